#!/bin/bash
# Description: serial against parallel demChuteFoam (issue 3, item 7). The tiny chute of
#   tinyCase.sh, sampling 0.3 s (540 frames), run serially and with `mpirun -np 2 demChuteFoam
#   -parallel` (LAMMPS domain decomposition, frames gathered and written by rank 0), same seed.
#   The ranks sum forces in another order, so the trajectories part after a while; the runs must
#   still write the same frames with the same particles, and their sample statistics (mean vx,
#   mean z, <vx'^2>, kinetic energy of the flowing grains) must agree within 4 standard errors
#   (compareFrames -statistics; standard errors from block means).
# Usage: parallelCase.sh SOURCE_CASE DEST BIN_DIR
set -u
src=$1; dest=$2; bin=$3
export PATH="$bin:$PATH"
rm -rf "$dest"; mkdir -p "$dest"

. "$(dirname "${BASH_SOURCE[0]}")/tinyCase.sh"

edits=(system/controlDict sampleDuration "0.3 [s]" system/controlDict restartInterval "0 [s]")
makeCase "$dest/serial" "${edits[@]}"
makeCase "$dest/parallel" "${edits[@]}"

echo "== serial run"
demChuteFoam -case "$dest/serial" > "$dest/serial/log.demChuteFoam" 2>&1 \
    || { tail -n 5 "$dest/serial/log.demChuteFoam"; echo "FAIL: the serial run failed"; exit 1; }
grep -E "grains, baseTop|steady at|wrote" "$dest/serial/log.demChuteFoam"

echo "== 2 ranks"
mpirun --allow-run-as-root --oversubscribe -np 2 demChuteFoam -case "$dest/parallel" -parallel \
    > "$dest/parallel/log.demChuteFoam" 2>&1 \
    || { tail -n 5 "$dest/parallel/log.demChuteFoam"; echo "FAIL: the parallel run failed"; exit 1; }
grep -E "grains, baseTop|steady at|wrote|ranks|processors" "$dest/parallel/log.demChuteFoam"
grep -m1 -E "^  [0-9]+ by [0-9]+ by [0-9]+ MPI processor grid" "$dest/parallel/dem/log.lammps" \
    || { echo "FAIL: LAMMPS did not run on 2 ranks"; exit 1; }

echo "== statistics"
compareFrames "$dest/serial/dem/frames" "$dest/parallel/dem/frames" -statistics 4
