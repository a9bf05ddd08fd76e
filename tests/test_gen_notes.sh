#!/usr/bin/env bash
# The generators' note lines for the legacy behaviours of the moving-
# boundary family that the generated files contain (spec
# moving-boundaries.md 9 items 2, 3, 12; legacy_f/gen/notes_objects_2D.f
# and its C twin): each deck gets exactly the notes its objects call for,
# the same from SPHYSICSgen_2D and msph gen.  And the one behaviour of
# the family that is refused rather than noted (item 1, NaN paddle
# positions): a piston with several frequencies and t_w(1) >= 0 stops both
# generators at the deck line of t_w(1), before any file; t_w(1) < 0 runs.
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
# item 1: the W2 deck with two frequencies
W2=$REF/W2_beach_piston_obstacle_dalrymple_double/deck.txt
if [ -f "$W2" ]; then
  for tw in 0 -0.01; do
    awk -v tw="$tw" 'NR==35 {sub(/^[^ \t]*/, "2")} NR==39 {print tw "\t\ttwinitial"; print "0.01\t\tAmplitude 2"; print "0.5\t\tPeriod 2"; print "0\t\tPhase 2"; print "0.05\t\ttwinitial 2"; next} {print}' "$W2" > "$w/mf$tw.txt"
    mkdir -p "$w/mf$tw/f" "$w/mf$tw/c"
    (cd "$w/mf$tw/f" && "$BIN/SPHYSICSgen_2D" < ../../mf$tw.txt > log 2> err); rf=$?
    (cd "$w/mf$tw/c" && "$BIN/msph" gen ../../mf$tw.txt > log 2> err); rc=$?
    nf=$(ls "$w/mf$tw/f" | grep -vc -e '^log$' -e '^err$'); nc=$(ls "$w/mf$tw/c" | grep -vc -e '^log$' -e '^err$')
    if [ "$tw" = 0 ]; then
      if [ $rf = 1 ] && [ $rc = 1 ] && [ "$nf" = 0 ] && [ "$nc" = 0 ] &&
         grep -q 'line 39: .*several frequencies.*9 item 1' "$w/mf$tw/f/err" && grep -q 'line 39: .*several frequencies.*9 item 1' "$w/mf$tw/c/err"; then
        pass "gen_notes item 1: a two-frequency piston with t_w(1) = 0 is refused by both at deck line 39, no file written"
      else
        fail "gen_notes item 1: t_w(1) = 0: status $rf/$rc, files $nf/$nc: $(cat "$w/mf$tw/f/err" "$w/mf$tw/c/err" | head -2 | tr '\n' ' ')"
      fi
    else
      if [ $rf = 0 ] && [ $rc = 0 ] && cmp -s "$w/mf$tw/f/wavemaker" "$w/mf$tw/c/wavemaker" && cmp -s "$w/mf$tw/f/IPART" "$w/mf$tw/c/IPART"; then
        pass "gen_notes item 1: with t_w(1) < 0 both generate, the same IPART and wavemaker"
      else
        fail "gen_notes item 1: t_w(1) < 0: status $rf/$rc or files differ"
      fi
    fi
  done
fi
exit $FAILED
