/* kernel_correction_kc_2d.h -- the kernel correction's share of one
 * visited pair of the force evaluation: the sums S of W V over the fluid
 * partners (spec riemann-and-corrections.md 2; the unused sum R is not
 * kept).  Called by every force pair function right after the kernel when
 * i_kernelcorrection = 1 (pair_prepare); twin of
 * legacy_f/kernel_correction_KC_2D.f. */
#ifndef MSPH_KERNEL_CORRECTION_KC_2D_H
#define MSPH_KERNEL_CORRECTION_KC_2D_H

#include "sph_state.h"

static inline void kernel_correction_kc_2d(struct sph_state *s, int i, int j,
                                           float wab)
{
    int nb = s->ii->nb;
    if (j > nb)
        s->kc_sum[i] = s->kc_sum[i] + wab * s->pVol[j];
    if (i > nb)
        s->kc_sum[j] = s->kc_sum[j] + wab * s->pVol[i];
}

#endif /* MSPH_KERNEL_CORRECTION_KC_2D_H */
