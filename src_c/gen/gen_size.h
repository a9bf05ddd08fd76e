/* gen_size.h -- the particles a deck asks for, counted before they are
 * made (issue 17 item 8; docs/robustness.md "Generator size") */
#ifndef MSPH_GEN_SIZE_H
#define MSPH_GEN_SIZE_H

#include "gen_state.h"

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

#endif
