#!/usr/bin/env bash
# Unit tests of the C port's pure cores and of the C/Fortran layer
# (issue 4), each against an independent reference:
#  - kernels and EoS against closed forms (tests/unit/test_kernels_eos.c);
#  - the gfortran output layouts (compat/fortran_format) and formatted
#    input (compat/fortran_read) against gfortran itself on ~40000 and
#    ~8000 values;
#  - the neighbour search (cell_pairs_2d and its helpers) against an
#    all-pairs search, on disordered particles of four short decks;
#  - compat/common_2d.h against the COMMON blocks of legacy_f/common.2D.
# Everything for both XZ kinds where the code depends on it.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
CC="gcc -std=c11 -O2 -g -ffp-contract=off -Wall -Wextra -Werror -Icompat -Isrc_c"
COMPAT="compat/list_directed.c compat/fortran_read.c compat/fortran_format.c compat/msph_error.c compat/atomic_file.c"

for k in 4 8; do
  if $CC -DMSPH_XZ_KIND=$k tests/unit/test_kernels_eos.c src_c/kernel_{gaussian,quadratic,cubic,wendland5}_2d.c \
       src_c/eos_tait_2d.c -lm -o "$w/kernels$k" 2> "$w/cc.log"; then
    "$w/kernels$k" | sed "s/^\(PASS\|FAIL\) /\1 xz$k /"
  else fail "xz$k kernels/EoS test: does not compile: $(head -3 "$w/cc.log")"; fi
done

# gfortran layouts: the same values through gfortran and through compat/
gfortran -O0 tests/unit/fortran_format_ref.f90 -o "$w/ffref" && "$w/ffref" > "$w/ffref.txt"
$CC tests/unit/fortran_format_test.c compat/fortran_format.c -lm -o "$w/fftest" &&
  "$w/fftest" < "$w/ffref.txt" > "$w/fftest.txt"
n=$(wc -l < "$w/ffref.txt"); d=$(diff "$w/ffref.txt" "$w/fftest.txt" | grep -c '^<')
[ "$n" -gt 30000 ] && [ "$d" = 0 ] && pass "fortran_format: E16.8, ES13.7, list-directed REAL(4)/REAL(8) identical to gfortran ($n values)" ||
  fail "fortran_format: $d of $n lines differ from gfortran (e.g. $(diff "$w/ffref.txt" "$w/fftest.txt" | sed -n 2p))"
gfortran -O0 tests/unit/fortran_read_ref.f90 -o "$w/frref" && "$w/frref" > "$w/frref.txt"
$CC tests/unit/fortran_read_test.c compat/fortran_read.c -o "$w/frtest" &&
  "$w/frtest" < "$w/frref.txt" > "$w/frtest.txt"
n=$(wc -l < "$w/frref.txt"); d=$(diff "$w/frref.txt" "$w/frtest.txt" | grep -c '^<')
[ "$n" -gt 7000 ] && [ "$d" = 0 ] && pass "fortran_read: (E16.8) input identical to gfortran ($n fields)" ||
  fail "fortran_read: $d of $n fields read differently from gfortran (e.g. $(diff "$w/frref.txt" "$w/frtest.txt" | sed -n 2p))"

# neighbour search against all pairs
SRCS=$(ls src_c/*.c | grep -v -E '/(msph|msph_solve|celij_2d|self_2d)\.c$')
for k in 4 8; do
  $CC -DMSPH_XZ_KIND=$k tests/unit/test_allpairs.c $SRCS compat/sph_state.c $COMPAT -lm -o "$w/allpairs$k" 2> "$w/cc.log" ||
    { fail "xz$k all-pairs test: does not compile: $(head -3 "$w/cc.log")"; continue; }
  for d in s04 s05 s06 s09; do
    "$REPO/tests/tools/run_case.sh" inputs/short/${d}_*.txt "$w/ap" > /dev/null 2>&1 || { fail "run of $d"; continue; }
    (cd "$w/ap" && "$w/allpairs$k") | sed "s/^\(PASS\|FAIL\) /\1 xz$k $d /"
  done
done

# the Micro-SPH passes against all pairs
SRCS=$(ls src_c/*.c | grep -v -E '/(msph|msph_solve)\.c$')
for k in 4 8; do
  $CC -DMSPH_XZ_KIND=$k tests/unit/test_msph_allpairs.c $SRCS compat/sph_state.c $COMPAT -lm -o "$w/msphpairs$k" 2> "$w/cc.log" ||
    { fail "xz$k Micro-SPH all-pairs test: does not compile: $(head -3 "$w/cc.log")"; continue; }
  for d in s10 s11; do
    "$REPO/tests/tools/run_case.sh" inputs/short/${d}_*.txt "$w/mp" > /dev/null 2>&1 || { fail "run of $d"; continue; }
    (cd "$w/mp" && "$w/msphpairs$k") | sed "s/^\(PASS\|FAIL\) /\1 xz$k $d /"
  done
done

# COMMON layout
for k in 4 8; do
  mkdir -p "$w/lay$k"
  printf '      integer kind_p\n      parameter (kind_p = %s)\n' $k > "$w/lay$k/precision_kind.2D"
  if gfortran -O0 -I"$w/lay$k" -Ilegacy_f -c tests/unit/common_layout.f -o "$w/lay$k/f.o" &&
     $CC -DMSPH_XZ_KIND=$k -c tests/unit/common_layout.c -o "$w/lay$k/c.o" &&
     $CC -DMSPH_XZ_KIND=$k -c compat/common_state.c -o "$w/lay$k/s.o" &&
     gfortran -o "$w/lay$k/t" "$w/lay$k"/*.o compat/msph_error.c 2> "$w/cc.log"; then
    "$w/lay$k/t" | sed "s/^\(PASS\|FAIL\) /\1 xz$k /"
  else fail "xz$k COMMON layout test: does not build: $(head -3 "$w/cc.log")"; fi
done
exit 0
