#!/usr/bin/env bash
# run_validate.sh -- make validate (issue 5, docs/validation.md): runs the
# Micro-SPH validation cases with msph, measures them with msph-validate,
# writes build/validation/summary.tsv (case metric value reference
# tolerance status) and one PNG plot per case, prints the table and exits
# non-zero when a row fails or a case cannot be run.
set -u
. "$(dirname "$0")/../tools/common.sh"
cd "$REPO"
out=$REPO/build/validation
V=$BIN/msph-validate
rm -rf "$out"; mkdir -p "$out"
rows=$out/rows.tsv; : > "$rows"
status=0

# run_deck CASE DECK: msph run of inputs/microsph/DECK into $out/CASE/run
run_deck() {
  local c=$1 deck=$REPO/inputs/microsph/$2 start
  mkdir -p "$out/$c"
  start=$(date +%s)
  if ! "$BIN/msph" run "$deck" -o "$out/$c/run" > "$out/$c/msph.log" 2>&1; then
    echo "validate: $c: msph run of $deck failed:" >&2; tail -3 "$out/$c/msph.log" >&2
    status=2; return 1
  fi
  echo "validate: $c: $(tail -1 "$out/$c/msph.log") (wall $(( $(date +%s) - start )) s)" >&2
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

measure adhesion_kernel kernels "$out/adhesion_kernel" && plot adhesion_kernel
run_deck static_disc static_disc.txt &&
  measure static_disc disc "$out/static_disc/run" "$out/static_disc" && plot static_disc
run_deck laplace laplace.txt &&
  measure laplace laplace "$out/laplace/run" "$out/laplace" && plot laplace

{ printf 'case\tmetric\tvalue\treference\ttolerance\tstatus\n'; cat "$rows"; } > "$out/summary.tsv"
rm -f "$rows"
column -t -s $'\t' "$out/summary.tsv"
nf=$(awk -F'\t' 'NR > 1 && $6 != "PASS"' "$out/summary.tsv" | wc -l)
nr=$(( $(wc -l < "$out/summary.tsv") - 1 ))
echo "validate: $((nr - nf)) of $nr rows PASS; table $out/summary.tsv, plots $out/*.png"
[ "$nf" -gt 0 ] && [ $status -eq 0 ] && status=1
exit $status
