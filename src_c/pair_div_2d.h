/* pair_div_2d.h -- one pair of the Micro-SPH curvature pass (thesis
 * Eqs. 19-20, spec microsph.md 2; twin of legacy_f/pair_div_2D.f), a small
 * inline function, visited by the neighbour-cell and same-cell modules
 * div_cal_celij, div_cal_selfij through cell_visit.h. */
#ifndef MSPH_PAIR_DIV_2D_H
#define MSPH_PAIR_DIV_2D_H

#include "cell_visit.h"
#include "kernel_2d.h"

/* curvature sums of a pair of interface particles: dn = n^_j - n^_i,
 * num += V (dn.grad_i W), den += V W on both sides */
static inline __attribute__((always_inline)) void
pair_div_2d(struct sph_state *s, struct sph_visit_acc *acc, struct sph_combo c,
            int i, int j, xz_t drx, xz_t drz, float rr2)
{
    (void)acc;
    if (s->i_interface[i] != 1 || s->i_interface[j] != 1)
        return;
    float frx, frz, wab;
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    float dnx = s->unx[j] - s->unx[i];
    float dnz = s->unz[j] - s->unz[i];
    float dot = dnx * frx + dnz * frz;
    s->curv_num[i] = s->curv_num[i] + s->pVol[j] * dot;
    s->curv_num[j] = s->curv_num[j] + s->pVol[i] * dot;
    s->curv_den[i] = s->curv_den[i] + s->pVol[j] * wab;
    s->curv_den[j] = s->curv_den[j] + s->pVol[i] * wab;
}

#endif /* MSPH_PAIR_DIV_2D_H */
