/* movingobjects_2d.c -- the moving-objects dispatcher: at the end of a
 * step (i_half = 2) the gate, then the paddle (with repulsive boundaries
 * followed by the normals of all moving particles nbf+1..nb), then the
 * sliding wedge; at both calls (i_half = 1 after the first half step, 2)
 * the rigid-body update of the floating bodies, once the main-loop step
 * counter itime (not yet incremented for this step) is > 0 (spec
 * moving-boundaries.md 5, 6.6; floating-bodies.md 6, 9; algorithm.md 13,
 * 17.12-17.13; twin of legacy_f/movingObjects_2D.f). */
#include "movingobjects_2d.h"

#include "movinggate_2d.h"
#include "movingpaddle_2d.h"
#include "movingwedge_2d.h"
#include "rigid_body_motion_2d.h"
#include "updatenormals_2d.h"

void movingobjects_2d(struct sph_state *s, int i_half)
{
    if (i_half == 2) {
        if (s->bi->iopt_gate == 1)
            movinggate_2d(s);
        if (s->bi->iopt_wavemaker == 1) {
            movingpaddle_2d(s);
            if (s->ii->IBC == 1)
                updatenormals_2d(s, s->ii->nbf + 1, s->ii->nb);
        }
        if (s->fi->iopt_RaichlenWedge == 1)
            movingwedge_2d(s);
    }
    if (s->fi->num_FB > 0 && s->si->itime > 0)
        rigid_body_motion_2d(s);
}
