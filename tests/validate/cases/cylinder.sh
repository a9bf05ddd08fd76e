# cylinder (issue 6; thesis sec. 3.2.1.1; spec microsph.md 6): Stokes flow
# around a cylinder in an x-periodic channel (Morris et al. 1997
# parameters), drag on the boundary against the body force at steady state;
# about 4.5 min on one core (7500 s, 18500 steps, 2976 particles)
run_decks cylinder inputs/thesis/cylinder/cylinder.txt &&
  measure cylinder cylinder "$out/cylinder/cylinder" "$out/cylinder" && plot cylinder
