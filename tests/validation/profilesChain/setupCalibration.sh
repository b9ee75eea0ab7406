#!/bin/bash
# k for the user's setup (issue 16, item 6): pivStudy setup takes the pivSetup of other footage
# (other pixels per d43, frame rate and windows), re-renders the calibrated profilesChain case
# with it, runs PIV, profiles and calibratePIV, and writes a k whose `setup` is that footage's:
# granularProfiles then applies it to footage of that setup without a mismatch. A pivSetup
# without d43 (pixels per d43 unknown) is refused with one line naming the file.
#   setupCalibration.sh BIN CASE PROJECT   (CASE: the calibrated profilesChain case; unchanged)
set -e
bin=$1 case=$2 project=$3 work=$2.userSetup
fail() { echo "setupCalibration: $*" >&2; exit 1; }
export PATH="$bin:$PATH" GF_PROJECT_DIR="$project"
study="$project/cases/pivCalibration/pivStudy"
rm -rf "$work" && mkdir -p "$work"
before=$(cd "$case" && find . -type f | LC_ALL=C sort | xargs md5sum)

# the other footage: 60 µm pixels (14.6 px per d43 of 0.8754 mm), pairs 1/900 s apart, 64/32/16 px
cat > "$work/pivSetup" <<'END'
FoamFile { format ascii; class dictionary; object pivSetup; }
pixelSize       6e-05 [m];
d43             0.0008754 [m];
pairInterval    0.001111111111 [s];
windowSizes     (64 32 16);
END
PAIRS=40 VIEWS=SV1 "$study" setup "$work/pivSetup" "$work/out" "$case" > "$work/log" 2>&1 ||
    { tail -20 "$work/log"; fail "pivStudy setup failed"; }
cal="$work/out/constant/pivCalibration"
[ -f "$cal" ] || fail "no $cal"
value() { "$bin/gfDictionary" "$cal" -entry "$1" -value | tr -d '();[]a-z' | xargs; }
k=$(value temperatureFactor | awk '{ print $1 }')
awk -v k="$k" 'BEGIN { exit !(k > 1 && k < 10) }' || fail "k = $k (PIV misses part of T: k > 1)"
px=$(value setup/pixelSize) dt=$(value setup/pairInterval) w=$(value setup/windowSizes)
awk -v p="$px" 'BEGIN { exit !(p > 5.88e-5 && p < 6.12e-5) }' || fail "setup pixelSize $px, not 6e-05 m"
awk -v t="$dt" 'BEGIN { exit !(t > 0.00109 && t < 0.00113) }' || fail "setup pairInterval $dt, not 1/900 s"
[ "$w" = "64 32 16" ] || fail "setup windowSizes '$w', not (64 32 16)"
grep -q "T_DEM2D" "$work/log" || fail "no k line in the log"

# footage of that setup: k applied without a word (the variant's fields are such footage)
variant="$work/out/$(basename "$case")"
cp "$cal" "$variant/constant/pivCalibration"
"$bin/granularProfiles" -case "$variant" -source piv -view SV1 > "$work/log.profiles" 2>&1 ||
    fail "granularProfiles failed on footage of the setup"
! grep -q "other settings" "$work/log.profiles" || { cat "$work/log.profiles"; fail "a setup warning on footage of the setup"; }
! grep -q "temperatureFactorMismatch" "$variant/postProcessing/granularProfiles/pivSV1/profiles.dat" ||
    fail "a mismatch line on footage of the setup"

# pixels per d43 unknown: refused, one line naming the file
sed 's/^d43 .*/d43 0 [m];/' "$work/pivSetup" > "$work/pivSetup.noD43"
if "$study" setup "$work/pivSetup.noD43" "$work/bad" "$case" > "$work/log.bad" 2>&1; then
    fail "a pivSetup without d43 was accepted"
fi
grep -q "pivSetup.noD43 needs pixelSize > 0, d43 > 0" "$work/log.bad" || { cat "$work/log.bad"; fail "no message naming the file"; }

after=$(cd "$case" && find . -type f | LC_ALL=C sort | xargs md5sum)
[ "$before" = "$after" ] || fail "the source case changed"
rm -rf "$work"
echo "setupCalibration: PASS (k $k for 6e-05 m, 900 Hz, 64/32/16 px)"
