#!/bin/bash
# inputsCheckedFirst.sh MAKEPIVCASE PIVFOAM DIR SCENARIO
# issue 17 (bad-input corpus, pivFoam): pivDict, the image size, times.dat and the frame range
# are checked before any pair is skipped or computed and before anything is written, also when
# every pair is done already. Each SCENARIO edits a fresh copy of a finished case (3 images of
# 128 x 96 px, windows 32/16 px) and expects exit 1, one line naming the file, line and keyword
# (or the option), and every file of the case unchanged:
#   unknownUnit      windowSizes (32 16) [furlong]
#   windowMm         windowSizes (1.28 0.64) [mm] is 32/16 px at 0.04 mm/px (exit 0)
#   windowLarger     windowSizes (256 128) [px] on 128 x 96 images, pairs done
#   doneSummary      a run with every pair done reports the grid of the fields, not 0 x 0
#   threshold        validation { normalisedMedian { threshold -1; } }, pairs done and -overwrite
#   missingImage     img_000001.png removed while listed in times.dat
#   timesDecreasing  times.dat 0.002 / 0.001 / 0.003: piv.pvd must not be rewritten
#   emptyRange       -start 50, -start 2 -end 2, frames { start 5; }: no pair selected
set -u
makePivCase="$1"; pivFoam="$2"; root="$3"; scenario="$4"
fail() { echo "FAIL ($scenario): $*"; exit 1; }
fixture=$root/fixture.$scenario
case=$root/$scenario

rm -rf "$root/$scenario" "$fixture" && mkdir -p "$root" || fail "cannot make $root"
"$makePivCase" make "$fixture" -windows "32 16" -images 3 -width 128 -height 96 >/dev/null || fail "makePivCase"
firstRun=$("$pivFoam" -case "$fixture" 2>&1) || fail "the first run: $firstRun"
cp -a "$fixture" "$case" || fail "cp"

checksum() { (cd "$case" && find . -type f | LC_ALL=C sort | xargs -r -d '\n' md5sum); }

# expectError REGEX ARGS...: exit 1, one "pivFoam:" line (warnings aside) matching REGEX,
# no file of the case changed, no temporary left
expectError() {
    local regex="$1"; shift
    local before after out rc lines
    before=$(checksum)
    out=$("$pivFoam" -case "$case" "$@" 2>&1); rc=$?
    after=$(checksum)
    [ $rc -eq 1 ] || fail "pivFoam $* exited $rc, not 1: $out"
    lines=$(printf '%s\n' "$out" | grep '^pivFoam:' | grep -cv '^pivFoam: warning')
    [ "$lines" -eq 1 ] || fail "pivFoam $*: $lines error lines, not 1: $out"
    printf '%s\n' "$out" | grep -Eq -- "$regex" || fail "pivFoam $*: '$out' does not match /$regex/"
    [ "$before" = "$after" ] || fail "pivFoam $* changed files: $(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | head -4 | tr '\n' ' ')"
    [ -z "$(find "$case" -name '*.tmp.*')" ] || fail "pivFoam $* left a temporary"
    echo "ok: pivFoam $*: $(printf '%s\n' "$out" | grep '^pivFoam:' | grep -v '^pivFoam: warning')"
}
setWindows() { sed -i "s/^windowSizes (32 16) \[px\];/windowSizes $1;/" "$case/system/pivDict"; }

case $scenario in
unknownUnit)
    setWindows "(32 16) [furlong]"
    expectError "system/pivDict at line [0-9]+: keyword 'windowSizes': unit \[furlong\]: unknown unit 'furlong'"
    expectError "system/pivDict at line [0-9]+: keyword 'windowSizes': unit \[furlong\]" -overwrite ;;
windowMm)
    setWindows "(1.28 0.64) [mm]"
    out=$("$pivFoam" -case "$case" -overwrite 2>&1) || fail "windows in mm: $out"
    printf '%s\n' "$out" | grep -q "windows 32/16 px" || fail "(1.28 0.64) [mm] is not 32/16 px: $out"
    sed -i "s/^windowSizes (1.28 0.64) \[mm\];/windowSizes (1.28 0.64) [s];/" "$case/system/pivDict"
    expectError "system/pivDict at line [0-9]+: keyword 'windowSizes': \[s\] \(s\) cannot be converted" ;;
windowLarger)
    setWindows "(256 128) [px]"
    expectError "system/pivDict at line [0-9]+: keyword 'windowSizes': window size 256 px is larger than the image \(128x96 px\)"
    expectError "system/pivDict at line [0-9]+: keyword 'windowSizes': window size 256 px" -overwrite ;;
doneSummary)
    grid=$(printf '%s\n' "$firstRun" | grep -o '[0-9]* x [0-9]* vectors') || fail "no grid in the first run: $firstRun"
    [ "$grid" != "0 x 0 vectors" ] || fail "the first run has a 0 x 0 grid"
    out=$("$pivFoam" -case "$case" 2>&1) || fail "the rerun: $out"
    printf '%s\n' "$out" | grep -q "2 pairs (0 computed, 2 already done), windows 32/16 px, $grid$" \
        || fail "the rerun does not report the grid of the fields ($grid): $out"
    ! printf '%s\n' "$out" | grep -q "0 x 0 vectors\|% valid" || fail "the rerun reports 0 x 0 vectors or a % valid of no pair: $out" ;;
threshold)
    echo 'validation { normalisedMedian { threshold -1; } }' >> "$case/system/pivDict"
    regex="system/pivDict at line [0-9]+: .*'threshold' = -1 is outside \\(0, 100\\]"
    expectError "$regex"
    expectError "$regex" -overwrite ;;
missingImage)
    rm "$case/images/SV1/img_000001.png"
    regex="images/SV1/times.dat at line 3: image 1 is listed here but .*images/SV1/img_000001.png is missing"
    expectError "$regex" -overwrite
    expectError "$regex" ;;
timesDecreasing)
    printf '# index time [s]\n0 0.002\n1 0.001\n2 0.003\n' > "$case/images/SV1/times.dat"
    regex="images/SV1/times.dat: images .*img_000000.png and .*img_000001.png have no positive time interval"
    expectError "$regex" -overwrite
    expectError "$regex" ;;
emptyRange)
    expectError "option -start 50 selects no image pair: view SV1 has 3 images \(positions 0..2\)" -start 50
    expectError "option -start 2, option -end 2 selects no image pair: view SV1 has 3 images" -start 2 -end 2
    echo 'frames { start 5; }' >> "$case/system/pivDict"
    expectError "system/pivDict at line [0-9]+: frames start 5 selects no image pair: view SV1 has 3 images"
    out=$("$pivFoam" -case "$case" -start 1 2>&1) || fail "-start 1 over frames start 5: $out" ;;
*)
    fail "unknown scenario" ;;
esac
echo "ok: $scenario"
