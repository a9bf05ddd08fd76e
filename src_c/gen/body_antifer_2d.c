/* body_antifer_2d.c -- the particles of an Antifer floating body, a
 * symmetric trapezoid block (legacy_f/gen/body_antifer_2D.f; spec
 * particle-generation.md 4, "Floating body, Antifer", and deck-format.md
 * 5 for the snapped sizes): four faces, the sloping left side from the
 * snapped bottom-left corner up (x advancing by r bottom / (k2 - k1) per
 * row, r = (1 - top/bottom)/2 of the typed sizes), the top to the right,
 * the sloping right side down, the bottom back to the left; single
 * running coordinates, each point rotated about the snapped corner
 * (body_point_2d).  Monaghan links: each face its own chain with
 * self-linked ends. */
#include "fortran_intrinsics.h"
#include "gen_msg.h"
#include "gen_particles.h"

#include <math.h>

int body_antifer_2d(struct gen_state *g, const struct gen_body *b, float xbl,
                    float zbl, float bot, float top, float hgt, float theta)
{
    double dx = g->dx, dz = g->dz;
    float r = 0.5f * (1.f - top / bot);
    int ib1 = fort_nint_r8(xbl / dx);
    int it1 = fort_nint_r8((xbl + r * bot) / dx);
    int it2 = fort_nint_r8((xbl + bot - r * bot) / dx);
    int k1 = fort_nint_r8(zbl / dz), k2 = fort_nint_r8((zbl + hgt) / dz);
    float cs = cosf(theta), sn = sinf(theta);
    float x0 = (float)(ib1 * dx), z0 = (float)(k1 * dz);
    float step = r * bot / (float)(k2 - k1);
    float x = x0, z = z0;
    int k, ia, nbot;

    /* left face, upwards */
    ia = g->np + 1;
    x = x - step;
    z = (float)(z - dz);
    for (k = k1; k <= k2; k++) {
        x = x + step;
        z = (float)(z + dz);
        GEN_TRY(body_point_2d(g, b, x, z, x0, z0, cs, sn));
    }
    link_chain_2d(g, ia, g->np, 1);
    /* top, to the right */
    ia = g->np + 1;
    x = (float)(x - dx);
    for (k = it1; k <= it2; k++) {
        x = (float)(x + dx);
        GEN_TRY(body_point_2d(g, b, x, z, x0, z0, cs, sn));
    }
    link_chain_2d(g, ia, g->np, 1);
    /* right face, downwards */
    ia = g->np + 1;
    x = x - step;
    z = (float)(z + dz);
    for (k = k1; k <= k2; k++) {
        x = x + step;
        z = (float)(z - dz);
        GEN_TRY(body_point_2d(g, b, x, z, x0, z0, cs, sn));
    }
    link_chain_2d(g, ia, g->np, 1);
    /* bottom, back to the left: as many points as dx spacings fit
     * between the right face's foot and the corner, plus one */
    ia = g->np + 1;
    nbot = fort_nint_r8((x - x0) / dx) + 1;
    x = (float)(x + dx);
    for (k = 1; k <= nbot; k++) {
        x = (float)(x - dx);
        GEN_TRY(body_point_2d(g, b, x, z, x0, z0, cs, sn));
    }
    link_chain_2d(g, ia, g->np, 1);
    return MSPH_OK;
}
