/* kernel_correction_kgc_2d.h -- the corrected kernel gradients of one
 * visited pair: from the uncorrected F = (*frx, *frz), G_i = L_i F into
 * (*frx, *frz) and G_j = L_j F into (*frxj, *frzj) (spec
 * riemann-and-corrections.md 3.2).  Called by every force pair function
 * right after the kernel when i_kernelcorrection = 2 (pair_prepare); twin
 * of legacy_f/kernel_correction_KGC_2D.f. */
#ifndef MSPH_KERNEL_CORRECTION_KGC_2D_H
#define MSPH_KERNEL_CORRECTION_KGC_2D_H

#include "sph_state.h"

static inline void kernel_correction_kgc_2d(const struct sph_state *s, int i,
                                            int j, float *frx, float *frz,
                                            float *frxj, float *frzj)
{
    float fx = *frx, fz = *frz;
    *frx = s->kgc_L11[i] * fx + s->kgc_L12[i] * fz;
    *frz = s->kgc_L21[i] * fx + s->kgc_L22[i] * fz;
    *frxj = s->kgc_L11[j] * fx + s->kgc_L12[j] * fz;
    *frzj = s->kgc_L21[j] * fx + s->kgc_L22[j] * fz;
}

#endif /* MSPH_KERNEL_CORRECTION_KGC_2D_H */
