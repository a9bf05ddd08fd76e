/* pair_monaghan_riemannconservative_2d.h -- the interaction of one visited pair
 * of the conservative Riemann formulation with repulsive (Monaghan) boundaries
 * (spec riemann-and-corrections.md 7.3, 7.4): a fluid pair takes the
 * momentum-flux, mass, volume and energy rates from the interface state of
 * approx_riemannsolver_conservative_2d, the rho, rho u, rho w, E gradient sums
 * (gradients_calc_conservative_2d), the laminar terms, XSPH and vorticity; a
 * fluid-boundary pair only gives the fluid particle the wall force times its
 * density (no friction). Called by
 * celij_/self_bc_monaghan_riemannconservative_2d; twin of
 * legacy_f/pair_Monaghan_RiemannConservative_2D.f. */
#ifndef MSPH_PAIR_MONAGHAN_RIEMANNCONSERVATIVE_2D_H
#define MSPH_PAIR_MONAGHAN_RIEMANNCONSERVATIVE_2D_H

#include "approx_riemannsolver_conservative_2d.h"
#include "gradients_calc_conservative_2d.h"
#include "pair_monaghan_riemannnonconservative_2d.h"

/* momentum flux (7.3 steps 3, 5) */
static inline void riemann_c_flux(struct sph_state *s, int i, int j,
                                  const struct riemann_nc_weights *g,
                                  const struct riemann_state *a)
{
    float ru = a->rho * a->u, rw = a->rho * a->w;
    float pxx = (ru * (a->u - a->u0)) + a->p;
    float pxz = rw * (a->u - a->u0);
    float pzx = ru * (a->w - a->w0);
    float pzz = (rw * (a->w - a->w0)) + a->p;
    s->ax[i] = s->ax[i] - ((pxx * g->kj) + (pxz * g->lj));
    s->az[i] = s->az[i] - ((pzx * g->kj) + (pzz * g->lj));
    s->ax[j] = s->ax[j] + ((pxx * g->ki) + (pxz * g->li));
    s->az[j] = s->az[j] + ((pzx * g->ki) + (pzz * g->li));
}

/* mass, volume and energy rates (7.3 steps 8-10) */
static inline void riemann_c_rates(struct sph_state *s,
                                   const struct sph_pair *q,
                                   const struct riemann_nc_weights *g,
                                   const struct riemann_state *a)
{
    int i = q->i, j = q->j;
    float du = a->u - a->u0, dw = a->w - a->w0;
    float Di = (du * g->ki) + (dw * g->li);
    float Dj = (du * g->kj) + (dw * g->lj);
    s->ar[i] = s->ar[i] - a->rho * Dj;
    s->ar[j] = s->ar[j] + a->rho * Di;
    float di = (q->dux * q->frx) + (q->dwz * q->frz);
    float dj = (q->dux * q->frx) + (q->dwz * q->frz);
    s->aVol[i] = s->aVol[i] - di * s->pVol[j];
    s->aVol[j] = s->aVol[j] - dj * s->pVol[i];
    s->aTE[i] =
        s->aTE[i] - ((a->E * Dj) + (a->p * ((a->u * g->kj) + (a->w * g->lj))));
    s->aTE[j] =
        s->aTE[j] + ((a->E * Di) + (a->p * ((a->u * g->ki) + (a->w * g->li))));
}

/* a fluid pair (7.3), shared with the floating-body variant; the
 * viscosity of c */
static inline __attribute__((always_inline)) void
riemann_c_fluid(struct sph_state *s, struct sph_visit_acc *acc,
                struct sph_pair *q, struct sph_combo c)
{
    int i = q->i, j = q->j;
    struct riemann_c_diff d = riemann_c_diff(s, i, j);
    struct riemann_state a;
    /* status 1 only with NaN states: the visit records the error
     * (pair_visit_end; 11 item 3) */
    if (approx_riemannsolver_conservative_2d(s, i, j, q->drx, q->drz, q->rr2,
                                             &d, &a))
        acc->riemann_fail = 1;
    struct riemann_nc_weights g = riemann_nc_weights(s, q);
    riemann_c_flux(s, i, j, &g, &a);
    gradients_calc_conservative_2d(s, q, &d);
    float termi, termj;
    q->visc = pair_visc(s, i, j);
    viscosity_2d_of(c.viscos, c.kercor, s, q, &termi, &termj);
    riemann_c_rates(s, q, &g, &a);
    pair_xsph(s, q);
    if (s->si->iSnapshot == 1 && s->ii->i_vort == 1)
        pair_vorticity(s, q, SPH_KERCOR_NONE);
}

static inline __attribute__((always_inline)) void
pair_monaghan_riemannconservative_2d(struct sph_state *s,
                                     struct sph_visit_acc *acc,
                                     struct sph_combo c, int i, int j, xz_t drx,
                                     xz_t drz, float rr2)
{
    int nb = s->ii->nb;
    struct sph_pair q;
    (void)pair_prepare(s, &q, i, j, drx, drz, rr2, c);
    pair_monitor(acc, &q);
    float fx, fz;
    if (i > nb && j > nb) {
        riemann_c_fluid(s, acc, &q, c);
    } else if (i > nb) {
        monaghanbc_2d(s, i, j, drx, drz, q.dux, q.dwz, &fx, &fz);
        s->ax[i] = s->ax[i] + fx * s->rhop[i];
        s->az[i] = s->az[i] + fz * s->rhop[i];
    } else {
        monaghanbc_2d(s, j, i, -drx, -drz, -q.dux, -q.dwz, &fx, &fz);
        s->ax[j] = s->ax[j] + fx * s->rhop[j];
        s->az[j] = s->az[j] + fz * s->rhop[j];
    }
}

#endif /* MSPH_PAIR_MONAGHAN_RIEMANNCONSERVATIVE_2D_H */
