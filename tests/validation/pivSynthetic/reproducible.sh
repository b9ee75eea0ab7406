#!/bin/bash
# reproducible.sh MAKEPIVCASE PIVFOAM DIR
# issue 17: two runs of pivFoam on the same images, same machine and thread count, write the same
# bytes. The windows are the paper's 88/44/22/10 px, zero-padded (linear), sizes for which FFTW_MEASURE chose
# different algorithms from run to run (and so different round-off).
set -u
makePivCase="$1"; pivFoam="$2"; dir="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir"
"$makePivCase" make "$dir/first" -flow shear -u 8 -v 0 -kind discs -windows '88 44 22 10' -images 3 \
    -width 512 -height 384 >/dev/null || fail "makePivCase"
echo 'correlation linear;   // zero-padded: 176/88/44/20 px transforms' >> "$dir/first/system/pivDict"
cp -r "$dir/first" "$dir/second"
for run in first second; do
    OMP_NUM_THREADS=2 "$pivFoam" -case "$dir/$run" > "$dir/log.$run" || fail "pivFoam ($run run)"
done
count=0
for f in "$dir/first/piv/SV1/"*; do
    cmp "$f" "$dir/second/piv/SV1/$(basename "$f")" || fail "$(basename "$f") differs between the runs"
    count=$((count + 1))
done
[ "$count" -eq 4 ] || fail "expected 2 fields, piv.pvd and pivSetup, found $count files"
echo "ok: two runs wrote the same bytes ($count files)"
