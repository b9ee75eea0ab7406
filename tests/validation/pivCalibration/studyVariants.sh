#!/bin/bash
# Description: pivStudy's variants are made by caseVariant (issue 18, item 5). On a copy of the
#   CI's chuteFixed38 (its dem/ and images/ linked): `pivStudy configurations` with 4 PIV pairs
#   of SV1 gives a row for each of the five configurations; run again, every variant is up to
#   date and nothing runs again; after the source's pivDict changes, every variant is made again
#   (its record, variantOf, no longer holds) and run again.
# Usage: studyVariants.sh PROJECT CHUTE_FIXED38_RUN DEST BIN_DIR
set -u
project=$1; run=$(cd "$2" && pwd) || exit 1; dest=$3
export GF_PROJECT_DIR=$project PATH="$4:$PATH"
rm -rf "$dest" && mkdir -p "$dest/source" || exit 1
cp -r "$run/constant" "$run/system" "$dest/source/" && ln -s "$run/dem" "$dest/source/dem" \
    && ln -s "$run/images" "$dest/source/images" || exit 1
study="$project/cases/pivCalibration/pivStudy"

bash "$study" configurations "$dest/source" "$dest/out" 4 SV1 > "$dest/log.first" 2>&1 \
    || { tail -n 20 "$dest/log.first"; echo "FAIL: the study failed"; exit 1; }
rows=$(grep -vc '^#' "$dest/out/configurations.dat")
[ "$rows" -eq 5 ] || { cat "$dest/out/configurations.dat"; echo "FAIL: $rows rows, 5 expected"; exit 1; }
[ -f "$dest/out/4-2-1d43/variantOf" ] || { echo "FAIL: no variantOf"; exit 1; }

bash "$study" configurations "$dest/source" "$dest/out" 4 SV1 > "$dest/log.again" 2>&1 || exit 1
ran=$(grep -c '^Running ' "$dest/log.again")
[ "$ran" -eq 0 ] || { grep '^Running ' "$dest/log.again"; echo "FAIL: $ran runs again"; exit 1; }

gfDictionary "$dest/source/system/pivDict" -entry overlap -set 0.75 > /dev/null || exit 1
bash "$study" configurations "$dest/source" "$dest/out" 4 SV1 > "$dest/log.edited" 2>&1 || exit 1
made=$(grep -c '^Running pivFoam' "$dest/log.edited")
[ "$made" -eq 5 ] || { echo "FAIL: $made of 5 variants run again after the source changed"; exit 1; }
grep -q "overlap  *0.75" "$dest/out/4d43/system/pivDict" || { echo "FAIL: the variant has the old pivDict"; exit 1; }
echo "PASS: 5 configurations; a rerun runs nothing; after the source's pivDict changed, 5 of 5 made and run again"
