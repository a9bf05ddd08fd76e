/* paddle_x_2d.c -- the x of a wavemaker's particles at height z (spec
 * moving-boundaries.md 8.3): piston X_c; prescribed motion x_start (the x
 * of the motion file's first record, single); piston-flap
 * X_c + 0.5 (1 + (z - SWL_p)/(L_f + SWL_p)) stroke with the denominator a
 * single sum and the rest in double. */
#include "gen_deck.h"
#include "gen_particles.h"

double paddle_x_2d(const struct gen_wm *w, double z)
{
    if (w->type == 2) {
        float den = w->flap + w->swl;
        return w->xc + 0.5f * (1.f + (z - w->swl) / den) * w->stroke;
    }
    if (w->type == 3)
        return w->xstart;
    return w->xc;
}
