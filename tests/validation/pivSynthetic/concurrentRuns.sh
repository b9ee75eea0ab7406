#!/bin/bash
# concurrentRuns.sh MAKEPIVCASE PIVFOAM DIR
# issue 17: one pivFoam per case at a time. A second run while the first holds the case exits 1
# with one line naming the holder's pid and host; after a kill -9 the next run takes the lock
# over with a warning naming the killed pid, removes the killed run's temporaries and completes.
set -u
makePivCase="$1"; pivFoam="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
host=$(hostname -s | tr -cd 'A-Za-z0-9-')
# wait until the run with pid $1 has written its lock (the case is then held)
waitForLock() {
    for _ in $(seq 1 200); do
        grep -q "^pid $1\$" "$dir/.pivFoam.lock" 2>/dev/null && return 0
        sleep 0.05
    done
    fail "pid $1 never wrote $dir/.pivFoam.lock"
}

rm -rf "$dir"
"$makePivCase" make "$dir" -flow uniform -u 2.5 -v 0.5 -windows '64 32 16 8' -images 12 \
    -width 1024 -height 576 >/dev/null || fail "makePivCase"

"$pivFoam" -case "$dir" > "$dir/log.first" 2>&1 &
first=$!
waitForLock $first
err=$("$pivFoam" -case "$dir" 2>&1 >/dev/null); rc=$?
[ $rc -eq 1 ] || fail "the second run exited $rc, not 1: $err"
[ "$(printf '%s\n' "$err" | grep -c .)" -eq 1 ] || fail "the second run printed more than one line: $err"
printf '%s' "$err" | grep -Eq "\.pivFoam\.lock: another run holds this case \(pid $first on host $host\)" \
    || fail "the second run's message does not name pid $first on host $host: $err"
echo "ok: $err"
wait $first || fail "the first run failed: $(cat "$dir/log.first")"
grep -q "11 pairs (11 computed" "$dir/log.first" || fail "the first run did not compute 11 pairs"

"$pivFoam" -case "$dir" -overwrite > "$dir/log.killed" 2>&1 &
killed=$!
waitForLock $killed
# a moment into the run (some pairs under way), not a fixed second: the whole run takes
# 0.9 s on a fast machine, and a kill after it has ended tests nothing
sleep 0.2
kill -9 $killed 2>/dev/null || fail "the run ended within 0.2 s of taking the lock: nothing to kill"
wait $killed 2>/dev/null
out=$("$pivFoam" -case "$dir" 2>&1) || fail "the run after the kill failed: $out"
printf '%s' "$out" | grep -q "warning: took over .*\.pivFoam\.lock from pid $killed on host $host, which no longer runs" \
    || fail "the run after the kill does not say it took the lock over from pid $killed: $out"
leftovers=$(find "$dir/piv" -name '.*.tmp.*')
[ -z "$leftovers" ] || fail "temporaries left: $leftovers"
[ "$(grep -c '<DataSet' "$dir/piv/SV1/piv.pvd")" -eq 11 ] || fail "piv.pvd does not list the 11 pairs"
[ ! -s "$dir/.pivFoam.lock" ] || fail "the lock still names a holder after the run"
echo "ok: the lock of killed pid $killed was taken over; 11 pairs listed, no temporaries left"
