#!/usr/bin/env bash
# Snapshot 10000 (issue 17, item 3): the 4-digit names PART_0001 ..
# PART_9999 are used up.  The legacy then wrote every later snapshot to one
# file PART_****, overwriting it, and exited 0.  Now both solvers
#  - refuse up front a run with a fixed time step whose tmax/out and
#    tmax/dt ask for 10000 snapshots or more (at most one per step),
#    naming INDAT line 32 (out), before writing anything; with a variable
#    time step the count is not known: one warning line, and the run goes
#    on (here it writes a snapshot every step, as the legacy);
#  - (not run here) stop with an error, never writing PART_****, if
#    snapshot 10000 comes all the same: with the check up front a
#    consistent INDAT reaches it only through rounding at the edge, and
#    DETPART_nnnn after 10000 steps of a fine dtrec_det (a run that writes
#    gigabytes: too long for make test).
# The deck: inputs/short/s02 (0.1 s, out 0.05 s).
set -u
. "$(dirname "$0")/tools/common.sh"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
deck=$(ls "$REPO"/inputs/short/s02_*.txt)
gen_folder "$deck" "$w/base" ||
  { fail "snapshot_limit: the generator failed on $deck"; exit 1; }
for p in lf c; do
  case $p in lf) prog=("$BIN/SPHYSICS_2D") ;; c) prog=("$BIN/msph" solve) ;; esac
  # a fixed time step of 1e-4 s to tmax = 2 s (20000 steps), out = 1e-6 s:
  # 20000 snapshots, refused up front
  d=$w/many.$p; cp -r "$w/base" "$d"
  awk 'NR == 29 {$0 = "           0"} NR == 31 {$0 = "   2.00000000    "} NR == 32 {$0 = "   1.00000000E-06"} {print}' "$w/base/INDAT" > "$d/INDAT"
  (cd "$d" && timeout 60 "${prog[@]}" > out.log 2>&1); rc=$?
  if [ $rc != 0 ] && grep -q 'INDAT line 32: out: .*and the fixed time step ask for 20000 snapshots, more than the 9999' "$d/out.log"; then
    pass "snapshot_limit $p: 20000 snapshots of a fixed time step refused, naming INDAT line 32 (status $rc)"
  else
    fail "snapshot_limit $p: 20000 snapshots (status $rc): $(grep -v '^ *Particle\|^ *Number' "$d/out.log" | tail -1)"
  fi
  ls "$d" | grep -q -e '^PART_' -e '^DT$' -e '^ENERGY$' && fail "snapshot_limit $p: files written before the refusal: $(cd "$d" && ls -d PART_* DT ENERGY 2>/dev/null | head -3 | tr '\n' ' ')" ||
    pass "snapshot_limit $p: nothing written before the refusal"
  # the deck's variable time step with out = 1e-6 s: one snapshot per
  # step, 354 of them, as the legacy; a warning says where it would stop
  d=$w/every.$p; cp -r "$w/base" "$d"
  awk 'NR == 32 {$0 = "   1.00000000E-06"} {print}' "$w/base/INDAT" > "$d/INDAT"
  (cd "$d" && timeout 60 "${prog[@]}" > out.log 2>&1); rc=$?
  n=$(ls "$d" | grep -c '^PART_')
  if [ $rc = 0 ] && [ "$n" -gt 300 ] && [ "$n" -lt 9999 ] && grep -q '^warning: INDAT line 32: out = .*asks for up to 100000 snapshots.*stop at 9999' "$d/out.log"; then
    pass "snapshot_limit $p: a variable time step with out below it runs ($n PART files) with one warning line"
  else
    fail "snapshot_limit $p: out below a variable time step (status $rc, $n PART files): $(grep -m1 warning "$d/out.log")"
  fi
done
bad=$(cmp_files "$w/every.lf" "$w/every.c" $(cd "$w/every.lf" && ls PART_* DT ENERGY EPART RESTART))
[ -z "$bad" ] && pass "snapshot_limit: legacy_f and msph write the same bytes with the warning" || fail "snapshot_limit: legacy_f and msph differ:$bad"
exit $FAILED
