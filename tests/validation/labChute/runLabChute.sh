#!/bin/bash
# Description: copy cases/labChute into the test folder and run its Allrun with the executables
#   of this build (on footage made from, and k taken from, the CI copy of chuteFixed38).
# Usage: runLabChute.sh CASE_SOURCE DEST BIN_DIR PROJECT_DIR FROM [ALLRUN OPTIONS...]
#   FOOTAGE_FROM=DIR (environment): link DIR/footage and DIR/calibration instead of making them
set -u
src=$1; dest=$2; bin=$3; top=$4; from=$5; shift 5
rm -rf "$dest"; mkdir -p "$(dirname "$dest")"; cp -r "$src" "$dest"
export PATH="$bin:$top/build/bin:$PATH"
export GF_PROJECT_DIR="$top"
cd "$dest" || exit 1
sed -i "s|\.\./\.\./bin/RunFunctions|$top/bin/RunFunctions|" Allrun Allclean
if [ -n "${FOOTAGE_FROM:-}" ]; then
    ln -s "$FOOTAGE_FROM/footage" footage && ln -s "$FOOTAGE_FROM/calibration" calibration || exit 1
fi
./Allrun -from "$from" -calibration "$from" "$@"; status=$?
for log in log.*; do echo "== $log"; tail -n 4 "$log"; done
exit $status
