#!/usr/bin/env bash
# The generators' note lines for the legacy behaviours of the moving-
# boundary family that the generated files contain (spec
# moving-boundaries.md 9 items 2, 3, 12; legacy_f/gen/notes_objects_2D.f
# and its C twin): each deck gets exactly the notes its objects call for,
# the same from SPHYSICSgen_2D and msph gen.
set -u
. "$(dirname "$0")/tools/common.sh"
R=$REF/generator
[ -d "$R" ] || { skip "gen_notes: $R not found"; exit 0; }
w=$(tmpdir); trap 'rm -rf "$w"' EXIT
# DECK-FOLDER WANT-NOTES (item numbers of the notes, in order)
check() {
  local d=$1 want=$2 got_f got_c
  mkdir -p "$w/$d/f" "$w/$d/c"
  (cd "$w/$d/f" && "$BIN/SPHYSICSgen_2D" < "$R/$d/deck.txt" > log 2>&1)
  (cd "$w/$d/c" && "$BIN/msph" gen "$R/$d/deck.txt" > log 2>&1)
  got_f=$(grep -o 'note: .*9 item [0-9]*' "$w/$d/f/log" | sed 's/.* item //' | tr '\n' ' ' | sed 's/ $//')
  got_c=$(grep -o 'note: .*9 item [0-9]*' "$w/$d/c/log" | sed 's/.* item //' | tr '\n' ' ' | sed 's/ $//')
  if [ "$got_f" = "$want" ] && [ "$got_c" = "$want" ] &&
     diff <(grep 'note: .*moving-boundaries' "$w/$d/f/log") <(grep 'note: .*moving-boundaries' "$w/$d/c/log") > /dev/null; then
    pass "gen_notes $d: notes of items '${want:-none}', the same lines from both generators"
  else
    fail "gen_notes $d: legacy_f '$got_f', msph '$got_c', want '$want'"
  fi
}
check G12_box_two_walls_two_gates_obstacle "2 3"
check G14_box_flap_dalrymple_two_wavemakers "2"
check G13_beach_monaghan_piston_obstacles_double "3"
check G11_beach_left_panel_trapezoid_gate "3"
check G1_sc_lattice ""
# the G12 deck with Monaghan boundaries (BC 1, its wall viscosity): item 12
if [ -f "$R/G12_box_two_walls_two_gates_obstacle/deck.txt" ]; then
  mkdir -p "$w/G12m/f" "$w/G12m/c"
  awk 'NR==13 {sub(/^[^ \t]*/, "1")} {print}' "$R/G12_box_two_walls_two_gates_obstacle/deck.txt" > "$w/G12m/deck.txt"
  (cd "$w/G12m/f" && "$BIN/SPHYSICSgen_2D" < ../deck.txt > log 2>&1)
  (cd "$w/G12m/c" && "$BIN/msph" gen ../deck.txt > log 2>&1)
  if grep -q 'note: Monaghan walls and gates.*item 12' "$w/G12m/f/log" && grep -q 'note: Monaghan walls and gates.*item 12' "$w/G12m/c/log"; then
    pass "gen_notes G12 with Monaghan boundaries: the default-links note (item 12) from both"
  else
    fail "gen_notes G12 with Monaghan boundaries: no item-12 note ($(grep -c note: "$w/G12m/f/log") / $(grep -c note: "$w/G12m/c/log") notes; $(tail -1 "$w/G12m/f/log"))"
  fi
fi
exit $FAILED
