/* adhesion_kernel.h -- the adhesion kernel A(r), support H = 2h, model 1
 * (thesis Eq. 21) or 2 (Eq. 23) as spec microsph.md 3 writes them (twin
 * of legacy_f/adhesion_kernel.f). */
#ifndef MSPH_ADHESION_KERNEL_H
#define MSPH_ADHESION_KERNEL_H

#include <math.h>

#include "sph_state.h"

void adhesion_kernel(const struct sph_state *s, float rad, float *akern);

/* the support H = 2h and the factors 0.007/H^2 (model 1) and (32/pi)/H^3
 * (model 2) that adhesion_kernel uses, in the single-precision order of
 * legacy_f/read_microsph_2D.f (inline: read_microsph_2d calls it whether
 * or not this module is ported) */
static inline void adhesion_kernel_constants(struct sph_msph_r *mr, float h)
{
    float pi_s = 4.0f * atanf(1.0f);
    mr->h_adh = 2.0f * h;
    mr->adh_c1 = 0.007f / (mr->h_adh * mr->h_adh);
    mr->adh_c2 = (32.0f / pi_s) / (mr->h_adh * mr->h_adh * mr->h_adh);
}

#endif /* MSPH_ADHESION_KERNEL_H */
