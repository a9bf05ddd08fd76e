/* viscosity_artificial_2d.c -- artificial viscosity, alpha = q->visc
 * (spec algorithm.md 5.5, 17.7; twin of
 * legacy_f/viscosity_artificial_2D.f); j's terms with j's gradient (frxj,
 * frzj: riemann-and-corrections.md 3.2). */
#include "viscosity_artificial_2d.h"

void viscosity_artificial_2d(struct sph_state *s, const struct sph_pair *q,
                             float *termi, float *termj)
{
    int i = q->i, j = q->j;
    float pi_visc;
    if (q->dot <= 0.0f) {
        float amubar = s->ir->h * q->dot / (q->rr2 + s->cr->eta2);
        pi_visc = -(q->visc * q->cbar * amubar / q->rhobar);
    } else {
        pi_visc = 0.0f;
    }
    s->ax[i] = s->ax[i] - s->pm[j] * pi_visc * q->frx;
    s->az[i] = s->az[i] - s->pm[j] * pi_visc * q->frz;
    s->ax[j] = s->ax[j] + s->pm[i] * pi_visc * q->frxj;
    s->az[j] = s->az[j] + s->pm[i] * pi_visc * q->frzj;
    *termi = 0.5f * pi_visc * (q->frx * q->dux + q->frz * q->dwz);
    *termj = 0.5f * pi_visc * (q->frxj * q->dux + q->frzj * q->dwz);
}
