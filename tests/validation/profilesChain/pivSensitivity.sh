#!/bin/sh
# Beyond the paper (its open question, §4.2: can k be predicted from a-priori parameters?): on
# the chain test's flow, the sweep of cases/pivCalibration's study driver (pivStudy sweep): one
# parameter changed at a time from the paper's PIV (4/2/1/0.5 d43) and the case's camera:
# smallest window, pixel size (re-rendered), frame rate (re-rendered), texture off, plain
# spheres. Writes postProcessing/pivSensitivity/sweep.dat (and .png) in the case and fails
# unless every variant still recovers the velocity (a within 5 %) and underestimates T (the
# 95 % interval of k above 1), except 600 Hz, where pivFoam must warn instead.
#
# Usage: pivSensitivity.sh BINDIR CASE [NPAIRS]
set -e
bin=$1
case=$2
pairs=${3:-60}
top=$(cd "$(dirname "$0")/../../.." && pwd)
out="$case/postProcessing/pivSensitivity"
rm -rf "$out"
PATH="$bin:$top/build/bin:$PATH" GF_PROJECT_DIR="$top" \
    bash "$top/cases/pivCalibration/pivStudy" sweep "$case" "$out" "$pairs" SV1
# 600 Hz breaks the paper's rule (largest displacement above a quarter of the first window):
# pivFoam must warn, and T_PIV is then not a measurement, so k is not checked there
awk '!/^#/ { if ($17 < 0.95 || $17 > 1.05) { print "FAIL a = " $17 " for " $21; bad = 1 }
             if ($21 != "rate600Hz" && $9 <= 1) { print "FAIL k interval reaches 1 for " $21; bad = 1 } }
     END { exit bad }' "$out/sweep.dat"
if [ -d "$out/rate600Hz" ]; then
    grep -q "below 4x the largest displacement" "$out/rate600Hz"/log.pivFoam* \
        || { echo "FAIL no loss-of-pair warning from pivFoam at 600 Hz"; exit 1; }
fi
