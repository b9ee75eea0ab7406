#!/bin/bash
# Description: cases/muIChute/twoSlopes/Allrun (3 seeds per truth) in a copy, through the
#   findMissingEffect utility. A larger dilatancy (not a candidate) is never named at one
#   slope or at two; with dilatancy a candidate and two slopes it is named in every study; a
#   rolling resistance is named rolling resistance at two slopes (with dilatancy a candidate
#   too) in at least 2 of 3 and never dilatancy. Then a careless option is refused.
# Usage: twoSlopes.sh SOURCE DEST BIN_DIR PROJECT_DIR
set -u
src=$1; dest=$2; bin=$3; top=$4
rm -rf "$dest"; mkdir -p "$dest" || exit 1
cp -r "$src"/constant "$src"/system "$src"/MeasuredFunctions "$src"/twoSlopes "$dest"/ || exit 1
export PATH="$bin:$top/build/bin:$PATH"
export GF_PROJECT_DIR="$top"
cd "$dest/twoSlopes" || exit 1
start=$(date +%s)
./Allrun -seeds 3 > log.Allrun 2>&1 || { echo "twoSlopes/Allrun failed"; tail -20 log.Allrun; exit 1; }
echo "twoSlopes/Allrun -seeds 3: $(( $(date +%s) - start )) s"
cat summary.md
python3 - summary.md <<'PY' || exit 1
import sys
rows = [[c.strip() for c in l.strip().strip("|").split("|")] for l in open(sys.argv[1]) if l.startswith("| ") and "---" not in l][1:]
ok = True
def fail(m):
    global ok; print("FAIL:", m); ok = False
dil = [r for r in rows if r[0].startswith("dilatancy")]
rol = [r for r in rows if r[0].startswith("rollingResistance")]
if len(dil) != 3 or len(rol) != 3: fail(f"{len(dil)} dilatancy and {len(rol)} rolling rows, not 3 and 3")
for r in dil:
    if r[2].startswith("**named") or r[3].startswith("**named"): fail(f"seed {r[1]}: a dilatancy named {r[2]} / {r[3]}")
    if r[4] != "**named: dilatancy**": fail(f"seed {r[1]}: two slopes with dilatancy a candidate gave {r[4]}")
named = sum(r[4] == "**named: rollingResistance**" for r in rol)
if named < 2: fail(f"rolling resistance named at two slopes in {named} of 3")
if any("dilatancy" in r[4] and r[4].startswith("**named") for r in rol): fail("a rolling resistance named dilatancy")
sys.exit(0 if ok else 1)
PY
out=$(./Allrun -seeds x 2>&1) && { echo "FAIL: -seeds x was accepted"; exit 1; }
printf '%s' "$out" | grep -q "needs a whole number" || { echo "FAIL: -seeds x: $out"; exit 1; }
echo "ok: a second slope tells them apart; -seeds x refused: $out"
