/* viscosity_artificial_2d.h -- Monaghan artificial viscosity of one pair
 * (twin of legacy_f/viscosity_artificial_2D.f; spec algorithm.md 5.5,
 * 17.7). */
#ifndef MSPH_VISCOSITY_ARTIFICIAL_2D_H
#define MSPH_VISCOSITY_ARTIFICIAL_2D_H

#include "sph_pair.h"
#include "sph_pass.h"
#include "sph_state.h"

/* the pair's terms with the kernel correction kcor (enum sph_kercor: under
 * KGC j's terms with j's gradient), inlined into the pair loops */
static inline __attribute__((always_inline)) void
viscosity_artificial_2d_inline(struct sph_state *s, const struct sph_pair *q,
                               float *termi, float *termj, int kcor)
{
    int i = q->i, j = q->j;
    int two = kcor == SPH_KERCOR_KGC;
    float gjx = two ? q->frxj : q->frx, gjz = two ? q->frzj : q->frz;
    float pi_visc;
    if (q->dot <= 0.0f) {
        float amubar = s->ir->h * q->dot / (q->rr2 + s->cr->eta2);
        pi_visc = -(q->visc * q->cbar * amubar / q->rhobar);
    } else {
        pi_visc = 0.0f;
    }
    s->ax[i] = s->ax[i] - s->pm[j] * pi_visc * q->frx;
    s->az[i] = s->az[i] - s->pm[j] * pi_visc * q->frz;
    s->ax[j] = s->ax[j] + s->pm[i] * pi_visc * gjx;
    s->az[j] = s->az[j] + s->pm[i] * pi_visc * gjz;
    *termi = 0.5f * pi_visc * (q->frx * q->dux + q->frz * q->dwz);
    *termj = 0.5f * pi_visc * (gjx * q->dux + gjz * q->dwz);
}

/* adds the viscous accelerations of pair q to ax, az of i and j; returns
 * the energy terms of i and j */
void viscosity_artificial_2d(struct sph_state *s, const struct sph_pair *q,
                             float *termi, float *termj);

#endif /* MSPH_VISCOSITY_ARTIFICIAL_2D_H */
