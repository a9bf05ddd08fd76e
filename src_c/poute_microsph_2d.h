/* poute_microsph_2d.h -- the Micro-SPH side file of a snapshot (twin of
 * legacy_f/poute_microsph_2D.f; spec microsph.md 5). */
#ifndef MSPH_POUTE_MICROSPH_2D_H
#define MSPH_POUTE_MICROSPH_2D_H

#include "sph_state.h"

/* CPART_<ngrab> (ikind 1), CDETPART_<ngrabdet> (2), CEPART (3) */
int poute_microsph_2d(struct sph_state *s, int ikind);

#endif /* MSPH_POUTE_MICROSPH_2D_H */
