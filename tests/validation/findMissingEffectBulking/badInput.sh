#!/bin/bash
# Description: findMissingEffect on a broken copy of a bulkingModels study made by
#   makeBulkingCase: exit 1, one message naming the file and keyword, no report written.
# Usage: badInput.sh BIN_DIR ROOT NAME MEASURED PATTERN [FILE ENTRY VALUE]...
#   copies ROOT/model and ROOT/MEASURED to ROOT/bad/NAME/, edits the model copy's FILE
#   (gfDictionary -entry ENTRY -set VALUE) and runs the study on the measured copy
set -u
bin=$1; root=$2; name=$3; measured=$4; pattern=$5; shift 5
dest=$root/bad/$name
rm -rf "$dest"; mkdir -p "$dest"
cp -r "$root/model" "$dest/model" && cp -r "$root/$measured" "$dest/measured" || exit 1
rm -rf "$dest/measured/postProcessing/findMissingEffect"   # of a study of the original
while [ $# -ge 3 ]; do
    "$bin/gfDictionary" "$dest/model/$1" -entry "$2" -set "$3" > /dev/null || exit 1
    shift 3
done
"$bin/findMissingEffect" -case "$dest/measured" -model "$dest/model" > "$dest/out.txt" 2> "$dest/err.txt"
status=$?
cat "$dest/out.txt" "$dest/err.txt"
[ $status -eq 1 ] || { echo "expected exit status 1, got $status"; exit 1; }
[ "$(wc -l < "$dest/err.txt")" -eq 1 ] || { echo "expected one line on stderr"; exit 1; }
grep -Eq "$pattern" "$dest/err.txt" || { echo "message does not match /$pattern/"; exit 1; }
[ ! -e "$dest/measured/postProcessing/findMissingEffect" ] || { echo "a report was written"; exit 1; }
[ ! -e "$dest/model.withDebulking" ] || { echo "a calibrated case was written"; exit 1; }
echo "PASS"
