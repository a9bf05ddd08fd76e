/* gen_checks.h -- the consistency checks of the generator (spec
 * particle-generation.md 7, deck-format.md 5) and the sort they use. */
#ifndef MSPH_GEN_CHECKS_H
#define MSPH_GEN_CHECKS_H

#include <stdint.h>

#include "gen_state.h"

/* check_position_2d.c: particles per 2h cell (more than 50: legacy stop)
 * and close pairs (a warning) */
int check_position_2d(struct gen_state *g);

/* sort_keys.c: heap sort of key[1..n] ascending, idx carried along */
void sort_keys(int n, int64_t *key, int *idx);

/* ifind.c: first position of k in the ascending key[1..n] (n+1 if k is
 * larger than every key) */
int ifind(int n, const int64_t *key, int64_t k);

/* timestep_checks_2d.c: the Courant and viscous time-step limits (log) */
void timestep_checks_2d(struct gen_state *g);

#endif /* MSPH_GEN_CHECKS_H */
