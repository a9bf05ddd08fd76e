/* viscosity_laminar_sps_2d.c -- SPS stress (tau/rho of correct_2d) and
 * laminar viscosity (spec algorithm.md 5.5, 17.7; twin of
 * legacy_f/viscosity_laminar+SPS_2D.f); j's terms with j's gradient
 * (riemann-and-corrections.md 3.2). */
#include "viscosity_laminar_sps_2d.h"

void viscosity_laminar_sps_2d(struct sph_state *s, const struct sph_pair *q,
                              float *termi, float *termj)
{
    viscosity_laminar_sps_2d_inline(s, q, termi, termj,
                                    s->ii->i_kernelcorrection);
}
