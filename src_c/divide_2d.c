/* divide_2d.c -- cell of a particle: column and row from the differences
 * to the grid origin times 1/(2h), clamped to the last column when
 * x-periodic (spec algorithm.md 5.1, 17.15; twin of legacy_f/divide_2D.f). */
#include "divide_2d.h"

int divide_2d(struct sph_state *s, int n_start, int n_end, int ikind)
{
    const struct sph_grid_r *gr = s->gr;
    float o2h = s->cr->one_over_2h;
    int ncx = s->gi->ncx, periodic = s->ii->i_periodicOBs[0] == 1;
    for (int k = n_start; k <= n_end; k++) {
        if (s->iflag[k] == 0)
            continue;
        float dxp = (float)(s->xp[k] - gr->xmin);
        float dzp = (float)(s->zp[k] - gr->zmin);
        int icell = (int)(dxp * o2h) + 1;
        int kcell = (int)(dzp * o2h) + 1;
        if (periodic && icell > ncx)
            icell = ncx;
        int ii = icell + (kcell - 1) * ncx;
        if (ii < 1 || ii > s->gi->nct)
            return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "cells",
                                  "particle %d at (%g, %g) falls in cell %d "
                                  "outside the grid 1..%d",
                                  k, (double)s->xp[k], (double)s->zp[k], ii,
                                  s->gi->nct);
        int *cnt = sph_nc(s, ii, ikind);
        if (*cnt >= s->nplink) {
            int st = sph_cells_reserve(s, s->nct_cap, s->nplink + 1);
            if (st != MSPH_OK)
                return msph_error_set(&s->err, st, NULL, 0, "cells",
                                      "cell %d already holds %d particles "
                                      "of one kind (legacy limit); "
                                      "particle %d",
                                      ii, s->nplink, k);
            cnt = sph_nc(s, ii, ikind);
        }
        *cnt = *cnt + 1;
        sph_cell_list(s, ii, ikind)[*cnt] = k;
    }
    return MSPH_OK;
}
