#!/usr/bin/env bash
# Gate and paddles (issue 12, solver part; spec moving-boundaries.md 1-7,
# 9): for each reference folder of ../shared/sphysics-ref with a moving
# gate or paddle whose solver outputs are byte-identical, the stored
# generator files are copied into a fresh folder (with precision_kind.2D
# written as the generator writes it) and legacy_f's SPHYSICS_2D and
# msph solve are run there; every stored solver file must be
# byte-identical, and the solver log must hold the note: line of the
# legacy behaviour (moving-boundaries.md 9) that the folder reproduces.
# (The generator part of issue 12 is checked elsewhere:
# these runs do not need it.)  Then the refusal of moving-boundaries.md 9
# item 1: a piston with two frequencies and t_w(1) >= 0 must stop both
# solvers before any solver file is written, naming the wavemaker file,
# its line and the reason; with t_w(1) < 0 both run and agree.  The W1
# gate with t_gate = 0 under Verlet and symplectic: both agree and the gate
# moves.  Bad input (a missing motion file, a gate range beyond nb, a
# paddle type 4): both stop before any PART file, naming the file.
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "moving boundaries: $REF not found"; exit 0; fi
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
INPUTS="INDAT IPART gate wavemaker Tsunami_Landslide.txt Floating_Bodies.txt NORMALS.init matlabin"

# prepare DIR REFDIR KIND: the solver inputs of REFDIR in DIR
prepare() {
  local d=$1 r=$2 k=$3 f pf
  mkdir -p "$d"
  for f in $INPUTS; do [ -e "$r/$f" ] && cp "$r/$f" "$d/"; done
  # a prescribed paddle's motion file (wavemaker line 11)
  pf=$(awk 'NR == 11 {print $1}' "$r/wavemaker")
  [ -n "$pf" ] && [ -e "$r/$pf" ] && cp "$r/$pf" "$d/"
  chmod -R u+w "$d"
  echo "           $k   XZ kind of the solver positions: 4 single, 8 double (deck answer 1 / 2)" > "$d/precision_kind.2D"
}
# solve PROG DIR: runs the solver PROG (f legacy_f, c msph) in DIR
solve() {
  if [ "$1" = f ]; then (cd "$2" && "$BIN/SPHYSICS_2D" > solve.log 2>&1)
  else (cd "$2" && "$BIN/msph" solve --quiet > solve.log 2>&1); fi
}

# folder:XZ kind:the item of moving-boundaries.md 9 its note names
for fk in W1_box_gate_wall_dalrymple:4:6 W2_beach_piston_obstacle_dalrymple_double:8:4 \
          W3_beach_flap_monaghan_second_paddle:4:2 W4_beach_trapezoid_prescribed_paddle_symplectic:4:5; do
  fo=${fk%%:*}; k=${fk#*:}; item=${k#*:}; k=${k%:*}; r=$REF/$fo
  if [ ! -d "$r" ]; then skip "$fo: not in $REF"; continue; fi
  files=$(cd "$r" && ls $SOLVER_FILES_GLOB 2>/dev/null)
  for p in f c; do
    label="moving boundaries $fo ($([ $p = f ] && echo legacy_f || echo msph))"
    d=$w/$fo.$p; prepare "$d" "$r" "$k"
    if ! solve $p "$d"; then fail "$label: solver failed: $(tail -1 "$d/solve.log")"; continue; fi
    bad=$(cmp_files "$r" "$d" $files)
    if [ -n "$bad" ]; then fail "$label: solver files differ:$bad"
    else pass "$label: $(echo $files | wc -w) solver files identical"; fi
    note=$(grep -m1 "^note: .*moving-boundaries.md 9 item $item)" "$d/solve.log")
    if [ -n "$note" ]; then pass "$label: $note"
    else fail "$label: no note: line naming moving-boundaries.md 9 item $item in the solver log"; fi
    rm -rf "$d"
  done
done

# ---- 9 item 1: a multi-frequency piston with t_w(1) >= 0 ----
r=$REF/W2_beach_piston_obstacle_dalrymple_double
if [ -d "$r" ]; then
  # wavemaker with Nfreq = 2 (line 12) and a second frequency; t_w(1) on line 16
  twofreq() {
    awk -v tw1="$2" 'NR == 12 {print "           2"; next}
                     NR == 16 {print "   " tw1; next} {print}
                     END {print "   1.00000000E-02"; print "  0.500000000"; print "   0.00000000"; print "   5.00000000E-02"}' \
      "$r/wavemaker" > "$1/wavemaker"
  }
  for p in f c; do
    prog=$([ $p = f ] && echo legacy_f || echo msph)
    d=$w/nan.$p; prepare "$d" "$r" 8; twofreq "$d" 0.00000000
    solve $p "$d"; rc=$?
    wrote=$(cd "$d" && ls PART_* EPART DT ENERGY RESTART 2>/dev/null | grep -v '^RESTART$' | tr '\n' ' ')
    msg=$(grep -m1 'wavemaker' "$d/solve.log")
    if [ $rc -eq 0 ]; then fail "9 item 1 ($prog): a piston with Nfreq = 2, t_w(1) = 0 was not refused"
    elif [ -n "$wrote" ]; then fail "9 item 1 ($prog): refused but wrote $wrote"
    elif ! grep -q 'line 16' <<< "$msg" || ! grep -q 't_w(1)' <<< "$msg"; then
      fail "9 item 1 ($prog): the message does not name wavemaker line 16, t_w(1): $(tail -1 "$d/solve.log")"
    else pass "9 item 1 ($prog): Nfreq = 2 with t_w(1) = 0 refused before any solver file: $msg"; fi
  done
  # with t_w(1) < 0 both run (a short run) and give the same bytes
  for p in f c; do
    d=$w/two.$p; prepare "$d" "$r" 8; twofreq "$d" -0.200000003
    awk 'NR == 31 {print "   1.00000000E-02"; next} NR == 32 {print "   5.00000000E-03"; next} {print}' \
      "$r/INDAT" > "$d/INDAT"
    solve $p "$d" || fail "two frequencies, t_w(1) < 0 ($p): solver failed: $(tail -1 "$d/solve.log")"
  done
  files=$(cd "$w/two.f" && ls $SOLVER_FILES_GLOB 2>/dev/null)
  bad=$(cmp_files "$w/two.f" "$w/two.c" $files)
  if [ -z "$files" ]; then fail "two frequencies, t_w(1) < 0: legacy_f wrote no solver file"
  elif [ -n "$bad" ]; then fail "two frequencies, t_w(1) < 0: legacy_f and msph differ:$bad"
  else pass "two frequencies, t_w(1) < 0: legacy_f and msph give the same $(echo $files | wc -w) solver files"; fi
fi

# ---- the gate under the other integrators (t_gate = 0, a short run):
# legacy_f and msph agree (symplectic: the old dt, Verlet: this step's) ----
r=$REF/W1_box_gate_wall_dalrymple
if [ -d "$r" ]; then
  for alg in 2:Verlet 3:symplectic; do
    for p in f c; do
      d=$w/gate${alg%:*}.$p; prepare "$d" "$r" 4
      awk 'NR == 5 {print "   0.00000000"; next} {print}' "$r/gate" > "$d/gate"
      awk -v a="${alg%:*}" 'NR == 2 {print "           " a; next}
           NR == 31 {print "   5.00000000E-03"; next} NR == 32 {print "   2.50000000E-03"; next}
           NR == 45 {print "          40"; next} {print}' \
        "$r/INDAT" > "$d/INDAT"
      solve $p "$d" || fail "gate, ${alg#*:} ($p): solver failed: $(tail -1 "$d/solve.log")"
    done
    files=$(cd "$w/gate${alg%:*}.f" && ls $SOLVER_FILES_GLOB 2>/dev/null)
    bad=$(cmp_files "$w/gate${alg%:*}.f" "$w/gate${alg%:*}.c" $files)
    # the 81 gate particles carry (VX, VZ) = (0.05, 0.9) in the first snapshot
    moved=$(grep -c '0.50000001E-01  0.89999998E+00' "$w/gate${alg%:*}.f/PART_0001" 2>/dev/null)
    if [ -z "$files" ]; then fail "gate, ${alg#*:}: legacy_f wrote no solver file"
    elif [ -n "$bad" ]; then fail "gate, ${alg#*:}: legacy_f and msph differ:$bad"
    elif [ "$moved" != 81 ]; then fail "gate, ${alg#*:}: $moved gate particles with the gate velocity in PART_0001, not 81"
    else pass "gate, ${alg#*:}, t_gate = 0: legacy_f and msph give the same $(echo $files | wc -w) solver files"; fi
  done
fi

# ---- bad moving-object input: both solvers stop naming the file ----
# badcase LABEL FOLDER KIND FILE-IN-MESSAGE EDIT: EDIT runs in the prepared folder
badcase() {
  local label=$1 r=$REF/$2 k=$3 want=$4 edit=$5 p d prog rc
  [ -d "$r" ] || return 0
  for p in f c; do
    prog=$([ $p = f ] && echo legacy_f || echo msph)
    d=$w/bad.$p; rm -rf "$d"; prepare "$d" "$r" "$k"; (cd "$d" && eval "$edit")
    solve $p "$d"; rc=$?
    if [ $rc -eq 0 ]; then fail "$label ($prog): not refused"
    elif ls "$d"/PART_* > /dev/null 2>&1; then fail "$label ($prog): refused but wrote PART files"
    elif ! grep -q "$want" "$d/solve.log"; then fail "$label ($prog): the message does not name $want: $(tail -1 "$d/solve.log")"
    else pass "$label ($prog): $(grep -m1 "$want" "$d/solve.log")"; fi
  done
}
badcase "prescribed motion file missing" W4_beach_trapezoid_prescribed_paddle_symplectic 4 \
  "paddle_W4.dat" "rm paddle_W4.dat"
badcase "gate range beyond nb" W1_box_gate_wall_dalrymple 4 "gate line 3" \
  "awk 'NR == 3 {print \"       99999\"; next} {print}' gate > g && mv g gate"
badcase "gate VX, VZ on two lines" W1_box_gate_wall_dalrymple 4 "gate line 4" \
  "awk 'NR == 4 {print \"   5.00000007E-02\"; print \"  0.899999976\"; next} {print}' gate > g && mv g gate"
badcase "paddle type 4" W2_beach_piston_obstacle_dalrymple_double 8 "wavemaker line 2" \
  "awk 'NR == 2 {print \"           4\"; next} {print}' wavemaker > g && mv g wavemaker"
exit $FAILED
