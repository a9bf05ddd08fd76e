#!/usr/bin/env bash
# The numerical watchdog (issue 17, items 5 and 6): a run that blows up
# or whose time step collapses stops, in both solvers, with the step, the
# time, the particle and the quantity, exit status non-zero, and keeps the
# last good snapshot with a RESTART that names it (nothing non-finite is
# written).  Before: with CFL 50 PART_0002 held infinite pressures and
# negative densities and RESTART pointed at it (exit 0); with CFL 5 and
# a snapshot every 0.01 s, PART_0003 on held negative densities; a time
# that stood still ran forever.  Base deck inputs/short/s01 (INDAT line 38
# the CFL number); the time standing still: a restart at t = 1e4 s with a
# fixed time step of 1e-4 s.
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
deck=$(ls "$REPO"/inputs/short/s01_*.txt)
gen_folder "$deck" "$w/base" ||
  { fail "watchdog: the generator failed on $deck"; exit 1; }
# finite_part FILE: 0 when every field of FILE is a finite number and
# every density (field 5) is positive
finite_part() {
  awk '{for (k = 1; k <= NF; k++) if ($k !~ /^-?[0-9.]+E[-+][0-9]+$/) exit 1; if ($5 + 0 <= 0) exit 1}' "$1"
}
for p in lf c; do
  case $p in lf) prog=("$BIN/SPHYSICS_2D") ;; c) prog=("$BIN/msph" solve) ;; esac
  # CFL 5 with a snapshot every 0.01 s: two snapshots, then the run blows
  # up (negative densities in step 6)
  d=$w/cfl.$p; cp -r "$w/base" "$d"
  awk 'NR == 32 {$0 = "   1.00000001E-02"} NR == 38 {$0 = "   5.00000000    "} {print}' "$w/base/INDAT" > "$d/INDAT"
  (cd "$d" && timeout 60 "${prog[@]}" > out.log 2>&1); rc=$?
  if [ $rc != 0 ] && [ $rc != 124 ] && grep -q 'step [0-9]*, time .* s: particle [0-9]* (\(fluid\|boundary\)): \(density\|pressure\|position\|velocity\) .*the run stops' "$d/out.log"; then
    pass "watchdog $p: CFL 5 stops naming step, time, particle, quantity (status $rc)"
  else
    fail "watchdog $p: CFL 5 (status $rc): $(grep -v '^ *Particle\|^ *Number' "$d/out.log" | tail -1)"
  fi
  ok=1
  for f in "$d"/PART_*; do [ -e "$f" ] || continue; finite_part "$f" || { ok=0; fail "watchdog $p: $(basename "$f") holds non-finite values or a density <= 0"; }; done
  [ $ok = 1 ] && pass "watchdog $p: every PART file written is finite with positive densities"
  if [ ! -s "$d/RESTART" ]; then fail "watchdog $p: no RESTART after two snapshots"
  else
    ng=$(cut -c25-32 "$d/RESTART" | tr -d " ")   # (I8, E16.8, I8, E16.8)
    [ -e "$d/$(printf 'PART_%04d' "$ng")" ] && grep -q "PART_$(printf '%04d' "$ng") and RESTART are kept" "$d/out.log" &&
      pass "watchdog $p: RESTART names the last good snapshot PART_$(printf '%04d' "$ng"), and the message says so" ||
      fail "watchdog $p: RESTART names snapshot $ng: missing, or not the one the message names"
  fi
  # a restart at t = 1e4 s with the fixed time step 1e-4 s: in single
  # precision t + dt = t, the time stands still (the legacy ran forever)
  d=$w/dt.$p; cp -r "$w/base" "$d"
  (cd "$d" && timeout 60 "${prog[@]}" > first.log 2>&1) || { fail "watchdog $p: the first run of s01 failed"; continue; }
  awk 'NR == 1 {$0 = substr($0, 1, 8) "  0.10000000E+05" substr($0, 25)} {print}' "$d/RESTART" > "$d/R" && mv "$d/R" "$d/RESTART"
  awk 'NR == 29 {$0 = "           0"} NR == 31 {$0 = "   10001.0000    "} NR == 32 {$0 = "   1000.00000    "} NR == 37 {$0 = "           1"} {print}' "$w/base/INDAT" > "$d/INDAT"
  (cd "$d" && timeout 60 "${prog[@]}" > out.log 2>&1); rc=$?
  if [ $rc != 0 ] && [ $rc != 124 ] && grep -q 'step [0-9]*, time *1.00000000E+04 s: the time did not advance' "$d/out.log"; then
    pass "watchdog $p: a time that stands still (t = 1e4 s, dt = 1e-4 s in single precision) stops the run (status $rc)"
  else
    fail "watchdog $p: t = 1e4 s, dt = 1e-4 s (status $rc): $(tail -1 "$d/out.log")"
  fi
done
exit $FAILED
