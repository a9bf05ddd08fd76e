/* cell_grid.h -- the size of the cell grid, checked before it is formed
 * (issue 17, "a cell grid out of proportion to the particle count";
 * spec algorithm.md 2 and 11 give the grid itself).  The spans in cells of
 * side 2h are the legacy's single-precision products; a span that is not
 * finite or reaches SPH_GRID_SPAN_MAX cells would overflow the integer
 * conversion, so it is refused before any integer is formed, and the cell
 * count is formed in 64 bits.  In msph's dynamic mode (no legacy limits)
 * a grid of more than SPH_GRID_CELLS_PER_PARTICLE cells per particle (and
 * more than SPH_GRID_CELLS_FLOOR cells) is refused: a particle far from
 * the others, not a grid anyone meant.  Used by getdata_2d (the initial
 * grid) and check_limits_2d (the rows added as the fluid rises); twins in
 * legacy_f/getdata_2D.f and check_limits_2D.f. */
#ifndef MSPH_CELL_GRID_H
#define MSPH_CELL_GRID_H

#include "sph_state.h"

/* 2^24: beyond it a float no longer counts cells one by one */
#define SPH_GRID_SPAN_MAX 16777216.0f
#define SPH_GRID_CELLS_PER_PARTICLE 16
#define SPH_GRID_CELLS_FLOOR 1048576

/* 1 when a span in cells (a float product) may become an int (NaN fails) */
static inline int sph_grid_span_ok(float span)
{
    return span >= 0.0f && span < SPH_GRID_SPAN_MAX;
}

/* the most cells the grid may have: the legacy limit, or in dynamic mode
 * the proportion to the particle count */
static inline long long sph_grid_cells_max(const struct sph_state *s)
{
    if (!s->dynamic)
        return s->nct_cap;
    long long n = (long long)SPH_GRID_CELLS_PER_PARTICLE * s->ii->np;
    return n > SPH_GRID_CELLS_FLOOR ? n : SPH_GRID_CELLS_FLOOR;
}

/* the particle of i1..i2 farthest from their mean along x (axis 0) or z
 * (axis 1): the one a message names when the span is too large */
static inline int sph_grid_outlier(const struct sph_state *s, int i1, int i2,
                                   int axis)
{
    const xz_t *c = axis == 0 ? s->xp : s->zp;
    double mean = 0.0, far = -1.0;
    int best = i1;
    for (int i = i1; i <= i2; i++)
        mean += (double)c[i] / (double)(i2 - i1 + 1);
    for (int i = i1; i <= i2; i++) {
        double d = (double)c[i] - mean;
        d = d < 0.0 ? -d : d;
        if (!(d <= far)) {
            far = d;
            best = i;
        }
    }
    return best;
}

#endif
