/* body_square_2d.c -- the particles of a square floating body
 * (legacy_f/gen/body_square_2D.f; spec particle-generation.md 4,
 * "Floating body, square"): one single layer, four sides (left up, top
 * right, right down, bottom back left) with single running coordinates
 * on the dx, dz grid, the sums in double and rounded; each point rotated
 * about the body's centre (body_point_2d).  Monaghan links: each side its
 * own chain with self-linked ends. */
#include "fortran_intrinsics.h"
#include "gen_msg.h"
#include "gen_particles.h"

#include <math.h>

int body_square_2d(struct gen_state *g, const struct gen_body *b, float xbl,
                   float zbl, float X, float Z, float theta)
{
    double dx = g->dx, dz = g->dz;
    int N1 = fort_nint_r8(xbl / dx) + 1, N2 = fort_nint_r8((xbl + X) / dx) + 1;
    int L1 = fort_nint_r8(zbl / dz) + 1, L2 = fort_nint_r8((zbl + Z) / dz) + 1;
    float cs = cosf(theta), sn = sinf(theta);
    float x = (float)((N1 - 1) * dx), z = (float)((L1 - 1) * dz);
    int k, ia;

    if (z < zbl)
        z = zbl;
    z = (float)(z - dz);
    /* left side, upwards */
    ia = g->np + 1;
    for (k = L1; k <= L2; k++) {
        z = (float)(z + dz);
        GEN_TRY(body_point_2d(g, b, x, z, b->xc, b->zc, cs, sn));
    }
    link_chain_2d(g, ia, g->np, 1);
    /* top, to the right */
    ia = g->np + 1;
    x = (float)(x - dx);
    for (k = N1; k <= N2; k++) {
        x = (float)(x + dx);
        GEN_TRY(body_point_2d(g, b, x, z, b->xc, b->zc, cs, sn));
    }
    link_chain_2d(g, ia, g->np, 1);
    /* right side, downwards */
    ia = g->np + 1;
    z = (float)(z + dz);
    for (k = L1; k <= L2; k++) {
        z = (float)(z - dz);
        GEN_TRY(body_point_2d(g, b, x, z, b->xc, b->zc, cs, sn));
    }
    link_chain_2d(g, ia, g->np, 1);
    /* bottom, back to the left */
    ia = g->np + 1;
    x = (float)(x + dx);
    for (k = N1; k <= N2; k++) {
        x = (float)(x - dx);
        GEN_TRY(body_point_2d(g, b, x, z, b->xc, b->zc, cs, sn));
    }
    link_chain_2d(g, ia, g->np, 1);
    return MSPH_OK;
}
