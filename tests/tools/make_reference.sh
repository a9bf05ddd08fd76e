#!/usr/bin/env bash
# make_reference.sh -- (make reference) regenerates the stored legacy
# outputs compare/reference/<deck>.h5 by running legacy_f on every deck in
# inputs/short/ and packing each run folder (all files but the *.log) with
# msph-compare --pack (docs/compare.md).  These are answer files:
# regenerate them only on purpose and give the reason in the commit message.
set -eu
. "$(dirname "$0")/common.sh"
out=$REPO/compare/reference
work=$REPO/build/reference-work
C=$BIN/msph-compare
mkdir -p "$out"
for deck in "$REPO"/inputs/short/*.txt; do
  n=$(basename "$deck" .txt)
  "$REPO/tests/tools/run_case.sh" "$deck" "$work/$n"
  "$C" --pack "$work/$n" "$out/$n.h5" --skip '*.log' > "$work/$n.pack.log"
  # the archive must give back the run it was made from
  if ! "$C" "$out/$n.h5" "$work/$n" > "$work/$n.check.log" 2>&1; then
    echo "make_reference: $n: the archive does not agree with the run:" >&2
    tail -3 "$work/$n.check.log" >&2
    exit 1
  fi
  rm -rf "${out:?}/$n"   # the plain-text reference folder it replaces
  echo "reference: $n.h5 ($(sed -n 's/.*: \([0-9]*\) files.*-> .*: \([0-9]*\) bytes.*/\1 files, \2 bytes/p' "$work/$n.pack.log"))"
done
