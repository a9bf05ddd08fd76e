#!/usr/bin/env bash
# The fast E16.8 writer and fixed-field reader of compat/io (issue 15)
# against their references (the C library's %e and strtof/strtod) on
# millions of values (tests/unit/fast_io_test.c), and on every distinct
# 16-column field of the stored gfortran particle files (PART_*, IPART,
# EPART of $REF and its generator references), each of which must also be
# written back byte for byte.  The program is built by make unit-tests.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
P=$REPO/build/tests/fast_io_test
[ -x "$P" ] || { fail "fast_io_test: not built (run make unit-tests)"; exit 1; }
shopt -s nullglob
files=("$REF"/*/PART_* "$REF"/*/IPART "$REF"/*/EPART "$REF"/generator/*/IPART)
if [ ${#files[@]} -gt 0 ]; then
  cat "${files[@]}" | fold -w16 | LC_ALL=C sort -u > "$w/fields"
  n=$(wc -l < "$w/fields")
  [ "$n" -gt 100000 ] && pass "stored files: $n distinct fields from ${#files[@]} files" ||
    fail "stored files: only $n distinct fields"
  "$P" "$w/fields"
else
  skip "no stored reference files under $REF"
  "$P"
fi
[ $? -eq 0 ] || FAILED=1
exit $FAILED
