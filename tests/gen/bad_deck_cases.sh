# bad_deck_cases.sh -- the bad decks shared by tests/test_generator_badinput.sh
# (SPHYSICSgen_2D) and tests/test_c_gen_badinput.sh (msph gen), sourced by
# both: each case writes $TMP/deck.txt from the good deck tests/gen/good_deck.txt
# (copied to $TMP/good.txt) and calls the test's own
#   check NAME LINE ITEM
# with the deck line and the item the message must name.
# setline N TEXT: the good deck with the answer part of line N replaced
setline() {
  awk -v n="$1" -v t="$2" 'NR==n { sub(/^[^ \t]*/, t) } { print }' "$TMP/good.txt"
}
head -20 "$TMP/good.txt" > "$TMP/deck.txt";          check truncated_deck 21 "add interior wall"
: > "$TMP/deck.txt";                                   check empty_deck 1 "start option"
setline 2 five > "$TMP/deck.txt";                      check non_number 2 "kernel"
setline 2 5.0 > "$TMP/deck.txt";                       check decimal_in_integer 2 "kernel"
setline 26 2.0 > "$TMP/deck.txt";                      check decimal_in_integer2 26 "initial fluid configuration"
setline 3 4 > "$TMP/deck.txt";                         check beeman 3 "time-stepping scheme"
setline 3 7 > "$TMP/deck.txt";                         check scheme_7 3 "time-stepping scheme"
setline 25 1 > "$TMP/deck.txt";                        check floating_body 25 "add floating body"
setline 21 1 > "$TMP/deck.txt";                        check interior_wall 21 "add interior wall"
setline 22 1 > "$TMP/deck.txt";                        check obstacle 22 "add obstacle"
setline 15 2 > "$TMP/deck.txt";                        check geometry_2 15 "geometry"
setline 15 3 > "$TMP/deck.txt";                        check geometry_3 15 "geometry"
setline 18 -0.03,0.03 > "$TMP/deck.txt";               check negative_dx 18 "particle spacing"
setline 17 4.0,0 > "$TMP/deck.txt";                    check zero_box 17 "box size"
setline 20 0,2,0 > "$TMP/deck.txt";                    check periodic_flag_2 20 "periodicity flags"
setline 10 2 > "$TMP/deck.txt";                        check eos_ideal_gas 10 "equation of state"
setline 10 3 > "$TMP/deck.txt";                        check eos_morris 10 "equation of state"
setline 10 4 > "$TMP/deck.txt";                        check eos_4 10 "equation of state"
setline 6 2 > "$TMP/deck.txt";                         check kernel_correction 6 "kernel correction"
setline 37 1 > "$TMP/deck.txt";                        check riemann 37 "Riemann solver"
setline 39 3 > "$TMP/deck.txt";                        check precision_3 39 "position precision"
setline 2 4 > "$TMP/deck.txt";                         check kernel_4 2 "kernel"
setline 26 4 > "$TMP/deck.txt";                        check initial_config_4 26 "initial fluid configuration"
# Verlet: the period line is inserted after line 3, DBC period 15 on line 15
setline 3 2 | awk 'NR==3 { print; print "1   Verlet period"; next } { print }' \
    > "$TMP/deck.txt";                                 check verlet_dbc 15 "DBC update period"
setline 36 3.0 > "$TMP/deck.txt";                      check fifty_per_cell 36 "smoothing-length coefficient"
setline 17 4.0 > "$TMP/deck.txt";                      check comment_as_value 17 "box size"
setline 17 4.0,,4.0 > "$TMP/deck.txt";                 check null_value 17 "box size"
setline 17 4.0/ > "$TMP/deck.txt";                     check slash_early 17 "box size"
setline 34 2*0.0001 > "$TMP/deck.txt";                 check repeat_mixed_types 34 "initial dt"
setline 11 1e39 > "$TMP/deck.txt";                     check overflow_real 11 "maximum depth"
setline 28 1.0,0.03 > "$TMP/deck.txt";                 check fill_x_reversed 28 "fill region 1 XMin"
setline 19 95 > "$TMP/deck.txt";                       check floor_angle 19 "floor inclination"
setline 5 0 > "$TMP/deck.txt";                         check filter_period_0 5 "filter period"
# blank line before the last answer: the read continues, then end of input
awk 'NR==39 { print "" } { print }' "$TMP/good.txt" | head -39 > "$TMP/deck.txt"
check blank_line_then_eof 40 "position precision"
