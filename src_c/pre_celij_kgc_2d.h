/* pre_celij_kgc_2d.h -- neighbour-cell visit (j1, j2) of the KGC matrix
 * pass, every particle pair the force evaluation visits (twin of
 * legacy_f/pre_celij_KGC_2D.f; spec riemann-and-corrections.md 3.1,
 * algorithm.md 5.2). */
#ifndef MSPH_PRE_CELIJ_KGC_2D_H
#define MSPH_PRE_CELIJ_KGC_2D_H

#include "sph_state.h"

void pre_celij_kgc_2d(struct sph_state *s, int j1, int j2, int kind_p1,
                      int ini_kind_p2, int lx2);

#endif /* MSPH_PRE_CELIJ_KGC_2D_H */
