#!/usr/bin/env bash
# run_legacy.sh DECK FOLDER -- make run: runs DECK with legacy_f in FOLDER
# and says where the outputs are.
set -eu
. "$(dirname "$0")/common.sh"
deck=$1; dir=$2
echo "Running $deck with legacy_f (SPHYSICSgen_2D, SPHYSICS_2D) in $dir ..."
start=$(date +%s)
"$REPO/tests/tools/run_case.sh" "$deck" "$dir"
echo "Done in $(( $(date +%s) - start )) s: $(ls "$dir"/PART_* 2>/dev/null | wc -l) PART files, EPART, DT, ENERGY, RESTART in $dir"
echo "(generator log: $dir/gen.log, solver log: $dir/solve.log)"
