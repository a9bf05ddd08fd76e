/* viscosity_artificial_2d.c -- artificial viscosity, alpha = q->visc
 * (spec algorithm.md 5.5, 17.7; twin of
 * legacy_f/viscosity_artificial_2D.f); j's terms with j's gradient (frxj,
 * frzj: riemann-and-corrections.md 3.2). */
#include "viscosity_artificial_2d.h"

#include "sph_pass.h"

/* the pair's terms; two = 0: one gradient, 1: j's own */
static inline __attribute__((always_inline)) void
artificial(struct sph_state *s, const struct sph_pair *q, float *termi,
           float *termj, int two)
{
    int i = q->i, j = q->j;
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

void viscosity_artificial_2d(struct sph_state *s, const struct sph_pair *q,
                             float *termi, float *termj)
{
    if (s->ii->i_kernelcorrection != SPH_KERCOR_KGC)
        artificial(s, q, termi, termj, 0);
    else
        artificial(s, q, termi, termj, 1);
}
