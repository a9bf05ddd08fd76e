#!/usr/bin/env bash
# The layouts added to compat/io/fortran_format for the C generator, against
# gfortran itself: G15.7 of REAL(4) (fort_g15_7: values in the generator's
# messages) on about 33000 values, and I6 / I12 (fort_iw: NORMALS.init,
# precision_kind.2D) on about 2000 integers, overflow to asterisks
# included.
set -u
. "$(dirname "$0")/tools/common.sh"
B=$REPO/build/c-format-test
mkdir -p "$B"
U=$REPO/build/tests   # the programs, built by make (tests/unit/unit.mk)
[ -x "$U/ref/fortran_format_more_ref" ] && [ -x "$U/fortran_format_more_test" ] ||
  { fail "c_fortran_format_more: not built (run make unit-tests)"; exit 1; }
"$U/ref/fortran_format_more_ref" > "$B/ref.txt"
"$U/fortran_format_more_test" < "$B/ref.txt" > "$B/c.txt"
for k in f i; do
  n=$(grep -c "^$k " "$B/ref.txt")
  d=$(diff <(grep "^$k " "$B/ref.txt") <(grep "^$k " "$B/c.txt") | grep -c '^<')
  what=$([ $k = f ] && echo "G15.7" || echo "I6, I12")
  if [ "$n" -gt 0 ] && [ "$d" -eq 0 ]; then
    pass "c_fortran_format_more $what: $n values identical to gfortran"
  else
    diff <(grep "^$k " "$B/ref.txt") <(grep "^$k " "$B/c.txt") | head -10 | sed 's/^/  /'
    fail "c_fortran_format_more $what: $d of $n differ"
  fi
done
exit $FAILED
