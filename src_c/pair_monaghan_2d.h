/* pair_monaghan_2d.h -- the interaction of one visited pair with
 * repulsive (Monaghan) boundaries: fluid pairs as with dynamic boundaries
 * but continuity before energy; a fluid-boundary pair only gives the fluid
 * particle the repulsive force and the wall friction (spec algorithm.md
 * 5.4, 17.5, Monaghan branch).  Called by celij_bc_monaghan_2d and
 * self_bc_monaghan_2d; legacy_f's twin is pair_Monaghan_2D.f. */
#ifndef MSPH_PAIR_MONAGHAN_2D_H
#define MSPH_PAIR_MONAGHAN_2D_H

#include "monaghanbc_2d.h"
#include "pair_prepare.h"
#include "viscosity_2d.h"

/* wall friction factor (V_f nu_w) (r.grad W)/(r^2 + eta^2) of fluid f,
 * with f's kernel gradient (gx, gz) */
static inline float pair_wall_friction(const struct sph_state *s,
                                       const struct sph_pair *q, int f,
                                       float gx, float gz)
{
    return (float)(s->pVol[f] * s->ir->visc_wall *
                   ((q->drx * gx + q->drz * gz) / (q->rr2 + s->cr->eta2)));
}

/* the pair function (sph_pair_fn) in the combination c (sph_combo.h: the
 * kernel, the viscosity and the kernel correction) */
static inline __attribute__((always_inline)) void
pair_monaghan_2d(struct sph_state *s, struct sph_visit_acc *acc,
                 struct sph_combo c, int i, int j, xz_t drx, xz_t drz,
                 float rr2)
{
    int kcor = c.kercor;
    struct sph_pair q;
    int nb = s->ii->nb;
    float pmp = pair_prepare(s, &q, i, j, drx, drz, rr2, c);
    pair_monitor(acc, &q);
    float fxbp, fzbp, tau_w;
    if (i > nb && j > nb) {
        pair_pressure(s, &q, pmp, kcor);
        if (c.viscos == 3)
            pair_gradients(s, &q, kcor);
        float termi, termj;
        q.visc = pair_visc(s, i, j);
        viscosity_2d_of(c.viscos, kcor, s, &q, &termi, &termj);
        pair_continuity(s, &q, kcor);
        pair_energy(s, &q, pmp, termi, termj, kcor);
        pair_xsph(s, &q);
        if (s->si->iSnapshot == 1 && s->ii->i_vort == 1)
            pair_vorticity(s, &q, kcor);
    } else if (i > nb) {
        monaghanbc_2d(s, i, j, drx, drz, q.dux, q.dwz, &fxbp, &fzbp);
        s->ax[i] = s->ax[i] + fxbp;
        s->az[i] = s->az[i] + fzbp;
        tau_w = pair_wall_friction(s, &q, i, q.frx, q.frz);
        s->ax[i] = s->ax[i] + tau_w * q.dux;
        s->az[i] = s->az[i] + tau_w * q.dwz;
    } else {
        monaghanbc_2d(s, j, i, -drx, -drz, -q.dux, -q.dwz, &fxbp, &fzbp);
        s->ax[j] = s->ax[j] + fxbp;
        s->az[j] = s->az[j] + fzbp;
        tau_w = pair_wall_friction(s, &q, j, pair_gjx(&q, kcor),
                                   pair_gjz(&q, kcor));
        s->ax[j] = s->ax[j] - tau_w * q.dux;
        s->az[j] = s->az[j] - tau_w * q.dwz;
    }
}

#endif /* MSPH_PAIR_MONAGHAN_2D_H */
