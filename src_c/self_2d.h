/* self_2d.h -- one same-cell visit, dispatched like celij_2d (twin of
 * legacy_f/self_2D.f). */
#ifndef MSPH_SELF_2D_H
#define MSPH_SELF_2D_H

#include "sph_state.h"

void self_2d(struct sph_state *s, int iwhat, int j1, int kind_p1,
             int ini_kind_p2);

#endif /* MSPH_SELF_2D_H */
