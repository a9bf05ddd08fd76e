# interface_profiles (issue 6; thesis 3.3.1, Figs. 35-36; spec microsph.md 6):
# colour, |n|, curvature and |F| across the interface of the square drop of
# the finest droplet deck, first snapshot (after two steps)
run_decks interface_profiles inputs/thesis/interface_profiles/square_drop.txt &&
  measure interface_profiles profiles "$out/interface_profiles/square_drop" \
    "$out/interface_profiles" && plot interface_profiles
