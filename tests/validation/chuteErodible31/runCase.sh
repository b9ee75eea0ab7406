#!/bin/bash
# Description: copy the erodible-bed tutorial into the test folder, set entries with gfDictionary,
#   run its Allrun (DEM -> render -> PIV -> transient profiles -> trackBoundary -> bulkingModels)
#   with the executables of this build.
# Usage: runCase.sh SOURCE_CASE DEST BIN_DIR PROJECT_DIR [ALLRUN_OPTION...] -- [FILE ENTRY VALUE]...
set -u
src=$1; dest=$2; bin=$3; top=$4; shift 4
allrunOptions=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do allrunOptions+=("$1"); shift; done
[ $# -gt 0 ] && shift
rm -rf "$dest"; mkdir -p "$(dirname "$dest")"; cp -r "$src" "$dest"
export PATH="$bin:$top/build/bin:$PATH"
export GF_PROJECT_DIR="$top"
cd "$dest" || exit 1
sed -i "s|\.\./\.\./bin/RunFunctions|$top/bin/RunFunctions|" Allrun Allclean
./Allclean > /dev/null 2>&1
while [ $# -ge 3 ]; do
    gfDictionary "$1" -entry "$2" -set "$3" || exit 1
    shift 3
done
start=$(date +%s)
./Allrun "${allrunOptions[@]}"; status=$?
echo "Allrun: $(( $(date +%s) - start )) s wall"
for log in log.demChuteFoam log.trackBoundary log.bulkingModels; do
    [ -f $log ] && { echo "== $log"; tail -n 6 $log; }
done
[ $status -eq 0 ] || { echo "Allrun failed with status $status"; ls log.*; exit 1; }
echo "frames: $(ls dem/frames | wc -l), PIV fields: $(ls piv/SV1/*.vti | wc -l)"
