/* viscosity_artificial_2d.c -- artificial viscosity, alpha = q->visc
 * (spec algorithm.md 5.5, 17.7; twin of
 * legacy_f/viscosity_artificial_2D.f); j's terms with j's gradient (frxj,
 * frzj: riemann-and-corrections.md 3.2). */
#include "viscosity_artificial_2d.h"

void viscosity_artificial_2d(struct sph_state *s, const struct sph_pair *q,
                             float *termi, float *termj)
{
    viscosity_artificial_2d_inline(s, q, termi, termj,
                                   s->ii->i_kernelcorrection);
}
