#!/bin/sh
# The PIV configuration comparison of the paper (§3.2.1, Fig 5) on the chain test's footage:
# 1, 2, 3 and 4 passes from a 4 d43 first window (halving), and 48/24/12/6 px; for each, the
# PIV of SV1 (first NPAIRS pairs) against the DEM truth of the same slice, calibrated through
# the origin. Writes pivConfigurations.dat in the case's postProcessing/ and fails unless every
# configuration recovers the velocity (a within 5 %) and underestimates T (k > 1).
#
# Usage: pivConfigurations.sh BINDIR CASE [NPAIRS]
set -e
bin=$1
case=$2
pairs=${3:-60}
out="$case/postProcessing/pivConfigurations"
rm -rf "$out"
mkdir -p "$out"
table="$out/pivConfigurations.dat"
printf '# PIV configurations on %s (SV1, %s pairs): T_DEM2D = k T_PIV, v_DEM = a v_PIV\n' "$case" "$pairs" > "$table.tmp"
printf '# passes [] k [] kLow [] kHigh [] kR2 [] a [] aR2 [] within20 [%%] config\n' >> "$table.tmp"
status=0
for config in "1|(4) [d43]" "2|(4 2) [d43]" "3|(4 2 1) [d43]" "4|(4 2 1 0.5) [d43]" "4|(48 24 12 6) [px]"; do
    passes=${config%%|*}
    sizes=${config#*|}
    name=$(echo "$sizes" | tr -d '()[] ' | tr -c 'a-zA-Z0-9\n' '_')
    dir="$out/$name"
    mkdir -p "$dir/system" "$dir/postProcessing/granularProfiles"
    for link in dem images; do ln -s "$(cd "$case" && pwd)/$link" "$dir/$link"; done
    cp -r "$case/constant" "$dir/constant"
    rm -f "$dir/constant/pivCalibration"
    cp -r "$case/postProcessing/granularProfiles/demSV1" "$dir/postProcessing/granularProfiles/"
    printf 'FoamFile { object pivDict; }\nwindowSizes %s;\noverlap 0.5;\n' "$sizes" > "$dir/system/pivDict"
    cp "$case/system/postProcessDict" "$dir/system/"
    "$bin/pivFoam" -case "$dir" -view SV1 -end "$pairs" > "$dir/log.pivFoam" 2>&1
    "$bin/granularProfiles" -case "$dir" -source piv -view SV1 > "$dir/log.granularProfiles" 2>&1
    "$bin/calibratePIV" -case "$dir" -resamples 500 > "$dir/log.calibratePIV" 2>&1
    awk -v passes="$passes" -v config="$sizes" '
        /^temperatureFactor /   { k = $2 }
        /^temperatureInterval / { gsub(/[();]/, ""); lo = $2; hi = $3 }
        /^temperatureR2 /       { kr = $2 }
        /^velocityFactor /      { a = $2 }
        /^velocityR2 /          { ar = $2 }
        /^temperatureWithin20 / { w = $2 }
        END { gsub(/;/, "", k); gsub(/;/, "", kr); gsub(/;/, "", a); gsub(/;/, "", ar); gsub(/;/, "", w);
              printf "%s %s %s %s %s %s %s %s \"%s\"\n", passes, k, lo, hi, kr, a, ar, w, config }' \
        "$dir/constant/pivCalibration" >> "$table.tmp"
done
mv "$table.tmp" "$table"
cat "$table"
# every configuration: a within 5 %, k > 1
awk '!/^#/ { if ($6 < 0.95 || $6 > 1.05) { print "FAIL a = " $6 " for " $9; bad = 1 }
             if ($3 <= 1) { print "FAIL k interval reaches 1 for " $9; bad = 1 } }
     END { exit bad }' "$table"
