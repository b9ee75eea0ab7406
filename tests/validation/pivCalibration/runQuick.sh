#!/bin/bash
# Description: run cases/pivCalibration/Allrun -quick in ROOT/cases (a copy of the case beside a
#   copy of the tutorial chuteFixed38's dictionaries, so that ../chuteFixed38 resolves) with the
#   executables of BIN_DIR, then check the numbers and the study's tables.
# Usage: runQuick.sh PROJECT_DIR ROOT BIN_DIR
set -u
top=$1; root=$2; bin=$3
rm -rf "$root"
mkdir -p "$root/cases/chuteFixed38" "$root/cases/pivCalibration" || exit 1
cp -r "$top/cases/chuteFixed38/constant" "$top/cases/chuteFixed38/system" "$root/cases/chuteFixed38/"
rm -f "$root/cases/chuteFixed38/constant/pivCalibration"
cp "$top/cases/pivCalibration/Allrun" "$top/cases/pivCalibration/pivStudy" "$root/cases/pivCalibration/"
# this build's executables first; listing the project's build/bin stops etc/bashrc prepending it
export PATH="$bin:$top/build/bin:$PATH"
export GF_PROJECT_DIR="$top"
cd "$root/cases/pivCalibration" || exit 1
./Allrun -quick || { echo "Allrun -quick failed"; exit 1; }

bad=0
fail() { echo "FAIL: $*"; bad=1; }
value() { gfDictionary "$1" -entry "$2" -value | tr -d '();'; }
cal=constant/pivCalibration
cat "$cal"
a=$(value $cal velocityFactor); aR2=$(value $cal velocityR2)
k=$(value $cal temperatureFactor); kR2=$(value $cal temperatureR2)
kLow=$(value $cal temperatureInterval | awk '{ print $1 }')
awk -v a="$a" -v r="$aR2" 'BEGIN { exit !(a >= 0.95 && a <= 1.05 && r >= 0.98) }' \
    || fail "velocity factor a = $a (R2 $aR2): want [0.95, 1.05], R2 >= 0.98"
awk -v k="$k" -v lo="$kLow" -v r="$kR2" 'BEGIN { exit !(k > 1 && lo > 1 && r >= 0.9) }' \
    || fail "temperature factor k = $k (low $kLow, R2 $kR2): want k and its interval > 1, R2 >= 0.9"

# Fig 5: five configurations; each recovers the velocity and underestimates T; four passes
# underestimate less than one (columns of pivStudy: passes 1, k 8, kLow 9, a 17, name 21)
table=study/configurations/configurations.dat
[ "$(grep -vc '^#' $table)" -eq 5 ] || fail "$table: not 5 configurations"
awk '!/^#/ { if ($17 < 0.95 || $17 > 1.05) { print "FAIL: a = " $17 " for " $21; bad = 1 }
             if ($9 <= 1) { print "FAIL: k interval reaches 1 for " $21; bad = 1 }
             if ($21 == "4d43") k1 = $8; if ($21 == "4-2-1-0.5d43") k4 = $8 }
     END { if (!(k4 < k1)) { print "FAIL: k of 4 passes " k4 " not below 1 pass " k1; bad = 1 }
           exit bad }' $table || bad=1
# the sweep: every variant underestimates T, except 600 Hz, where the largest displacement is
# more than a quarter of the first window (loss of pairs: pivFoam warns, T_PIV blows up)
table=study/sweep/sweep.dat
[ "$(grep -vc '^#' $table)" -eq 12 ] || fail "$table: not 12 variants"
awk '!/^#/ && $21 != "rate600Hz" && !($8 > 1) { print "FAIL: k = " $8 " for " $21; bad = 1 }
     END { exit bad }' $table || bad=1
grep -q "below 4x the largest displacement" study/sweep/rate600Hz/log.pivFoam.SV1 \
    || fail "no loss-of-pair warning from pivFoam at 600 Hz"
for png in postProcessing/calibratePIV/calibration.png study/configurations/configurations.png \
           study/sweep/sweep.png; do
    [ -s "$png" ] || fail "no $png"
done

# profiles.dat headers: the PIV surface velocity of each view within 10 % of the DEM truth's
for view in SV1 SV2; do
    dir=slopes/chuteFixed38/postProcessing/granularProfiles
    dem=$(sed -n 's/^# surfaceVelocity \([^ ]*\) .*/\1/p' "$dir/dem$view/profiles.dat")
    piv=$(sed -n 's/^# surfaceVelocity \([^ ]*\) .*/\1/p' "$dir/piv$view/profiles.dat")
    h=$(sed -n 's/^# flowHeight \([^ ]*\) .*/\1/p' "$dir/piv$view/profiles.dat")
    echo "$view: surface velocity DEM $dem, PIV $piv m/s; PIV flow height $h m"
    awk -v d="$dem" -v p="$piv" -v h="$h" 'BEGIN { exit !(d > 0 && p > 0 && h > 0 && p > 0.9*d && p < 1.1*d) }' \
        || fail "$view surface velocity: PIV $piv against DEM $dem m/s (flow height $h m)"
done
[ $bad -eq 0 ] && echo "pivCalibration -quick: all checks passed"
exit $bad
