/* check_limits_wrap_2d.c -- the wrap is summed in double and rounded to
 * single, also for double XZ (spec algorithm.md 17.15; twin of
 * legacy_f/check_limits_wrap_2D.f). */
#include "check_limits_wrap_2d.h"

void check_limits_wrap_2d(struct sph_state *s, int i)
{
    const struct sph_grid_d *gd = s->gd;
    float sx;
    if (s->xp[i] > s->gr->xmax_container)
        sx = (float)((s->xp[i] - gd->xmax_container_double) +
                     gd->xmin_container_double);
    else
        sx = (float)(gd->xmax_container_double -
                     (gd->xmin_container_double - s->xp[i]));
    s->xp[i] = sx;
}
