#!/bin/bash
# Description: a study reuses its model runs, and stops reusing them once the model case is
#   edited. Runs cases/muIChute/hidden/Allrun in a copy, then findMissingEffect on its null
#   case three times more: unchanged (all runs reused, no new run folder), after an edit of
#   the model's system/findMissingEffectDict (the same), and after the density of
#   the model case's constant/muIProperties is changed, an entry that no study varies (no run
#   reused, each skipped as stale, as many new run folders).
# Usage: reuse.sh SOURCE DEST BIN_DIR PROJECT_DIR
set -u
src=$1; dest=$2; bin=$3; top=$4
rm -rf "$dest"; mkdir -p "$dest" || exit 1
cp -r "$src"/constant "$src"/system "$src"/Allrun "$src"/Allclean "$src"/MeasuredFunctions "$src"/hidden "$dest"/ || exit 1
export PATH="$bin:$top/build/bin:$PATH"
export GF_PROJECT_DIR="$top"
cd "$dest/hidden" || exit 1
./Allrun > log.Allrun 2>&1 || { echo "hidden/Allrun failed"; tail -20 log.Allrun; exit 1; }
runs() { find model/findMissingEffect/runs -mindepth 1 -maxdepth 1 -type d | wc -l; }
n0=$(runs)
(cd none && findMissingEffect -model ../model > log.again 2>&1) || { cat none/log.again; exit 1; }
n1=$(runs)
reused1=$(grep -c " reused$" none/log.again)
echo "after the studies: $n0 runs; the null case again: $n1 runs, $reused1 reused"
[ "$n1" -eq "$n0" ] && [ "$reused1" -gt 0 ] || { echo "FAIL: an unchanged model must reuse its runs"; exit 1; }
# the study's own dictionary is not an input of the model: edited, every run is reused
echo "// edited after the studies (findMissingEffectReuse)" >> model/system/findMissingEffectDict
(cd none && findMissingEffect -model ../model > log.study 2>&1) || { cat none/log.study; exit 1; }
nStudy=$(runs)
echo "after an edit of the model's findMissingEffectDict: $nStudy runs, $(grep -c " reused$" none/log.study) reused"
[ "$nStudy" -eq "$n0" ] || { echo "FAIL: an edit of findMissingEffectDict made the runs stale"; exit 1; }
gfDictionary model/constant/muIProperties -entry density -set "2651 [kg/m^3]" || exit 1
(cd none && findMissingEffect -model ../model > log.edited 2>&1) || { cat none/log.edited; exit 1; }
n2=$(runs)
reused2=$(grep -c " reused$" none/log.edited)
stale=$(grep -c "not reused: the model case's inputs changed" none/log.edited)
echo "after editing the density of the model case: $n2 runs, $reused2 reused, $stale stale runs skipped"
# (every run made again; most are found and skipped as stale, a trial whose parameters differ
# from the earlier one's in the last digits is not looked up)
[ "$reused2" -eq 0 ] && [ "$n2" -eq $((n0 + reused1)) ] && [ "$stale" -ge $((reused1*9/10)) ] \
    || { echo "FAIL: runs of an edited model case must be redone"; exit 1; }
grep -q "density  *2651" "model/findMissingEffect/runs/$(printf %03d "$n0")/modelInputs" || { echo "FAIL: no modelInputs"; exit 1; }
# the same studies on the in-process model (model { inProcess yes; }: gf::ContinuumModel, no
# case copy, no shell per run) give the case-tree verdicts and sizes, and write no runs
# (the two-widths study too: its experiment's channelWidth 20 [d43] is written in d43 into the
# case-tree runs and converted to metres in-process)
for m in model modelTwoWidths; do
    rm -rf ${m}InProcess && cp -r $m ${m}InProcess && rm -rf ${m}InProcess/findMissingEffect || exit 1
    gfDictionary ${m}InProcess/system/findMissingEffectDict -entry model/inProcess -set yes || exit 1
done
for name in rollingResistance sidewallFriction pivSpatialAveraging sidewallFrictionTwoWidths; do
    model=../modelInProcess
    [ "$name" = sidewallFrictionTwoWidths ] && model=../modelTwoWidthsInProcess
    cp "$name/postProcessing/findMissingEffect/report.json" "$name/caseTree.json" || exit 1
    start=$(python3 -c 'import time; print(time.time())')
    (cd "$name" && findMissingEffect -model $model > log.inProcess 2>&1) \
        || { cat "$name/log.inProcess"; exit 1; }
    end=$(python3 -c 'import time; print(time.time())')
    python3 - "$name/caseTree.json" "$name/postProcessing/findMissingEffect/report.json" "$name" \
        "$start" "$end" <<'PY' || exit 1
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
va, vb = a["verdict"], b["verdict"]
sa = {e["name"]: e["size"] for e in va["effects"]}
sb = {e["name"]: e["size"] for e in vb["effects"]}
print(f"{sys.argv[3]}: case tree {va['kind']} {sa} ({a['runs']} runs), in-process {vb['kind']} {sb}"
      f" ({b['runs']} evaluations, {float(sys.argv[5]) - float(sys.argv[4]):.2f} s)")
ok = va["kind"] == vb["kind"] and sa.keys() == sb.keys() \
     and all(abs(sa[k] - sb[k]) <= 0.02*abs(sa[k]) + 1e-9 for k in sa)
sys.exit(0 if ok else 1)
PY
done
[ ! -d modelInProcess/findMissingEffect/runs ] || { echo "FAIL: an in-process study wrote runs"; exit 1; }
# the second experiment's runs carry the width in the model case's own unit
grep -q "channelWidth *20 \[d43\]" modelTwoWidths/findMissingEffect/runs/*/constant/muIProperties \
    || { echo "FAIL: no run of the 20 d43 wide experiment"; exit 1; }
grep -q "^## Experiments" sidewallFrictionTwoWidths/postProcessing/findMissingEffect/report.md &&
    [ -f sidewallFrictionTwoWidths/postProcessing/findMissingEffect/profiles.wide.dat ] \
    || { echo "FAIL: the two-widths report lacks its experiment"; exit 1; }
echo "the two-widths study: runs of the 20 d43 wide chute written in d43, report and profiles.wide.dat"
# a second experiment given in another unit than the model case writes: refused, naming the entry
gfDictionary modelTwoWidths/system/findMissingEffectDict -entry experiments/wide/set \
    -set "{ constant/muIProperties/channelWidth 0.0175 [m]; }" || exit 1
(cd sidewallFrictionTwoWidths && findMissingEffect -model ../modelTwoWidths > log.badUnit 2>&1) \
    && { echo "FAIL: a width in [m] against the case's [d43] was accepted"; exit 1; }
grep -q "findMissingEffectDict.*channelWidth.*\[m\].*\[d43\]" sidewallFrictionTwoWidths/log.badUnit \
    || { echo "FAIL: unclear message for a width in another unit"; cat sidewallFrictionTwoWidths/log.badUnit; exit 1; }
echo "a second experiment's width in [m] against the case's [d43]: $(head -1 sidewallFrictionTwoWidths/log.badUnit)"
# a measured case that states another slope than the model's: said before any run
rm -rf stated && cp -r none stated && mkdir -p stated/constant && cp model/constant/muIProperties stated/constant/ || exit 1
gfDictionary stated/constant/muIProperties -entry slope -set "26 [deg]" || exit 1
(cd stated && findMissingEffect -model ../modelInProcess > log.stated 2>&1) || { cat stated/log.stated; exit 1; }
grep -q "differ before any run: constant/muIProperties/slope: measured 26 deg, model 25 deg" stated/log.stated \
    && grep -q "^## Before any run" stated/postProcessing/findMissingEffect/report.md \
    || { echo "FAIL: the slope mismatch was not reported"; cat stated/log.stated; exit 1; }
echo "a stated slope of 26 deg against the model's 25 deg is reported before any run"
echo PASS
