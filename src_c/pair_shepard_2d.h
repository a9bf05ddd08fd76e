/* pair_shepard_2d.h -- Shepard filter sums of one fluid pair (spec
 * algorithm.md 8, 17.14; twin of legacy_f/pair_Shepard_2D.f). */
#ifndef MSPH_PAIR_SHEPARD_2D_H
#define MSPH_PAIR_SHEPARD_2D_H

#include "cell_visit.h"
#include "kernel_2d.h"

static inline __attribute__((always_inline)) void
pair_shepard_2d(struct sph_state *s, struct sph_visit_acc *acc,
                struct sph_combo c, int i, int j, xz_t drx, xz_t drz, float rr2)
{
    (void)acc;
    float frx, frz, wab;
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    s->sum_wab[i] = s->sum_wab[i] + wab * s->pVol[j];
    s->rhop_sum[i] = s->rhop_sum[i] + s->pm[j] * wab;
    s->sum_wab[j] = s->sum_wab[j] + wab * s->pVol[i];
    s->rhop_sum[j] = s->rhop_sum[j] + s->pm[i] * wab;
}

#endif /* MSPH_PAIR_SHEPARD_2D_H */
