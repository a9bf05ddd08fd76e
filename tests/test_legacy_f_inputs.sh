#!/usr/bin/env bash
# legacy_f against the stored legacy outputs compare/reference/<deck>/
# (made by `make reference`): a fresh run of every deck in inputs/short/
# must reproduce every stored file byte for byte.
set -u
. "$(dirname "$0")/tools/common.sh"
for deck in "$REPO"/inputs/short/*.txt; do
  n=$(basename "$deck" .txt); r=$REPO/compare/reference/$n
  if [ ! -d "$r" ]; then fail "$n: no stored reference (run make reference)"; continue; fi
  w=$(tmpdir)
  if ! "$REPO/tests/tools/run_case.sh" "$deck" "$w/run" > "$w/log" 2>&1; then
    fail "$n: run failed: $(tail -1 "$w/log")"; rm -rf "$w"; continue
  fi
  files=$(cd "$r" && ls)
  bad=$(cmp_files "$r" "$w/run" $files)
  if [ -n "$bad" ]; then fail "$n: differs from the stored reference:$bad"
  else pass "$n ($(echo $files | wc -w) files identical)"; fi
  rm -rf "$w"
done
