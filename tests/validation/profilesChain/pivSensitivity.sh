#!/bin/sh
# Beyond the paper (its open question, §4.2: can k be predicted from a-priori parameters?):
# on the chain test's flow, re-render SV1 with one camera parameter changed at a time and
# measure k again with the paper's PIV (4/2/1/0.5 d43): grain texture off, half the pixels per
# d43 (0.08 mm/px), half the frame rate (900 Hz). Writes pivSensitivity.dat in the case's
# postProcessing/ and fails unless every variant still recovers the velocity (a within 5 %) and
# underestimates T (k > 1).
#
# Usage: pivSensitivity.sh BINDIR CASE [NPAIRS]
set -e
bin=$1
case=$2
pairs=${3:-60}
out="$case/postProcessing/pivSensitivity"
rm -rf "$out"
mkdir -p "$out"
table="$out/pivSensitivity.dat"
printf '# k against camera parameters on %s (SV1, <= %s pairs, PIV 4/2/1/0.5 d43)\n' "$case" "$pairs" > "$table.tmp"
printf '# pxPerD43 [] frameRate [Hz] texture [] k [] kLow [] kHigh [] kR2 [] a [] variant\n' >> "$table.tmp"
for variant in "baseline||" "noTexture|render/texture/amplitude|0" \
               "halfResolution|pixelSize|0.08 [mm]" "halfFrameRate|frameRate|900 [Hz]"; do
    name=${variant%%|*}
    rest=${variant#*|}
    entry=${rest%%|*}
    value=${rest#*|}
    dir="$out/$name"
    mkdir -p "$dir/system" "$dir/postProcessing/granularProfiles"
    ln -s "$(cd "$case" && pwd)/dem" "$dir/dem"
    cp -r "$case/constant" "$dir/constant"
    rm -f "$dir/constant/pivCalibration"
    cp "$case/system/pivDict" "$case/system/postProcessDict" "$dir/system/"
    cp -r "$case/postProcessing/granularProfiles/demSV1" "$dir/postProcessing/granularProfiles/"
    if [ -n "$entry" ]; then
        "$bin/gfDictionary" "$dir/constant/cameraProperties" -entry "$entry" -set "$value"
    fi
    "$bin/renderSideViews" -case "$dir" -view SV1 > "$dir/log.renderSideViews" 2>&1
    images=$(ls "$dir/images/SV1" | grep -c '^img_')
    last=$((images - 1))
    [ "$last" -gt "$pairs" ] && last=$pairs
    "$bin/pivFoam" -case "$dir" -view SV1 -end "$last" > "$dir/log.pivFoam" 2>&1
    "$bin/granularProfiles" -case "$dir" -source piv -view SV1 > "$dir/log.granularProfiles" 2>&1
    "$bin/calibratePIV" -case "$dir" -resamples 500 > "$dir/log.calibratePIV" 2>&1
    awk -v name="$name" -v info="$dir/images/SV1/viewInfo" -v cam="$dir/constant/cameraProperties" '
        BEGIN { while ((getline line < info) > 0) {
                    n = split(line, f, /[ \t;]+/)
                    if (f[1] == "pixelSize") px = f[2]
                    if (f[1] == "frameRate") rate = f[2]
                    if (f[1] == "flowD43") d = f[2] }
                texture = 1
                while ((getline line < cam) > 0) if (line ~ /amplitude[ \t]+0;/) texture = 0 }
        /^temperatureFactor /   { k = $2 }
        /^temperatureInterval / { gsub(/[();]/, ""); lo = $2; hi = $3 }
        /^temperatureR2 /       { kr = $2 }
        /^velocityFactor /      { a = $2 }
        END { gsub(/;/, "", k); gsub(/;/, "", kr); gsub(/;/, "", a)
              printf "%.4g %s %d %s %s %s %s %s %s\n", d/px, rate, texture, k, lo, hi, kr, a, name }' \
        "$dir/constant/pivCalibration" >> "$table.tmp"
done
mv "$table.tmp" "$table"
cat "$table"
awk '!/^#/ { if ($8 < 0.95 || $8 > 1.05) { print "FAIL a = " $8 " for " $9; bad = 1 }
             if ($5 <= 1) { print "FAIL k interval reaches 1 for " $9; bad = 1 } }
     END { exit bad }' "$table"
