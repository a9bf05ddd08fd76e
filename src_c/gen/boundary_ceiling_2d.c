/* boundary_ceiling_2d.c -- the Micro-SPH ceiling
 * (legacy_f/gen/boundary_ceiling_2D.f; docs/microsph.md, "Deck extension";
 * spec microsph.md 5 and 6: a ceiling like the floor, a moving lid): a top
 * wall at z = L dz, the top of the side walls, laid out like the Dalrymple
 * BOX floor (particle-generation.md 3.1) mirrored: inner layer
 * (i dx, L dz), i = 1..N-1 (x-periodic: 1..N), then outer layer
 * ((i+1/2) dx, L dz + dz/2), i = 0..N-1.  Placed right after the floor, so
 * its particles ms_ic1..ms_ic2 are fixed boundaries; boundary_pressure_2d
 * gives them u = U (ms_uceil), w = 0 and the density, pressure and mass of
 * every boundary particle.  Nothing without the ceiling keyword. */
#include <stdio.h>

#include "gen_msg.h"
#include "gen_particles.h"

int boundary_ceiling_2d(struct gen_state *g)
{
    int ilast;

    if (g->ms_ln[14] == 0 || g->ms_iwall >= 1)
        return MSPH_OK; /* with wall_treatment: boundary_wall_layers_2d */
    snprintf(g->gen_item, sizeof g->gen_item, "ceiling");
    g->gen_line = g->ms_ln[14];
    if (g->i_periodicOBs[0] == 1)
        ilast = g->ncx;
    else
        ilast = g->ncx - 1;
    gen_log_list(g, "ci", " ceiling starts at ", g->np + 1);
    g->ms_ic1 = g->np + 1;
    GEN_TRY(dalrymple_row_2d(g, ilast, g->ncz * g->dz, g->dz / 2.f, 0.f));
    g->ms_ic2 = g->np;
    g->nbf = g->np;
    return MSPH_OK;
}
