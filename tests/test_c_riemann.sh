#!/usr/bin/env bash
# msph solve with the approximate Riemann solvers (issue 14; spec
# riemann-and-corrections.md 4-8, 11; floating-bodies.md 3.4):
#  1. the pure functions against values worked out by hand from the spec:
#     the beta-minmod limiter (5.2: unclipped, clipped towards i or j, the
#     delta_j <= 0 branch, delta_j = 0) and the HLLC interface state of a
#     head-on compression (4.3-4.7: star-L sampling, rho_a, p_a), and
#     the failure status of a NaN state (4.6 item 5, 11 #3);
#  2. the conservative note: line (11 #6) in exactly the conservative
#     short decks (s15, s19; none in s16); byte identity of the four
#     Riemann references for msph is checked by
#     tests/test_msph_sphysics_ref.sh;
#  3. refusals before any output file: a Riemann solver with Dalrymple
#     boundaries (the legacy never calls it, 11 #1-2), an unknown option,
#     the conservative solver with Verlet (11 #4), the non-conservative
#     solver with floating bodies.
set -u
. "$(dirname "$0")/tools/common.sh"
cd "$REPO"
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
MSPH="$BIN/msph"

# 1. unit check of the headers (compiled here, XZ kind 8)
cat > "$w/u.c" <<'EOC'
#include <stdio.h>
#include <math.h>
#include "limiter_betaminmod_2d.h"
#include "riemann_star_2d.h"
static int bad = 0;
static void lim(float b, float di, float dj, float d, float wi, float wj)
{
    float li, lj;
    limiter_betaminmod_2d(b, di, dj, d, &li, &lj);
    if (li != wi || lj != wj) {
        printf("limiter(%g,%g,%g,%g) = (%g,%g), want (%g,%g)\n", b, di, dj,
               d, li, lj, wi, wj);
        bad = 1;
    }
}
int main(void)
{
    lim(1.0f, 1.0f, 2.0f, 10.0f, 1.0f, 1.0f);   /* unclipped: min of slopes */
    lim(1.5f, 1.0f, 2.0f, 0.5f, 0.0f, 0.25f);   /* clipped, towards j */
    lim(1.0f, 4.0f, 2.0f, 1.0f, 0.5f, 0.0f);    /* clipped, towards i */
    lim(2.0f, -1.0f, -3.0f, -0.5f, 0.0f, -0.25f); /* delta_j < 0, clipped */
    lim(2.0f, -1.0f, -3.0f, -5.0f, -2.0f, -2.0f); /* delta_j < 0, unclipped */
    lim(1.0f, 3.0f, 0.0f, -1.0f, 0.0f, 0.0f);   /* delta_j = 0: nothing */
    /* head-on compression along x: i at the left moving right at 1 m/s, j
     * moving left; rho0 1000, c0 10, B = rho0 c0^2/7.  c* = 10 + 1.5*2 =
     * 13, p* > 0 but rho* > rho_L (q = 1), S_L = -9, S* = 0 >= u0R = 0:
     * star-L state Q = 1000*(-10/-9) = 1111.11, u~ = 0,
     * p_a = B((10/9)^7 - 1) = 15582.1 */
    struct riemann_eos k = {1000.0f, 10.0f, 100000.0f / 7.0f, 7};
    float cth, sth;
    riemann_frame(-0.01, 0.0, 1.0e-4f, &cth, &sth);
    struct riemann_side l = {1.0f, 0.0f, 1000.0f}, r = {-1.0f, 0.0f, 1000.0f};
    struct riemann_state a;
    int st = riemann_star_2d(&k, cth, sth, l, r, 0.0f, 0.0f, 1, &a);
    if (st != 0 || cth != 1.0f || sth != 0.0f ||
        fabsf(a.rho - 1111.111f) > 0.01f || fabsf(a.u) > 1e-6f ||
        fabsf(a.w) > 1e-6f || fabsf(a.p - 15582.1f) > 1.0f) {
        printf("star state: st %d frame (%g,%g) rho_a %g u_a %g w_a %g "
               "p_a %g, want 1111.11 0 0 15582.1\n", st, cth, sth, a.rho,
               a.u, a.w, a.p);
        bad = 1;
    }
    /* a NaN state takes no HLLC branch: status 1 (4.6 item 5) */
    struct riemann_side n = {NAN, 0.0f, 1000.0f};
    if (riemann_star_2d(&k, cth, sth, n, r, 0.0f, 0.0f, 1, &a) != 1) {
        printf("NaN state: status 0, want 1\n");
        bad = 1;
    }
    return bad;
}
EOC
if gcc -std=c11 -O2 -ffp-contract=off -DMSPH_XZ_KIND=8 -Isrc_c -Isrc_c/state -Icompat/io \
     -o "$w/u" "$w/u.c" -lm 2> "$w/cc.txt"; then
  out=$("$w/u") && pass "riemann (C): limiter and HLLC star state as worked out from the spec" ||
    fail "riemann (C): unit check: $out"
else
  fail "riemann (C): unit check does not compile: $(head -3 "$w/cc.txt")"
fi

if [ ! -d "$REF" ]; then skip "riemann (C): $REF not found"; exit $FAILED; fi
NOTE='^note: conservative Riemann solver: .*riemann-and-corrections.md 7.5, 7.6, 11 #6\)'
# 2. the note lines
# the note: line of the conservative formulation, once in a conservative
# run and never in a non-conservative one (the short decks of the family;
# byte identity of W8, W9, W13 and W6/riemann_conservative_variant is
# checked by tests/test_*_sphysics_ref.sh)
for dn in s16_riemann_nonconservative_tvd_symplectic_wendland_double:0 \
          s15_riemann_conservative_tvd_pc_cubic:1 \
          s19_floating_bodies_riemann_conservative_symplectic:1; do
  n0=${dn%%:*}; nn=${dn#*:}; d=$w/notes_$n0
  if ! GEN="$MSPH gen" GEN_TAKES_PATH=1 SOLVE="$MSPH solve" "$REPO/tests/tools/run_case.sh" "$REPO/inputs/short/$n0.txt" "$d" > /dev/null 2>&1; then
    fail "riemann (C) $n0: the run failed"; continue
  fi
  n=$(grep -cE "$NOTE" "$d/solve.log")
  [ "$n" = "$nn" ] && pass "riemann (C) $n0: $n note: line(s) of the conservative formulation" ||
    fail "riemann (C) $n0: $n note: lines of the conservative formulation, expected $nn"
  rm -rf "$d"
done

# 3. refusals
base() {
  local d=$1 r=$2 f
  mkdir -p "$d"
  for f in INDAT IPART gate wavemaker obstacle Tsunami_Landslide.txt Floating_Bodies.txt NORMALS.init matlabin; do
    [ -e "$r/$f" ] && cp "$r/$f" "$d/"
  done
  chmod -R u+w "$d"
  printf '%12d   XZ kind of the solver positions: 4 single, 8 double (deck answer 1 / 2)\n' "${3:-4}" > "$d/precision_kind.2D"
}
refused() {
  local name=$1 d=$2 want=$3
  (cd "$d" && "$MSPH" solve > out.txt 2> err.txt); local rc=$?
  local msg; msg=$(head -1 "$d/err.txt")
  if [ $rc -eq 0 ]; then fail "riemann (C) $name: exit status 0"; return; fi
  if ! grep -qE "^msph: $want" "$d/err.txt"; then fail "riemann (C) $name: message '$msg' does not match '$want'"; return; fi
  local outs; outs=$(cd "$d" && ls PART_* EPART DT ENERGY RESTART 2>/dev/null | tr '\n' ' ')
  if [ -n "$outs" ]; then fail "riemann (C) $name: output written before the refusal: $outs"; return; fi
  pass "riemann (C) $name: $msg"
}
W9=$REF/W9_box_riemann_nonconservative_tvd_symplectic_wendland_double
W8=$REF/W8_box_riemann_conservative_tvd_pc_cubic
W6R=$REF/W6_box_floating_two_bodies_monaghan/riemann_conservative_variant
if [ -d "$W9" ]; then
  d=$w/dal; base "$d" "$W9" 8; sed -i '5s/.*/           2/' "$d/INDAT"
  refused "non-conservative Riemann with Dalrymple boundaries" "$d" 'INDAT line 41: iRiemannSolver: 2: a Riemann solver needs repulsive \(Monaghan\) boundaries, INDAT line 5 IBC = 1: the legacy never calls it'
  d=$w/opt3; base "$d" "$W9" 8; sed -i '41s/.*/           3/' "$d/INDAT"
  refused "Riemann option 3" "$d" 'INDAT line 41: iRiemannSolver: 3: must be 0, 1'
fi
if [ -d "$W8" ]; then
  d=$w/dal1; base "$d" "$W8"; sed -i '5s/.*/           2/' "$d/INDAT"
  refused "conservative Riemann with Dalrymple boundaries" "$d" 'INDAT line 41: iRiemannSolver: 1: a Riemann solver needs repulsive'
  d=$w/verlet; base "$d" "$W8"; sed -i '2s/.*/           2/' "$d/INDAT"
  refused "conservative Riemann with Verlet" "$d" 'INDAT line 2: i_algorithm: 2: the conservative Riemann solver needs the predictor-corrector'
fi
if [ -d "$W6R" ]; then
  d=$w/nc_bodies; base "$d" "$W6R" 8; sed -i '41s/.*/           2/' "$d/INDAT"
  refused "non-conservative Riemann with floating bodies" "$d" 'INDAT line 41: iRiemannSolver: the non-conservative Riemann solver with floating bodies is not supported'
fi
exit $FAILED
