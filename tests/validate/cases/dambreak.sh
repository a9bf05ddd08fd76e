# dambreak (issue 6; thesis sec. 3.2.2.1; spec microsph.md 6): collapse of
# a water column, the SPHysics Case1 geometry, front against Martin & Moyce
# 1952 (n^2 = 2); about 35 s on one core
run_decks dambreak inputs/thesis/dambreak/dambreak.txt &&
  measure dambreak dambreak "$out/dambreak/dambreak" "$out/dambreak" \
    "$REPO/tests/validate/data/martin_moyce1952_n2_2.tsv" &&
  plot dambreak
