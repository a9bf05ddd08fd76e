/* wall_restore.c -- wall_treatment adami or morris (docs/microsph.md
 * "Wall treatment"): after the force pass, a second wall pass (stage 2,
 * pair_wall_fix) puts the fluid particles' continuity rates and XSPH
 * velocities back to the walls' prescribed velocity (only the viscous
 * and pressure terms are to see the extrapolated one: Adami, Hu & Adams
 * 2012 use it in the viscous term), then each boundary particle gets its
 * prescribed velocity back (wall_function gave the pass the extrapolated
 * one) and a zero density rate, so that the step routines integrate
 * nothing for it (its density is set from the fluid at every force
 * evaluation: nothing to clip, nothing that can ratchet).  Twin of
 * legacy_f/wall_restore.f. */
#include "wall_restore.h"

#include "cell_pairs_2d.h"
#include "sph_pass.h"

void wall_restore(struct sph_state *s)
{
    if (s->mi->i_wall < 1)
        return;
    s->mi->i_wall_stage = 2;
    cell_pairs_2d(s, SPH_PASS_WALL);
    s->mi->i_wall_stage = 1;
    for (int b = 1; b <= s->ii->nb; b++) {
        s->up[b] = s->wall_u0[b];
        s->wp[b] = s->wall_w0[b];
        s->rdot[b] = 0.0f;
    }
}
