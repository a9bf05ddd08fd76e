/* boundary_cylinder_2d.c -- the Micro-SPH cylinders
 * (legacy_f/gen/boundary_cylinder_2D.f; docs/microsph.md, "Deck extension";
 * spec microsph.md 5: Dalrymple two-layer walls around cylinders): for
 * each cylinder of the deck block, in deck order, right after the ceiling
 * (fixed boundaries, u = w = 0):
 *   ring 1 on r = R:        n1 = nint(2 pi R/dx) points,
 *                           angles 2 pi j/n1, j = 0..n1-1;
 *   ring 2 on r = R - dx/2: n2 = nint(2 pi (R - dx/2)/dx) points,
 *                           angles 2 pi (j+1/2)/n2, j = 0..n2-1
 * (cylinder_ring_2d).  msph_geom_box has checked R >= dx and that the
 * cylinder lies inside the box. */
#include <stdio.h>

#include "gen_msg.h"
#include "gen_particles.h"

int boundary_cylinder_2d(struct gen_state *g)
{
    for (int k = 0; k < g->ms_ncyl; k++) {
        snprintf(g->gen_item, sizeof g->gen_item, "cylinder");
        g->gen_line = g->ms_cln[k];
        gen_log_list(g, "cici", " cylinder ", k + 1, " starts at ", g->np + 1);
        GEN_TRY(cylinder_ring_2d(g, k, g->ms_cyl[k][2], 0.0));
        GEN_TRY(cylinder_ring_2d(g, k, g->ms_cyl[k][2] - g->dx / 2.f, 0.5));
    }
    if (g->ms_ncyl > 0)
        g->nbf = g->np;
    return MSPH_OK;
}
