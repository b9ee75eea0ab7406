#!/bin/bash
# partialRange.sh MAKEPIVCASE PIVFOAM DIR
# issue 17: a run over part of the frame range of a finished case keeps every field in piv.pvd,
# and a range that cannot be run (start after end, stride below 1) changes nothing.
set -u
makePivCase="$1"; pivFoam="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
datasets() { grep -c '<DataSet' "$dir/piv/SV1/piv.pvd"; }

rm -rf "$dir"
"$makePivCase" make "$dir" -flow uniform -u 1 -v 0 -windows '32' -images 6 -width 96 -height 64 >/dev/null \
    || fail "makePivCase"
"$pivFoam" -case "$dir" >/dev/null || fail "the full run"
[ "$(datasets)" -eq 5 ] || fail "the full run lists $(datasets) fields, not 5"

"$pivFoam" -case "$dir" -start 1 -end 3 -overwrite >/dev/null || fail "-start 1 -end 3"
[ "$(datasets)" -eq 5 ] || fail "after -start 1 -end 3 piv.pvd lists $(datasets) fields, not 5"
"$pivFoam" -case "$dir" -start 0 -stride 2 >/dev/null || fail "-stride 2"
[ "$(datasets)" -eq 5 ] || fail "after -stride 2 piv.pvd lists $(datasets) fields, not 5"
for i in 000000 000001 000002 000003 000004; do
    grep -q "file=\"$i.vti\"" "$dir/piv/SV1/piv.pvd" || fail "$i.vti is not in piv.pvd"
done
grep -o 'timestep="[^"]*"' "$dir/piv/SV1/piv.pvd" | sort -c -t'"' -k2 -g || fail "piv.pvd is not sorted by time"

before=$(cd "$dir/piv" && find . -type f | sort | xargs md5sum)
expectFailure() {
    local regex="$1"; shift
    err=$("$pivFoam" -case "$dir" "$@" 2>&1 >/dev/null); rc=$?
    [ $rc -eq 1 ] || fail "pivFoam $* exited $rc, not 1: $err"
    [ "$(printf '%s\n' "$err" | grep -c .)" -eq 1 ] || fail "pivFoam $*: not one line: $err"
    printf '%s' "$err" | grep -Eq -- "$regex" || fail "pivFoam $*: '$err' does not match '$regex'"
    echo "ok: pivFoam $*: $err"
}
expectFailure "option -start 300 is after -end 100" -start 300 -end 100
expectFailure "option -stride 0 must be 1 or more" -stride 0
expectFailure "option -stride -1 must be 1 or more" -stride -1
expectFailure "option -start -2 must be 0 or more" -start -2
echo 'frames { start 4; end 2; }' >> "$dir/system/pivDict"
expectFailure "pivDict at line [0-9]+: frames start 4 is after frames end 2" -overwrite
expectFailure "pivDict at line [0-9]+: option -start 3 is after frames end 2" -start 3
after=$(cd "$dir/piv" && find . -type f | sort | xargs md5sum)
[ "$before" = "$after" ] || fail "a rejected run changed piv/"
echo "ok: piv.pvd keeps every field; bad ranges change nothing"

# a run that stops on an error (a truncated image) still lists the pairs it finished
rm -rf "$dir/piv"
sed -i '/^frames { start 4; end 2; }$/d' "$dir/system/pivDict"
head -c 300 "$dir/images/SV1/img_000003.png" > "$dir/truncated.png" && mv "$dir/truncated.png" "$dir/images/SV1/img_000003.png"
err=$("$pivFoam" -case "$dir" 2>&1 >/dev/null) && fail "a truncated image did not stop pivFoam"
printf '%s' "$err" | grep -q "img_000003.png" || fail "the error does not name the truncated image: $err"
[ "$(datasets)" -eq 2 ] || fail "after the error piv.pvd lists $(datasets) fields, not the 2 finished"
echo "ok: a run stopped by an error lists the 2 pairs it finished"
