#!/bin/bash
# perViewPixelSize.sh MAKEPIVCASE BINDIR DIR
# issue 18 item 1: one view resolver (gf::ViewGeometry). Lab-like footage without viewInfo whose
# pixel size is given for its view only (cameraProperties views/SV1 pixelSize 5e-5 m, the top
# level 4e-5 m for the other views): pivFoam, granularProfiles and trackBoundary must all use
# 5e-5 m, so every stage gives the same m/s, that of the known shear u = 6 px/frame z/H.
# With the top-level value in any stage, its m/s would be 0.8 times the truth.
set -u
make="$1"; bin="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir" && "$make" make "$dir" -flow shear -u 6 -windows "32 16" -images 4 -width 256 -height 256 \
    > /dev/null || fail "makePivCase"
rm -f "$dir/images/SV1/viewInfo"        # footage: the camera is described in cameraProperties only
cat > "$dir/constant/cameraProperties" <<'DICT'
FoamFile { format ascii; class dictionary; object cameraProperties; }
pixelSize 4e-05 [m];     // every view but SV1
frameRate 1000 [Hz];
d43       2e-4 [m];      // the one place for the grain size of footage
views
{
    SV1 { wall yLow; pixelSize 5e-5 [m]; }
}
DICT
cat > "$dir/system/postProcessDict" <<'DICT'
FoamFile { format ascii; class dictionary; object postProcessDict; }
baseTop      0 [m];
binHeight    10 [d43];
steadyWindow all;
boundary { }
DICT
for app in pivFoam "granularProfiles -source piv" trackBoundary; do
    log=$("$bin"/$app -case "$dir" 2>&1) || fail "$app: $log"
done
# u [m/s] = 6 px/frame * z/(256 px) * 5e-5 m/px * 1000 Hz, z in px = z [m] / 5e-5
slope=$(awk 'BEGIN { print 6*1000/256 }')      # m/s per m of height

# pivFoam: the grid spacing (8 px) and the m/s field U against u [px/frame] (their maxima)
vti="$dir/piv/SV1/000000.vti"
spacing=$(grep -o 'Spacing="[^ ]*' "$vti" | head -1 | cut -d'"' -f2)
uMax=$(grep -o 'Name="u" format="binary" RangeMin="[^"]*" RangeMax="[^"]*"' "$vti" | sed 's/.*RangeMax="//; s/"//')
UMax=$(grep -o 'Name="U" NumberOfComponents="3" format="binary" RangeMin="[^"]*" RangeMax="[^"]*"' "$vti" | sed 's/.*RangeMax="//; s/"//')
awk -v s="$spacing" -v u="$uMax" -v U="$UMax" 'BEGIN {
    if (s < 0.000399 || s > 0.000401) { print "pivFoam: vector spacing " s " m, not 8 px of 5e-5 m"; exit 1 }
    r = U/u; if (r < 0.0495 || r > 0.0505) { print "pivFoam: U/u = " r " m/s per px/frame, not 0.05"; exit 1 }
    print "pivFoam: spacing " s " m, U/u " r " m/s per px/frame" }' || fail "pivFoam's scale"

# trackBoundary: every row of every frame from z 3 to 11 mm within 2 % of the shear
awk -v a="$slope" '!/^#/ && NF == 4 && $2 > 0.003 && $2 < 0.011 {
        n++; e = $3/(a*$2) - 1; if (e > worst || -e > worst) worst = (e < 0 ? -e : e) }
    END { if (n < 20) { print "trackBoundary: only " n " rows"; exit 1 }
          print "trackBoundary: " n " rows, worst " 100*worst " % from the truth"; exit worst > 0.02 }' \
    "$dir/postProcessing/trackBoundary/velocityMap.dat" || fail "trackBoundary's m/s"

# granularProfiles: each full bin (z 4 to 12 mm) against the shear at the mean height of its
# vectors, 0.4 mm apart from 0.375 mm: within 2 %
awk -v a="$slope" '!/^#/ && $1 > 0.004 && $1 < 0.012 {
        lo = $1 - 0.001; zs = 0; m = 0
        for (z = 0.000375; z < lo + 0.002; z += 0.0004) if (z >= lo) { zs += z; m++ }
        e = $4/(a*zs/m) - 1; n++; if (e > worst || -e > worst) worst = (e < 0 ? -e : e) }
    END { if (n < 3) { print "granularProfiles: only " n " bins"; exit 1 }
          print "granularProfiles: " n " bins, worst " 100*worst " % from the truth"; exit worst > 0.02 }' \
    "$dir/postProcessing/granularProfiles/pivSV1/profiles.dat" || fail "granularProfiles' m/s"
echo "ok: the per-view pixel size gives the same m/s in pivFoam, granularProfiles and trackBoundary"
