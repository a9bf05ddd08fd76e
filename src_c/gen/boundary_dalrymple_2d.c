/* boundary_dalrymple_2d.c -- the BOX container for dynamic boundary
 * particles, IBC = 2 (legacy_f/gen/boundary_Dalrymple_2D.f; spec
 * particle-generation.md 3.1): two staggered layers per wall in the order
 * left inner, left outer, right inner, right outer, floor inner, floor
 * outer; x-periodic: no side walls and the floor inner layer to i = N;
 * z-periodic: no floor.  The floor is a dalrymple_row_2d. */
#include "gen_msg.h"
#include "gen_particles.h"

int boundary_dalrymple_2d(struct gen_state *g)
{
    int k, N, L, ilast;
    double dx = g->dx, dz = g->dz;

    N = g->ncx;
    L = g->ncz;
    if (g->ms_iwall >= 1)
        return MSPH_OK; /* the walls of boundary_wall_layers_2d */
    if (g->i_periodicOBs[0] != 1) {
        gen_log_list(g, "ci", " left wall starts at ", g->np + 1);
        for (k = 0; k <= L; k++)
            GEN_TRY(add_particle(g, 0.0, k * dz));
        for (k = 0; k <= L; k++)
            GEN_TRY(add_particle(g, -dx / 2.f, (k - 0.5f) * dz));
        gen_log_list(g, "ci", " right wall starts at ", g->np + 1);
        for (k = g->k0r; k <= L; k++)
            GEN_TRY(add_particle(g, N * dx, k * dz));
        for (k = g->k0r; k <= L; k++)
            GEN_TRY(add_particle(g, (N + 0.5f) * dx, (k - 0.5f) * dz));
    }
    if (g->i_periodicOBs[2] != 1) {
        gen_log_list(g, "ci", " bottom starts at ", g->np + 1);
        if (g->i_periodicOBs[0] == 1)
            ilast = N;
        else
            ilast = N - 1;
        GEN_TRY(dalrymple_row_2d(g, ilast, -0.0, -dz / 2.f, g->tan_beta));
    }
    g->nbf = g->np;
    return MSPH_OK;
}
