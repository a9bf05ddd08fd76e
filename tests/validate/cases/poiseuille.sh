# poiseuille (issue 6; thesis 3.1.1; spec microsph.md 6): start-up of the
# body-force driven flow between two plates, 20 x 40 particles, against the
# series solution (thesis Eq. 31, sign corrected) with the L2 norm of
# thesis Eq. 32, at t = 0.05 s and t = 1 s
run_decks poiseuille inputs/thesis/poiseuille/poiseuille.txt &&
  measure poiseuille poiseuille "$out/poiseuille/poiseuille" "$out/poiseuille" &&
  plot poiseuille
