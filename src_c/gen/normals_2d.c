/* normals_2d.c -- normals of the Monaghan boundary particles for
 * NORMALS.init (legacy_f/gen/normals_2D.f; spec particle-generation.md
 * 3.2 and 8).  P = previous, Q = next neighbour; a link to the particle
 * itself is replaced by the mirror image of the other neighbour (formed in
 * double, then rounded).  Positions rounded to single;
 * d = (Q - i) + (i - P), n = (-d_z, d_x)/|d|, all in single. */
#include <math.h>
#include <stdlib.h>

#include "gen_msg.h"
#include "gen_particles.h"

int normals_2d(struct gen_state *g)
{
    int i, ip, iq;
    float xi, zi, xpp, zpp, xq, zq, ddx, ddz, rn;

    free(g->xnb);
    free(g->znb);
    g->xnb = malloc(((size_t)g->nb + 1) * sizeof *g->xnb);
    g->znb = malloc(((size_t)g->nb + 1) * sizeof *g->znb);
    if (g->xnb == NULL || g->znb == NULL)
        return gen_fail(g, MSPH_ENOMEM, g->ln_dxdz,
                        "box size and particle spacing",
                        "out of memory for the boundary normals");
    for (i = 1; i <= g->nb; i++) {
        ip = g->iprev[i];
        iq = g->inext[i];
        xi = (float)g->xp[i];
        zi = (float)g->zp[i];
        if (ip != i) {
            xpp = (float)g->xp[ip];
            zpp = (float)g->zp[ip];
        } else {
            xpp = (float)(2.f * g->xp[i] - g->xp[iq]);
            zpp = (float)(2.f * g->zp[i] - g->zp[iq]);
        }
        if (iq != i) {
            xq = (float)g->xp[iq];
            zq = (float)g->zp[iq];
        } else {
            xq = (float)(2.f * g->xp[i] - g->xp[ip]);
            zq = (float)(2.f * g->zp[i] - g->zp[ip]);
        }
        ddx = (xq - xi) + (xi - xpp);
        ddz = (zq - zi) + (zi - zpp);
        rn = sqrtf(ddx * ddx + ddz * ddz);
        if (rn > 0.f) {
            g->xnb[i] = -ddz / rn;
            g->znb[i] = ddx / rn;
        } else {
            g->xnb[i] = 0.f;
            g->znb[i] = 0.f;
        }
    }
    return MSPH_OK;
}
