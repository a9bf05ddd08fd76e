/* wall_restore.c -- wall_treatment adami (docs/microsph.md "Wall
 * treatment"): after the force pass, each boundary particle gets its
 * prescribed velocity back (wall_function gave the pass the extrapolated
 * one) and a zero density rate, so that the step routines integrate
 * nothing for it (its density is set from the fluid at every force
 * evaluation: nothing to clip, nothing that can ratchet).  Twin of
 * legacy_f/wall_restore.f. */
#include "wall_restore.h"

void wall_restore(struct sph_state *s)
{
    if (s->mi->i_wall < 1)
        return;
    for (int b = 1; b <= s->ii->nb; b++) {
        s->up[b] = s->wall_u0[b];
        s->wp[b] = s->wall_w0[b];
        s->rdot[b] = 0.0f;
    }
}
