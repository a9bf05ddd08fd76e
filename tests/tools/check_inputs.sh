#!/usr/bin/env bash
# check_inputs.sh -- a program against the stored legacy outputs
# compare/reference/<deck>.h5 (HDF5 archives made by `make reference`): a
# fresh run of every deck in inputs/short/ must reproduce every stored file
# byte for byte (msph-compare, exact mode: a file that differs or is
# missing fails).  The program is $GEN / $SOLVE as for run_case.sh
# (default legacy_f's); $LABEL_PREFIX starts every PASS/FAIL line.
set -u
. "$(dirname "$0")/common.sh"
C=$BIN/msph-compare
if [ ! -x "$C" ]; then fail "legacy_f_inputs: $C not built (make)"; exit 0; fi
for deck in "$REPO"/inputs/short/*.txt; do
  n=$(basename "$deck" .txt); r=$REPO/compare/reference/$n.h5
  label=${LABEL_PREFIX:-}$n
  if [ ! -f "$r" ]; then fail "$label: no stored reference $r (run make reference)"; continue; fi
  w=$(tmpdir)
  if ! "$REPO/tests/tools/run_case.sh" "$deck" "$w/run" > "$w/log" 2>&1; then
    fail "$label: run failed: $(tail -1 "$w/log")"; rm -rf "$w"; continue
  fi
  if "$C" "$r" "$w/run" > "$w/cmp" 2>&1; then
    pass "$label ($(tail -1 "$w/cmp" | sed -n 's/^AGREE (exact): \([0-9]*\) files* compared$/\1/p') files identical)"
  else
    bad=$(grep -E '^(DIFFER|MISSING|ERROR) ' "$w/cmp" | awk '$2 !~ /^[(]/ {printf " %s", $2}' | tr -d ':')
    fail "$label: differs from the stored reference:${bad:- $(tail -1 "$w/cmp")}"
  fi
  rm -rf "$w"
done
