#!/bin/bash
# Description: run queued scan cases one after another (nice'd, one core).
# Usage: runScan2.sh name:theta:mu:mur:muw:e:T ...   (in the folder holding settled.restart)
for spec in "$@"; do
  IFS=: read name theta mu mur muw e T <<<"$spec"
  [ -f $name.out ] && continue
  nice -n 10 lmp -in $(dirname $0)/flow.in -var theta $theta -var E 1.5e7 -var e ${e:-0.6} -var mu $mu \
     -var mur $mur -var muw $muw -var T ${T:-2.0} -log none > $name.out 2>&1
done
