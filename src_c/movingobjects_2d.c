/* movingobjects_2d.c -- at the end of a step (i_half = 2) the gate, then
 * the paddle, then with repulsive boundaries the normals of all moving
 * particles nbf+1..nb after a paddle move; the first-half call moves only
 * floating bodies, which are outside the scope (spec moving-boundaries.md
 * 5, 6.6; algorithm.md 13, 17.12-17.13; twin of
 * legacy_f/movingObjects_2D.f). */
#include "movingobjects_2d.h"

#include "movinggate_2d.h"
#include "movingpaddle_2d.h"
#include "updatenormals_2d.h"

void movingobjects_2d(struct sph_state *s, int i_half)
{
    if (i_half != 2)
        return;
    if (s->bi->iopt_gate == 1)
        movinggate_2d(s);
    if (s->bi->iopt_wavemaker == 1) {
        movingpaddle_2d(s);
        if (s->ii->IBC == 1)
            updatenormals_2d(s, s->ii->nbf + 1, s->ii->nb);
    }
}
