/* pair_coh_2d.h -- one pair of the Micro-SPH adhesion and cohesion
 * pass (thesis Eqs. 21-23, spec microsph.md 3; twin of legacy_f/pair_coh_2D.f),
 * a small inline function, visited by the neighbour-cell and same-cell modules
 * coh_cal_celij, coh_cal_selfij through cell_visit.h. */
#ifndef MSPH_PAIR_COH_2D_H
#define MSPH_PAIR_COH_2D_H

#include <math.h>

#include "adhesion_kernel.h"
#include "cell_visit.h"

/* wall adhesion (fluid-boundary: the fluid particle pulled towards the
 * boundary particle with beta of its phase) and cohesion (fluid pair of
 * one phase, gamma); the factor (beta m A)/r in single, then times the
 * separation */
static inline __attribute__((always_inline)) void
pair_coh_2d(struct sph_state *s, struct sph_visit_acc *acc,
            struct sph_combo combo, int i, int j, xz_t drx, xz_t drz, float rr2)
{
    (void)acc;
    (void)combo; /* no run choice here */
    int nb = s->ii->nb;
    float rad = sqrtf(rr2), akern, fac, c;
    if (i <= nb) {
        c = s->mr->beta_phase[s->iphase[j] - 1];
        if (c == 0.0f)
            return;
        adhesion_kernel(s, rad, &akern);
        fac = c * s->pm[i] * akern / rad;
        s->ax[j] = (float)(s->ax[j] + fac * drx);
        s->az[j] = (float)(s->az[j] + fac * drz);
    } else if (j <= nb) {
        c = s->mr->beta_phase[s->iphase[i] - 1];
        if (c == 0.0f)
            return;
        adhesion_kernel(s, rad, &akern);
        fac = c * s->pm[j] * akern / rad;
        s->ax[i] = (float)(s->ax[i] - fac * drx);
        s->az[i] = (float)(s->az[i] - fac * drz);
    } else if (s->mr->gamma_coh != 0.0f && s->iphase[i] == s->iphase[j]) {
        float g = s->mr->gamma_coh;
        adhesion_kernel(s, rad, &akern);
        fac = g * s->pm[j] * akern / rad;
        s->ax[i] = (float)(s->ax[i] - fac * drx);
        s->az[i] = (float)(s->az[i] - fac * drz);
        fac = g * s->pm[i] * akern / rad;
        s->ax[j] = (float)(s->ax[j] + fac * drx);
        s->az[j] = (float)(s->az[j] + fac * drz);
    }
}

#endif /* MSPH_PAIR_COH_2D_H */
