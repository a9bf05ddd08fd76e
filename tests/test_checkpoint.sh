#!/usr/bin/env bash
# The exact checkpoint (issue 17, docs/checkpoint.md): `msph solve
# --checkpoint` killed with kill -9 and continued with `msph solve --resume`
# writes every output byte-identical to the uninterrupted run, judged
# against outputs msph did not make: the real SPHysics outputs of V1
# (../shared/sphysics-ref) and the stored legacy_f outputs of the
# Micro-SPH decks s10 (single) and s11 (double, a legacy restart run)
# (compare/reference/*.h5, msph-compare exact).  The legacy RESTART path
# is shown not to be exact by the same comparison; and --resume refuses a
# missing, cut, damaged or foreign checkpoint.
set -u
. "$(dirname "$0")/tools/common.sh"
M=$BIN/msph; C=$BIN/msph-compare
W=$(tmpdir); trap 'rm -rf "$W"' EXIT

# solve --checkpoint in the background, kill -9 once a checkpoint exists
# (after DELAY more seconds), then solve --resume; in the current folder.
# With KILL_BEFORE=k the solver kills itself (SIGKILL) where it would
# write its k-th checkpoint (MSPH_TEST_KILL_BEFORE_CHECKPOINT, msph_solve.c):
# after that snapshot's PART, DT and ENERGY output
kill_and_resume() {
  local delay=$1
  MSPH_TEST_KILL_BEFORE_CHECKPOINT=${KILL_BEFORE:-0} "$M" solve --quiet --checkpoint > solve1.log 2>&1 & local pid=$!
  while [ ! -e CHECKPOINT.h5 ] && kill -0 $pid 2> /dev/null; do sleep 0.02; done
  if [ "${KILL_BEFORE:-0}" = 0 ]; then sleep "$delay"; kill -9 $pid 2> /dev/null; fi
  wait $pid 2> /dev/null
  KILLED_AT="$(ls PART_* 2> /dev/null | tail -1), $(grep -c . DT) DT lines$([ -e EPART ] && echo ', after the end')"
  "$M" solve --quiet --resume > resume.log 2>&1
}
# the second stage of run_case.sh's restart protocol: INDAT line 37 = 1
restart_indat() {
  awk 'NR==37 {print "           1"; next} {print}' INDAT > INDAT.r && mv INDAT.r INDAT
}
# msph-compare exact of a stored reference against a folder: PASS when it agrees
agrees() {
  local label=$1 ref=$2 dir=$3
  if "$C" "$ref" "$dir" > "$dir/cmp" 2>&1; then pass "$label ($(tail -1 "$dir/cmp"))"
  else fail "$label: $(grep -E '^(DIFFER|MISSING|ERROR) ' "$dir/cmp" | head -3 | tr '\n' ' ')"; fi
}

# ---- V1 against the real SPHysics outputs ----
V1=$REF/V1_dambreak_wendland_mls
if [ -d "$V1" ]; then
  d=$W/v1; mkdir -p "$d"; cp "$V1/deck.txt" "$d"/
  # deterministic: killed where it would write checkpoint 5, resumed from 4
  (cd "$d" && "$M" gen deck.txt > gen.log 2>&1 && KILL_BEFORE=5 kill_and_resume 30 && echo "$KILLED_AT" > killed)
  rc=$?; files=$(cd "$V1" && ls $SOLVER_FILES_GLOB 2> /dev/null)
  bad=$(cmp_files "$V1" "$d" $files)
  if [ $rc = 0 ] && [ -z "$bad" ]; then
    KILLED_AT=$(cat "$d/killed"); pass "V1: kill -9 at $KILLED_AT; --resume: $(echo $files | wc -w) files identical to SPHysics"
  else fail "V1: kill -9 and --resume (exit $rc): differ:$bad $(tail -1 "$d/resume.log")"; fi
  [ ! -e "$d/CHECKPOINT.h5.partial" ] && pass "V1: no partial checkpoint left" ||
    fail "V1: CHECKPOINT.h5.partial left"
else
  skip "V1: $V1 not found"
fi

# ---- s10 (Micro-SPH, single precision) against the stored legacy_f outputs ----
s10=s10_microsph_disc_cubic_pc_laminar_periodic; r10=$REPO/compare/reference/$s10.h5
d=$W/s10; mkdir -p "$d"; (cd "$d" && "$M" gen "$REPO/inputs/short/$s10.txt" > gen.log 2>&1)
cp -r "$d" "$W/s10_restart"
"$M" run "$REPO/inputs/short/$s10.txt" -o "$W/s10_full" --quiet --checkpoint > "$W/s10_run.log" 2>&1
agrees "s10: msph run --checkpoint writes the legacy files of a plain run" "$r10" "$W/s10_full"
(cd "$W/s10_full" && "$M" solve --quiet --resume --threads 2 > resume.log 2>&1)
agrees "s10: --resume --threads 2 from the last checkpoint of a finished run" "$r10" "$W/s10_full"
(cd "$d" && kill_and_resume 0 && echo "$KILLED_AT" > killed)
agrees "s10: kill -9 at $(cat "$d/killed"); --resume" "$r10" "$d"

# the legacy RESTART path (run_case.sh's protocol: to tmax/2, restart) is
# not byte-identical: the same comparison fails
(cd "$W/s10_restart" && cp INDAT INDAT.full &&
  awk 'NR==31 {printf "   %.9g\n", $1/2; next} {print}' INDAT.full > INDAT &&
  "$M" solve --quiet > s1.log 2>&1 && cp INDAT.full INDAT && rm INDAT.full && restart_indat &&
  "$M" solve --quiet > s2.log 2>&1)
# (INDAT differs by its restart flag: not compared)
if "$C" --skip INDAT "$r10" "$W/s10_restart" > "$W/s10_restart/cmp" 2>&1; then
  fail "s10: the legacy RESTART run agrees with the uninterrupted one (the comparison cannot fail?)"
else
  pass "s10: the legacy RESTART run differs from the uninterrupted one:$(grep '^DIFFER' "$W/s10_restart/cmp" | awk '{printf " %s", $2}' | head -c 120)"
fi

# ---- s11 (Micro-SPH, double precision, a legacy restart run): the
# restarted stage checkpointed, killed and resumed ----
s11=s11_microsph_restart_wendland_symplectic_monaghan_double; r11=$REPO/compare/reference/$s11.h5
d=$W/s11; mkdir -p "$d"
(cd "$d" && "$M" gen "$REPO/inputs/short/$s11.txt" > gen.log 2>&1 && cp INDAT INDAT.full &&
  awk 'NR==31 {printf "   %.9g\n", $1/2; next} {print}' INDAT.full > INDAT &&
  "$M" solve --quiet > s1.log 2>&1 && cp INDAT.full INDAT && rm INDAT.full && restart_indat &&
  kill_and_resume 0 && echo "$KILLED_AT" > killed)
agrees "s11 (XZ kind 8, restart stage): kill -9 at $(cat "$d/killed"); --resume" "$r11" "$d"

# ---- refusals ----
d=$W/s10_full
expect 2 "refusal: --fast --checkpoint" "$M" solve --fast --checkpoint
rm -f "$W/s10_restart/CHECKPOINT.h5"
OUT=$(cd "$W/s10_restart" && "$M" solve --quiet --resume 2>&1); rc=$?
[ $rc != 0 ] && grep -q 'CHECKPOINT.h5.*no checkpoint' <<< "$OUT" && pass "refusal: no checkpoint (exit $rc: $OUT)" ||
  fail "refusal: no checkpoint: exit $rc: $OUT"
cp "$d/CHECKPOINT.h5" "$W/ck.h5"
n=$(stat -c %s "$W/ck.h5")
head -c $((n / 2)) "$W/ck.h5" > "$d/CHECKPOINT.h5"
OUT=$(cd "$d" && "$M" solve --quiet --resume 2>&1); rc=$?
[ $rc != 0 ] && grep -q 'CHECKPOINT.h5' <<< "$OUT" && pass "refusal: a cut checkpoint (exit $rc: $OUT)" ||
  fail "refusal: a cut checkpoint: exit $rc: $OUT"
# one byte changed in the last array data (the end of the file)
cp "$W/ck.h5" "$d/CHECKPOINT.h5"
printf '\x5a' | dd of="$d/CHECKPOINT.h5" bs=1 seek=$((n - 100)) conv=notrunc 2> /dev/null
OUT=$(cd "$d" && "$M" solve --quiet --resume 2>&1); rc=$?
[ $rc != 0 ] && grep -q 'CHECKPOINT.h5' <<< "$OUT" && pass "refusal: a damaged checkpoint (exit $rc: $OUT)" ||
  fail "refusal: a damaged checkpoint: exit $rc: $OUT"
# another run's INDAT (tmax changed)
cp "$W/ck.h5" "$d/CHECKPOINT.h5"; cp "$d/INDAT" "$W/INDAT.keep"
awk 'NR==31 {printf "   %.9g\n", $1*2; next} {print}' "$W/INDAT.keep" > "$d/INDAT"
OUT=$(cd "$d" && "$M" solve --quiet --resume 2>&1); rc=$?
[ $rc != 0 ] && grep -q 'INDAT' <<< "$OUT" && pass "refusal: INDAT changed since the checkpoint (exit $rc: $OUT)" ||
  fail "refusal: INDAT changed: exit $rc: $OUT"
cp "$W/INDAT.keep" "$d/INDAT"
# a kind-4 checkpoint in the kind-8 folder of s11
cp "$W/ck.h5" "$W/s11/CHECKPOINT.h5"
OUT=$(cd "$W/s11" && "$M" solve --quiet --resume 2>&1); rc=$?
[ $rc != 0 ] && grep -q 'XZ kind 4' <<< "$OUT" && pass "refusal: a checkpoint of the other XZ kind (exit $rc: $OUT)" ||
  fail "refusal: another XZ kind: exit $rc: $OUT"
# DT shorter than at the checkpoint: not this run's files
cp "$W/ck.h5" "$d/CHECKPOINT.h5"; : > "$d/DT"
OUT=$(cd "$d" && "$M" solve --quiet --resume 2>&1); rc=$?
[ $rc != 0 ] && grep -q 'DT' <<< "$OUT" && pass "refusal: DT shorter than at the checkpoint (exit $rc: $OUT)" ||
  fail "refusal: DT cut: exit $rc: $OUT"
# a new run (no --resume) removes the folder's stale checkpoint
cp "$W/ck.h5" "$d/CHECKPOINT.h5"; (cd "$d" && "$M" solve --quiet > plain.log 2>&1)
[ ! -e "$d/CHECKPOINT.h5" ] && pass "a plain solve removes the stale CHECKPOINT.h5" ||
  fail "a plain solve left the old CHECKPOINT.h5"
exit $FAILED
