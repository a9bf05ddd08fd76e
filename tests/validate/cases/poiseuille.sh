# poiseuille (issue 6; thesis 3.1.1; spec microsph.md 6; issue 16: the
# wall_treatment walls and the 40 x 80 refinement): start-up of the
# body-force driven flow between two plates, 20 x 40 and 40 x 80
# particles, against the series solution (thesis Eq. 31, sign corrected)
# with the L2 norm of thesis Eq. 32, at t = 0.05 s and t = 1 s
run_decks poiseuille inputs/thesis/poiseuille/poiseuille.txt inputs/thesis/poiseuille/poiseuille_40x80.txt &&
  measure poiseuille poiseuille "$out/poiseuille/poiseuille" "$out/poiseuille" "$out/poiseuille/poiseuille_40x80" &&
  plot poiseuille
