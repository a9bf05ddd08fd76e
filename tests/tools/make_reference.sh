#!/usr/bin/env bash
# make_reference.sh -- (make reference) regenerates the stored legacy
# outputs compare/reference/<deck>/ by running legacy_f on every deck in
# inputs/short/.  These are answer files: regenerate them only on purpose
# and give the reason in the commit message.
set -eu
. "$(dirname "$0")/common.sh"
out=$REPO/compare/reference
work=$REPO/build/reference-work
mkdir -p "$out"
for deck in "$REPO"/inputs/short/*.txt; do
  n=$(basename "$deck" .txt)
  "$REPO/tests/tools/run_case.sh" "$deck" "$work/$n"
  rm -rf "$out/$n"; mkdir -p "$out/$n"
  (cd "$work/$n" && cp $(ls | grep -v '\.log$') "$out/$n/")
  echo "reference: $n ($(ls "$out/$n" | wc -l) files)"
done
