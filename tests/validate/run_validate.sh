#!/usr/bin/env bash
# run_validate.sh -- make validate (issues 5 and 6, docs/validation.md):
# runs the validation cases with msph, measures them with msph-validate,
# writes build/validation/summary.tsv (case metric value reference
# tolerance status), build/validation/runs.tsv (case run particles
# fluid wall_s) and one PNG plot per case, prints both tables and exits
# non-zero when a row fails (1) or a case cannot be run or measured (2).
#
# Each case is tests/validate/cases/CASE.sh, run in the order of CASES
# (make validate CASES="poiseuille droplet" runs a subset); a case script
# uses run_deck / run_decks, measure and plot below.  VALIDATE_JOBS
# (default 2) runs of one run_decks call go at the same time.
set -u
. "$(dirname "$0")/../tools/common.sh"
cd "$REPO"
out=$REPO/build/validation
V=$BIN/msph-validate
ALL_CASES="adhesion_kernel static_disc laplace poiseuille couette cavity_re100 dambreak
cylinder droplet interface_profiles drop_on_surface parallel_plates"
CASES=${CASES:-$ALL_CASES}
JOBS=${VALIDATE_JOBS:-2}
# a full run starts from an empty folder; a subset replaces only its own
# cases' folders and plots (and the two tables)
if [ "$CASES" = "$ALL_CASES" ]; then rm -rf "$out"; fi
mkdir -p "$out"
for c in $CASES; do rm -rf "${out:?}/$c" "$out/$c.png"; done
rows=$(mktemp "$out/rows.XXXXXX"); runs=$(mktemp "$out/runs.XXXXXX")
status=0

# run_deck CASE RUN DECK: msph run of DECK (a path from the repository
# root) into $out/CASE/RUN; one line of runs.tsv
run_deck() {
  local c=$1 r=$2 deck=$REPO/$3 start np nb
  mkdir -p "$out/$c"
  start=$(date +%s)
  if ! "$BIN/msph" run "$deck" -o "$out/$c/$r" > "$out/$c/$r.log" 2>&1; then
    echo "validate: $c: msph run of $deck failed:" >&2; tail -3 "$out/$c/$r.log" >&2
    return 1
  fi
  local wall=$(( $(date +%s) - start ))
  np=$(sed -n 26p "$out/$c/$r/INDAT" | tr -d ' '); nb=$(sed -n 27p "$out/$c/$r/INDAT" | tr -d ' ')
  printf '%s\t%s\t%s\t%s\t%s\n' "$c" "$r" "$np" "$((np - nb))" "$wall" >> "$runs"
  echo "validate: $c/$r: $np particles ($((np - nb)) fluid), wall $wall s" >&2
}

# run_decks CASE DECK...: run_deck of each deck (run name: the deck's file
# name without .txt), JOBS at a time; fails when one of them failed
run_decks() {
  local c=$1 d pids=() failed=0; shift
  for d in "$@"; do
    run_deck "$c" "$(basename "$d" .txt)" "$d" & pids+=($!)
    if [ ${#pids[@]} -ge "$JOBS" ]; then wait "${pids[0]}" || failed=1; pids=("${pids[@]:1}"); fi
  done
  for d in "${pids[@]}"; do wait "$d" || failed=1; done
  [ $failed -eq 0 ] || { status=2; return 1; }
}

# measure CASE ARGS...: msph-validate rows into rows.tsv
measure() {
  local c=$1; shift
  mkdir -p "$out/$c"
  "$V" "$@" >> "$rows" 2> "$out/$c/measure.log"; local rc=$?
  cat "$out/$c/measure.log" >&2
  if [ $rc -eq 2 ]; then echo "validate: $c: cannot be measured" >&2; status=2; return 1; fi
  return 0
}

# plot CASE: gnuplot tests/validate/CASE.gp in $out/CASE -> $out/CASE.png
plot() {
  if ! (cd "$out/$1" && gnuplot -e "out='$out/$1.png'" "$REPO/tests/validate/$1.gp") 2> "$out/$1/plot.log" ||
     [ ! -s "$out/$1.png" ]; then
    echo "validate: $1: plot failed: $(head -2 "$out/$1/plot.log")" >&2; status=2
  fi
}

for c in $CASES; do
  if [ ! -f "$REPO/tests/validate/cases/$c.sh" ]; then
    echo "validate: no case '$c' (known: $(echo $ALL_CASES))" >&2; status=2; continue
  fi
  t0=$(date +%s)
  . "$REPO/tests/validate/cases/$c.sh"
  echo "validate: $c done in $(( $(date +%s) - t0 )) s" >&2
done

{ printf 'case\tmetric\tvalue\treference\ttolerance\tstatus\n'; cat "$rows"; } > "$out/summary.tsv"
{ printf 'case\trun\tparticles\tfluid\twall_s\n'; cat "$runs"; } > "$out/runs.tsv"
rm -f "$rows" "$runs"
column -t -s $'\t' "$out/runs.tsv"
echo
column -t -s $'\t' "$out/summary.tsv"
nf=$(awk -F'\t' 'NR > 1 && $6 != "PASS"' "$out/summary.tsv" | wc -l)
nr=$(( $(wc -l < "$out/summary.tsv") - 1 ))
echo "validate: $((nr - nf)) of $nr rows PASS; tables $out/summary.tsv, $out/runs.tsv; plots $out/*.png"
[ "$nf" -gt 0 ] && [ $status -eq 0 ] && status=1
exit $status
