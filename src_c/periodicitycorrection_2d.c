/* periodicitycorrection_2d.c -- the separation across the x-periodic
 * boundary, summed in double and rounded to single also for double XZ
 * (spec algorithm.md 17.9; twin of legacy_f/periodicityCorrection_2D.f). */
#include "periodicitycorrection_2d.h"

void periodicitycorrection_2d(const struct sph_state *s, int i, int j,
                              xz_t *drx, int lx2)
{
    const struct sph_grid_d *gd = s->gd;
    float four_h = s->cr->four_h;
    if (lx2 > s->gi->ncx && *drx > four_h) {
        float sdrx = (float)((gd->xmax_container_double - s->xp[i]) +
                             (s->xp[j] - gd->xmin_container_double));
        *drx = -sdrx;
    } else if (lx2 < 3 && *drx < -four_h) {
        float sdrx = (float)((s->xp[i] - gd->xmin_container_double) +
                             (gd->xmax_container_double - s->xp[j]));
        *drx = sdrx;
    }
}
