/* pair_mls_2d.h -- MLS filter sums of one fluid pair: pass 1 the moment
 * matrix (upper triangle a11 a12 a13 a22 a23 a33 in A_MLS[6 i + 0..5]),
 * pass 2 the corrected density; products with the separation and the
 * additions in the XZ kind (spec algorithm.md 8, 17.14 steps 2 and 4;
 * twin of legacy_f/pair_MLS_2D.f). */
#ifndef MSPH_PAIR_MLS_2D_H
#define MSPH_PAIR_MLS_2D_H

#include "cell_visit.h"
#include "kernel_2d.h"

static inline __attribute__((always_inline)) void
pair_mls_moments_2d(struct sph_state *s, struct sph_visit_acc *acc,
                    struct sph_combo c, int i, int j, xz_t drx, xz_t drz,
                    float rr2)
{
    (void)acc;
    float frx, frz, wab;
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    float *ai = &s->A_MLS[6 * i], *aj = &s->A_MLS[6 * j];
    float vj = s->pVol[j], vi = s->pVol[i];
    ai[0] = ai[0] + wab * vj;
    ai[1] = (float)(ai[1] + drx * wab * vj);
    ai[2] = (float)(ai[2] + drz * wab * vj);
    ai[3] = (float)(ai[3] + drx * drx * wab * vj);
    ai[4] = (float)(ai[4] + drx * drz * wab * vj);
    ai[5] = (float)(ai[5] + drz * drz * wab * vj);
    aj[0] = aj[0] + wab * vi;
    aj[1] = (float)(aj[1] - drx * wab * vi);
    aj[2] = (float)(aj[2] - drz * wab * vi);
    aj[3] = (float)(aj[3] + drx * drx * wab * vi);
    aj[4] = (float)(aj[4] + drx * drz * wab * vi);
    aj[5] = (float)(aj[5] + drz * drz * wab * vi);
}

static inline __attribute__((always_inline)) void
pair_mls_density_2d(struct sph_state *s, struct sph_visit_acc *acc,
                    struct sph_combo c, int i, int j, xz_t drx, xz_t drz,
                    float rr2)
{
    (void)acc;
    float frx, frz, wab;
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    float wi = (float)((s->beta0_MLS[i] + s->beta1x_MLS[i] * drx +
                        s->beta1z_MLS[i] * drz) *
                       wab);
    float wj = (float)((s->beta0_MLS[j] - s->beta1x_MLS[j] * drx -
                        s->beta1z_MLS[j] * drz) *
                       wab);
    s->rhop_sum[i] = s->rhop_sum[i] + s->pm[j] * wi;
    s->rhop_sum[j] = s->rhop_sum[j] + s->pm[i] * wj;
}

#endif /* MSPH_PAIR_MLS_2D_H */
