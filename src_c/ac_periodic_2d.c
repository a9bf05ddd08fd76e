/* ac_periodic_2d.c -- three loops in the legacy order: last column to
 * the first column of the same row, then of the next row (rows
 * 1..ncz-1); the top-right cell to the first column of its row; the first
 * column to the last column of the next row (spec algorithm.md 12; twin of
 * legacy_f/ac_periodic_2D.f). */
#include "ac_periodic_2d.h"

#include "celij_2d.h"

void ac_periodic_2d(struct sph_state *s, int iwhat, int kind_p1,
                    int ini_kind_p2)
{
    int ncx = s->gi->ncx, ncz = s->gi->ncz;
    int lx2 = ncx + 1;
    for (int lz = 1; lz <= ncz - 1; lz++) {
        int j1 = ncx + (lz - 1) * ncx;
        if (*sph_nc(s, j1, kind_p1) > 0) {
            celij_2d(s, iwhat, j1, j1 + 1 - ncx, kind_p1, ini_kind_p2, lx2);
            celij_2d(s, iwhat, j1, j1 + 1, kind_p1, ini_kind_p2, lx2);
        }
    }
    int j1 = ncx * ncz;
    if (*sph_nc(s, j1, kind_p1) > 0)
        celij_2d(s, iwhat, j1, j1 + 1 - ncx, kind_p1, ini_kind_p2, lx2);
    lx2 = 2;
    for (int lz = 1; lz <= ncz - 1; lz++) {
        j1 = 1 + (lz - 1) * ncx;
        if (*sph_nc(s, j1, kind_p1) > 0)
            celij_2d(s, iwhat, j1, j1 + 2 * ncx - 1, kind_p1, ini_kind_p2, lx2);
    }
}
