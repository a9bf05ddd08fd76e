/* pair_norm_2d.h -- one pair of the Micro-SPH normal pass (thesis
 * Eq. 18, spec microsph.md 2; twin of legacy_f/pair_norm_2D.f), a small inline
 * function, visited by the neighbour-cell and same-cell modules norm_cal_celij,
 * norm_cal_selfij through cell_visit.h. */
#ifndef MSPH_PAIR_NORM_2D_H
#define MSPH_PAIR_NORM_2D_H

#include "cell_visit.h"
#include "kernel_2d.h"

/* colour gradient: dc = c_j - c_i, n_i += V_j dc grad_i W, n_j += V_i dc
 * grad_i W */
static inline __attribute__((always_inline)) void
pair_norm_2d(struct sph_state *s, struct sph_visit_acc *acc, struct sph_combo c,
             int i, int j, xz_t drx, xz_t drz, float rr2)
{
    (void)acc;
    float frx, frz, wab;
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    float dc = s->colour[j] - s->colour[i];
    s->anx[i] = s->anx[i] + s->pVol[j] * dc * frx;
    s->anz[i] = s->anz[i] + s->pVol[j] * dc * frz;
    s->anx[j] = s->anx[j] + s->pVol[i] * dc * frx;
    s->anz[j] = s->anz[j] + s->pVol[i] * dc * frz;
}

#endif /* MSPH_PAIR_NORM_2D_H */
