#!/usr/bin/env bash
# run_case.sh DECK DIR -- runs a deck in DIR (created, emptied first):
# generator ($GEN, see run_gen in common.sh) then solver ($SOLVE, in DIR); by default
# legacy_f's programs.  A deck whose name contains "restart" is run in two
# stages, as a user restarts a run: stage 1 to half of tmax (INDAT line 31),
# then INDAT line 37 set to 1 (restart from RESTART) and run to tmax.
# Files in the folder NAME.in beside a deck NAME.txt are copied into DIR
# first.
set -eu
. "$(dirname "$0")/common.sh"
GEN=${GEN:-$BIN/SPHYSICSgen_2D}
SOLVE=${SOLVE:-$BIN/SPHYSICS_2D}
deck=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); dir=$2
rm -rf "$dir"; mkdir -p "$dir"
# the solver's input files that no generator writes (the wedge's
# Benchmark_4_run30.txt): a deck NAME.txt keeps them in the folder NAME.in
[ -d "${deck%.txt}.in" ] && cp "${deck%.txt}.in"/* "$dir"/
cd "$dir"
run_gen "$deck" > gen.log 2>&1 || { echo "run_case: generator failed on $deck:" >&2; tail -3 gen.log >&2; exit 1; }
if [[ $(basename "$deck") == *restart* ]]; then
  cp INDAT INDAT.generated
  half=$(awk 'NR==31 {printf "%.9g", $1/2}' INDAT.generated)
  awk -v t="$half" 'NR==31 {print "   " t; next} {print}' INDAT.generated > INDAT
  $SOLVE > solve1.log 2>&1 || { echo "run_case: solver stage 1 failed:" >&2; tail -3 solve1.log >&2; exit 1; }
  awk 'NR==37 {print "           1"; next} {print}' INDAT.generated > INDAT
  rm INDAT.generated
fi
$SOLVE > solve.log 2>&1 || { echo "run_case: solver failed on $deck:" >&2; tail -3 solve.log >&2; exit 1; }
