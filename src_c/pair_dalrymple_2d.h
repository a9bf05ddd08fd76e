/* pair_dalrymple_2d.h -- the interaction of one visited pair with dynamic
 * (Dalrymple) boundaries, where boundary particles act like fluid (spec
 * algorithm.md 5.4, 17.5, Dalrymple branch).  The neighbour-cell and the
 * same-cell visits (celij_bc_dalrymple_2d, self_bc_dalrymple_2d) both
 * call it; legacy_f's twin is pair_Dalrymple_2D.f. */
#ifndef MSPH_PAIR_DALRYMPLE_2D_H
#define MSPH_PAIR_DALRYMPLE_2D_H

#include "pair_prepare.h"
#include "viscosity_2d.h"

/* the pair (i, j) of a run of pairs of i (cell_visit.h: the visits with
 * pair_run_begin and pair_run_end around each run) in the combination c
 * (sph_combo.h: the kernel, the viscosity and the kernel correction), with
 * what its lane k of L holds (pair_prepare.h: the kernel, the terms, the
 * viscosity coefficient and the artificial Pi): i's sums in acc->pi, j's
 * read once and written once */
static inline __attribute__((always_inline)) void
pair_dalrymple_2d_k(struct sph_state *s, struct sph_visit_acc *acc,
                    struct sph_combo c, int i, int j, xz_t drx, xz_t drz,
                    float rr2, const struct pair_lanes *L, int k)
{
    int kcor = c.kercor;
    struct sph_pair q;
    struct sph_sums *si = &acc->pi.sum, sj;
    struct pair_terms t;
    pair_terms_lane(L, k, &t);
    float pmp = pair_prepare_k(s, &q, i, j, drx, drz, rr2, L->frx[k],
                               L->frz[k], L->wab[k], &t, c);
    sph_sums_read(s, j, &sj);
    pair_monitor(acc, &q);
    pair_pressure_sums(&q, pmp, kcor, si, &sj);
    if (c.viscos == 3)
        pair_gradients(s, &q, kcor);
    float termi, termj;
    q.visc = L->visc[k];
    if (c.viscos == 1)
        viscosity_artificial_2d_apply(&q, L->pi_visc[k], si, &sj, &termi,
                                      &termj, kcor);
    else
        viscosity_2d_sums_of(c.viscos, kcor, s, &q, si, &sj, &termi, &termj);
    pair_energy_sums(&q, pmp, termi, termj, kcor, si, &sj);
    pair_continuity_sums(&q, kcor, si, &sj);
    pair_xsph_sums(&q, si, &sj);
    sph_sums_write(s, j, &sj);
    if (s->si->iSnapshot == 1 && s->ii->i_vort == 1 && i > s->ii->nb &&
        j > s->ii->nb)
        pair_vorticity(s, &q, kcor);
}

/* a batch of pairs of i in range (cell_visit.h, sph_batch_fn): what
 * depends on one pair alone in lanes, then the pairs in order */
static inline __attribute__((always_inline)) void
pair_dalrymple_2d_batch(struct sph_state *s, struct sph_visit_acc *acc,
                        const struct visit_batch *b, int i, sph_pair_fn pair,
                        struct sph_combo c)
{
    (void)pair;
    struct pair_lanes L;
    pair_lanes_of(s, i, &acc->pi.v, b, c, &L);
    for (int k = 0; k < b->n; k++)
        pair_dalrymple_2d_k(s, acc, c, i, b->j[k], b->drx[k], b->drz[k],
                            b->rr2[k], &L, k);
}

/* the pair function (sph_pair_fn) of one pair on its own: a run of one
 * pair, a batch of one */
static inline __attribute__((always_inline)) void
pair_dalrymple_2d(struct sph_state *s, struct sph_visit_acc *acc,
                  struct sph_combo c, int i, int j, xz_t drx, xz_t drz,
                  float rr2)
{
    struct visit_batch b = {
        .n = 1, .j = {j}, .drx = {drx}, .drz = {drz}, .rr2 = {rr2}};
    pair_run_begin(s, acc, i);
    pair_dalrymple_2d_batch(s, acc, &b, i, NULL, c);
    pair_run_end(s, acc, i);
}

#endif /* MSPH_PAIR_DALRYMPLE_2D_H */
