#!/bin/sh
# The PIV configuration comparison of the paper (§3.2.1, Fig 5) on the chain test's footage,
# by the study driver of cases/pivCalibration (pivStudy configurations): 1, 2, 3 and 4 passes
# from a 4 d43 first window (halving), and 48/24/12/6 px; for each, the PIV of SV1 (first
# NPAIRS pairs) against the DEM truth of the same slice over the same time, calibrated through
# the origin. Writes postProcessing/pivConfigurations/configurations.dat (and .png) in the case
# and fails unless every configuration recovers the velocity (a within 5 %) and underestimates
# T (the 95 % interval of k above 1).
#
# Usage: pivConfigurations.sh BINDIR CASE [NPAIRS]
set -e
bin=$1
case=$2
pairs=${3:-60}
top=$(cd "$(dirname "$0")/../../.." && pwd)
out="$case/postProcessing/pivConfigurations"
rm -rf "$out"
# this build's executables first; listing the project's build/bin stops etc/bashrc prepending it
PATH="$bin:$top/build/bin:$PATH" GF_PROJECT_DIR="$top" \
    bash "$top/cases/pivCalibration/pivStudy" configurations "$case" "$out" "$pairs" SV1
# columns (pivStudy): kLow 9, a 17, name 21
awk '!/^#/ { if ($17 < 0.95 || $17 > 1.05) { print "FAIL a = " $17 " for " $21; bad = 1 }
             if ($9 <= 1) { print "FAIL k interval reaches 1 for " $21; bad = 1 } }
     END { exit bad }' "$out/configurations.dat"
