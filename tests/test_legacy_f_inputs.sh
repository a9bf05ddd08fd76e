#!/usr/bin/env bash
# legacy_f against the stored legacy outputs compare/reference/<deck>.h5
# (HDF5 archives made by `make reference`): a fresh run of every deck in
# inputs/short/ must reproduce every stored file byte for byte
# (msph-compare, exact mode: a file that differs or is missing fails).
set -u
. "$(dirname "$0")/tools/common.sh"
C=$BIN/msph-compare
if [ ! -x "$C" ]; then fail "legacy_f_inputs: $C not built (make)"; exit 0; fi
for deck in "$REPO"/inputs/short/*.txt; do
  n=$(basename "$deck" .txt); r=$REPO/compare/reference/$n.h5
  if [ ! -f "$r" ]; then fail "$n: no stored reference $r (run make reference)"; continue; fi
  w=$(tmpdir)
  if ! "$REPO/tests/tools/run_case.sh" "$deck" "$w/run" > "$w/log" 2>&1; then
    fail "$n: run failed: $(tail -1 "$w/log")"; rm -rf "$w"; continue
  fi
  if "$C" "$r" "$w/run" > "$w/cmp" 2>&1; then
    pass "$n ($(tail -1 "$w/cmp" | sed -n 's/^AGREE (exact): \([0-9]*\) files* compared$/\1/p') files identical)"
  else
    bad=$(grep -E '^(DIFFER|MISSING|ERROR) ' "$w/cmp" | awk '$2 !~ /^[(]/ {printf " %s", $2}' | tr -d ':')
    fail "$n: differs from the stored reference:${bad:- $(tail -1 "$w/cmp")}"
  fi
  rm -rf "$w"
done
