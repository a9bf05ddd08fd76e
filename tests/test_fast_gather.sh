#!/usr/bin/env bash
# The fast mode's gather-form force pass (src_c/forces_gather_2d.c,
# docs/performance.md "Fast mode: gather-form force pass (issue 15)"):
# `msph solve --fast` on the V1 (Wendland, artificial viscosity), V3
# (cubic with tensile correction, laminar viscosity) and V6 (x-periodic,
# double XZ) references must agree
# with the real SPHysics within 3x its rounding envelope; the bytes must
# not depend on the thread count nor change from run to run; the gather
# pass must have been taken (MSPH_FAST_GATHER=0, the generic visits, gives
# other bytes), and a run it does not support (V5, Monaghan boundaries)
# must keep the generic visits (the same bytes with and without it).
# The runs stop at t = 0.035 s (INDAT line 31: frames 1-3 of the references,
# the rest is the long check of tests/test_msph_sphysics_ref.sh's kind).
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "fast gather: $REF not found"; exit 0; fi
MSPH=$BIN/msph
CMP=$BIN/msph-compare
T=$(tmpdir)
trap 'rm -rf "$T"' EXIT
OUTS="PART_* EPART DT ENERGY RESTART"
FRAMES='PART_000[123]'
export OMP_WAIT_POLICY=passive
# gen DECK DIR: the generator's folder, the run cut at t = 0.035 s
gen() {
  mkdir -p "$2" && (cd "$2" && "$MSPH" gen "$1" > gen.log 2>&1 && sed -i '31s/.*/  0.0350000000/' INDAT)
}

# solve GEN DIR CMD...: DIR a fresh copy of the generated folder GEN,
# solved there by CMD --quiet
solve() {
  local g=$1 d=$2; shift 2
  rm -rf "$d"; cp -r "$g" "$d"
  (cd "$d" && "$@" --quiet > solve.log 2>&1)
}
same() { (cd "$1" && ls $OUTS) | while read -r f; do cmp -s "$1/$f" "$2/$f" || echo "$f"; done; }

for c in V1_dambreak_wendland_mls V3_dambreak_cubic_shepard_laminar V6_periodic_symplectic_double; do
  r=$REF/$c; w=$T/$c
  # the envelope's header names the period of an x-periodic reference
  per=$(head -3 "$r/envelope.txt" | grep -o 'x taken modulo [0-9.]*' | awk '{print "--periodic-x", $4}')
  gen "$r/deck.txt" "$w.gen" || { fail "$c: msph gen failed"; continue; }
  solve "$w.gen" "$w" "$MSPH" solve --fast --threads 2 || { fail "$c: msph solve --fast --threads 2 failed"; continue; }
  res=$("$CMP" --envelope "$r/envelope.txt" --factor 3 $per --only "$FRAMES" "$r" "$w" 2>&1 | tail -1)
  grep -q '^AGREE' <<< "$res" && pass "$c: --fast --threads 2 within 3x the envelope ($res)" ||
    fail "$c: --fast --threads 2 outside 3x the envelope: $res"
  solve "$w.gen" "$w.t1" "$MSPH" solve --fast --threads 1 || { fail "$c: --threads 1 failed"; continue; }
  bad=$(same "$w" "$w.t1")
  [ -z "$bad" ] && pass "$c: --fast, 1 and 2 threads: the same bytes" || fail "$c: --fast, 1 and 2 threads differ in: $(echo $bad)"
  solve "$w.gen" "$w.again" "$MSPH" solve --fast --threads 2 || { fail "$c: second run failed"; continue; }
  bad=$(same "$w" "$w.again")
  [ -z "$bad" ] && pass "$c: --fast, run twice: the same bytes" || fail "$c: --fast, two runs differ in: $(echo $bad)"
  solve "$w.gen" "$w.generic" env MSPH_FAST_GATHER=0 "$MSPH" solve --fast --threads 2 || { fail "$c: MSPH_FAST_GATHER=0 failed"; continue; }
  bad=$(same "$w" "$w.generic")
  [ -n "$bad" ] && pass "$c: the gather pass was taken (the generic visits give other bytes)" ||
    fail "$c: MSPH_FAST_GATHER=0 gives the same bytes: the gather pass was not taken"
done

# an unsupported run (Monaghan boundaries) keeps the generic visits
c=V5_monaghan_wendland_shepard; r=$REF/$c; w=$T/$c
if gen "$r/deck.txt" "$w.gen" &&
   solve "$w.gen" "$w" "$MSPH" solve --fast --threads 2 && solve "$w.gen" "$w.generic" env MSPH_FAST_GATHER=0 "$MSPH" solve --fast --threads 2; then
  bad=$(same "$w" "$w.generic")
  [ -z "$bad" ] && pass "$c: not supported by the gather pass: the generic visits (the same bytes)" ||
    fail "$c: Monaghan boundaries changed by the gather switch in: $(echo $bad)"
else
  fail "$c: msph gen or solve --fast failed"
fi
exit $FAILED
