# droplet (issue 6; thesis 3.3.2, Figs. 38-39; spec microsph.md 6): a square
# drop of side L relaxes to a disc; its diameter against time at dx = L/20,
# L/30, L/40, and the final diameter of the finest run against 2L/sqrt(pi)
# (docs/validation.md).  Order: the longest run starts second, so that the
# two jobs overlap.
run_decks droplet inputs/thesis/droplet/d20.txt inputs/thesis/droplet/d30.txt \
    inputs/thesis/droplet/d40.txt &&
  measure droplet droplet "$out/droplet" "$out/droplet/d20" "$out/droplet/d30" \
    "$out/droplet/d40" && plot droplet
