/* dalrymple_row_2d.c -- one horizontal wall of dynamic boundary particles,
 * two staggered layers (legacy_f/gen/dalrymple_row_2D.f; spec
 * particle-generation.md 3.1, the BOX floor): the inner layer
 * (i dx, zb + (i dx) t), i = 1..ilast, then the outer layer
 * ((i+1/2) dx, zb + (i dx) t + dzo), i = 0..N-1, all in double.
 *   floor:   zb = -0, dzo = -dz/2, t = tan(beta) (adding -0 and -dz/2
 *            gives exactly the legacy h_i and h_i - dz/2, signed zeros
 *            included);
 *   ceiling: zb = L dz, dzo = +dz/2, t = 0 (docs/microsph.md).
 * ilast is N-1, or N with x-periodicity. */
#include "gen_msg.h"
#include "gen_particles.h"

int dalrymple_row_2d(struct gen_state *g, int ilast, double zb, double dzo,
                     float t)
{
    const double dx = g->dx;
    for (int i = 1; i <= ilast; i++)
        GEN_TRY(add_particle(g, i * dx, zb + (i * dx) * t));
    for (int i = 0; i <= g->ncx - 1; i++)
        GEN_TRY(add_particle(g, (i + 0.5f) * dx, zb + (i * dx) * t + dzo));
    return MSPH_OK;
}
