/* cell_pairs_2d.h -- visits the neighbour pairs of the cell lists in the
 * legacy order, which fixes the summation order and so the bits (twin of
 * legacy_f/cell_pairs_2D.f; spec algorithm.md 5.2, 12). */
#ifndef MSPH_CELL_PAIRS_2D_H
#define MSPH_CELL_PAIRS_2D_H

#include "sph_state.h"

/* iwhat: 1 force evaluation, 2 Shepard filter, 3 and 4 the MLS passes,
 * 5 colour, 6 normal, 7 curvature, 8 adhesion and cohesion (Micro-SPH) */
void cell_pairs_2d(struct sph_state *s, int iwhat);

#endif /* MSPH_CELL_PAIRS_2D_H */
