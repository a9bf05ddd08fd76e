/* periodicitycorrection_2d.h -- x-periodic correction of a pair
 * separation in a neighbour visit (twin of
 * legacy_f/periodicityCorrection_2D.f; spec algorithm.md 12, 17.9). */
#ifndef MSPH_PERIODICITYCORRECTION_2D_H
#define MSPH_PERIODICITYCORRECTION_2D_H

#include "sph_state.h"

/* drx = x_i - x_j of a visit whose column flag is lx2 (column of the
 * visiting cell plus one); corrected in place */
void periodicitycorrection_2d(const struct sph_state *s, int i, int j,
                              xz_t *drx, int lx2);

#endif /* MSPH_PERIODICITYCORRECTION_2D_H */
