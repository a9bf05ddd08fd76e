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

/* gen_size.c: the particles a deck asks for, counted before they are
 * made (issue 17 item 8; docs/robustness.md "Generator size") */
/* the generator's particle arrays (gen_state.h: 2 doubles, 7 floats,
 * 3 ints, 1 int64) while they grow by doubling, about twice their size */
#define GEN_BYTES_PER_PARTICLE 128.0
/* one IPART line: 7 fields of 16 characters and the newline */
#define GEN_IPART_BYTES_PER_PARTICLE 113.0
/* from this many particles on, the estimate is printed */
#define GEN_SIZE_ANNOUNCE 1.0e6

/* n, an upper bound of the particles the answer of deck line `line`
 * (item `item`) will make, added to those made so far; prints the estimate
 * from GEN_SIZE_ANNOUNCE particles on, and refuses (MSPH_ELIMIT) an
 * estimate whose memory or IPART does not fit this machine, unless the
 * environment has MSPH_GEN_LARGE=1 */
int gen_size_check(struct gen_state *g, double n, int line, const char *item);

#endif /* MSPH_GEN_CHECKS_H */
