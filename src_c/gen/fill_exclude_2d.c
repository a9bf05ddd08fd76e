/* fill_exclude_2d.c -- the object exclusion test of a fluid candidate
 * (spec particle-generation.md 5; moving-boundaries.md 8.3, 8.5):
 *   - BEACH with a wavemaker: left out unless x > X(z) + dx/2, X of the
 *     LAST wavemaker entered (a BOX makes no such test: the legacy flag
 *     has been overwritten by the last "another wavemaker?" answer, G14);
 *   - when the last obstacle entered was a trapezoid: each trapezoid in
 *     entry order, by the x interval the point falls in, left out when it
 *     lies less than 1.25 dz above the down-slope face (typed corner z3),
 *     0.75 dz above the first dz level above the top, or 0.75 dz above the
 *     up-slope face. */
#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_particles.h"

int fill_exclude_2d(const struct gen_state *g, double x, double z)
{
    double dz = g->dz;
    if (g->i_geometry == 2 && g->iopt_wavemaker == 1 && g->nwm > 0 &&
        !(x > paddle_x_2d(&g->wms[g->nwm - 1], z) + g->dx / 2.f))
        return 1;
    if (g->last_trap)
        for (int t = 0; t < g->ntrap; t++) {
            const float *c = g->trap[t];
            float zf;
            if (x >= c[6])
                continue;
            if (x >= c[4]) {
                zf = (float)(c[5] + (x - c[4]) * g->trap_s3[t]);
                if (z < zf + (0.75f + 0.5f) * dz)
                    return 1;
            } else if (x >= c[2]) {
                zf = (float)((fort_int_r8(c[3] / dz) + 1) * dz);
                if (z < zf + 0.75f * dz)
                    return 1;
            } else if (x >= c[0]) {
                zf = (float)(c[1] + (x - c[0]) * g->trap_s1[t]);
                if (z < zf + 0.75f * dz)
                    return 1;
            }
        }
    return 0;
}
