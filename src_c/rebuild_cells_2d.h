/* rebuild_cells_2d.h -- cell lists for one force evaluation (twin of
 * legacy_f/rebuild_cells_2D.f; spec algorithm.md 5.1). */
#ifndef MSPH_REBUILD_CELLS_2D_H
#define MSPH_REBUILD_CELLS_2D_H

#include "sph_state.h"

int rebuild_cells_2d(struct sph_state *s);

#endif /* MSPH_REBUILD_CELLS_2D_H */
