/* pair_colour_2d.h -- one pair of the Micro-SPH colour pass (thesis
 * Eqs. 16-17, spec microsph.md 2; twin of legacy_f/pair_colour_2D.f), a small
 * inline function, visited by the neighbour-cell and same-cell modules
 * color_cal_celij, color_cal_selfij through cell_visit.h. */
#ifndef MSPH_PAIR_COLOUR_2D_H
#define MSPH_PAIR_COLOUR_2D_H

#include "cell_visit.h"
#include "kernel_2d.h"

/* colour: c_i += V_j W when j is in the coloured phase, and vice versa */
static inline __attribute__((always_inline)) void
pair_colour_2d(struct sph_state *s, struct sph_visit_acc *acc,
               struct sph_combo c, int i, int j, xz_t drx, xz_t drz, float rr2)
{
    (void)acc;
    float frx, frz, wab;
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    int P = s->mi->icolour_phase;
    if (s->iphase[j] == P)
        s->colour[i] = s->colour[i] + s->pVol[j] * wab;
    if (s->iphase[i] == P)
        s->colour[j] = s->colour[j] + s->pVol[i] * wab;
}

#endif /* MSPH_PAIR_COLOUR_2D_H */
