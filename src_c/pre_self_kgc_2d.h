/* pre_self_kgc_2d.h -- same-cell visit of cell j1 of the KGC matrix pass:
 * boundary-fluid pairs (kind_p1 = 1) or fluid pairs (kind_p1 = 2) (twin of
 * legacy_f/pre_self_KGC_2D.f; spec riemann-and-corrections.md 3.1). */
#ifndef MSPH_PRE_SELF_KGC_2D_H
#define MSPH_PRE_SELF_KGC_2D_H

#include "sph_state.h"

void pre_self_kgc_2d(struct sph_state *s, int j1, int kind_p1, int ini_kind_p2);

#endif /* MSPH_PRE_SELF_KGC_2D_H */
