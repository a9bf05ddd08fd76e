/* beach_dalrymple_2d.c -- the BEACH container with Dalrymple BC
 * (legacy_f/gen/beach_Dalrymple_2D.f; spec moving-boundaries.md 8.6,
 * particle-generation.md 5.2): N = nint(vlx/dx), N1 = nint(vlx1/dx),
 * L = nint(vlz/dz), two staggered layers each, in this order: the left
 * wall (only when no wavemaker was announced) as in a BOX; the right wall
 * at N dx from k0r (the slope top, beach_2d); the flat floor, inner
 * i = 1 .. N1-1, outer i = 0 .. N1-1; the slope, inner i = N1+1 .. N-1 at
 * ((i - N1) dx) tan(beta), outer i = N1 .. N-1 half a spacing right of
 * and below the inner height of column i.  (The Fortran makes the slope
 * only for beta > 0; the C makes it for beta = 0 too.) */
#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int beach_dalrymple_2d(struct gen_state *g)
{
    int i, k, N, N1, L;
    double dx = g->dx, dz = g->dz;
    float t = g->tan_beta;

    N = g->ncx;
    L = g->ncz;
    N1 = fort_nint_r8(g->vlx1 / dx);
    if (g->iopt_wavemaker != 1) {
        gen_log_list(g, "ci", " left wall starts at ", g->np + 1);
        for (k = 0; k <= L; k++)
            GEN_TRY(add_particle(g, 0.0, k * dz));
        for (k = 0; k <= L; k++)
            GEN_TRY(add_particle(g, -dx / 2.f, (k - 0.5f) * dz));
    }
    gen_log_list(g, "ci", " right wall starts at ", g->np + 1);
    for (k = g->k0r; k <= L; k++)
        GEN_TRY(add_particle(g, N * dx, k * dz));
    for (k = g->k0r; k <= L; k++)
        GEN_TRY(add_particle(g, (N + 0.5f) * dx, (k - 0.5f) * dz));
    gen_log_list(g, "ci", " bottom starts at ", g->np + 1);
    for (i = 1; i <= N1 - 1; i++)
        GEN_TRY(add_particle(g, i * dx, 0.0));
    for (i = 0; i <= N1 - 1; i++)
        GEN_TRY(add_particle(g, (i + 0.5f) * dx, -dz / 2.f));
    gen_log_list(g, "ci", " slope starts at ", g->np + 1);
    for (i = N1 + 1; i <= N - 1; i++)
        GEN_TRY(add_particle(g, i * dx, ((i - N1) * dx) * t));
    for (i = N1; i <= N - 1; i++)
        GEN_TRY(add_particle(g, (i + 0.5f) * dx,
                             ((i - N1) * dx) * t - dz / 2.f));
    g->nbf = g->np;
    return MSPH_OK;
}
