#!/bin/bash
# staleTemporary.sh PIVFOAM CASE DIR
# issue 17: a run killed during a write leaves a hidden temporary; the next run removes it (its
# process no longer runs on this host) and says so, and keeps a temporary of a process that runs.
set -u
pivFoam="$1"; case="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir" && cp -r "$case" "$dir" || fail "copy $case"
sh -c 'exit 0' & wait $!
dead=$!                                   # a pid that has ended
host=$(hostname -s | tr -cd 'A-Za-z0-9-')
out="$dir/piv/SV1"
echo half > "$out/.000037.tmp.$dead@$host.vti"
echo half > "$out/.000038.tmp.$dead.vti"          # named before the host was part of it
echo live > "$out/.000039.tmp.$$@$host.vti"        # this script still runs
log=$("$pivFoam" -case "$dir") || fail "pivFoam: $log"
echo "$log" | grep -q "removed .*piv/SV1/.000037.tmp.$dead@$host.vti, left by process $dead that no longer runs" \
    || fail "no message about .000037.tmp.$dead@$host.vti: $log"
[ ! -e "$out/.000037.tmp.$dead@$host.vti" ] || fail "the killed run's temporary is still there"
[ ! -e "$out/.000038.tmp.$dead.vti" ] || fail "the killed run's old-style temporary is still there"
[ -e "$out/.000039.tmp.$$@$host.vti" ] || fail "the temporary of a running process was removed"
echo "ok: removed the temporaries of ended pid $dead, kept the one of running pid $$"
