#!/usr/bin/env bash
# sanitize.sh -- (make test-sanitize) builds msph and the C unit tests with
# AddressSanitizer and UndefinedBehaviorSanitizer into build/asan/ and runs
# them: msph on every short deck (outputs compared with legacy_f's, which
# also shows the instrumented build computes the same bits), on two
# reference folders and on the bad-input cases; the unit tests.  Any
# sanitizer report fails.
set -u
. "$(dirname "$0")/common.sh"
cd "$REPO"
A=$REPO/build/asan
rm -rf "$A"; mkdir -p "$A/xz4" "$A/xz8"
SAN="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# HDF5: the checkpoint of msph solve (src_c/msph_checkpoint.c)
CC="gcc -std=c11 -O1 -g -ffp-contract=off -Wall -Wextra $SAN -Icompat/io -Isrc_c/state -Isrc_c -Isrc_c/gen $(pkg-config --cflags hdf5)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
FAILED=0
kind_files=$(ls src_c/*.c | grep -v -E '/msph\.c$')
for k in 4 8; do
  for f in $kind_files src_c/state/sph_state.c; do
    $CC -fopenmp -DMSPH_XZ_KIND=$k -c "$f" -o "$A/xz$k/$(basename "$f" .c).o" || { echo "FAIL asan build $f"; exit 1; }
  done
done
# merged and renamed as the Makefile does (xz_merge): the kind-8 objects
# with the suffix _xz8, and, for msph --fast, the same instrumented objects
# of each kind once more with _fast4 and _fast8 (the fast mode's code paths
# under the sanitizers, in the exact build's arithmetic)
merge() {
  ld -r -o "$A/$2.tmp" "$A/$1"/*.o
  nm -g --defined-only "$A/$2.tmp" | awk -v x=$2 'NF==3 {s=$3; if (s ~ /_$/) print s, substr(s,1,length(s)-1) "_" x "_"; else print s, s "_" x}' > "$A/$2.syms"
  objcopy --redefine-syms="$A/$2.syms" "$A/$2.tmp" "$A/$2.o"
}
merge xz8 xz8; merge xz4 fast4; merge xz8 fast8
$CC -fopenmp -o "$A/msph" src_c/msph.c src_c/gen/*.c compat/io/*.c "$A"/xz4/*.o "$A/xz8.o" "$A/fast4.o" "$A/fast8.o" $(pkg-config --libs hdf5) -lm ||
  { echo "FAIL asan link"; exit 1; }
pass "sanitizer build of msph"
ln -sf "$REPO/build/bin/SPHYSICSgen_2D" "$REPO/build/bin/SPHYSICS_2D" "$A/"

w=$(tmpdir); trap 'rm -rf "$w"' EXIT
for d in inputs/short/*.txt; do
  n=$(basename "$d" .txt)
  "$REPO/tests/tools/run_case.sh" "$d" "$w/ref/$n" > /dev/null 2>&1
  if ! GEN="$A/msph gen" GEN_TAKES_PATH=1 SOLVE="$A/msph solve --quiet" \
       "$REPO/tests/tools/run_case.sh" "$d" "$w/asan/$n" > "$w/$n.log" 2>&1; then
    fail "asan msph $n: $(grep -m1 -E 'ERROR|runtime error|run_case' "$w/$n.log" "$w/asan/$n"/*.log 2>/dev/null)"; continue
  fi
  bad=$(cmp_files "$w/ref/$n" "$w/asan/$n" $(cd "$w/ref/$n" && ls | grep -v '\.log$'))
  [ -z "$bad" ] && pass "asan msph $n (clean, outputs identical to legacy_f)" || fail "asan msph $n differs:$bad"
done
if [ -d "$REF" ]; then
  for v in V5_monaghan_wendland_shepard V6_periodic_symplectic_double; do
    GEN="$A/msph gen" GEN_TAKES_PATH=1 SOLVE="$A/msph solve --quiet" LABEL_PREFIX="asan msph " \
      "$REPO/tests/tools/check_ref_folder.sh" "$REF/$v"
  done
fi
MSPH_BIN=$A "$REPO/tests/test_msph_badinput.sh" 2>&1 | grep -E '^(PASS|FAIL)' | sed 's/^\(PASS\|FAIL\) /\1 asan /'
# the runaway grids (issue 17): refused without an overflow
MSPH_BIN=$A "$REPO/tests/test_grid_limits.sh" 2>&1 | grep -E '^(PASS|FAIL)' | sed 's/^\(PASS\|FAIL\) /\1 asan /'
# the C unit tests, instrumented
for k in 4 8; do
  $CC -DMSPH_XZ_KIND=$k tests/unit/test_kernels_eos.c src_c/kernel_{gaussian,quadratic,cubic,wendland5}_2d.c \
    src_c/eos_tait_2d.c -lm -o "$w/kernels$k" && "$w/kernels$k" | grep -c '^PASS' | xargs -I{} echo "PASS asan xz$k kernels/EoS unit tests ({} checks)"
done
exit $FAILED
