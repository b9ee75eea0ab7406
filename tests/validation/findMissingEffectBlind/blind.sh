#!/bin/bash
# Description: the blind sweep of cases/muIChute/blind/Allrun (2 seeds per class, seeds of
#   its own: -offset 70000), run in a copy through the findMissingEffect utility, with the
#   tutorial's dictionary. Asserts what issue 15 asks of every blind set: no wrong name
#   anywhere (null, 0.5x, pairs, effects outside the catalogue), the catalogue effects at
#   1x and above and the pairs right in at least 85 % together, and the null "none" in at
#   least 3 of 4. Then a careless user's options are refused with a message, and so are
#   options other than those the folder's studies were made with.
# Usage: blind.sh SOURCE DEST BIN_DIR PROJECT_DIR
set -u
src=$1; dest=$2; bin=$3; top=$4
rm -rf "$dest"; mkdir -p "$dest" || exit 1
cp -r "$src"/constant "$src"/system "$src"/MeasuredFunctions "$src"/blind "$dest"/ || exit 1
export PATH="$bin:$top/build/bin:$PATH"
export GF_PROJECT_DIR="$top"
cd "$dest/blind" || exit 1
./Allclean
start=$(date +%s)
./Allrun -seeds 2 -offset 70000 > log.Allrun 2>&1 || { echo "blind/Allrun failed"; tail -20 log.Allrun; exit 1; }
echo "blind/Allrun -seeds 2: $(( $(date +%s) - start )) s"
cat summary.md
python3 - summary.json <<'PY' || exit 1
import json, sys
rows = json.load(open(sys.argv[1]))
count = lambda t, k: rows[t].get(k, 0)
ok = True
wrong = sum(count(t, "wrong") for t in rows)
if wrong:
    print(f"FAIL: {wrong} wrong names"); ok = False
graded = [t for t in rows if not t.startswith(("null", "outside")) and not t.endswith("0.5x")]
right = sum(count(t, "right") for t in graded); total = sum(count(t, "studies") for t in graded)
print(f"1x and above, and pairs: right {right} of {total}")
if total < 15 or right < 0.85*total:
    print("FAIL: fewer than 85 % right (or too few classes ran)"); ok = False
outside = [t for t in rows if t.startswith("outside")]
if len(outside) < 6:
    print(f"FAIL: {len(outside)} kinds outside the catalogue ran, 6 at least"); ok = False
if "null" not in rows or count("null", "none") < 3:
    print("FAIL: the null case is not 'none' in 3 of 4"); ok = False
sys.exit(0 if ok else 1)
PY
# restitution among the candidates (a folder of its own: other options), with the offset of T
# outside the candidates, which PIV's noise floor as a look-alike keeps from being named
# restitution (seed 96004 of these was, before it)
cd "$dest" && cp -r blind blindRestitution && cd blindRestitution && ./Allclean || exit 1
./Allrun -seeds 4 -offset 70000 -restitution -only "rest1x|rest2x|nonlocal" > log.Allrun 2>&1 \
    || { echo "blind/Allrun -restitution failed"; tail -20 log.Allrun; exit 1; }
python3 -c 'import json, sys; sys.exit(json.load(open("summary.json")).get("rest2x", {}).get("studies") != 4)' && grep -q "candidates.*restitution" model/system/findMissingEffectDict \
    || { echo "FAIL: -restitution ran no restitution class"; cat summary.md; exit 1; }
python3 - summary.json <<'PY' || { cat summary.md; exit 1; }
import json, sys
rows = json.load(open(sys.argv[1]))
wrong = sum(r.get("wrong", 0) for r in rows.values())
ran = rows.get("outside.nonlocalT", {}).get("studies", 0)
print(f"blind/Allrun -restitution: {wrong} wrong names; the offset of T ran {ran} times")
sys.exit(1 if wrong or ran != 4 else 0)
PY
echo "blind/Allrun -restitution: $(grep -E '^\| (rest[12]x|outside.nonlocalT)' summary.md | tr '\n' ' ')"
cd "$dest/blind" || exit 1
# a careless user's options
# (the last: other options than the folder's studies were made with)
for bad in "-seeds 0" "-seeds ten" "-seeds" "-heldOut maybe" "-jobs 2" "-noise x" "-muS 0.3" "-seeds 2 -noise 2"; do
    ./Allrun $bad > log.bad 2>&1 && { echo "FAIL: blind/Allrun $bad was accepted"; exit 1; }
    grep -q "blind/Allrun:" log.bad || { echo "FAIL: no message for $bad"; cat log.bad; exit 1; }
    echo "blind/Allrun $bad: $(head -1 log.bad)"
done
echo PASS
