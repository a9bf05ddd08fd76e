/* pair_monaghan_riemannnonconservative_2d.h -- the interaction of one visited
 * pair of the non-conservative Riemann formulation with repulsive (Monaghan)
 * boundaries (spec riemann-and-corrections.md 6.1): a fluid pair takes the
 * pressure, density and energy rates from the interface state of
 * approx_riemannsolver_nonconservative_2d, the u, w, rho, e gradient sums,
 * the viscous terms, XSPH and vorticity; fluid-boundary pairs are those of
 * pair_monaghan_2d.  Called by
 * celij_/self_bc_monaghan_riemannnonconservative_2d; twin of
 * legacy_f/pair_Monaghan_RiemannNonConservative_2D.f. */
#ifndef MSPH_PAIR_MONAGHAN_RIEMANNNONCONSERVATIVE_2D_H
#define MSPH_PAIR_MONAGHAN_RIEMANNNONCONSERVATIVE_2D_H

#include "approx_riemannsolver_nonconservative_2d.h"
#include "pair_monaghan_2d.h"

/* the rho and e gradient sums of a fluid pair (algorithm.md 17.6 second
 * half) */
static inline void pair_gradients_rho_e(struct sph_state *s,
                                        const struct sph_pair *q)
{
    int i = q->i, j = q->j;
    float gx = s->pVol[j] * q->frx, gz = s->pVol[j] * q->frz;
    float hx = s->pVol[i] * q->frx, hz = s->pVol[i] * q->frz;
    float dr = s->rhop[i] - s->rhop[j];
    s->drhodx[i] = s->drhodx[i] - dr * gx;
    s->drhodz[i] = s->drhodz[i] - dr * gz;
    s->drhodx[j] = s->drhodx[j] - dr * hx;
    s->drhodz[j] = s->drhodz[j] - dr * hz;
    float de = s->TEp[i] - s->TEp[j];
    s->dTEdx[i] = s->dTEdx[i] - de * gx;
    s->dTEdz[i] = s->dTEdz[i] - de * gz;
    s->dTEdx[j] = s->dTEdx[j] - de * hx;
    s->dTEdz[j] = s->dTEdz[j] - de * hz;
}

/* the Riemann rates of a fluid pair (6.1 steps 2, 3, 6, 7) before and
 * after the viscous terms */
struct riemann_nc_weights {
    float ki, li, kj, lj;
};

static inline struct riemann_nc_weights
riemann_nc_weights(const struct sph_state *s, const struct sph_pair *q)
{
    struct riemann_nc_weights g;
    g.kj = (s->pVol[q->j] * 2.0f) * q->frx;
    g.lj = (s->pVol[q->j] * 2.0f) * q->frz;
    g.ki = (s->pVol[q->i] * 2.0f) * q->frx;
    g.li = (s->pVol[q->i] * 2.0f) * q->frz;
    return g;
}

static inline void riemann_nc_pressure(struct sph_state *s, int i, int j,
                                       const struct riemann_nc_weights *g,
                                       float pa)
{
    float ri = 1.0f / s->rhop[i], rj = 1.0f / s->rhop[j];
    s->ax[i] = s->ax[i] - (pa * g->kj) * ri;
    s->az[i] = s->az[i] - (pa * g->lj) * ri;
    s->ax[j] = s->ax[j] + (pa * g->ki) * rj;
    s->az[j] = s->az[j] + (pa * g->li) * rj;
}

static inline void
riemann_nc_continuity_energy(struct sph_state *s, int i, int j,
                             const struct riemann_nc_weights *g,
                             const struct riemann_state *a)
{
    float di = ((a->u - s->up[j]) * g->ki) + ((a->w - s->wp[j]) * g->li);
    float dj = ((a->u - s->up[i]) * g->kj) + ((a->w - s->wp[i]) * g->lj);
    s->ar[i] = s->ar[i] - s->rhop[i] * dj;
    s->ar[j] = s->ar[j] + s->rhop[j] * di;
    float ri = 1.0f / s->rhop[i], rj = 1.0f / s->rhop[j];
    s->aTE[i] = s->aTE[i] - (a->p * dj) * ri;
    s->aTE[j] = s->aTE[j] + (a->p * di) * rj;
}

static inline __attribute__((always_inline)) void
pair_monaghan_riemannnonconservative_2d(struct sph_state *s,
                                        struct sph_visit_acc *acc,
                                        struct sph_combo c, int i, int j,
                                        xz_t drx, xz_t drz, float rr2)
{
    int nb = s->ii->nb;
    if (!(i > nb && j > nb)) {
        pair_monaghan_2d(s, acc, c, i, j, drx, drz, rr2);
        return;
    }
    struct sph_pair q;
    (void)pair_prepare(s, &q, i, j, drx, drz, rr2, c);
    pair_monitor(acc, &q);
    struct riemann_state a;
    /* status 1 only with NaN states: the visit records the error
     * (pair_visit_end; riemann-and-corrections.md 11 item 3) */
    if (approx_riemannsolver_nonconservative_2d(s, i, j, drx, drz, rr2, &a))
        acc->riemann_fail = 1;
    struct riemann_nc_weights g = riemann_nc_weights(s, &q);
    riemann_nc_pressure(s, i, j, &g, a.p);
    pair_gradients(s, &q, SPH_KERCOR_NONE);
    pair_gradients_rho_e(s, &q);
    float termi, termj;
    q.visc = pair_visc(s, i, j);
    viscosity_2d_of(c.viscos, c.kercor, s, &q, &termi, &termj);
    riemann_nc_continuity_energy(s, i, j, &g, &a);
    pair_xsph(s, &q);
    if (s->si->iSnapshot == 1 && s->ii->i_vort == 1)
        pair_vorticity(s, &q, SPH_KERCOR_NONE);
}

#endif /* MSPH_PAIR_MONAGHAN_RIEMANNNONCONSERVATIVE_2D_H */
