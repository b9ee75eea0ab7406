#!/bin/bash
# Description: kill -9 tests (issue 17, item 7). Each stage is run once uninterrupted (the
#   reference), then on a fresh copy killed with SIGKILL (several times, at growing delays, for the
#   fast stages), checked after every kill (no output file half-written: every file present is
#   one of the reference's, byte for byte, or a documented partial one), then rerun to completion:
#   the outputs must be byte-identical to the reference and no temporary may be left.
#   - pivFoam (29 pairs of a synthetic 128 x 96 sequence): every .vti present after a kill equals
#     the reference's; the rerun resumes; piv.pvd and every .vti equal the reference.
#   - renderSideViews (125 frames, 2 views): "complete or absent" (docs/renderSideViews.md):
#     after a kill images/<view>/ is absent or the reference's, file for file; the rerun removes
#     the temporary folder.
#   - granularProfiles (dem, 500 frames): every table present after a kill equals the reference's.
#   - demChuteFoam (when BIN_DIR has it): the tiny chute of chuteFixedResume (~270 grains, restarts
#     every 0.05 s) uninterrupted, then killed once by a relative -case (after a restart written
#     during sampling) and once by an absolute -case (after a restart written before sampling);
#     each rerun must resume ("resuming from") and give frames identical to the uninterrupted
#     run, particle by particle, bit for bit (compareFrames; docs/demChuteFoam.md, Restart), the
#     same dem/chuteGeometry, and no restart or temporary left.
#     Over a finished case (docs/demChuteFoam.md, "Earlier outputs"): a fresh run killed after a
#     restart written during sampling is resumed the same way (bit for bit), and the earlier
#     outputs it had moved aside are removed once it has finished; a fresh run killed before its
#     first restart leaves the earlier outputs aside byte for byte, the next start puts them back
#     (here a start that then fails: the case is the finished one again, file for file), and a
#     run that finishes gives the uninterrupted run's frames.
# Usage: kill.sh BIN_DIR WORK_DIR [piv] [render] [profiles] [dem]   (default: all)
# Only processes this script starts are killed, by their pid.
set -u
if [ $# -lt 2 ]; then echo "Usage: kill.sh BIN_DIR WORK_DIR [piv|render|profiles|dem]..." >&2; exit 2; fi
bin=$(cd "$1" && pwd) || exit 2
mkdir -p "$2" || exit 2
work=$(cd "$2" && pwd)/kill
shift 2
parts=${*:-piv render profiles dem}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(cd "$here/../.." && pwd)
export PATH="$bin:$PATH"
rm -rf "$work"; mkdir -p "$work"
SECONDS=0
failures=0
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
temporaries() { find "$@" \( -name '*.tmp.*' -o -name 'tmp_*' -o -name '*.tmp' \) -print 2>/dev/null; }
# files of the reference tree REF below SUB that differ from those of DIR (a missing file counts
# only with "all")
differing() {   # differing REF DIR SUB all|present [EXCLUDE_REGEX]
    local ref=$1 dir=$2 sub=$3 mode=$4 exclude=${5:-'^$'} f
    (cd "$ref" && find "$sub" -type f | LC_ALL=C sort) | grep -v -E "$exclude" | while read -r f; do
        if [ -e "$dir/$f" ]; then cmp -s "$ref/$f" "$dir/$f" || echo "$f differs"
        elif [ "$mode" = all ]; then echo "$f missing"; fi
    done
    # files in DIR that the reference does not have (a temporary aside: checked separately)
    (cd "$dir" && find "$sub" -type f 2>/dev/null | LC_ALL=C sort) | grep -v -E "$exclude" | while read -r f; do
        [ -e "$ref/$f" ] || case $f in *.tmp.*|*/tmp_*) ;; *) echo "$f is not in the reference";; esac
    done
}
# killLoop NAME DIR CHECK_FUNCTION COMMAND...: run COMMAND in the background, SIGKILL it after
# 0.05, 0.1, 0.15 ... s until a run ends before it is killed (at most 12 kills); CHECK after each kill
killLoop() {
    local name=$1 dir=$2 check=$3 delay kills=0 pid
    shift 3
    for delay in 0.05 0.1 0.15 0.2 0.3 0.4 0.5 0.7 0.9 1.2 1.6 2.0; do
        "$@" > "$dir.log.$kills" 2>&1 &
        pid=$!
        sleep "$delay"
        if kill -0 "$pid" 2> /dev/null; then
            kill -9 "$pid" 2> /dev/null
            wait "$pid" 2> /dev/null
            kills=$((kills + 1))
            local bad
            bad=$($check)
            [ -n "$bad" ] && { fail "$name: after kill $kills (at $delay s): $(echo "$bad" | head -3 | tr '\n' ' ')"; return 1; }
        else
            wait "$pid"; local status=$?
            [ $status -eq 0 ] || { fail "$name: a run after $kills kills failed (status $status): $(tail -2 "$dir.log.$kills")"; return 1; }
            echo "  $name: killed $kills times, then a run finished"
            return 0
        fi
    done
    echo "  $name: killed $kills times"
}

# ------------------------------------------------------------------------------------- pivFoam
if [[ " $parts " == *" piv "* ]]; then
    ref=$work/piv.reference; dir=$work/piv
    makePivCase make "$ref" -windows "32 16" -images 30 -width 128 -height 96 > /dev/null || fail "piv: makePivCase"
    cp -a "$ref" "$dir"
    pivFoam -case "$ref" > "$ref.log" 2>&1 || fail "piv: the reference run failed"
    pivCheck() { differing "$ref" "$dir" piv present 'piv\.pvd$'; }
    killLoop pivFoam "$dir" pivCheck pivFoam -case "$dir"
    pivFoam -case "$dir" > "$dir.log" 2>&1 || fail "piv: the rerun failed: $(tail -1 "$dir.log")"
    bad=$(differing "$ref" "$dir" piv all); tmps=$(temporaries "$dir")
    if [ -n "$bad" ]; then fail "pivFoam: rerun differs from the reference: $(echo "$bad" | head -3 | tr '\n' ' ')"
    elif [ -n "$tmps" ]; then fail "pivFoam: temporary left: $tmps"
    else pass "pivFoam: killed and rerun, $(ls "$dir/piv/SV1" | wc -l) files identical to the uninterrupted run, no temporary"; fi
fi

# ----------------------------------------------------------------------------- renderSideViews
if [[ " $parts " == *" render "* || " $parts " == *" profiles "* ]]; then
    prof=$work/profiles.reference
    makeProfilesCase make "$prof" > /dev/null || fail "makeProfilesCase"
fi
if [[ " $parts " == *" render "* ]]; then
    ref=$work/render.reference; dir=$work/render
    mkdir -p "$ref" && cp -r "$prof/dem" "$prof/constant" "$ref/" && rm -f "$ref/constant/pivCalibration"
    gfDictionary "$ref/constant/cameraProperties" -entry frameRate -set "50 [Hz]" > /dev/null
    cp -a "$ref" "$dir"
    renderSideViews -case "$ref" > "$ref.log" 2>&1 || fail "render: the reference run failed: $(tail -1 "$ref.log")"
    # complete or absent: after a kill images/<view>/ is either absent (only a temporary folder)
    # or the reference's, file for file (a kill after the view was committed, before the exit:
    # on a slow machine the last delays reach that point)
    renderCheck() {
        local v bad
        for v in SV1 SV2; do
            [ -e "$dir/images/$v" ] || continue
            bad=$(differing "$ref" "$dir" "images/$v" all)
            if [ -n "$bad" ]; then echo "images/$v exists after a kill and is not complete: $(echo "$bad" | head -2 | tr '\n' ' ')"
            else echo "  NOTE renderSideViews: images/$v complete after a kill (killed after its commit)" >&2; fi
        done
    }
    killLoop renderSideViews "$dir" renderCheck renderSideViews -case "$dir"
    if [ -e "$dir/images/SV1" ]; then rm -rf "$dir/images"; fi   # a run that finished in the loop
    renderSideViews -case "$dir" > "$dir.log" 2>&1 || fail "render: the rerun failed: $(tail -1 "$dir.log")"
    bad=$(differing "$ref" "$dir" images all); tmps=$(temporaries "$dir")
    if [ -n "$bad" ]; then fail "renderSideViews: rerun differs from the reference: $(echo "$bad" | head -3 | tr '\n' ' ')"
    elif [ -n "$tmps" ]; then fail "renderSideViews: temporary left: $tmps"
    else pass "renderSideViews: killed and rerun, $(find "$dir/images" -type f | wc -l) files identical to the uninterrupted run, no temporary"; fi
    # killed while an older complete output exists: the older output stays as it was
    gfDictionary "$dir/constant/cameraProperties" -entry render/supersampling -set 6 > /dev/null
    # (the killed run's temporary folders images/.SVn.tmp.<pid>@<host>/ aside: the next run removes them)
    views() { (cd "$dir" && find images/SV1 images/SV2 -type f | LC_ALL=C sort | xargs md5sum); }
    before=$(views)
    renderSideViews -case "$dir" > "$dir.log.over" 2>&1 & pid=$!
    sleep 0.5; kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null
    after=$(views)
    gfDictionary "$dir/constant/cameraProperties" -entry render/supersampling -remove > /dev/null
    renderSideViews -case "$dir" > "$dir.log.again" 2>&1 || fail "render: the run after the second kill failed"
    tmps=$(temporaries "$dir"); bad=$(differing "$ref" "$dir" images all)
    if [ "$before" != "$after" ]; then fail "renderSideViews: a run killed over an older output changed it"
    elif [ -n "$tmps" ]; then fail "renderSideViews: the temporary of a killed run was not removed by the next: $tmps"
    elif [ -n "$bad" ]; then fail "renderSideViews: the run after a killed one differs: $(echo "$bad" | head -3 | tr '\n' ' ')"
    else pass "renderSideViews: a run killed over an older output left it as it was; the next run removed its temporary"; fi
fi

# ---------------------------------------------------------------------------- granularProfiles
if [[ " $parts " == *" profiles "* ]]; then
    ref=$prof; dir=$work/profiles
    cp -a "$ref" "$dir"
    granularProfiles -case "$ref" -source dem > "$ref.log" 2>&1 || fail "profiles: the reference run failed"
    # the plots are drawn by a gnuplot child that writes profiles.png itself (not through a
    # temporary) and outlives a SIGKILL of granularProfiles: a .png that differs right after the
    # kill is checked again after 2 s and only reported (NOTE) when it is complete by then
    profCheck() {
        local bad; bad=$(differing "$ref" "$dir" postProcessing present)
        if [ -n "$bad" ] && ! echo "$bad" | grep -v -q '\.png differs$'; then
            sleep 2; local again; again=$(differing "$ref" "$dir" postProcessing present)
            [ -z "$again" ] && { echo "  NOTE granularProfiles: right after a kill: $bad (complete 2 s later: the orphaned gnuplot)" >&2; bad=""; } || bad=$again
        fi
        echo "$bad"
    }
    killLoop granularProfiles "$dir" profCheck granularProfiles -case "$dir" -source dem
    granularProfiles -case "$dir" -source dem > "$dir.log" 2>&1 || fail "profiles: the rerun failed: $(tail -1 "$dir.log")"
    bad=$(differing "$ref" "$dir" postProcessing all); tmps=$(temporaries "$dir")
    if [ -n "$bad" ]; then fail "granularProfiles: rerun differs from the reference: $(echo "$bad" | head -3 | tr '\n' ' ')"
    elif [ -n "$tmps" ]; then fail "granularProfiles: temporary left: $tmps"
    else pass "granularProfiles: killed and rerun, $(find "$dir/postProcessing" -type f | wc -l) files identical to the uninterrupted run, no temporary"; fi
fi

# -------------------------------------------------------------------------------- demChuteFoam
if [[ " $parts " == *" dem "* ]]; then
  if [ ! -x "$bin/demChuteFoam" ]; then
    echo "SKIP demChuteFoam: not in $bin (a build without LAMMPS)"
  else
    (   src=$src/cases/chuteFixed38
        . "$here/../validation/chuteFixedResume/tinyCase.sh"
        makeCase "$work/dem.reference"; makeCase "$work/demRelative"; makeCase "$work/demAbsolute" )
    demChuteFoam -case "$work/dem.reference" > "$work/dem.reference.log" 2>&1 \
        || fail "dem: the uninterrupted run failed: $(tail -2 "$work/dem.reference.log")"
    # the folder a fresh run over a finished case keeps the earlier outputs in, and its states
    held() { ls -d "$1"/.demChuteFoam.previous* 2> /dev/null; }
    # demKill NAME CASE_ARG CWD WHEN [over]: kill -9 once a restart state shows WHEN
    # (sampling|flow); "over": the case held a finished run, whose outputs the run moved aside
    demKill() {
        local name=$1 caseArg=$2 cwd=$3 when=$4 over=${5:-} dir=$work/$1 pid killed=no state
        (cd "$cwd" && exec demChuteFoam -case "$caseArg") > "$dir.log.killed" 2>&1 &
        pid=$!
        while kill -0 $pid 2> /dev/null; do
            for state in "$dir"/dem/restart/state_*; do
                [ -f "$state" ] || continue
                if [ "$when" = sampling ]; then
                    awk '/^frameCount/{k=$2} /^sampleStart/{s=$2} /^sampling yes/{y=1} END{exit !(y && k+0 > s+0)}' "$state" || continue
                else
                    grep -q '^sampling no' "$state" || continue
                fi
                kill -9 $pid; killed=yes; break 2
            done
            sleep 0.05
        done
        wait $pid 2> /dev/null
        [ $killed = yes ] || { fail "demChuteFoam $name: the run ended before it could be killed"; return; }
        local frames; frames=$(ls "$dir/dem/frames" 2> /dev/null | wc -l)
        if [ -n "$over" ] && [ ! -d "$dir/.demChuteFoam.previous" ]; then
            fail "demChuteFoam $name: the earlier outputs are not in .demChuteFoam.previous after the kill"; return
        fi
        (cd "$cwd" && demChuteFoam -case "$caseArg") > "$dir.log" 2>&1 \
            || { fail "demChuteFoam $name: the rerun failed: $(tail -2 "$dir.log")"; return; }
        local why=""
        grep -q "resuming from" "$dir.log" || why="the rerun did not resume"
        [ -z "$why" ] && [ -d "$dir/dem/restart" ] && why="restarts left after a finished run"
        [ -z "$why" ] && [ -e "$dir/$caseArg" ] && why="a stray $dir/$caseArg"
        [ -z "$why" ] && [ -n "$(held "$dir")" ] && why="left $(held "$dir")"
        [ -z "$why" ] && [ -n "$over" ] && ! grep -q "earlier outputs stay in .demChuteFoam.previous" "$dir.log" \
            && why="the rerun did not say that it resumed over the earlier outputs"
        [ -z "$why" ] && { cmp -s "$work/dem.reference/dem/chuteGeometry" "$dir/dem/chuteGeometry" || why="dem/chuteGeometry differs"; }
        [ -z "$why" ] && { tmps=$(temporaries "$dir"); [ -n "$tmps" ] && why="temporary left: $tmps"; }
        if [ -z "$why" ]; then
            compareFrames "$work/dem.reference/dem/frames" "$dir/dem/frames" > "$dir.compare" 2>&1 \
                || why="frames differ from the uninterrupted run: $(tail -2 "$dir.compare" | tr '\n' ' ')"
        fi
        if [ -n "$why" ]; then fail "demChuteFoam $name (-case $caseArg): $why"
        else pass "demChuteFoam $name (-case $caseArg): killed during $when with $frames frames, resumed, frames identical bit for bit ($(tail -1 "$dir.compare"))"; fi
    }
    demKill demRelative demRelative "$work" sampling
    demKill demAbsolute "$work/demAbsolute" / flow
    cp -a "$work/dem.reference" "$work/demOverResumed"
    demKill demOverResumed "$work/demOverResumed" / sampling over

    # a fresh run over a finished case killed before its first restart
    demOverEarly() {
        local ref=$work/dem.reference dir=$work/demOverEarly pid killed=no bad kept
        local aside=$dir/.demChuteFoam.previous
        cp -a "$ref" "$dir"
        demChuteFoam -case "$dir" > "$dir.log.killed" 2>&1 &
        pid=$!
        # killed once the earlier outputs are aside and the new run has written dem/initial.data
        while kill -0 $pid 2> /dev/null; do
            if [ -d "$aside" ] && [ -f "$dir/dem/initial.data" ]; then kill -9 $pid; killed=yes; break; fi
            sleep 0.02
        done
        wait $pid 2> /dev/null
        [ $killed = yes ] || { fail "demChuteFoam demOverEarly: the run ended before it could be killed"; return; }
        ls "$dir"/dem/restart/state_* > /dev/null 2>&1 && { fail "demChuteFoam demOverEarly: killed after its first restart"; return; }
        # kept: every output of the finished run is aside, byte for byte
        bad=$(differing "$ref" "$aside" dem all; differing "$ref" "$aside" postProcessing all)
        [ -n "$bad" ] && { fail "demChuteFoam demOverEarly: the earlier outputs aside differ: $(echo "$bad" | head -3 | tr '\n' ' ')"; return; }
        kept="$(find "$aside" -type f | wc -l) files ($(find "$aside" -type f -printf '%s\n' | awk '{ s += $1 } END { print s }') bytes)"
        # the next start puts them back; this one then fails (not steady by endTime), and puts
        # them back again: the case must be the finished one, file for file
        gfDictionary "$dir/system/demDict" -entry steadyState/tolerance -set 1e-9 > /dev/null
        gfDictionary "$dir/system/controlDict" -entry endTime -set "0.15 [s]" > /dev/null
        demChuteFoam -case "$dir" > "$dir.log.failing" 2>&1; local status=$?
        cp "$ref/system/demDict" "$ref/system/controlDict" "$dir/system/"
        bad=$(differing "$ref" "$dir" dem all; differing "$ref" "$dir" postProcessing all)
        if [ $status -ne 2 ]; then fail "demChuteFoam demOverEarly: the failing start gave status $status (2 expected)"; return
        elif ! grep -q "put back the [0-9]* earlier outputs of the case from .demChuteFoam.previous: the run started over them was interrupted" "$dir.log.failing"; then
            fail "demChuteFoam demOverEarly: the next start did not say that it put the earlier outputs back"; return
        elif [ -n "$bad" ] || [ -n "$(held "$dir")" ]; then
            fail "demChuteFoam demOverEarly: after the failing start the case is not the finished one: $(echo "$bad" | head -3 | tr '\n' ' ') $(held "$dir")"; return
        fi
        # a run that finishes replaces them: the uninterrupted run's frames, nothing aside left
        demChuteFoam -case "$dir" > "$dir.log" 2>&1 || { fail "demChuteFoam demOverEarly: the last run failed: $(tail -2 "$dir.log")"; return; }
        compareFrames "$ref/dem/frames" "$dir/dem/frames" > "$dir.compare" 2>&1 \
            || { fail "demChuteFoam demOverEarly: frames differ: $(tail -2 "$dir.compare" | tr '\n' ' ')"; return; }
        tmps=$(temporaries "$dir")
        if [ -n "$(held "$dir")" ] || [ -n "$tmps" ]; then fail "demChuteFoam demOverEarly: left $(held "$dir") $tmps"
        else pass "demChuteFoam demOverEarly: killed before its first restart over a finished case: its $kept kept aside byte for byte, put back by the next start (a failing one: the case then identical to the finished one), a finished run then identical ($(tail -1 "$dir.compare"))"; fi
    }
    demOverEarly
  fi
fi

echo "== kill: $failures failed; ${SECONDS} s"
[ $failures -eq 0 ]
