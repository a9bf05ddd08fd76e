#!/usr/bin/env bash
# Runaway cell grids (issue 17, item 7): a particle far from the others
# must stop both solvers at once with a message that names it, never an
# integer overflow ("outside the grid 1..-2147483629") or an allocation
# that grows without end.  The deck is inputs/short/s05 (double-precision
# positions, x-periodic), its IPART line 400 (a fluid particle) edited:
#  - z = 0.12E+40 (the fuzzed reproducer): the span is not finite; both
#    programs refuse before the first step, naming particle 400 and IPART
#    line 400;
#  - z = 1e5 m: msph (no fixed limits) refuses a grid of 36 million cells
#    for 1100 particles, out of proportion; legacy_f over its legacy limit;
#  - w = 1e8 m/s with a fixed time step of 1e-4 s: the particle rises 1e4 m
#    in the first step; msph stops with the step, the time, the particle
#    and its height; legacy_f over its legacy limit.
# Each run must end within 20 s under a 2 GB address-space limit (today's
# msph allocated 3.85 GB in 45 s).  Valid decks keep their bytes: the
# reference tests.
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
deck=$REPO/inputs/short/s05_cubic_symplectic_periodic_double.txt
gen_folder "$deck" "$w/base" ||
  { fail "grid_limits: the generator failed on $deck"; exit 1; }
# edit LABEL FIELD VALUE: IPART line 400 with field FIELD (1 x, 2 z, 4 w)
# set to VALUE (E16.8), in $w/LABEL
edit() {
  cp -r "$w/base" "$w/$1"
  awk -v f=$2 -v v="$3" 'NR == 400 {$0 = substr($0, 1, 16 * (f - 1)) sprintf("%16s", v) substr($0, 16 * f + 1)} {print}' \
    "$w/base/IPART" > "$w/$1/IPART"
}
# solve LABEL TAG PROG...: PROG in a copy of LABEL, $w/LABEL.TAG (its
# status in rc, its output in out.log)
solve() {
  local d=$w/$1.$2
  cp -r "$w/$1" "$d"; shift 2
  (cd "$d" && ulimit -v 2000000 && timeout 20 "$@" > out.log 2>&1); echo $? > "$d/rc"
}
edit inf 2 0.12000000E+40
edit far 2 0.10000000E+06
edit fast 4 0.10000000E+09
# (a fixed time step, INDAT line 29 = 0: the variable one collapses with
# such a velocity, and the watchdog stops the run first, tests/test_watchdog.sh)
awk 'NR == 29 {$0 = "           0"} {print}' "$w/base/INDAT" > "$w/fast/INDAT"
for k in inf far fast; do
  solve $k lf "$BIN/SPHYSICS_2D"
  solve $k c "$BIN/msph" solve
done
# check LABEL PROG PATTERN WHAT
check() {
  local d=$w/$1.$2 rc; rc=$(cat "$d/rc")
  if [ "$rc" = 124 ] || [ "$rc" = 137 ]; then fail "grid_limits $1 $2: did not stop within 20 s (status $rc)"; return; fi
  if [ "$rc" = 0 ]; then fail "grid_limits $1 $2: exit status 0"; return; fi
  if grep -q -- '-[0-9]\{6,\}\|\*\*\*\*\*' "$d/out.log"; then fail "grid_limits $1 $2: an overflowed count in the message: $(grep -m1 -- '-[0-9]\{6,\}\|\*\*\*\*\*' "$d/out.log")"; return; fi
  if grep -q -- "$3" "$d/out.log"; then pass "grid_limits $1 $2: $4 (status $rc)"
  else fail "grid_limits $1 $2: no message '$3': $(tail -1 "$d/out.log")"; fi
}
check inf lf 'particle *400 (IPART line *400) at .*lies far from the others' "z = 1.2e39 refused, naming particle 400 and IPART line 400"
check inf c 'particle 400 (IPART line 400) at (0.3, 1.2e+39) lies far from the others' "z = 1.2e39 refused, naming particle 400 and IPART line 400"
check far lf 'exceeds the legacy limit of *30000' "z = 1e5 m over the legacy cell limit"
check far c 'out of proportion to the 1100 particles.*particle 400 (IPART line 400)' "z = 1e5 m: 36 million cells for 1100 particles refused, naming particle 400"
check fast lf 'cell grid grew to .* over the limit of *30000' "w = 1e8 m/s: the grid outgrows the legacy limit"
check fast c 'step 1, time .*: fluid particle [0-9]* rose to z = .*out of proportion' "w = 1e8 m/s: stops in step 1, naming the particle and its height"
for k in inf far; do
  for p in lf c; do
    ls "$w/$k.$p" | grep -q '^PART_' && fail "grid_limits $k $p: a PART file was written before the refusal" || pass "grid_limits $k $p: refused before any PART file"
  done
done
exit $FAILED
