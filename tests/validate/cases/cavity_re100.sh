# cavity_re100 (issue 6; thesis 3.1.2; spec microsph.md 6): lid-driven
# cavity at Re = 100, 39 x 39 particles, centreline velocities against
# Ghia, Ghia & Shin 1982, averaged over t U/l = 7.5 .. 10
run_decks cavity_re100 inputs/thesis/cavity_re100/cavity_re100.txt &&
  measure cavity_re100 cavity "$out/cavity_re100/cavity_re100" "$out/cavity_re100" \
    "$REPO/tests/validate/data/ghia1982_re100.tsv" &&
  plot cavity_re100
