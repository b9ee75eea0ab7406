#!/bin/bash
# Description: demChuteFoam on a broken copy of chuteFixed38: exit 1, one message naming the
#   file and keyword, and nothing written (no dem/, no postProcessing/).
# Usage: badInput.sh SOURCE_CASE DEST BIN_DIR PATTERN [FILE ENTRY VALUE]...
set -u
src=$1; dest=$2; bin=$3; pattern=$4; shift 4
rm -rf "$dest"; mkdir -p "$(dirname "$dest")"; cp -r "$src" "$dest"
cd "$dest" || exit 1
rm -rf dem postProcessing log.*
while [ $# -ge 3 ]; do
    "$bin/gfDictionary" "$1" -entry "$2" -set "$3" > /dev/null || exit 1
    shift 3
done
"$bin/demChuteFoam" > out.txt 2> err.txt; status=$?
cat out.txt err.txt
[ $status -eq 1 ] || { echo "expected exit status 1, got $status"; exit 1; }
grep -Eq "$pattern" err.txt || { echo "message does not match /$pattern/"; exit 1; }
[ ! -e dem ] && [ ! -e postProcessing ] || { echo "output was written"; exit 1; }
echo "PASS"
