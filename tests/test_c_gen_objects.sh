#!/usr/bin/env bash
# The C generator (msph gen) on the walls / gates / wavemakers / obstacles /
# BEACH family (issue 12; spec moving-boundaries.md 8, 9): every generator
# file stored in the reference folders G11-G14 and W1-W4 must come out
# byte-identical (tests/tools/check_ref_folder.sh with msph; the W folders'
# solver part may still refuse cleanly, see tests/tools/pending_refs.tsv),
# fort.66 included where a folder keeps one; the Monaghan default links of
# interior walls (9 item 12); then the refusals of decks of this family:
# exit status 1, one message naming the deck line and the answer, nothing
# written.  One PASS/FAIL line per check.
set -u
. "$(dirname "$0")/tools/common.sh"
MSPH=${MSPH_GEN_BIN:-$BIN/msph}
[ -x "$MSPH" ] || { fail "c_gen_objects: $MSPH missing (run make)"; exit 1; }
TMP=$(tmpdir) || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM
G=$REF/generator
FOLDERS="$G/G12_box_two_walls_two_gates_obstacle $G/G14_box_flap_dalrymple_two_wavemakers
 $REF/W1_box_gate_wall_dalrymple $G/G11_beach_left_panel_trapezoid_gate
 $G/G13_beach_monaghan_piston_obstacles_double $REF/W2_beach_piston_obstacle_dalrymple_double
 $REF/W3_beach_flap_monaghan_second_paddle $REF/W4_beach_trapezoid_prescribed_paddle_symplectic"

# the reference folders: generator files identical (GEN_ONLY=1; a refusal is a FAIL here)
for r in $FOLDERS; do
  [ -d "$r" ] || { fail "c_gen_objects: $r missing"; continue; }
  out=$(GEN="$MSPH gen" GEN_TAKES_PATH=1 GEN_ONLY=1 \
        "$REPO/tests/tools/check_ref_folder.sh" "$r")
  case $out in
    PASS*"generator files identical"*) pass "c_gen_objects ${out#PASS }" ;;
    PASS*) fail "c_gen_objects $(basename "$r"): the generator refused: ${out#PASS }" ;;
    *) fail "c_gen_objects ${out#FAIL }" ;;
  esac
done
# fort.66 (the wavemakers after the first; also in GEN_FILES, checked
# here on its own so that a missing one is named)
for r in $FOLDERS; do
  [ -f "$r/fort.66" ] || continue
  w=$TMP/f66_$(basename "$r"); mkdir -p "$w"
  (cd "$w" && "$MSPH" gen "$r/deck.txt" > gen.log 2>&1)
  if cmp -s "$r/fort.66" "$w/fort.66"; then pass "c_gen_objects $(basename "$r"): fort.66 identical"
  else fail "c_gen_objects $(basename "$r"): fort.66 differs or missing"; fi
done

# Monaghan BC on the G12 deck: the walls keep the default sequential links,
# so every wall point gets n = (-1, 0) and the first one, linked to the
# last floor point, (-0.0063, -0.99998) (spec moving-boundaries.md 9 item 12)
w=$TMP/g12m; mkdir -p "$w"
awk 'NR==13 {sub(/^[^ \t]*/, "1")} NR==14 {sub(/^[^ \t]*/, "1.0e-5")} {print}' \
    "$G/G12_box_two_walls_two_gates_obstacle/deck.txt" > "$w/deck.txt"
if (cd "$w" && "$MSPH" gen deck.txt > gen.log 2>&1) &&
   awk '$3 == 224 && $1 == "-0.62891832E-02" && $2 == "-0.99998021E+00" && $5 == 223 && $6 == 225 {a = 1}
        $3 == 225 && $1 == "-0.10000000E+01" && $2 == "0.00000000E+00" {b = 1}
        END {exit !(a && b)}' "$w/NORMALS.init"; then
  pass "c_gen_objects G12 deck with Monaghan BC: default wall links and normals"
else
  fail "c_gen_objects G12 deck with Monaghan BC: wall links or normals not as in spec 9 item 12"
fi

# refuse NAME LINE ITEM DECK [DIR]: msph gen DECK in an empty folder must
# exit 1 with one message "msph: DECK line LINE: ITEM..." and write nothing
refuse() {
  local name=$1 line=$2 item=$3 deck=$4 run=$TMP/run_$1 rc msg
  mkdir -p "$run"
  (cd "$run" && "$MSPH" gen "$deck" > "$TMP/out.txt" 2> "$TMP/err.txt"); rc=$?
  msg=$(cat "$TMP/err.txt"); local why=""
  [ $rc -eq 1 ] || why="$why exit status $rc, expected 1;"
  case $msg in "msph: $deck line $line: $item"*) ;; *) why="$why message does not name line $line / '$item';" ;; esac
  [ "$(printf '%s\n' "$msg" | wc -l)" -eq 1 ] || why="$why not one line;"
  [ -z "$(ls "$run")" ] || why="$why files written: $(ls "$run" | tr '\n' ' ');"
  if [ -z "$why" ]; then pass "c_gen_objects refuses $name -> ${msg#"msph: $TMP/"}"
  else fail "c_gen_objects refuses $name:$why $msg"; fi
}
# edit SRC OUT AWK: OUT = SRC through the awk program
edit() { awk "$3" "$1" > "$2"; }
G11=$G/G11_beach_left_panel_trapezoid_gate/deck.txt
G13=$G/G13_beach_monaghan_piston_obstacles_double/deck.txt
W4=$REF/W4_beach_trapezoid_prescribed_paddle_symplectic/deck.txt
# a third trapezoid (the legacy overflows its two-entry corner table)
edit "$G11" "$TMP/trap3.txt" 'NR==29 {for (t = 0; t < 2; t++) {print "1  another obstacle"; print "2  trapezoid";
  print "0.60,0.0"; print "0.62,0.02"; print "0.64,0.02"; print "0.66,0.0"}; print "0  no more"; next} {print}'
refuse third_trapezoid 36 "obstacle 3 shape" "$TMP/trap3.txt"
# (the sliding wedge and the floating bodies are generated now: their
# checks and refusals are in tests/test_c_gen_bodies.sh)
edit "$G11" "$TMP/solitary.txt" 'NR==44 {sub(/^[^ \t]*/, "1")} {print}'
refuse solitary_wave 44 "add solitary wave" "$TMP/solitary.txt"
edit "$G11" "$TMP/periodic.txt" 'NR==21 {sub(/^[^ \t]*/, "1,0,0")} {print}'
refuse beach_periodic_x 21 "periodicity flags" "$TMP/periodic.txt"
edit "$G11" "$TMP/shape3.txt" 'NR==24 {sub(/^[^ \t]*/, "3")} {print}'
refuse obstacle_shape_3 24 "obstacle 1 shape" "$TMP/shape3.txt"
edit "$G13" "$TMP/solid_monaghan.txt" 'NR==25 {sub(/^[^ \t]*/, "1")} {print}'
refuse solid_obstacle_monaghan 25 "obstacle 1 kind" "$TMP/solid_monaghan.txt"
edit "$G13" "$TMP/paddle4.txt" 'NR==37 {sub(/^[^ \t]*/, "4")} {print}'
refuse paddle_type_4 37 "wavemaker 1 paddle type" "$TMP/paddle4.txt"
# bad values of the new answers
G12=$G/G12_box_two_walls_two_gates_obstacle/deck.txt
G14=$G/G14_box_flap_dalrymple_two_wavemakers/deck.txt
edit "$G12" "$TMP/ndens0.txt" 'NR==31 {sub(/^[^ \t]*/, "0")} {print}'
refuse obstacle_ndens_0 31 "obstacle 1 ndens" "$TMP/ndens0.txt"
edit "$G12" "$TMP/obst_x.txt" 'NR==32 {sub(/^[^ \t]*/, "0.65,0.55")} {print}'
refuse obstacle_xmax_below_xmin 32 "obstacle 1 XMin, XMax" "$TMP/obst_x.txt"
edit "$G12" "$TMP/obst_angle.txt" 'NR==34 {sub(/^[^ \t]*/, "0")} {print}'
refuse obstacle_angle_0 34 "obstacle 1 face inclination" "$TMP/obst_angle.txt"
edit "$G12" "$TMP/gate_z.txt" 'NR==39 {sub(/^[^ \t]*/, "0.35,0.0")} {print}'
refuse gate_zmax_below_zmin 39 "gate 1 ZZmin, ZZmax" "$TMP/gate_z.txt"
edit "$G14" "$TMP/flap0.txt" 'NR==26 {sub(/^[^ \t]*/, "0")} NR==27 {sub(/^[^ \t]*/, "0")} {print}'
refuse flap_length_plus_swl_0 27 "wavemaker 1 flap_length" "$TMP/flap0.txt"
edit "$G14" "$TMP/nfreq0.txt" 'NR==30 {sub(/^[^ \t]*/, "0")} {print}'
refuse nfreq_0 30 "wavemaker 1 number of frequencies" "$TMP/nfreq0.txt"
edit "$G11" "$TMP/trap_vertical.txt" 'NR==26 {sub(/^[^ \t]*/, "0.30,0.05")} {print}'
refuse trapezoid_vertical_face 24 "obstacle 1 shape" "$TMP/trap_vertical.txt"
edit "$G11" "$TMP/vlx1.txt" 'NR==19 {sub(/^[^ \t]*/, "1.5")} {print}'
refuse flat_part_too_long 19 "length of the flat part" "$TMP/vlx1.txt"
edit "$G11" "$TMP/slope_neg.txt" 'NR==20 {sub(/^[^ \t]*/, "-5")} {print}'
refuse beach_negative_slope 20 "slope angle" "$TMP/slope_neg.txt"
# the prescribed-motion file must exist (here: neither in the run folder nor
# beside the deck)
mkdir -p "$TMP/nofile"; cp "$W4" "$TMP/nofile/deck.txt"
refuse motion_file_missing 32 "wavemaker 1 motion file name" "$TMP/nofile/deck.txt"
exit $FAILED
