/* movinggate_2d.c -- once the start-of-step time reaches t_gate, every
 * gate particle moves by (VX, VZ) dt (products single, sums in the XZ
 * kind), its z capped at zmax_ini, and takes the gate velocity (spec
 * moving-boundaries.md 6.1; twin of legacy_f/movingGate_2D.f). */
#include "movinggate_2d.h"

void movinggate_2d(struct sph_state *s)
{
    const struct sph_objects_i *bi = s->bi;
    const struct sph_objects_r *br = s->br;
    float dt = s->ir->dt, t = s->sr->time;
    xz_t ztop = (xz_t)s->gr->zmax_ini;
    for (int i = bi->ngate_ini; i <= bi->ngate_end; i++) {
        if (t >= br->tgate) {
            s->xp[i] = s->xp[i] + br->VXgate * dt;
            xz_t z = s->zp[i] + br->VZgate * dt;
            s->zp[i] = z < ztop ? z : ztop;
            s->up[i] = br->VXgate;
            s->wp[i] = br->VZgate;
        }
    }
}
