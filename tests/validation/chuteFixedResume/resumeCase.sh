#!/bin/bash
# Description: restart and resume of demChuteFoam (issue 3, item 6). A tiny copy of a chute case
#   (5 x 5 d43, 6 d43 deep, ~270 grains, restarts every 0.05 s, a loose steady-state test on
#   0.05 s intervals so that it samples after ~0.2 s) is run twice: once uninterrupted (A), and
#   once (B) killed with SIGKILL as soon as a restart has been written during sampling, then
#   rerun, which must resume from the newest complete restart. The frames of A and B must be
#   identical (compareFrames: every particle by id, bit for bit). B is run by a relative -case.
# Usage: resumeCase.sh SOURCE_CASE DEST BIN_DIR
set -u
src=$1; dest=$2; bin=$3
export PATH="$bin:$PATH"
rm -rf "$dest"; mkdir -p "$dest"

. "$(dirname "${BASH_SOURCE[0]}")/tinyCase.sh"

makeCase "$dest/uninterrupted"
makeCase "$dest/interrupted"

echo "== uninterrupted run"
demChuteFoam -case "$dest/uninterrupted" > "$dest/uninterrupted/log.demChuteFoam" 2>&1 \
    || { tail -n 5 "$dest/uninterrupted/log.demChuteFoam"; echo "FAIL: the run failed"; exit 1; }
grep -E "grains, baseTop|steady at|wrote" "$dest/uninterrupted/log.demChuteFoam"

echo "== interrupted run: killed after a restart written during sampling"
caseB="$dest/interrupted"
# the interrupted case by a relative -case (from its parent folder): the run changes into the
# case, and once took the restart folder as <case>/<case>/dem/restart (LAMMPS aborted at the first
# restart; a resume did not find its state file)
(cd "$dest" && exec demChuteFoam -case interrupted) > "$caseB/log.demChuteFoam.killed" 2>&1 &
pid=$!
killed=no
while kill -0 $pid 2> /dev/null; do
    for state in "$caseB"/dem/restart/state_*; do
        [ -f "$state" ] || continue
        # a restart after the first frame of the sample: the kill leaves frames on both sides
        if awk '/^frameCount/{k=$2} /^sampleStart/{s=$2} /^sampling yes/{y=1}
                END{exit !(y && k+0 > s+0)}' "$state"; then
            kill -9 $pid; killed=yes; break 2
        fi
    done
    sleep 0.05
done
wait $pid 2> /dev/null
[ $killed = yes ] || { echo "FAIL: the run ended before it could be interrupted"; exit 1; }
echo "killed after $(ls "$caseB"/dem/restart); $(ls "$caseB/dem/frames" | wc -l) frames written"

echo "== rerun"
(cd "$dest" && demChuteFoam -case interrupted) > "$caseB/log.demChuteFoam" 2>&1 \
    || { tail -n 5 "$caseB/log.demChuteFoam"; echo "FAIL: the rerun failed"; exit 1; }
[ ! -e "$caseB/interrupted" ] || { echo "FAIL: a stray $caseB/interrupted"; exit 1; }
grep -q "resuming from" "$caseB/log.demChuteFoam" \
    || { echo "FAIL: the rerun did not resume"; exit 1; }
grep -E "resuming from|wrote" "$caseB/log.demChuteFoam"
# LAMMPS restores the contact history (tangential springs) with the wall and pair fixes
grep -A1 "Resetting peratom fix info" "$caseB/dem/log.lammps.resumed" | grep "fix style"
[ ! -d "$caseB/dem/restart" ] || { echo "FAIL: restarts left after a finished run"; exit 1; }

echo "== frames"
compareFrames "$dest/uninterrupted/dem/frames" "$caseB/dem/frames"
