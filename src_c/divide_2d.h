/* divide_2d.h -- appends particles to the cell lists (twin of
 * legacy_f/divide_2D.f; spec algorithm.md 5.1, 17.15). */
#ifndef MSPH_DIVIDE_2D_H
#define MSPH_DIVIDE_2D_H

#include "sph_state.h"

/* particles n_start..n_end in the domain go to the lists of kind ikind
 * (1 boundary, 2 fluid) in ascending order.  A cell outside the grid is
 * MSPH_ERUN; a full cell is MSPH_ELIMIT with the legacy capacity, and
 * makes the lists grow in msph. */
int divide_2d(struct sph_state *s, int n_start, int n_end, int ikind);

#endif /* MSPH_DIVIDE_2D_H */
