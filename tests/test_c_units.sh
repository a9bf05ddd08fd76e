#!/usr/bin/env bash
# Unit tests of the C port's pure cores and of the C/Fortran layer
# (issue 4), each against an independent reference:
#  - kernels and EoS against closed forms (tests/unit/test_kernels_eos.c);
#  - the gfortran output layouts (compat/io/fortran_format) and formatted
#    input (compat/io/fortran_read) against gfortran itself on ~40000 and
#    ~8000 values;
#  - the neighbour search (cell_pairs_2d and its helpers) against an
#    all-pairs search, on disordered particles of four short decks;
#  - the pair functions against themselves: (i, j) and (j, i) give the
#    same bits, fluid pairs equal and opposite accelerations, and no pair
#    writes the shared scalars (tests/unit/test_pair_symmetry.c);
#  - compat/bind/common_2d.h against the COMMON blocks of
#    legacy_f/common.2D.
# Everything for both XZ kinds where the code depends on it.  The programs
# are built by make (tests/unit/unit.mk: make unit-tests, which make test
# and make check run first), with the Makefile's flags.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
U=$REPO/build/tests
built() { # PROGRAM...: FAIL unless make built them
  local p ok=0
  for p in "$@"; do [ -x "$U/$p" ] || { fail "$p: not built (run make unit-tests)"; ok=1; }; done
  return $ok
}

for k in 4 8; do
  built xz$k/test_kernels_eos && "$U/xz$k/test_kernels_eos" | sed "s/^\(PASS\|FAIL\) /\1 xz$k /"
done

# gfortran layouts: the same values through gfortran and through compat/io
# vs_gfortran NAME MIN WHAT: ref/NAME_ref's lines fed to NAME_test must come
# back unchanged, and there must be more than MIN of them
vs_gfortran() {
  local name=$1 min=$2 what=$3
  built ref/${name}_ref ${name}_test || return
  "$U/ref/${name}_ref" > "$w/$name.ref"
  "$U/${name}_test" < "$w/$name.ref" > "$w/$name.out"
  local n d; n=$(wc -l < "$w/$name.ref"); d=$(diff "$w/$name.ref" "$w/$name.out" | grep -c '^<')
  [ "$n" -gt "$min" ] && [ "$d" = 0 ] && pass "$name: $what identical to gfortran ($n lines)" ||
    fail "$name: $d of $n lines differ from gfortran (e.g. $(diff "$w/$name.ref" "$w/$name.out" | sed -n 2p))"
}
vs_gfortran fortran_format 30000 "E16.8, ES13.7, list-directed REAL(4)/REAL(8)"
vs_gfortran fortran_read 7000 "(E16.8) input"

# neighbour search against all pairs
for k in 4 8; do
  built xz$k/test_allpairs || continue
  for d in s04 s05 s06 s09; do
    "$REPO/tests/tools/run_case.sh" inputs/short/${d}_*.txt "$w/ap" > /dev/null 2>&1 || { fail "run of $d"; continue; }
    (cd "$w/ap" && "$U/xz$k/test_allpairs") | sed "s/^\(PASS\|FAIL\) /\1 xz$k $d /"
  done
done

# the Micro-SPH passes against all pairs
for k in 4 8; do
  built xz$k/test_msph_allpairs || continue
  for d in s10 s11; do
    "$REPO/tests/tools/run_case.sh" inputs/short/${d}_*.txt "$w/mp" > /dev/null 2>&1 || { fail "run of $d"; continue; }
    (cd "$w/mp" && "$U/xz$k/test_msph_allpairs") | sed "s/^\(PASS\|FAIL\) /\1 xz$k $d /"
  done
done

# the pair functions: (i, j) and (j, i) alike, equal and opposite, nothing
# in the shared state (tests/unit/test_pair_symmetry.c)
for k in 4 8; do
  built xz$k/test_pair_symmetry || continue
  for d in s01 s02 s03 s04 s08 s10 s11; do
    "$REPO/tests/tools/run_case.sh" inputs/short/${d}_*.txt "$w/ps" > /dev/null 2>&1 || { fail "run of $d"; continue; }
    (cd "$w/ps" && "$U/xz$k/test_pair_symmetry") | sed "s/^\(PASS\|FAIL\) /\1 xz$k $d /"
  done
done

# COMMON layout
for k in 4 8; do
  built xz$k/common_layout && "$U/xz$k/common_layout" | sed "s/^\(PASS\|FAIL\) /\1 xz$k /"
done
exit $FAILED
