#!/usr/bin/env bash
# The approximate Riemann solvers of legacy_f (issue 14; spec
# riemann-and-corrections.md 4-8, 11; floating-bodies.md 3.4):
#  1. the note: line of the conservative formulation (11 #6) in the
#     conservative short decks (s15, s19), absent from the non-conservative
#     one (s16); byte identity of the four Riemann references (W8, W9,
#     W13, W6/riemann_conservative_variant) is checked by
#     tests/test_legacy_f_sphysics_ref.sh;
#  2. the MUSCL reconstruction matters: W9 with iTVD = 0 gives another
#     PART_0001 than the reference (a solver that ignored iTVD would not);
#  3. refusals before any output file: a Riemann solver with Dalrymple
#     boundaries (never called by the legacy, 11 #1-2), the conservative
#     solver with Verlet (11 #4) or SPS viscosity, an unknown option, the
#     non-conservative solver with floating bodies.
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "riemann: $REF not found"; exit 0; fi
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
S="$BIN/SPHYSICS_2D"
W9=$REF/W9_box_riemann_nonconservative_tvd_symplectic_wendland_double
W8=$REF/W8_box_riemann_conservative_tvd_pc_cubic
W6R=$REF/W6_box_floating_two_bodies_monaghan/riemann_conservative_variant
NOTE='^note: conservative Riemann solver: .*riemann-and-corrections.md 7.5, 7.6, 11 #6\)'

# the note: line of the conservative formulation, once in a conservative
# run and never in a non-conservative one (the short decks of the family;
# byte identity of W8, W9, W13 and W6/riemann_conservative_variant is
# checked by tests/test_*_sphysics_ref.sh)
for dn in s16_riemann_nonconservative_tvd_symplectic_wendland_double:0 \
          s15_riemann_conservative_tvd_pc_cubic:1 \
          s19_floating_bodies_riemann_conservative_symplectic:1; do
  n0=${dn%%:*}; nn=${dn#*:}; d=$w/notes_$n0
  if ! "$REPO/tests/tools/run_case.sh" "$REPO/inputs/short/$n0.txt" "$d" > /dev/null 2>&1; then
    fail "riemann $n0: the run failed"; continue
  fi
  n=$(grep -cE "$NOTE" "$d/solve.log")
  [ "$n" = "$nn" ] && pass "riemann $n0: $n note: line(s) of the conservative formulation" ||
    fail "riemann $n0: $n note: lines of the conservative formulation, expected $nn"
  rm -rf "$d"
done

# base DIR REF [XZKIND]: the solver inputs of a reference folder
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
  (cd "$d" && "$S" > out.txt 2> err.txt); local rc=$?
  local msg; msg=$(head -1 "$d/err.txt")
  if [ $rc -eq 0 ]; then fail "$name: exit status 0"; return; fi
  if ! grep -qE "^SPHYSICS_2D: $want" "$d/err.txt"; then fail "$name: message '$msg' does not match '$want'"; return; fi
  local outs; outs=$(cd "$d" && ls $SOLVER_FILES_GLOB 2>/dev/null | tr '\n' ' ')
  if [ -n "$outs" ]; then fail "$name: output written before the refusal: $outs"; return; fi
  pass "$name: $msg"
}

if [ -d "$W9" ]; then
  # first order instead of MUSCL: the first snapshot must differ
  d=$w/w9tvd0; base "$d" "$W9" 8; sed -i '42s/.*/           0/' "$d/INDAT"
  # tmax (line 31) 0.025: PART_0001 (the step after t = 0.02) and EPART
  awk 'NR == 31 {print "  0.025"; next} {print}' "$d/INDAT" > "$d/I" && mv "$d/I" "$d/INDAT"
  if (cd "$d" && "$S" > out.txt 2>&1) && [ -f "$d/PART_0001" ]; then
    cmp -s "$d/PART_0001" "$W9/PART_0001" &&
      fail "riemann W9 with iTVD = 0: PART_0001 equals the TVD reference (MUSCL not applied?)" ||
      pass "riemann W9 with iTVD = 0: PART_0001 differs from the TVD reference"
  else
    fail "riemann W9 with iTVD = 0: the run failed: $(tail -1 "$d/out.txt")"
  fi
  d=$w/dal; base "$d" "$W9" 8; sed -i '5s/.*/           2/' "$d/INDAT"
  refused "non-conservative Riemann with Dalrymple boundaries" "$d" 'INDAT line 41: iRiemannSolver: 2: a Riemann solver needs repulsive \(Monaghan\) boundaries, INDAT line 5 IBC = 1'
  d=$w/opt3; base "$d" "$W9" 8; sed -i '41s/.*/           3/' "$d/INDAT"
  refused "Riemann option 3" "$d" 'INDAT line 41: iRiemannSolver: 3: must be 0, 1'
fi
if [ -d "$W8" ]; then
  d=$w/dal1; base "$d" "$W8"; sed -i '5s/.*/           2/' "$d/INDAT"
  refused "conservative Riemann with Dalrymple boundaries" "$d" 'INDAT line 41: iRiemannSolver: 1: a Riemann solver needs repulsive'
  d=$w/verlet; base "$d" "$W8"; sed -i '2s/.*/           2/' "$d/INDAT"
  refused "conservative Riemann with Verlet" "$d" 'INDAT line 2: i_algorithm: 2: the conservative Riemann solver needs the predictor-corrector'
  d=$w/sps; base "$d" "$W8"; sed -i '4s/.*/           3/' "$d/INDAT"
  refused "conservative Riemann with SPS" "$d" 'INDAT line 4: i_viscos: 3: the conservative Riemann solver needs laminar viscosity'
fi
if [ -d "$W6R" ]; then
  d=$w/nc_bodies; base "$d" "$W6R" 8; sed -i '41s/.*/           2/' "$d/INDAT"
  refused "non-conservative Riemann with floating bodies" "$d" 'INDAT line 41: iRiemannSolver: the non-conservative Riemann solver with floating bodies is not supported'
fi
exit $FAILED
