#!/usr/bin/env bash
# The pair counter of make bench (tests/tools/count_pairs.c; spec
# algorithm.md 5.2 and 5.4: fluid-fluid and boundary-fluid pairs with
# 1e-18 < r^2 < 4h^2, each once, no boundary-boundary pairs): a hand-counted
# configuration, and the cell-list count equal to the all-pairs count on the
# 5k bench deck (generated and after some disorder: the IPART lattice with
# every particle shifted by a pseudo-random fraction of h).
set -u
. "$(dirname "$0")/tools/common.sh"
. "$(dirname "$0")/tools/count_pairs_build.sh"
count_pairs_build || { fail "count_pairs.c does not compile"; exit 1; }
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

# indat DIR H NP NB: an INDAT with h, np, nb on lines 25-27 (the rest 0)
indat() { awk -v h="$2" -v n="$3" -v b="$4" 'BEGIN {for (k = 1; k <= 47; k++) print (k == 25 ? h : k == 26 ? n : k == 27 ? b : 0)}' > "$1/INDAT"; }
# h = 0.5: 4h^2 = 1 (exact in binary).  Particles 1, 2 boundary, 3-7 fluid:
#   1 (0,0)  2 (0.5,0)  3 (0,0.9)  4 (0.5,0.9)  5 (0,1)  6 (3,3)  7 (3,3)
# pairs with r^2 < 1: 1-2 (boundary-boundary: not counted), 1-3 (0.81),
# 2-4 (0.81), 3-4 (0.25), 3-5 (0.01), 4-5 (0.26); 1-5 has r^2 = 1 exactly
# (not < 4h^2), 1-4, 2-3 have 1.06, 2-5 1.25; 6-7 coincide (r^2 = 0, not
# > 1e-18).  So 2 boundary-fluid, 3 fluid-fluid.
mkdir -p "$w/hand" && indat "$w/hand" 0.5 7 2
printf '%16.8E%16.8E%16.8E%16.8E%16.8E%16.8E%16.8E\n' \
  0 0 0 0 1000 0 1   0.5 0 0 0 1000 0 1   0 0.9 0 0 1000 0 1   0.5 0.9 0 0 1000 0 1 \
  0 1 0 0 1000 0 1   3 3 0 0 1000 0 1     3 3 0 0 1000 0 1 > "$w/hand/IPART"
want="pairs=5 fluid_fluid=3 boundary_fluid=2"
for mode in "" --all; do
  got=$("$COUNT_PAIRS" $mode "$w/hand/INDAT" "$w/hand/IPART")
  [[ $got == "$want "* ]] && pass "hand-counted configuration ${mode:-cell list}: $want" ||
    fail "hand-counted configuration ${mode:-cell list}: got '$got', want '$want'"
done

mkdir -p "$w/5k" && (cd "$w/5k" && "$BIN/SPHYSICSgen_2D" < "$REPO/inputs/bench/bench_5k.txt" > gen.log 2>&1) ||
  { fail "SPHYSICSgen_2D on bench_5k.txt"; exit 1; }
h=$(awk 'NR == 25 {print $1}' "$w/5k/INDAT")
awk -v h="$h" 'BEGIN {s = 12345} function r() {s = (s * 1103515245 + 12345) % 2147483648; return s / 2147483648 - 0.5}
  {printf "%16.8E%16.8E%16.8E%16.8E%16.8E%16.8E%16.8E\n", $1 + 0.6 * h * r(), $2 + 0.6 * h * r(), $3, $4, $5, $6, $7}' \
  "$w/5k/IPART" > "$w/5k/SHIFTED"
for f in IPART SHIFTED; do
  a=$("$COUNT_PAIRS" "$w/5k/INDAT" "$w/5k/$f" | cut -d' ' -f1-3)
  b=$("$COUNT_PAIRS" --all "$w/5k/INDAT" "$w/5k/$f" | cut -d' ' -f1-3)
  n=$(echo "$a" | grep -o '^pairs=[0-9]*' | cut -d= -f2)
  if [ -n "$a" ] && [ "$a" = "$b" ] && [ "${n:-0}" -gt 5123 ]; then pass "bench_5k $f: cell list = all pairs ($a)"
  else fail "bench_5k $f: cell list '$a', all pairs '$b'"; fi
done
exit $FAILED
