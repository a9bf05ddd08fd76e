#!/usr/bin/env bash
# msph solve --fast (issue 15): the fast mode reorders arithmetic (FMA,
# the fast builds of the solver, the fast-mode variants of the pair
# visits), so it is judged against the rounding envelope of the real
# SPHysics: for V1-V6 every PART frame and EPART must lie within 3 times
# the envelope (msph-compare --envelope, x modulo the box for the
# x-periodic V6).  And it is deterministic: the same bytes for any thread
# count (the threads split the work, not the sums; run after run:
# tests/test_fast_gather.sh).
# Every deck of inputs/short/ must run in fast mode to the end.
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "fast_mode: $REF not found"; exit 0; fi
C=$BIN/msph-compare
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
# fast_run REFNAME DIR THREADS: msph gen + msph solve --fast in DIR
fast_run() {
  mkdir -p "$2" && (cd "$2" && "$BIN/msph" gen "$REF/$1/deck.txt" > gen.log 2>&1 &&
    "$BIN/msph" solve --fast --threads "$3" > solve.log 2>&1)
}
export -f fast_run; export BIN REF
printf '%s\n' V1_dambreak_wendland_mls V2_dambreak_cubic_nofilter_double V3_dambreak_cubic_shepard_laminar \
  V4_dambreak_symplectic_sps V5_monaghan_wendland_shepard V6_periodic_symplectic_double |
  xargs -P 2 -I{} bash -c 'fast_run "$1" "$0/$1" 1' "$w" {}
for d in "$w"/V*; do
  v=$(basename "$d"); env=$REF/$v/envelope.txt
  if [ ! -f "$d/EPART" ]; then fail "fast $v: the run did not finish: $(tail -2 "$d/solve.log" | tr '\n' ' ')"; continue; fi
  grep -q 'fast mode, 1 thread$' "$d/solve.log" || fail "fast $v: the summary does not say fast mode: $(tail -1 "$d/solve.log")"
  per=$(sed -n 's/.*x taken modulo \([0-9.eE+-]*\).*/\1/p' "$env" | head -1)
  if "$C" --envelope "$env" --factor 3 ${per:+--periodic-x "$per"} --only 'PART_*' --only EPART "$REF/$v" "$d" > "$d/cmp" 2>&1; then
    pass "fast $v: every frame within 3x the envelope ($(tail -1 "$d/cmp" | sed 's/.*: //'))"
  else
    fail "fast $v: outside 3x the envelope: $(grep -m1 '^DIFFER' "$d/cmp") $(tail -1 "$d/cmp")"
  fi
  # the exact mode differs from the fast one: the fast path was taken
  if cmp -s "$REF/$v/EPART" "$d/EPART"; then fail "fast $v: EPART is the exact one: the fast build did not run"; fi
done
# determinism over the thread count on V5 (Monaghan: the generic visits of
# the fast build; the gather pass's determinism, run after run and over
# threads, is tests/test_fast_gather.sh's)
v=V5_monaghan_wendland_shepard
fast_run "$v" "$w/t2_$v" 2
bad=$(cmp_files "$w/$v" "$w/t2_$v" $(cd "$w/$v" && ls PART_* EPART DT ENERGY RESTART))
if [ -z "$bad" ]; then pass "fast $v: --threads 2 gives the bytes of --threads 1"
else fail "fast $v: --threads 2 differs from --threads 1 in:$bad"; fi
# every short deck runs in fast mode
for deck in "$REPO"/inputs/short/*.txt; do
  n=$(basename "$deck" .txt); d=$w/short_$n
  if GEN="$BIN/msph gen" GEN_TAKES_PATH=1 SOLVE="$BIN/msph solve --quiet --fast --threads 2" \
       "$REPO/tests/tools/run_case.sh" "$deck" "$d" > "$w/$n.log" 2>&1 && [ -f "$d/EPART" ]; then
    pass "fast $n: runs to the end"
  else
    fail "fast $n: $(tail -1 "$w/$n.log")"
  fi
done
exit 0
