/* add_fluid.c -- a fluid particle of the initial fill (list, rectangle or
 * drop; spec particle-generation.md 5, 5.1) at (x, z) with the geometry of
 * the Micro-SPH block (legacy_f/gen/add_fluid.f; docs/microsph.md, "Deck
 * extension"):
 *   - with fluid_offset the particle goes to (x + SX, z + SZ) (the caller
 *     gives it the hydrostatic state of the unshifted z);
 *   - a particle whose (displaced) position lies closer than R + dx/2 to
 *     the centre of a cylinder is not created (*kept = 0; counted in
 *     ms_nexcl).
 * Without these keywords this is add_particle(x, z). */
#include <math.h>

#include "gen_msg.h"
#include "gen_state.h"

int add_fluid(struct gen_state *g, double x, double z, int *kept)
{
    double xs = x, zs = z;
    if (g->ms_ln[16] > 0) {
        xs = x + g->ms_off[0];
        zs = z + g->ms_off[1];
    }
    *kept = 1;
    for (int k = 0; k < g->ms_ncyl; k++) {
        double ddx = xs - g->ms_cyl[k][0], ddz = zs - g->ms_cyl[k][1];
        if (sqrt(ddx * ddx + ddz * ddz) < g->ms_cyl[k][2] + g->dx / 2.f)
            *kept = 0;
    }
    if (!*kept) {
        g->ms_nexcl++;
        return MSPH_OK;
    }
    return add_particle(g, xs, zs);
}
