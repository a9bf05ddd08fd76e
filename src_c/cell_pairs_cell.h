/* cell_pairs_cell.h -- the neighbour-cell visits of one cell in a pass:
 * east, north, north-west, north-east, in this order (spec algorithm.md
 * 5.2, 12).  Written once for the serial visit of every cell
 * (cell_pairs_2d) and the threaded one (cell_pairs_threads_2d). */
#ifndef MSPH_CELL_PAIRS_CELL_H
#define MSPH_CELL_PAIRS_CELL_H

#include "celij_2d.h"
#include "sph_state.h"

/* the visits of cell (lx, lz), j1 = lx + (lz - 1) ncx, which holds
 * particles of kind kind_p1 */
static inline void cell_pairs_cell(struct sph_state *s, int iwhat, int lx,
                                   int lz, int kind_p1, int ini_kind_p2)
{
    int ncx = s->gi->ncx, ncz = s->gi->ncz;
    int j1 = lx + (lz - 1) * ncx;
    int lx2 = lx + 1;
    if (lx2 <= ncx)
        celij_2d(s, iwhat, j1, j1 + 1, kind_p1, ini_kind_p2, lx2);
    if (lz < ncz) {
        int j2 = j1 + ncx;
        celij_2d(s, iwhat, j1, j2, kind_p1, ini_kind_p2, lx2);
        if (lx > 1)
            celij_2d(s, iwhat, j1, j2 - 1, kind_p1, ini_kind_p2, lx2);
        if (lx2 <= ncx)
            celij_2d(s, iwhat, j1, j2 + 1, kind_p1, ini_kind_p2, lx2);
    }
}

#endif /* MSPH_CELL_PAIRS_CELL_H */
