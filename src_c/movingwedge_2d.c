/* movingwedge_2d.c -- the Raichlen wedge: with t the time at the start of
 * the step, in the table interval t_{k-1} < t <= t_k the particles
 * nbf+1..nb (nbf+1..nbfm with floating bodies, which follow nbfm) take
 * x = (x0 - D_{k-1}) - phi (D_k - D_{k-1}),
 * z = z0 - (x0 - x) tan(slope), and the velocities of the move over the
 * current dt; outside the table nothing changes (spec floating-bodies.md 9;
 * twin of legacy_f/movingWedge_2D.f). */
#include "movingwedge_2d.h"

void movingwedge_2d(struct sph_state *s)
{
    const struct sph_bodies_r *fr = s->fr;
    float t = s->sr->time, dt = s->ir->dt;
    int nlast = s->fi->num_FB > 0 ? s->ii->nbfm : s->ii->nb;
    for (int k = 2; k <= s->fi->n_wedge; k++) {
        if (!(t > fr->t_wedge[k - 1] && t <= fr->t_wedge[k]))
            continue;
        float phi =
            (t - fr->t_wedge[k - 1]) / (fr->t_wedge[k] - fr->t_wedge[k - 1]);
        float d0 = fr->d_wedge[k - 1], dd = fr->d_wedge[k] - fr->d_wedge[k - 1];
        for (int p = s->ii->nbf + 1; p <= nlast; p++) {
            float x_old = (float)s->xp[p], z_old = (float)s->zp[p];
            s->xp[p] = (s->x_ini[p] - d0) - phi * dd;
            s->zp[p] = s->z_ini[p] - (s->x_ini[p] - s->xp[p]) * fr->tan_slope;
            s->up[p] = (float)((s->xp[p] - x_old) / dt);
            s->wp[p] = (float)((s->zp[p] - z_old) / dt);
        }
    }
}
