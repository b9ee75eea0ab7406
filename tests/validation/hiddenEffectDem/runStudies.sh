#!/bin/bash
# Description: copy cases/hiddenEffect (its inputs) into the test folder, run its Allrun with
#   the executables of this build, and check the verdicts of the studies.
# Usage: runStudies.sh SOURCE DEST BIN_DIR PROJECT_DIR ALLRUN_ARGS -- NAME=VERDICT...
#   VERDICT: the effect that must be named (and then the structured gap must fall by half),
#   none, unexplained, or ambiguous:EFFECT (ambiguous, with EFFECT one of the pair)
set -u
src=$1; dest=$2; bin=$3; top=$4; shift 4
args=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do args+=("$1"); shift; done
[ $# -gt 0 ] && shift
rm -rf "$dest"; mkdir -p "$dest" || exit 1
cp -r "$src/model" "$src/makeMeasured" "$src/Allrun" "$src/Allclean" "$dest"/ || exit 1
rm -rf "$dest/model/findMissingEffect" "$dest"/model/log.* "$dest"/model/dem "$dest"/model/postProcessing
# this build's executables first; listing the project's build/bin stops etc/bashrc prepending it
export PATH="$bin:$top/build/bin:$PATH"
export GF_PROJECT_DIR="$top"
cd "$dest" || exit 1
SECONDS=0
./Allrun "${args[@]}"; status=$?
echo "Allrun ${args[*]}: status $status after $SECONDS s"
[ $status -eq 0 ] || exit 1
fail=0
for expect in "$@"; do
    name=${expect%%=*}; want=${expect#*=}
    json=$name/postProcessing/findMissingEffect/report.json
    [ -f "$json" ] || { echo "$name: no report.json"; fail=1; continue; }
    kind=$(sed -n 's/.*"kind": *"\([a-z]*\)".*/\1/p' "$json" | head -1)
    effect=$(sed -n 's/.*"effect": *"\([A-Za-z]*\)".*/\1/p' "$json" | head -1)
    other=$(sed -n 's/.*"alternative": *"\([A-Za-z]*\)".*/\1/p' "$json" | head -1)
    gap=$(sed -n 's/.*"structuredGap": {"before": *\([^,]*\), "after": *\([^}]*\)}.*/\1 \2/p' "$json")
    got=$kind
    [ "$kind" = named ] && got=$effect
    [ "$kind" = ambiguous ] && [ "${want#ambiguous:}" != "$want" ] \
        && { [ "$effect" = "${want#ambiguous:}" ] || [ "$other" = "${want#ambiguous:}" ]; } && got=$want
    echo "$name: verdict $kind $effect $other (expected $want), structured gap before/after $gap;" \
         "$(tr '\n' ' ' < "truth/$name/hiddenTruth" | cut -c1-200)"
    [ "$got" = "$want" ] || { fail=1; continue; }
    if [ "$kind" = named ]; then
        awk -v g="$gap" 'BEGIN { split(g, a, " "); exit !(a[2] <= 0.5*a[1]) }' \
            || { echo "$name: the structured gap did not fall by half"; fail=1; }
    fi
done
exit $fail
