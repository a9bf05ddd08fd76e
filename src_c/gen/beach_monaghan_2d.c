/* beach_monaghan_2d.c -- the BEACH container with Monaghan BC
 * (legacy_f/gen/beach_Monaghan_2D.f; spec moving-boundaries.md 8.6):
 * N = nint(vlx/dx), L = nint(vlz/dz), one layer, each segment its own
 * open polyline (link_chain_2d): the left wall (only when no wavemaker
 * was announced; linked as in a BOX, backward); the right wall k0r .. L
 * (forward); the flat floor i = 0 .. M1, M1 = int(vlx1/dx), at z = 0
 * (forward); the slope i = M1+1 .. N at ((i - M1 - 1) dx) tan(beta)
 * (forward). */
#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int beach_monaghan_2d(struct gen_state *g)
{
    int i, k, N, M1, L, ia;
    double dx = g->dx, dz = g->dz;
    float t = g->tan_beta;

    N = g->ncx;
    L = g->ncz;
    if (g->iopt_wavemaker != 1) {
        gen_log_list(g, "ci", " left wall starts at ", g->np + 1);
        ia = g->np + 1;
        for (k = 0; k <= L; k++)
            GEN_TRY(add_particle(g, 0.0, k * dz));
        link_chain_2d(g, ia, g->np, -1);
    }
    gen_log_list(g, "ci", " right wall starts at ", g->np + 1);
    ia = g->np + 1;
    for (k = g->k0r; k <= L; k++)
        GEN_TRY(add_particle(g, N * dx, k * dz));
    link_chain_2d(g, ia, g->np, 1);
    gen_log_list(g, "ci", " bottom starts at ", g->np + 1);
    M1 = fort_int_r8(g->vlx1 / dx);
    ia = g->np + 1;
    for (i = 0; i <= M1; i++)
        GEN_TRY(add_particle(g, i * dx, 0.0));
    link_chain_2d(g, ia, g->np, 1);
    gen_log_list(g, "ci", " slope starts at ", g->np + 1);
    ia = g->np + 1;
    for (i = M1 + 1; i <= N; i++)
        GEN_TRY(add_particle(g, i * dx, ((i - M1 - 1) * dx) * t));
    link_chain_2d(g, ia, g->np, 1);
    g->nbf = g->np;
    return MSPH_OK;
}
