#!/bin/bash
# Description: copy a chute case into the test folder, shorten it with gfDictionary, run
#   its Allrun with the executables of this build, and require a steady state.
# Usage: runCase.sh SOURCE_CASE DEST BIN_DIR PROJECT_DIR [FILE ENTRY VALUE]...
set -u
src=$1; dest=$2; bin=$3; top=$4; shift 4
rm -rf "$dest"; mkdir -p "$(dirname "$dest")"; cp -r "$src" "$dest"
# this build's executables first; listing the project's build/bin stops etc/bashrc prepending it
export PATH="$bin:$top/build/bin:$PATH"
export GF_PROJECT_DIR="$top"
cd "$dest" || exit 1
# the copy lives outside cases/: point its scripts at the project's RunFunctions
sed -i "s|\.\./\.\./bin/RunFunctions|$top/bin/RunFunctions|" Allrun Allclean
./Allclean > /dev/null 2>&1
while [ $# -ge 3 ]; do
    gfDictionary "$1" -entry "$2" -set "$3" || exit 1
    shift 3
done
./Allrun; status=$?
log=log.demChuteFoam; [ -f $log ] || log=log.demChuteFoam.failed
tail -n 12 "$log"
[ $status -eq 0 ] || { echo "Allrun failed with status $status"; exit 1; }
grep -q "steady at t = " "$log" || { echo "no steady state reached"; exit 1; }
echo "steady state reached and frames written: $(ls dem/frames | wc -l)"
