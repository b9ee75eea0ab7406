#!/bin/sh
# Which k (issue 19, item 4): constant/pivCalibration records the camera and PIV settings of
# its footage (setup, from piv/<view>/pivSetup); granularProfiles applies k to footage made
# with the same settings without a word, and to other footage with a warning naming both
# settings and a `# temperatureFactorMismatch` line in the profiles table.
#   calibrationSetup.sh BIN CASE      (CASE: the calibrated profilesChain case; left unchanged)
set -e
bin=$1 case=$2 copy=$2.setup
fail() { echo "calibrationSetup: $*" >&2; exit 1; }
grep -q "^setup" "$case/constant/pivCalibration" || fail "no setup in $case/constant/pivCalibration"

rm -rf "$copy" && cp -r "$case" "$copy"
"$bin/granularProfiles" -case "$copy" -source piv -view SV1 > "$copy/log.same" 2>&1 ||
    fail "granularProfiles failed on the calibration's own footage"
table="$copy/postProcessing/granularProfiles/pivSV1/profiles.dat"
grep -q "^# temperatureFactor " "$table" || fail "k not applied"
! grep -q "temperatureFactorMismatch" "$table" || fail "a mismatch on the calibration's own footage"
! grep -q "other settings" "$copy/log.same" || fail "a warning on the calibration's own footage"

# the same k on footage processed with other windows and filmed at another rate
"$bin/gfDictionary" "$copy/piv/SV1/pivSetup" -entry windowSizes -set "(48 24 12)" > /dev/null
"$bin/gfDictionary" "$copy/piv/SV1/pivSetup" -entry pairInterval -set "0.01 [s]" > /dev/null
"$bin/granularProfiles" -case "$copy" -source piv -view SV1 > "$copy/log.other" 2>&1 ||
    fail "granularProfiles failed on footage of other settings (it should warn only)"
grep -q "(48 24 12) px in view SV1" "$copy/log.other" || { cat "$copy/log.other"; fail "no window warning"; }
grep -q "0.01 s in view SV1" "$copy/log.other" || fail "no pair-interval warning"
[ "$(grep -c "^# temperatureFactorMismatch" "$table")" = 2 ] || fail "not 2 mismatch lines in $table"
rm -rf "$copy"
echo "calibrationSetup: PASS"
