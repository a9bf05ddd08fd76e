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
# a floating body of type 3 (tetrapod, not coded in SPHysics): the type is
# the line inserted after line 25 (spec deck-format.md 4.6)
setline 25 1 | awk 'NR==25 { print; print "3        floating body type"; next } { print }' \
    > "$TMP/deck.txt";                                 check floating_body_type3 26 "floating body type"
setline 15 3 > "$TMP/deck.txt";                        check geometry_3 15 "geometry"
setline 18 -0.03,0.03 > "$TMP/deck.txt";               check negative_dx 18 "particle spacing"
setline 17 4.0,0 > "$TMP/deck.txt";                    check zero_box 17 "box size"
setline 20 0,2,0 > "$TMP/deck.txt";                    check periodic_flag_2 20 "periodicity flags"
setline 10 2 > "$TMP/deck.txt";                        check eos_ideal_gas 10 "equation of state"
setline 10 3 > "$TMP/deck.txt";                        check eos_morris 10 "equation of state"
setline 10 4 > "$TMP/deck.txt";                        check eos_4 10 "equation of state"
setline 6 3 > "$TMP/deck.txt";                         check kernel_correction 6 "kernel correction"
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

# ---- the Micro-SPH block (docs/microsph.md, "Deck extension")
# msph_block LINE...: MICRO-SPH on line 1, the LINEs on lines 2, 3, ...,
# END MICRO-SPH, then the good deck (box 4.0 x 4.0 on deck line 17 + block)
msph_block() {
  echo "MICRO-SPH"
  for l in "$@"; do printf '%s\n' "$l"; done
  echo "END MICRO-SPH"
  cat "$TMP/good.txt"
}
msph_block 'phases 2' 'surface_tension 1' > "$TMP/deck.txt";  check msph_unknown_keyword 3 "Micro-SPH block"
msph_block 'sigma 1' '# c' 'SIGMA 2' > "$TMP/deck.txt";        check msph_twice 4 "sigma"
msph_block 'phases 2.0' > "$TMP/deck.txt";                     check msph_phases_real 2 "phases"
msph_block 'phases 99999999999' > "$TMP/deck.txt";             check msph_phases_overflow 2 "phases"
msph_block 'phases 9' > "$TMP/deck.txt";                       check msph_phases_9 2 "phases"
msph_block 'phases 0' > "$TMP/deck.txt";                       check msph_phases_0 2 "phases"
msph_block 'sigma abc' > "$TMP/deck.txt";                      check msph_sigma_text 2 "sigma"
msph_block 'sigma' > "$TMP/deck.txt";                          check msph_sigma_missing 2 "sigma"
msph_block 'sigma -1' > "$TMP/deck.txt";                       check msph_sigma_negative 2 "sigma"
msph_block 'sigma 1e39' > "$TMP/deck.txt";                     check msph_sigma_overflow 2 "sigma"
msph_block 'sigma 1 2' > "$TMP/deck.txt";                      check msph_sigma_two 2 "sigma"
msph_block 'eps_n 0' > "$TMP/deck.txt";                        check msph_eps_n_0 2 "eps_n"
msph_block 'adhesion_model 3' > "$TMP/deck.txt";               check msph_adhesion_3 2 "adhesion_model"
msph_block 'gamma -0.5' > "$TMP/deck.txt";                     check msph_gamma_negative 2 "gamma"
msph_block 'c0 0' > "$TMP/deck.txt";                           check msph_c0_0 2 "c0"
msph_block 'gravity 0' > "$TMP/deck.txt";                      check msph_gravity_one 2 "gravity"
msph_block 'gravity 0 -9.81 5' > "$TMP/deck.txt";              check msph_gravity_three 2 "gravity"
msph_block 'gravity 0 9.81' > "$TMP/deck.txt";                 check msph_gravity_up 2 "gravity"
msph_block 'gravity 0,,-9.81' > "$TMP/deck.txt";               check msph_null_value 2 "gravity"
msph_block 'gravity 3*0' > "$TMP/deck.txt";                    check msph_repeat_too_many 2 "gravity"
msph_block 'body_force 0*1 0' > "$TMP/deck.txt";               check msph_zero_repeat 2 "body_force"
msph_block 'body_force 1 x*2' > "$TMP/deck.txt";               check msph_bad_repeat 2 "body_force"
msph_block 'interface_label 0.5 0.3' > "$TMP/deck.txt";        check msph_label_reversed 2 "interface_label"
msph_block 'interface_label 0.3 2.5' > "$TMP/deck.txt";        check msph_label_above_2 2 "interface_label"
msph_block 'phases 2' 'coloured_phase 3' > "$TMP/deck.txt";    check msph_coloured_gt_n 3 "coloured_phase"
msph_block 'coloured_phase 2' > "$TMP/deck.txt";               check msph_coloured_one_phase 2 "coloured_phase"
msph_block 'viscosity 1e-6 2e-6' 'phases 3' > "$TMP/deck.txt"; check msph_viscosity_count 2 "viscosity"
msph_block 'viscosity 1e-6 -2e-6' > "$TMP/deck.txt";           check msph_viscosity_negative 2 "viscosity"
msph_block 'phases 2' 'beta 1 2 3' > "$TMP/deck.txt";          check msph_beta_count 3 "beta"
msph_block 'phases 2' 'beta 1 9*2' > "$TMP/deck.txt";          check msph_beta_nine 3 "beta"
msph_block 'phases 2' 'rho0 1000 998' > "$TMP/deck.txt";       check msph_rho0_unequal 3 "rho0"
msph_block 'phases 3' 'rho0 1000 1000' > "$TMP/deck.txt";      check msph_rho0_count 3 "rho0"
msph_block 'rho0 -1000' > "$TMP/deck.txt";                     check msph_rho0_negative 2 "rho0"
msph_block 'region 1 rect 0 5 0 1' > "$TMP/deck.txt";          check msph_region_rect_outside 2 "region"
msph_block 'phases 2' 'region 2 circle 0.1 2 0.5' > "$TMP/deck.txt"; check msph_region_circle_outside 3 "region"
msph_block 'region 1 rect -0.1 1 0 1' > "$TMP/deck.txt";       check msph_region_rect_negative 2 "region"
msph_block 'phases 2' 'region 3 rect 0 1 0 1' > "$TMP/deck.txt"; check msph_region_phase_gt_n 3 "region"
msph_block 'region 0 rect 0 1 0 1' > "$TMP/deck.txt";          check msph_region_phase_0 2 "region"
msph_block 'region 1 square 0 1 0 1' > "$TMP/deck.txt";        check msph_region_kind 2 "region"
msph_block 'region 1' > "$TMP/deck.txt";                       check msph_region_no_kind 2 "region"
msph_block 'region 1 rect 1 0.5 0 1' > "$TMP/deck.txt";        check msph_region_rect_reversed 2 "region"
msph_block 'region 1 circle 1 1 0' > "$TMP/deck.txt";          check msph_region_circle_r0 2 "region"
msph_block 'region 1 circle 1 1 0.5 0' > "$TMP/deck.txt";      check msph_region_circle_four 2 "region"
msph_block 'region 1 rect 0 1 0' > "$TMP/deck.txt";            check msph_region_rect_three 2 "region"
{ echo MICRO-SPH; for k in $(seq 33); do echo 'region 1 rect 0 1 0 1'; done; echo 'END MICRO-SPH'; cat "$TMP/good.txt"; } \
    > "$TMP/deck.txt";                                         check msph_region_33 34 "region"
msph_block 'END' > "$TMP/deck.txt";                            check msph_end_alone 2 "Micro-SPH block"
msph_block "sigma $(printf ' %.0s' $(seq 4100))1" > "$TMP/deck.txt"; check msph_long_line 2 "Micro-SPH block"
# END MICRO-SPH forgotten: the first legacy answer is taken as a keyword
{ echo MICRO-SPH; echo 'phases 2'; cat "$TMP/good.txt"; } > "$TMP/deck.txt"; check msph_no_end 3 "Micro-SPH block"
# END MICRO-SPH forgotten at the end of the input
printf 'MICRO-SPH\nphases 2\n\n# only the block\n' > "$TMP/deck.txt"; check msph_eof_in_block 5 "Micro-SPH block"
# an error in the legacy answers names the deck line (block lines counted)
msph_block 'phases 2' 'sigma 1' | awk 'NR==6 { sub(/^[^ \t]*/, "five") } { print }' \
    > "$TMP/deck.txt";                                         check msph_legacy_line 6 "kernel"

# ---- the geometry keywords of the Micro-SPH block: ceiling, cylinder,
# fluid_offset (box 4.0 x 4.0, dx = dz = 0.03: N = L = 133, N dx = L dz = 3.99;
# with a block of K lines the legacy answers move down by K + 2 lines)
msph_block 'ceiling' > "$TMP/deck.txt";                        check msph_ceiling_no_value 2 "ceiling"
msph_block 'ceiling 1e-3 2' > "$TMP/deck.txt";                 check msph_ceiling_two 2 "ceiling"
msph_block 'ceiling fast' > "$TMP/deck.txt";                   check msph_ceiling_text 2 "ceiling"
msph_block 'ceiling 0' 'ceiling 1' > "$TMP/deck.txt";          check msph_ceiling_twice 3 "ceiling"
# BC 1 (Monaghan) on line 13 + 3, its wall viscosity on line 14 + 3
msph_block 'ceiling 0' | awk 'NR==16 { sub(/^[^ \t]*/, "1") } NR==17 { $0 = "0.0     wall viscosity" } { print }' \
    > "$TMP/deck.txt";                                         check msph_ceiling_monaghan 2 "ceiling"
msph_block 'ceiling 0' | awk 'NR==23 { sub(/^[^ \t]*/, "0,0,1") } { print }' \
    > "$TMP/deck.txt";                                         check msph_ceiling_z_periodic 2 "ceiling"
msph_block 'cylinder 1 1' > "$TMP/deck.txt";                   check msph_cylinder_two_values 2 "cylinder"
msph_block 'cylinder 1 1 0.5 0.5' > "$TMP/deck.txt";           check msph_cylinder_four_values 2 "cylinder"
msph_block 'cylinder 1 a 0.5' > "$TMP/deck.txt";               check msph_cylinder_text 2 "cylinder"
msph_block 'cylinder 0.1 2 0.5' > "$TMP/deck.txt";             check msph_cylinder_outside_left 2 "cylinder"
msph_block 'cylinder 2 2 0.5' 'cylinder 2 3.8 0.3' > "$TMP/deck.txt"; check msph_cylinder_outside_top 3 "cylinder"
msph_block 'cylinder 3.6 2 0.4' > "$TMP/deck.txt";             check msph_cylinder_outside_right 2 "cylinder"
msph_block 'cylinder 2 2 0.02' > "$TMP/deck.txt";              check msph_cylinder_r_below_dx 2 "cylinder"
msph_block 'cylinder 2 2 -0.5' > "$TMP/deck.txt";              check msph_cylinder_r_negative 2 "cylinder"
{ echo MICRO-SPH; for k in 1 2 3 4 5 6 7 8 9; do echo "cylinder 0.$k 2 0.05"; done; echo 'END MICRO-SPH'; cat "$TMP/good.txt"; } \
    > "$TMP/deck.txt";                                         check msph_cylinder_9 10 "cylinder"
msph_block 'cylinder 2 2 0.5' | awk 'NR==16 { sub(/^[^ \t]*/, "1") } NR==17 { $0 = "0.0     wall viscosity" } { print }' \
    > "$TMP/deck.txt";                                         check msph_cylinder_monaghan 2 "cylinder"
msph_block 'fluid_offset 0.01' > "$TMP/deck.txt";              check msph_offset_one_value 2 "fluid_offset"
msph_block 'fluid_offset 0.04 0' > "$TMP/deck.txt";            check msph_offset_x_too_large 2 "fluid_offset"
msph_block 'sigma 1' 'fluid_offset 0 -0.031' > "$TMP/deck.txt"; check msph_offset_z_too_large 3 "fluid_offset"
msph_block 'fluid_offset 0 0' 'fluid_offset 0 0' > "$TMP/deck.txt"; check msph_offset_twice 3 "fluid_offset"
