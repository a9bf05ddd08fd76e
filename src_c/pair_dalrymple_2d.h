/* pair_dalrymple_2d.h -- the interaction of one visited pair with dynamic
 * (Dalrymple) boundaries, where boundary particles act like fluid (spec
 * algorithm.md 5.4, 17.5, Dalrymple branch).  The neighbour-cell and the
 * same-cell visits (celij_bc_dalrymple_2d, self_bc_dalrymple_2d) both
 * call it; legacy_f's twin is pair_Dalrymple_2D.f. */
#ifndef MSPH_PAIR_DALRYMPLE_2D_H
#define MSPH_PAIR_DALRYMPLE_2D_H

#include "pair_prepare.h"
#include "viscosity_2d.h"

/* the pair function (sph_pair_fn) in the combination c (sph_combo.h: the
 * kernel, the viscosity and the kernel correction) */
static inline __attribute__((always_inline)) void
pair_dalrymple_2d(struct sph_state *s, struct sph_visit_acc *acc,
                  struct sph_combo c, int i, int j, xz_t drx, xz_t drz,
                  float rr2)
{
    int kcor = c.kercor;
    struct sph_pair q;
    float pmp = pair_prepare(s, &q, i, j, drx, drz, rr2, c);
    pair_monitor(acc, &q);
    pair_pressure(s, &q, pmp, kcor);
    if (c.viscos == 3)
        pair_gradients(s, &q, kcor);
    float termi, termj;
    q.visc = pair_visc(s, i, j);
    viscosity_2d_of(c.viscos, kcor, s, &q, &termi, &termj);
    pair_energy(s, &q, pmp, termi, termj, kcor);
    pair_continuity(s, &q, kcor);
    pair_xsph(s, &q);
    if (s->si->iSnapshot == 1 && s->ii->i_vort == 1 && i > s->ii->nb &&
        j > s->ii->nb)
        pair_vorticity(s, &q, kcor);
}

#endif /* MSPH_PAIR_DALRYMPLE_2D_H */
