/* trap_point_2d.c -- one trapezoid face point (x, z) and, with Dalrymple
 * BC, its companion (x + dx/2, z + dz/2) (legacy_f/gen/trap_point_2D.f;
 * spec moving-boundaries.md 8.5). */
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int trap_point_2d(struct gen_state *g, double x, double z)
{
    GEN_TRY(add_particle(g, x, z));
    if (g->IBC != 1)
        GEN_TRY(add_particle(g, x + g->dx / 2.f, z + g->dz / 2.f));
    return MSPH_OK;
}
