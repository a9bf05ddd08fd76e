/* pair_dalrymple_2d.h -- the interaction of one visited pair with dynamic
 * (Dalrymple) boundaries, where boundary particles act like fluid (spec
 * algorithm.md 5.4, 17.5, Dalrymple branch).  The neighbour-cell and the
 * same-cell visits (celij_bc_dalrymple_2d, self_bc_dalrymple_2d) both
 * call it; legacy_f's twin is pair_Dalrymple_2D.f. */
#ifndef MSPH_PAIR_DALRYMPLE_2D_H
#define MSPH_PAIR_DALRYMPLE_2D_H

#include "pair_prepare.h"
#include "viscosity_2d.h"

/* the pair with the kernel correction kcor (enum sph_kercor) */
static inline __attribute__((always_inline)) void
pair_dalrymple_kercor(struct sph_state *s, struct sph_visit_acc *acc, int i,
                      int j, xz_t drx, xz_t drz, float rr2, int kcor)
{
    struct sph_pair q;
    float pmp = pair_prepare(s, &q, i, j, drx, drz, rr2, kcor);
    pair_monitor(acc, &q);
    pair_pressure(s, &q, pmp, kcor);
    if (s->ii->i_viscos == 3)
        pair_gradients(s, &q, kcor);
    float termi, termj;
    q.visc = pair_visc(s, i, j);
    viscosity_2d(s, &q, &termi, &termj);
    pair_energy(s, &q, pmp, termi, termj, kcor);
    pair_continuity(s, &q, kcor);
    pair_xsph(s, &q);
    if (s->si->iSnapshot == 1 && s->ii->i_vort == 1 && i > s->ii->nb &&
        j > s->ii->nb)
        pair_vorticity(s, &q, kcor);
}

/* the pair functions (sph_pair_fn) of the three kernel corrections */
static inline __attribute__((always_inline)) void
pair_dalrymple_2d(struct sph_state *s, struct sph_visit_acc *acc, int i, int j,
                  xz_t drx, xz_t drz, float rr2)
{
    pair_dalrymple_kercor(s, acc, i, j, drx, drz, rr2, SPH_KERCOR_NONE);
}

static inline __attribute__((always_inline)) void
pair_dalrymple_kc_2d(struct sph_state *s, struct sph_visit_acc *acc, int i,
                     int j, xz_t drx, xz_t drz, float rr2)
{
    pair_dalrymple_kercor(s, acc, i, j, drx, drz, rr2, SPH_KERCOR_KC);
}

static inline __attribute__((always_inline)) void
pair_dalrymple_kgc_2d(struct sph_state *s, struct sph_visit_acc *acc, int i,
                      int j, xz_t drx, xz_t drz, float rr2)
{
    pair_dalrymple_kercor(s, acc, i, j, drx, drz, rr2, SPH_KERCOR_KGC);
}

#endif /* MSPH_PAIR_DALRYMPLE_2D_H */
