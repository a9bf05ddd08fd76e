/* viscosity_laminar_2d.c -- laminar viscosity, nu = viscos_val (spec
 * algorithm.md 5.5, 17.7; twin of legacy_f/viscosity_laminar_2D.f). */
#include "viscosity_laminar_2d.h"

void viscosity_laminar_2d(struct sph_state *s, const struct sph_pair *q,
                          float *termi, float *termj)
{
    float ki = viscosity_laminar_factor(s, q, q->frx, q->frz);
    float kj = viscosity_laminar_factor_j(s, q, ki);
    viscosity_laminar_apply(s, q, ki, kj);
    *termi = viscosity_laminar_term(q, ki);
    *termj = viscosity_laminar_term(q, kj);
}
