/* viscosity_laminar_2d.c -- laminar viscosity, nu = viscos_val (spec
 * algorithm.md 5.5, 17.7; twin of legacy_f/viscosity_laminar_2D.f). */
#include "viscosity_laminar_2d.h"

void viscosity_laminar_2d(struct sph_state *s, const struct sph_pair *q,
                          float *termi, float *termj)
{
    viscosity_laminar_2d_inline(s, q, termi, termj, s->ii->i_kernelcorrection);
}
