/* gradients_calc_conservative_2d.h -- the rho, rho u, rho w, E gradient
 * sums of a fluid pair of the conservative Riemann formulation (spec
 * riemann-and-corrections.md 7.3 step 6, 5.1); twin of
 * legacy_f/gradients_calc_Conservative_2D.f. */
#ifndef MSPH_GRADIENTS_CALC_CONSERVATIVE_2D_H
#define MSPH_GRADIENTS_CALC_CONSERVATIVE_2D_H

#include "approx_riemannsolver_conservative_2d.h"
#include "sph_pair.h"

/* the conservative gradient sums of a fluid pair (7.3 step 6; twin of
 * legacy_f/gradients_calc_Conservative_2D.f) */
static inline void gradients_calc_conservative_2d(struct sph_state *s,
                                                  const struct sph_pair *q,
                                                  const struct riemann_c_diff *d)
{
    int i = q->i, j = q->j;
    float gx = s->pVol[j] * q->frx, gz = s->pVol[j] * q->frz;
    float hx = s->pVol[i] * q->frx, hz = s->pVol[i] * q->frz;
    s->drhodx[i] = s->drhodx[i] - d->rho * gx;
    s->drhodz[i] = s->drhodz[i] - d->rho * gz;
    s->drhodx[j] = s->drhodx[j] - d->rho * hx;
    s->drhodz[j] = s->drhodz[j] - d->rho * hz;
    s->drudx[i] = s->drudx[i] - d->ru * gx;
    s->drudz[i] = s->drudz[i] - d->ru * gz;
    s->drudx[j] = s->drudx[j] - d->ru * hx;
    s->drudz[j] = s->drudz[j] - d->ru * hz;
    s->drwdx[i] = s->drwdx[i] - d->rw * gx;
    s->drwdz[i] = s->drwdz[i] - d->rw * gz;
    s->drwdx[j] = s->drwdx[j] - d->rw * hx;
    s->drwdz[j] = s->drwdz[j] - d->rw * hz;
    s->dEdx[i] = s->dEdx[i] - d->E * gx;
    s->dEdz[i] = s->dEdz[i] - d->E * gz;
    s->dEdx[j] = s->dEdx[j] - d->E * hx;
    s->dEdz[j] = s->dEdz[j] - d->E * hz;
}

#endif /* MSPH_GRADIENTS_CALC_CONSERVATIVE_2D_H */
