# parallel_plates (issue 6): thesis 3.4.1, Fig. 42, Table 6 (spec
# microsph.md 6): a square drop between two plates, sigma = 0, g = 0, wall
# adhesion beta = 0 (common), 2, 5, 10 with both adhesion models; final at
# 5 s; the receding interface's radius must decrease as beta rises
# (tests/validate/thesis_parallel_plates.c)
pp=inputs/thesis/parallel_plates
pp_runs="beta0 m1_beta2 m1_beta5 m1_beta10 m2_beta2 m2_beta5 m2_beta10"
run_decks parallel_plates $(for r in $pp_runs; do echo $pp/$r.txt; done) &&
  measure parallel_plates parallel_plates "$out/parallel_plates" \
    $(for r in $pp_runs; do echo "$out/parallel_plates/$r"; done) &&
  plot parallel_plates
