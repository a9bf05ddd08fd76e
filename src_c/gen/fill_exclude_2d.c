/* fill_exclude_2d.c -- the object exclusion test of a fluid candidate
 * (spec particle-generation.md 5; moving-boundaries.md 8.3, 8.5):
 *   - BEACH with a wavemaker: left out unless x > X(z) + dx/2, X of the
 *     LAST wavemaker entered (a BOX makes no such test: the legacy flag
 *     has been overwritten by the last "another wavemaker?" answer, G14);
 *   - when the last obstacle entered was a trapezoid: each trapezoid in
 *     entry order, by the x interval the point falls in, left out when it
 *     lies less than 1.25 dz above the down-slope face (typed corner z3),
 *     0.75 dz above the first dz level above the top, or 0.75 dz above the
 *     up-slope face;
 *   - the sliding wedge: left out when x lies in [x1 - dx/4, x2 + dx/4]
 *     and z <= top + dz/2;
 *   - each floating body: the point in the body frame (rotated back by
 *     the body angle about the body's rotation centre) left out when
 *     inside the outline enlarged by 0.99 dx, 0.99 dz. */
#include <math.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_particles.h"

/* 1 when (x, z) lies inside floating body b enlarged by 0.99 dx, dz */
static int in_body(const struct gen_state *g, const struct gen_body *b,
                   double x, double z)
{
    float a = (float)(x - b->xr), c = (float)(z - b->zr);
    float xq = a * b->cs + c * b->sn, zq = -a * b->sn + c * b->cs;
    float ex = (float)(0.99f * g->dx), ez = (float)(0.99f * g->dz);
    if (b->type == 1)
        return fabsf(xq) < 0.5f * b->sx + ex && fabsf(zq) < 0.5f * b->sz + ez;
    /* Antifer, frame of the snapped bottom-left corner: the references
     * (G17, G19) drop the points of the bottom x height rectangle
     * enlarged by 0.99 dx, 0.99 dz, the sloping sides play no part */
    return xq > -ex && xq < b->sx + ex && zq > -ez && zq < b->sz + ez;
}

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
    if (g->iw2 >= g->iw1 && x >= g->wx1 - g->dx / 4.f &&
        x <= g->wx2 + g->dx / 4.f && z <= g->wztop + g->dz / 2.f)
        return 1;
    for (int k = 0; k < g->nbody; k++)
        if (in_body(g, &g->bodies[k], x, z))
            return 1;
    return 0;
}
