/* viscosity_laminar_2d.c -- laminar viscosity, nu = viscos_val (spec
 * algorithm.md 5.5, 17.7; twin of legacy_f/viscosity_laminar_2D.f). */
#include "viscosity_laminar_2d.h"

#include "sph_pass.h"

/* the pair's laminar terms; two = 0: one gradient (K_j = K_i), 1: j's own */
static inline __attribute__((always_inline)) void
laminar(struct sph_state *s, const struct sph_pair *q, float *termi,
        float *termj, int two)
{
    float ki = viscosity_laminar_factor(s, q, q->frx, q->frz);
    float kj = two ? viscosity_laminar_factor(s, q, q->frxj, q->frzj) : ki;
    viscosity_laminar_apply(s, q, ki, kj);
    *termi = viscosity_laminar_term(q, ki);
    *termj = viscosity_laminar_term(q, kj);
}

void viscosity_laminar_2d(struct sph_state *s, const struct sph_pair *q,
                          float *termi, float *termj)
{
    if (s->ii->i_kernelcorrection != SPH_KERCOR_KGC)
        laminar(s, q, termi, termj, 0);
    else
        laminar(s, q, termi, termj, 1);
}
