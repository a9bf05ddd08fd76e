/* approx_riemannsolver_conservative_2d.h -- the interface state of a
 * fluid-fluid pair of the conservative (Vila) formulation: the states of
 * particles i and j, first order (u, w, rho, the stored E) or
 * MUSCL-reconstructed from the previous rho u, rho w, E, rho gradient sums
 * (spec riemann-and-corrections.md 5, 7.3 step 2), then the shared solver
 * (4, riemann_star_2d.h).  Twin of
 * legacy_f/approx_RiemannSolver_Conservative_2D.f. */
#ifndef MSPH_APPROX_RIEMANNSOLVER_CONSERVATIVE_2D_H
#define MSPH_APPROX_RIEMANNSOLVER_CONSERVATIVE_2D_H

#include "approx_riemannsolver_nonconservative_2d.h"

/* the pair differences of 7.3 step 1 */
struct riemann_c_diff {
    float rho, ru, rw, E;
};

static inline struct riemann_c_diff riemann_c_diff(const struct sph_state *s,
                                                   int i, int j)
{
    struct riemann_c_diff d;
    d.rho = s->rhop[i] - s->rhop[j];
    d.ru = (s->pMomx[i] / s->pVol[i]) - (s->pMomx[j] / s->pVol[j]);
    d.rw = (s->pMomz[i] / s->pVol[i]) - (s->pMomz[j] / s->pVol[j]);
    d.E = s->Etot[i] - s->Etot[j];
    return d;
}

/* the limited increments of one conservative variable: slopes from the old
 * sums (gx, gz), pair difference dd (5.1, 5.2) */
static inline void muscl_limit_d(const struct sph_state *s, const float *gx,
                                 const float *gz, float dd, int i, int j,
                                 xz_t dix, xz_t diz, xz_t djx, xz_t djz,
                                 float *li, float *lj)
{
    muscl_2d(s->ir->beta_lim, dd, gx[i], gz[i], gx[j], gz[j], dix, diz, djx,
             djz, li, lj);
}

static inline int approx_riemannsolver_conservative_2d(
    const struct sph_state *s, int i, int j, xz_t drx, xz_t drz, float rr2,
    const struct riemann_c_diff *d, struct riemann_state *o)
{
    struct riemann_side l = {s->up[i], s->wp[i], s->rhop[i]};
    struct riemann_side r = {s->up[j], s->wp[j], s->rhop[j]};
    float El = s->Etot[i], Er = s->Etot[j];
    if (s->ii->iTVD == 1) {
        xz_t dix, diz, djx, djz;
        float lui, luj, lwi, lwj, lEi, lEj, lri, lrj;
        muscl_offsets(s, i, j, &dix, &diz, &djx, &djz);
        muscl_limit_d(s, s->drudx_o, s->drudz_o, -d->ru, i, j, dix, diz, djx,
                      djz, &lui, &luj);
        muscl_limit_d(s, s->drwdx_o, s->drwdz_o, -d->rw, i, j, dix, diz, djx,
                      djz, &lwi, &lwj);
        muscl_limit_d(s, s->dEdx_o, s->dEdz_o, -d->E, i, j, dix, diz, djx,
                      djz, &lEi, &lEj);
        muscl_limit_d(s, s->drhodx_o, s->drhodz_o, -d->rho, i, j, dix, diz,
                      djx, djz, &lri, &lrj);
        l.rho = s->rhop[i] + lri;
        r.rho = s->rhop[j] - lrj;
        l.u = s->up[i] + (lui / l.rho);
        l.w = s->wp[i] + (lwi / l.rho);
        r.u = s->up[j] - (luj / r.rho);
        r.w = s->wp[j] - (lwj / r.rho);
        El = s->Etot[i] + lEi;
        Er = s->Etot[j] - lEj;
    }
    float cth, sth;
    riemann_frame(drx, drz, rr2, &cth, &sth);
    struct riemann_eos k = riemann_eos_of(s);
    return riemann_star_2d(&k, cth, sth, l, r, El, Er, 0, o);
}

#endif /* MSPH_APPROX_RIEMANNSOLVER_CONSERVATIVE_2D_H */
