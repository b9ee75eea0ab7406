#!/bin/bash
# Description: restart and resume of the erodible-bed demChuteFoam (issue 7: "same restart
#   behaviour as the fixed-bed solver"). A copy of cases/chuteErodible31 (60 mm gate) with
#   0.06 s of flow and a restart every 0.02 s is run twice: once uninterrupted (A), and once (B)
#   killed with SIGKILL as soon as the first restart of the flow is complete, then rerun, which
#   must resume from it. The frames of A and B must be identical (compareFrames: every particle
#   by id, bit for bit), as chuteFixedResume requires of the fixed bed.
# Usage: resumeCase.sh SOURCE_CASE DEST BIN_DIR
set -u
src=$1; dest=$2; bin=$3
export PATH="$bin:$PATH"
rm -rf "$dest"; mkdir -p "$dest"

makeCase()
{
    cp -r "$src" "$1"
    (cd "$1" && rm -rf dem images piv postProcessing log.*
     gfDictionary system/controlDict -entry sampleDuration -set "0.06 [s]" &&
     gfDictionary system/controlDict -entry endTime -set "0.06 [s]" &&
     gfDictionary system/controlDict -entry writeInterval -set "0 [s]" &&
     gfDictionary system/controlDict -entry restartInterval -set "0.02 [s]") > /dev/null || exit 1
}
makeCase "$dest/uninterrupted"
makeCase "$dest/interrupted"

echo "== uninterrupted run"
demChuteFoam -case "$dest/uninterrupted" > "$dest/uninterrupted/log.demChuteFoam" 2>&1 \
    || { tail -n 5 "$dest/uninterrupted/log.demChuteFoam"; echo "FAIL: the run failed"; exit 1; }

echo "== interrupted run: killed after the first restart of the flow"
caseB="$dest/interrupted"
demChuteFoam -case "$caseB" > "$caseB/log.demChuteFoam.killed" 2>&1 &
pid=$!
killed=no
while kill -0 $pid 2> /dev/null; do
    if ls "$caseB"/dem/restart/state_* > /dev/null 2>&1; then
        kill -9 $pid; killed=yes; break
    fi
    sleep 0.05
done
wait $pid 2> /dev/null
[ $killed = yes ] || { echo "FAIL: the run ended before it could be interrupted"; exit 1; }
echo "killed after $(ls "$caseB"/dem/restart | tr '\n' ' '); $(ls "$caseB/dem/frames" | wc -l) frames written"

echo "== rerun"
demChuteFoam -case "$caseB" > "$caseB/log.demChuteFoam" 2>&1 \
    || { tail -n 5 "$caseB/log.demChuteFoam"; echo "FAIL: the rerun failed"; exit 1; }
grep -E "resuming from" "$caseB/log.demChuteFoam" || { echo "FAIL: the rerun did not resume"; exit 1; }
[ ! -d "$caseB/dem/restart" ] || { echo "FAIL: restarts left after a finished run"; exit 1; }

echo "== frames"
compareFrames "$dest/uninterrupted/dem/frames" "$caseB/dem/frames"
