#!/bin/bash
# Description: table-driven bad-input corpus (issue 17, item 7). Builds small base fixtures once,
#   then for every row of cases.tsv copies a fixture, applies the edit, runs the command and checks:
#   - expect "err": exit status in 1..127 (not 0, not a signal), no "terminate called" /
#     "Segmentation fault" / "Aborted"; exactly one line starting with "<exe>:" (the one-line error);
#     the output (stdout + stderr) matches the regex; the checksum of every file of the case is the
#     same before and after the run (nothing lost, changed or half-written; the emptied .*.lock
#     files of gf::StageLock are bookkeeping, not outputs, and left out); no temporary
#     (*.tmp.*, tmp_*) left anywhere in the case.
#   - expect "warn": exit status 0, the output matches the regex, no temporary left.
#   - expect "either": "err" when the exit status is not 0, else "warn" (unknown keywords: an
#     error or a warning naming file, line and keyword are both fine; silence is not).
#   - expect "failed" (a run that fails after it has started and reports it by its exit status
#     and a warning: demChuteFoam 2 not steady, 3 stopped): as "err", but the one "<exe>:" line
#     may be a warning.
#   A row with a knownBug entry that fails is reported as KNOWN-FAIL (not a pass, not a failure);
#   one that passes is reported as XPASS (the bug may be fixed: update the table).
# Usage: run.sh BIN_DIR WORK_DIR [NAME...]     (NAME: a case name, a category, or a shell glob
#   of either, e.g. 'piv.*' for every pivFoam case or frame for the corrupt-frame cases)
#   BADINPUT_KEEP=1 keeps the copies of passing cases as well (failing ones are always kept).
set -u
if [ $# -lt 2 ]; then echo "Usage: run.sh BIN_DIR WORK_DIR [NAME...]" >&2; exit 2; fi
bin=$(cd "$1" && pwd) || exit 2
mkdir -p "$2" || exit 2
work=$(cd "$2" && pwd)
shift 2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(cd "$here/../.." && pwd)
table=$here/cases.tsv
export PATH="$bin:$PATH"
fix=$work/fixtures
cases=$work/cases
mkdir -p "$fix" "$cases"
SECONDS=0

have() { [ -x "$bin/$1" ]; }
log() { echo "$*" >&2; }

# ---------------------------------------------------------------------------------------------
# Fixtures: each built once (a fixture folder with a .done marker is reused) from the helpers
# makePivCase, makeProfilesCase, makeBulkingCase and the tutorial cases; every one holds the
# outputs of a successful run, which the failing runs must leave as they are.
# ---------------------------------------------------------------------------------------------
needed=""
fixtureOf() { awk -F'\t' -v n="$1" '$1 == n { print $3 }' "$table"; }

build() {
    local name=$1 dir=$fix/$1
    # reused unless an executable of BIN_DIR is newer (a rebuild makes the fixtures again)
    if [ -e "$dir/.done" ]; then
        [ -z "$(find "$bin" -maxdepth 1 -type f -newer "$dir/.done" -print -quit)" ] && return 0
    fi
    rm -rf "$dir"
    case $name in
    piv)    # 3 synthetic 128 x 96 images, uniform (3.3, 1.7) px, windows 32/16 px, PIV run
        makePivCase make "$dir" -windows "32 16" -images 3 -width 128 -height 96 &&
        pivFoam -case "$dir" ;;
    prof)   # makeProfilesCase: DEM frames + PIV fields; profiles (dem, piv SV1), calibratePIV
        makeProfilesCase make "$dir" &&
        granularProfiles -case "$dir" -source dem &&
        granularProfiles -case "$dir" -source piv -view SV1 &&
        calibratePIV -case "$dir" -resamples 200 ;;
    rend)   # the DEM frames of prof, rendered at 20 Hz (52 images per view)
        build prof && mkdir -p "$dir" && cp -r "$fix/prof/dem" "$fix/prof/constant" "$dir/" &&
        rm -f "$dir/constant/pivCalibration" &&
        gfDictionary "$dir/constant/cameraProperties" -entry frameRate -set "20 [Hz]" &&
        renderSideViews -case "$dir" ;;
    tb)     # trackBoundary on the PIV fields of prof, with a column narrower than the field
        build prof && mkdir -p "$dir" &&
        cp -r "$fix/prof/dem" "$fix/prof/piv" "$fix/prof/constant" "$fix/prof/system" "$dir/" &&
        mkdir -p "$dir/images/SV1" && cp "$fix/prof/images/SV1/times.dat" "$dir/images/SV1/" &&
        rm -rf "$dir/dem/frames" &&
        gfDictionary "$dir/system/postProcessDict" -entry boundary/columnWidth -set "4 [d43]" &&
        trackBoundary -case "$dir" -noPlot ;;
    bulk)   # makeBulkingCase: model + measured (hidden) of a bulkingModels study; its report
        makeBulkingCase make "$dir" && rm -rf "$dir/badColumn" "$dir/badTimes" "$dir/null" &&
        findMissingEffect -case "$dir/hidden" -model "$dir/model" ;;
    bm)     # bulkingModels on the measured case of bulk (SV1 zones as the zones table)
        build bulk && mkdir -p "$dir/system" && cp -r "$fix/bulk/hidden/dem" "$dir/" &&
        mkdir -p "$dir/postProcessing/trackBoundary" &&
        cp "$fix/bulk/hidden/postProcessing/trackBoundary/SV1/zones.dat" "$dir/postProcessing/trackBoundary/" &&
        cp "$fix/bulk/model/system/postProcessDict" "$dir/system/" &&
        bulkingModels -case "$dir" -noPlot ;;
    mui)    # the muIChute tutorial case, run
        mkdir -p "$dir" && cp -r "$src/cases/muIChute/constant" "$src/cases/muIChute/system" "$dir/" &&
        muIChuteFoam -case "$dir" ;;
    cam)    # five synthetic chessboard views, calibrated (lens and pixelSize written)
        makePivCase chessboards "$dir" && mkdir -p "$dir/constant" &&
        calibrateCamera -case "$dir" -corners 10x7 -pitch 0.02 ;;
    gfd)    # one plain dictionary for gfDictionary
        mkdir -p "$dir" && cp "$src/cases/chuteFixed38/system/controlDict" "$dir/dict" ;;
    dem)    # the tiny chute of chuteFixedResume (inputs only; demChuteFoam -dryRun reads them)
        (   src="$src/cases/chuteFixed38"
            . "$src/../../tests/validation/chuteFixedResume/tinyCase.sh"
            makeCase "$dir" ) ;;
    demRun) # the same tiny chute, run (~270 grains, 180 frames; ~10 s)
        build dem && cp -r "$fix/dem" "$dir" && rm -f "$dir/.done" && demChuteFoam -case "$dir" ;;
    eroRun) # a tiny erodible bed (cases/chuteErodible31 shrunk: 14 x 3.2 mm, bed 3.2 mm, ~440
            # grains), run for 0.02 s of flow (36 frames; ~7 s)
        mkdir -p "$dir" && cp -r "$src/cases/chuteErodible31/constant" "$src/cases/chuteErodible31/system" "$dir/" &&
        (   cd "$dir" && set -e
            g() { gfDictionary "$1" -entry "$2" -set "$3" > /dev/null; }
            g constant/chuteProperties sizes/small/length "14 [mm]"
            g constant/chuteProperties sizes/small/width "3.2 [mm]"
            g constant/chuteProperties substrate/depth "3.2 [mm]"
            g constant/chuteProperties substrate/lipHeight "3.2 [mm]"
            g constant/chuteProperties substrate/gateOpening "2.5 [mm]"
            g constant/chuteProperties substrate/releaseLength "4 [mm]"
            g constant/chuteProperties substrate/releaseHeight "4 [mm]"
            for e in endTime sampleDuration; do g system/controlDict $e "0.02 [s]"; done
            for e in writeInterval restartInterval; do g system/controlDict $e "0 [s]"; done
            g system/demDict settleTime "0.05 [s]"
            g system/demDict relaxTime "0.05 [s]" ) &&
        demChuteFoam -case "$dir" ;;
    none)   mkdir -p "$dir" ;;
    *)      log "unknown fixture $name"; return 1 ;;
    esac > "$fix/$name.log" 2>&1 < /dev/null || { log "fixture $name failed, see $fix/$name.log"; tail -5 "$fix/$name.log" >&2; return 1; }
    touch "$dir/.done"
}

# ---------------------------------------------------------------------------------------------
checksum() { (cd "$1" && find . -type f ! -name .done ! -name '.*.lock' | LC_ALL=C sort | xargs -r -d '\n' md5sum); }
temporaries() { find "$1" \( -name '*.tmp.*' -o -name 'tmp_*' -o -name '*.tmp' \) -print 2>/dev/null; }

pass=0; fail=0; known=0; xpass=0; skipped=0; total=0
failures=""; knownList=""; xpassList=""
selected() {   # selected NAME CATEGORY: a pattern matches the name or the category
    [ ${#patterns[@]} -eq 0 ] && return 0
    local p; for p in "${patterns[@]}"; do [[ $1 == $p || $2 == $p ]] && return 0; done
    return 1
}
patterns=("$@")
# helpers for the edit column: gfset FILE ENTRY VALUE, gfrm FILE ENTRY (gfDictionary)
helpers='gfset() { gfDictionary "$1" -entry "$2" -set "$3" > /dev/null; }
gfrm() { gfDictionary "$1" -entry "$2" -remove > /dev/null; }'

while IFS=$'\t' read -r name category fixture edit exe command expect regex knownBug; do
    [ -z "$name" ] && continue
    [[ $name == \#* ]] && continue
    selected "$name" "$category" || continue
    total=$((total + 1))
    if ! have "$exe" || { [[ $fixture == dem* || $fixture == eroRun ]] && ! have demChuteFoam; }; then
        echo "SKIP $name: $exe not in $bin"; skipped=$((skipped + 1)); continue
    fi
    if [ "$exe" = plotCase ] && ! command -v gnuplot > /dev/null; then
        echo "SKIP $name: no gnuplot"; skipped=$((skipped + 1)); continue
    fi
    build "$fixture" || { echo "FAIL $name: fixture $fixture could not be built"; fail=$((fail + 1)); continue; }
    dir=$cases/$name
    rm -rf "$dir"
    cp -a "$fix/$fixture" "$dir" && rm -f "$dir/.done"
    if [ -n "$edit" ] && [ "$edit" != "-" ]; then
        if ! (cd "$dir" && C=$dir B=$bin S=$src bash -c "$helpers
$edit") > "$dir.edit.log" 2>&1 < /dev/null; then
            echo "FAIL $name: the edit failed: $(head -c 300 "$dir.edit.log")"; fail=$((fail + 1)); continue
        fi
    fi
    rm -f "$dir.edit.log"
    before=$(checksum "$dir")
    # the command runs in the folder holding the case: $C is the absolute case path, $N its
    # name (a relative -case), $B the bin folder, $S the source tree
    out=$(cd "$cases" && C=$dir N=$name B=$bin S=$src timeout 120 nice -n 10 bash -c "$command" 2>&1 < /dev/null)
    status=$?
    after=$(checksum "$dir")
    printf '%s\n' "$out" > "$dir.out"
    why=""
    # lines starting with "<exe>:", progress ("<exe>: 50/50 (100%) ...") and warnings aside
    errorLines=$(printf '%s\n' "$out" | grep -E "^$exe:" | grep -c -v -E "^$exe: ([0-9]+/[0-9]+ \(|warning)")
    mode=$expect
    # either: an error (all the err checks) or, with exit status 0, a warning naming it
    [ "$expect" = either ] && { [ $status -eq 0 ] && mode=warn || mode=err; }
    # failed: the err checks, the one line being a warning or an error
    if [ "$expect" = failed ]; then
        mode=err
        errorLines=$(printf '%s\n' "$out" | grep -E "^$exe:" | grep -c -v -E "^$exe: [0-9]+/[0-9]+ \(")
    fi
    if [ "$mode" = err ]; then
        if [ $status -eq 0 ]; then why="exit status 0 on bad input"
        elif [ $status -eq 124 ]; then why="timed out (120 s)"
        elif [ $status -ge 128 ]; then why="killed by signal $((status - 128)) (crash)"
        elif printf '%s' "$out" | grep -Eq "terminate called|Segmentation fault|Aborted|core dumped|std::"; then why="crash/uncaught exception text in the output"
        fi
        [ -z "$why" ] && [ "$errorLines" -ne 1 ] && why="$errorLines lines start with '$exe:' (one expected)"
    else
        [ $status -ne 0 ] && why="exit status $status (warning expected, exit 0)"
    fi
    if [ -z "$why" ] && ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then why="output does not match /$regex/"; fi
    if [ -z "$why" ] && [ "$mode" = err ] && [ "$before" != "$after" ]; then
        why="files changed by the failing run: $(diff <(printf '%s\n' "$before") <(printf '%s\n' "$after") | grep '^[<>]' | head -3 | tr '\n' ' ')"
    fi
    tmps=$(temporaries "$dir")
    [ -z "$why" ] && [ -n "$tmps" ] && why="temporary left: $(printf '%s' "$tmps" | head -2 | tr '\n' ' ')"
    firstLine=$(printf '%s\n' "$out" | grep -E "^$exe:" | grep -v -E "^$exe: [0-9]+/[0-9]+ \(" | head -1 | cut -c1-200)
    [ -z "$firstLine" ] && firstLine=$(printf '%s\n' "$out" | tail -1 | cut -c1-200)
    if [ -z "$why" ]; then
        if [ -n "$knownBug" ]; then
            echo "XPASS $name: passes although marked knownBug ($knownBug)"; xpass=$((xpass + 1)); xpassList+=" $name"
        else
            echo "PASS $name"; pass=$((pass + 1))
        fi
        [ "${BADINPUT_KEEP:-0}" = 1 ] || rm -rf "$dir" "$dir.out"
    elif [ -n "$knownBug" ]; then
        echo "KNOWN-FAIL $name: $why [$knownBug] -- $firstLine"; known=$((known + 1)); knownList+=" $name"
    else
        echo "FAIL $name: $why -- $firstLine (status $status; output in $dir.out)"; fail=$((fail + 1)); failures+=" $name"
    fi
done < "$table"

elapsed=$SECONDS
echo "== badInput: $total cases: $pass passed, $fail failed, $known known bugs (KNOWN-FAIL), $xpass XPASS, $skipped skipped; ${elapsed} s"
[ -n "$failures" ] && echo "failed:$failures"
[ -n "$knownList" ] && echo "known bugs:$knownList"
[ -n "$xpassList" ] && echo "XPASS (fixed? update cases.tsv):$xpassList"
[ $fail -eq 0 ] && [ $total -gt 0 ]
