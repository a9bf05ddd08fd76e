#!/usr/bin/env bash
# legacy_f generator: interior walls, obstacles (rectangular, trapezoid),
# wavemakers, gates and the BEACH geometry (issue 12, generator part;
# spec moving-boundaries.md 8, 9).  Every reference folder below must give
# byte-identical generator files through tests/tools/check_ref_folder.sh
# (the W folders: their generator files only, GEN_ONLY=1),
# and fort.66 (further wavemakers) must match where the folder keeps one.
# Then the refusals added with this family: each must stop with a non-zero
# status, name the deck line and item, and write nothing.
set -u
. "$(dirname "$0")/tools/common.sh"
if [ ! -d "$REF" ]; then skip "generator objects: $REF not found"; exit 0; fi
GEN=$BIN/SPHYSICSgen_2D
[ -x "$GEN" ] || { fail "generator objects: $GEN missing (run make)"; exit 1; }
TMP=$(tmpdir) || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM

for f in generator/G12_box_two_walls_two_gates_obstacle \
         generator/G14_box_flap_dalrymple_two_wavemakers \
         W1_box_gate_wall_dalrymple \
         generator/G11_beach_left_panel_trapezoid_gate \
         generator/G13_beach_monaghan_piston_obstacles_double \
         W2_beach_piston_obstacle_dalrymple_double \
         W3_beach_flap_monaghan_second_paddle \
         W4_beach_trapezoid_prescribed_paddle_symplectic; do
  out=$(GEN=$GEN GEN_ONLY=1 "$REPO/tests/tools/check_ref_folder.sh" "$REF/$f" 2>&1)
  case $out in
    "PASS "*"generator files identical"*) pass "objects ${f#generator/}: generator files identical" ;;
    *) fail "objects ${f#generator/}: $out" ;;
  esac
  if [ -f "$REF/$f/fort.66" ]; then
    w=$TMP/run_$(basename "$f"); mkdir -p "$w"
    for t in $(ls "$REF/$f"); do case $t in paddle_*) cp "$REF/$f/$t" "$w/";; esac; done
    (cd "$w" && "$GEN" < "$REF/$f/deck.txt" > gen.log 2>&1)
    if cmp -s "$REF/$f/fort.66" "$w/fort.66"; then pass "objects ${f#generator/}: fort.66 identical"
    else fail "objects ${f#generator/}: fort.66 differs"; fi
  fi
done

# ---- refusals (bad decks built from the G11 BEACH deck, the G12 BOX deck;
# the wedge and floating-body refusals are in test_generator_bodies.sh)
G11=$REF/generator/G11_beach_left_panel_trapezoid_gate/deck.txt
G12=$REF/generator/G12_box_two_walls_two_gates_obstacle/deck.txt
# setline DECK N TEXT: DECK with the answer part of line N replaced
setline() { awk -v n="$2" -v t="$3" 'NR==n { sub(/^[^ \t]*/, t) } { print }' "$1"; }
# refuse NAME LINE ITEM: $TMP/deck.txt must be refused naming LINE / ITEM
refuse() {
  local name=$1 line=$2 item=$3 run=$TMP/bad_$1 rc msg
  mkdir -p "$run"
  (cd "$run" && "$GEN" < "$TMP/deck.txt" > "$TMP/out.txt" 2> "$TMP/err.txt"); rc=$?
  msg=$(cat "$TMP/err.txt")
  if [ $rc -eq 0 ]; then fail "objects refusal $name: exit status 0"
  elif [[ $msg != *"SPHYSICSgen_2D: <stdin> line $line: $item"* ]]; then fail "objects refusal $name: message does not name line $line / '$item': $msg"
  elif [ -n "$(ls "$run")" ]; then fail "objects refusal $name: wrote $(ls "$run" | tr '\n' ' ')"
  else pass "objects refusal $name -> $msg"; fi
}
# a third trapezoid (spec moving-boundaries.md 9 item 10): line 29 answers
# "another obstacle" 1 twice, the third shape answer is deck line 36
awk 'NR==29 { print "1"; print "2"; print "0.6,0.0"; print "0.62,0.02";
              print "0.64,0.02"; print "0.66,0.0"; print "1"; print "2";
              print "0.8,0.0"; print "0.82,0.02"; print "0.84,0.02";
              print "0.86,0.0"; print "0"; next } { print }' "$G11" > "$TMP/deck.txt"
refuse third_trapezoid 36 "obstacle shape"
setline "$G11" 44 1 > "$TMP/deck.txt";  refuse solitary_wave 44 "add solitary wave"
setline "$G11" 21 1,0,0 > "$TMP/deck.txt";  refuse beach_x_periodic 21 "periodicity flags"
setline "$G11" 24 3 > "$TMP/deck.txt";  refuse obstacle_shape_3 24 "obstacle shape"
# W4 without its motion file in the run folder (line 32 names it)
cp "$REF/W4_beach_trapezoid_prescribed_paddle_symplectic/deck.txt" "$TMP/deck.txt"
refuse missing_paddle_file 32 "paddle motion file name"
# a solid rectangular obstacle with the Monaghan BC (legacy stop): G12 with
# BC 1 (line 13), wall viscosity 0 (line 14), obstacle kind 1 (line 30)
awk 'NR==13 { sub(/^[^ \t]*/, "1") } NR==14 { sub(/^[^ \t]*/, "0.0") }
     NR==30 { sub(/^[^ \t]*/, "1") } { print }' "$G12" > "$TMP/deck.txt"
refuse monaghan_solid_obstacle 30 "rectangular obstacle kind"
# a paddle type other than 1, 2, 3 (legacy stop): G12 with a wavemaker
setline "$G12" 36 1 | awk 'NR==37 { print "4      paddle type" } { print }' > "$TMP/deck.txt"
refuse paddle_type_4 37 "paddle type"
exit $FAILED
