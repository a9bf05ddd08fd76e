# drop_on_surface (issue 6): thesis 3.3.3, Fig. 41 (spec microsph.md 6): a
# single-phase drop falls 0.5 m onto the floor, sigma = 100, 500, 1000,
# 5000; final shapes at 5 s; the spread width must decrease as sigma rises
# (tests/validate/thesis_drop_on_surface.c)
dos=inputs/thesis/drop_on_surface
run_decks drop_on_surface $dos/sigma100.txt $dos/sigma500.txt $dos/sigma1000.txt $dos/sigma5000.txt &&
  measure drop_on_surface drop_on_surface "$out/drop_on_surface" \
    "$out/drop_on_surface/sigma100" "$out/drop_on_surface/sigma500" \
    "$out/drop_on_surface/sigma1000" "$out/drop_on_surface/sigma5000" &&
  plot drop_on_surface
