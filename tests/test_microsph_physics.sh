#!/usr/bin/env bash
# Micro-SPH physics against independent references (issue 5; the long
# cases are in make validate, docs/validation.md):
#   - the adhesion kernels against their closed forms, the check values and
#     the area integrals of spec microsph.md 3 (msph-validate kernels);
#   - the static disc of inputs/microsph/static_disc.txt (R = 20 dx): the
#     static checks of spec microsph.md 2 (msph-validate disc: weighted
#     mean curvature within 5 % of 1/R, normals, force integral, net force);
#   - the same disc with the disc made the outer phase (coloured_phase 2):
#     the normals and the curvature change sign, the force does not;
#   - a uniform acceleration: a box of fluid at rest with gravity (0.3, 0)
#     and body force (0.45, 0.1), no surface tension: away from the walls
#     every particle has u = 0.75 T, w = 0.1 T after the time T the
#     integration covered (INDAT's dt for step 1, then the dt step 1
#     left), in legacy_f and in msph.
# One PASS/FAIL line per row or check.
set -u
. "$(dirname "$0")/tools/common.sh"
V=$BIN/msph-validate
for p in "$V" "$BIN/msph" "$BIN/SPHYSICS_2D"; do
  [ -x "$p" ] || { fail "microsph_physics: $p missing (run make)"; exit 1; }
done
w=$(tmpdir); trap 'rm -rf "$w"' EXIT

mkdir -p "$w/k"
vrows "$w" kernels kernels "$w/k"

disc=$REPO/inputs/microsph/static_disc.txt
if "$BIN/msph" run "$disc" -o "$w/disc" > "$w/disc.log" 2>&1; then
  vrows "$w" static_disc disc "$w/disc" "$w/disc"
else
  fail "static disc: msph run failed: $(tail -1 "$w/disc.log")"
fi

# the disc as the uncoloured phase: colour 1 outside, normals outwards,
# curvature -1/R; msph-validate takes the sign from MICROSPH
sed 's/^coloured_phase 1/coloured_phase 2/' "$disc" > "$w/outer.txt"
if "$BIN/msph" run "$w/outer.txt" -o "$w/outer" > "$w/outer.log" 2>&1; then
  vrows "$w" static_disc_outer disc "$w/outer" "$w/outer"
  # the curvature of the disc's interface particles really is negative
  kneg=$(awk '$1 != "#" && $3 == 1 {n++; if ($6 < 0) k++} END {printf "%d %d", k, n}' "$w/outer/static_disc.dat")
  set -- $kneg
  if [ "$2" -gt 0 ] && [ $(( $1 * 10 )) -ge $(( $2 * 9 )) ]; then
    pass "outer disc: $1 of $2 interface particles have k < 0"
  else fail "outer disc: only $1 of $2 interface particles have k < 0"; fi
else
  fail "outer disc: msph run failed: $(tail -1 "$w/outer.log")"
fi

# uniform acceleration, both solvers
{ printf 'MICRO-SPH\nphases 1\nsigma 0\nviscosity 0.1\nc0 20.\ngravity 0.3 0\nbody_force 0.45 0.1\nEND MICRO-SPH\n'
  sed -n '/^END MICRO-SPH/,$p' "$disc" | tail -n +2; } > "$w/accel.txt"
accel() {
  local name=$1 d=$w/acc_$1
  mkdir -p "$d"
  if ! (cd "$d" && "$BIN/SPHYSICSgen_2D" < "$w/accel.txt" > gen.log 2>&1 && $2 > solve.log 2>&1); then
    fail "uniform acceleration ($name): run failed: $(tail -1 "$d/solve.log" 2>/dev/null)"; return
  fi
  # the snapshot is taken after step 2 (with RESTART: itime time ngrab
  # dt).  Step 1 integrates with INDAT's dt, step 2 with the dt step 1
  # left; the recorded time is the sum of the dts each step leaves
  # (spec algorithm.md 9.1, 17.12): T = dt_INDAT + time - dt
  local T; T=$(awk 'FNR == NR {if (FNR == 30) dt0 = $1; next}
                    {if ($1 != 2) bad = 1; t = dt0 + $2 - $4} END {if (bad) t = -1; printf "%.9g", t}' "$d/INDAT" "$d/RESTART")
  local h nb; h=$(sed -n 25p "$d/INDAT"); nb=$(sed -n 27p "$d/INDAT")
  local res; res=$(awk -v T="$T" -v h="$h" -v nb="$nb" 'NR > nb {
      x = substr($0, 1, 16) + 0; z = substr($0, 17, 16) + 0
      u = substr($0, 33, 16) + 0; wv = substr($0, 49, 16) + 0
      if (x < 3*h || x > 1 - 3*h || z < 3*h || z > 1 - 3*h) next
      n++; eu = (u - 0.75*T)/(0.75*T); ew = (wv - 0.1*T)/(0.1*T)
      if (eu < 0) eu = -eu; if (ew < 0) ew = -ew
      if (eu > mu) mu = eu; if (ew > mw) mw = ew }
      END {printf "%d %.3g %.3g", n, mu, mw}' "$d/PART_0001")
  set -- $res
  # single precision over two steps (u = 2 u_half - u_o, T from 8-digit
  # texts): relative 1e-5; a missing or misdirected force is off by > 0.1
  if [ "$1" -gt 1000 ] && awk -v a="$2" -v b="$3" 'BEGIN {exit !(a < 1e-5 && b < 1e-5)}'; then
    pass "uniform acceleration ($name): $1 interior particles, u = 0.75 T and w = 0.1 T within $2, $3 (T = $T s)"
  else
    fail "uniform acceleration ($name): $1 interior particles, largest relative errors u $2, w $3 (T = $T s)"
  fi
}
accel legacy_f "$BIN/SPHYSICS_2D"
accel msph "$BIN/msph solve --quiet"
exit ${FAILED:-0}
