# static_disc (issue 5): colour, normals and curvature of a two-fluid disc,
# first snapshot (spec microsph.md 2, static checks)
run_decks static_disc inputs/microsph/static_disc.txt &&
  measure static_disc disc "$out/static_disc/static_disc" "$out/static_disc" && plot static_disc
