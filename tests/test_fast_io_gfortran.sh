#!/usr/bin/env bash
# The fast E16.8 writer and fixed-field reader of compat/io (issue 15)
# against gfortran itself, the independent check: fast_io_gf gen writes
# about 1.2 million REAL(4)/REAL(8) values and 550 000 16-column fields
# (random over every exponent, ties and near ties of the 8th digit, powers
# of ten, next-decade values, float rounding midpoints, and a sample of the
# distinct fields of the stored gfortran particle files); gfortran
# (tests/unit/fast_io_gf_ref.f90: WRITE (E16.8), READ (E16.8) into REAL(4)
# and REAL(8)) and the C layer (fast_io_gf run) answer every line, and the
# answers must be byte-identical.  Built by make unit-tests.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
U=$REPO/build/tests
for p in fast_io_gf ref/fast_io_gf_ref; do
  [ -x "$U/$p" ] || { fail "$p: not built (run make unit-tests)"; exit 1; }
done
shopt -s nullglob
files=("$REF"/*/PART_* "$REF"/*/IPART "$REF"/generator/*/IPART)
: > "$w/fields"
if [ ${#files[@]} -gt 0 ]; then
  # every 10th distinct field
  cat "${files[@]}" | fold -w16 | LC_ALL=C sort -u | awk 'NR % 10 == 1' > "$w/fields"
else
  skip "no stored reference files under $REF: generated values only"
fi
"$U/fast_io_gf" gen "$w/fields" > "$w/in"
nw=$(grep -c '^[fd]' "$w/in"); nr=$(grep -c '^r' "$w/in")
"$U/ref/fast_io_gf_ref" < "$w/in" > "$w/gfortran"
"$U/fast_io_gf" run < "$w/in" > "$w/c"
n=$(wc -l < "$w/in")
for what in "E16.8 output:^[fd]" "(E16.8) input:^r"; do
  label=${what%%:*}; pat=${what#*:}
  paste -d'#' "$w/in" "$w/gfortran" "$w/c" | grep "$pat" | awk -F'#' '$2 != $3' > "$w/diff"
  m=$(grep -c "$pat" "$w/in"); d=$(wc -l < "$w/diff")
  [ "$(wc -l < "$w/gfortran")" = "$n" ] && [ "$m" -gt 100000 ] && [ "$d" = 0 ] &&
    pass "$label: compat/io identical to gfortran on $m lines" ||
    fail "$label: $d of $m lines differ from gfortran (e.g. $(head -1 "$w/diff"))"
done
exit $FAILED
