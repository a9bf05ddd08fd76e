#!/usr/bin/env bash
# msph solve --threads N (issue 15): the threaded pair visits
# (src_c/cell_pairs_threads_2d.c) keep every particle's sums in the serial
# order, so every deck of inputs/short/ (all boundary treatments, kernels,
# filters, time steppers, periodic x, restarts, Micro-SPH, bodies, Riemann
# solvers, kernel corrections) must reproduce the stored legacy_f outputs
# byte for byte with 3 threads, as msph does with one (test_msph_inputs).
# The summary line must say that 3 threads ran, so a build where the
# threaded path is not taken (or OpenMP is off) fails here.
# MSPH_LOOP_MIN=1: the per-particle loops (sph_loop_threads,
# src_c/state/sph_state.h) take the threads even in these small decks.
export MSPH_LOOP_MIN=1
. "$(dirname "$0")/tools/common.sh"
# the command line
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
for bad in 0 -1 x 257 ""; do
  expect 2 "msph solve --threads '$bad' is refused" "$BIN/msph" solve --threads $bad
  has "--threads '$bad': the message names the range" "give a number of threads from 1 to 256"
done
# the threads that ran, from the summary line
mkdir -p "$w/run" && (cd "$w/run" && "$BIN/msph" gen "$REPO/inputs/short/s01_gaussian_pc_artificial.txt" > gen.log &&
  "$BIN/msph" solve --threads 3 > solve.log 2>&1)
if grep -q 'exact mode, 3 threads$' "$w/run/solve.log"; then pass "msph solve --threads 3: 3 threads ran"
else fail "msph solve --threads 3: the summary does not say 3 threads ran: $(tail -1 "$w/run/solve.log")"; fi
# every short deck, byte for byte
GEN="$BIN/msph gen" GEN_TAKES_PATH=1 SOLVE="$BIN/msph solve --quiet --threads 3" LABEL_PREFIX="msph --threads 3 " \
  "$REPO/tests/tools/check_inputs.sh"
