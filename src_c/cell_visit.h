/* cell_visit.h -- the two ways of visiting the pairs of the cell lists
 * (spec algorithm.md 5.2 items 5-6, 17.5 steps 1-2, 17.9), written once
 * and shared by every pair loop: the force evaluation with either
 * boundary treatment, the two density filters and the Micro-SPH passes.
 * The interaction is a pair function (pair_dalrymple_2d, pair_monaghan_2d,
 * pair_shepard_2d, pair_colour_2d, ...); these helpers and the pair
 * functions are always inlined (a GCC attribute), so that each
 * neighbour-cell / same-cell module compiles to one loop with the
 * interaction in it: the hot path of the solver, where a call per pair
 * would cost more than the port gains over legacy_f.
 *
 * The legacy routines these helpers stand for (their C twins, where
 * lower-casing the legacy name finds no file of its own; docs/porting.md):
 *   visit_neighbour_cells  the loops of celij_BC_Dalrymple_2D,
 *                          celij_BC_Monaghan_2D, pre_celij_Shepard_2D,
 *                          pre_celij_MLS_2D and msph_celij_2D
 *   visit_same_cell        the loops of self_BC_Dalrymple_2D,
 *                          self_BC_Monaghan_2D, pre_self_Shepard_2D,
 *                          pre_self_MLS_2D and msph_self_2D
 * Both gather the pairs in range of each particle into batches before
 * evaluating them in order (visit_batch_test); visit_neighbour_cells_runs
 * and visit_same_cell_runs, which they call, also take a batch function
 * and hooks around each particle's run of pairs (the Dalrymple force
 * visits: the pairs prepared in SIMD lanes, docs/performance.md "Exact
 * pair loop: lanes and hoisting").
 * msph_pair_2D, legacy_f's dispatch of a Micro-SPH pass to its pair
 * routine, has no C twin: each C module (color_cal_celij, ...) passes its
 * pair function to the visit directly. */
#ifndef MSPH_CELL_VISIT_H
#define MSPH_CELL_VISIT_H

#include "periodicitycorrection_2d.h"
#include "sph_combo.h"
#include "sph_pair.h"
#include "sph_state.h"

/* what the pairs of one visit accumulate that is not per particle: the
 * running maximum of the viscous time-step monitor (pair_prepare.h).  It
 * belongs to the visit, not to the shared state; the force visits combine
 * it with the run's once, at the end (pair_visit_end). */
struct sph_visit_acc {
    float visc_dt;
    int riemann_fail; /* a Riemann pair found no HLLC branch (NaN states,
                         riemann-and-corrections.md 4.6 item 5, 11 #3) */
    struct sph_pair_i pi; /* particle i of the current run of pairs of a
                             force visit (sph_pair.h; unused elsewhere) */
};

/* a pair function: the interaction of pair (i, j) in the combination c of
 * run constants (sph_combo.h: constants in each inlined copy) */
typedef void (*sph_pair_fn)(struct sph_state *s, struct sph_visit_acc *acc,
                            struct sph_combo c, int i, int j, xz_t drx,
                            xz_t drz, float rr2);

/* the pairs in range of one particle i with the candidates of one list
 * (a run of pairs), gathered before they are evaluated: the tests of the
 * candidates need no branch (visit_batch_test), so a partner out of range
 * costs no mispredicted branch, and the pairs of a batch can be prepared
 * in SIMD lanes (pair_dalrymple_2d_batch).  The pairs are evaluated after
 * the tests, in list order, which is the legacy order: the tests read
 * only positions, which no pair function writes.  VISIT_CHUNK candidates
 * at most per batch: a longer list gives several. */
enum { VISIT_CHUNK = 64 };

struct visit_batch {
    int n;                  /* pairs in range */
    int j[VISIT_CHUNK];     /* their partners, in list order */
    xz_t drx[VISIT_CHUNK];  /* x_i - x_j (periodic-corrected) */
    xz_t drz[VISIT_CHUNK];  /* z_i - z_j */
    float rr2[VISIT_CHUNK]; /* squared distance */
};

/* adds the candidate j at (drx, drz) to b when 1e-18 < r^2 < 4h^2
 * (algorithm.md 17.5 step 2), without a branch */
static inline __attribute__((always_inline)) void
visit_batch_test(struct visit_batch *b, int j, xz_t drx, xz_t drz,
                 float fourh2)
{
    float rr2 = (float)(drx * drx + drz * drz);
    int k = b->n;
    b->j[k] = j;
    b->drx[k] = drx;
    b->drz[k] = drz;
    b->rr2[k] = rr2;
    b->n = k + ((rr2 < fourh2) & (rr2 > 1.e-18f));
}

/* what a visit does with a batch of pairs (i, b->j[k]): the pair function
 * pair on each, in order (visit_batch_pairs), or a force visit's own
 * evaluation of the batch, which gives the same (pair_dalrymple_2d_batch:
 * what depends on one pair alone in lanes, then the pairs in order) */
typedef void (*sph_batch_fn)(struct sph_state *s, struct sph_visit_acc *acc,
                             const struct visit_batch *b, int i,
                             sph_pair_fn pair, struct sph_combo c);

static inline __attribute__((always_inline)) void
visit_batch_pairs(struct sph_state *s, struct sph_visit_acc *acc,
                  const struct visit_batch *b, int i, sph_pair_fn pair,
                  struct sph_combo c)
{
    for (int k = 0; k < b->n; k++)
        pair(s, acc, c, i, b->j[k], b->drx[k], b->drz[k], b->rr2[k]);
}

/* what a visit does around the run of pairs of particle i: nothing
 * (visit_i_none), or, in the force visits, read i's values and sums
 * before the run and store the sums after it (pair_prepare.h:
 * pair_run_begin, pair_run_end) */
typedef void (*sph_run_fn)(struct sph_state *s, struct sph_visit_acc *acc,
                           int i);

static inline void visit_i_none(struct sph_state *s, struct sph_visit_acc *acc,
                                int i)
{
    (void)s;
    (void)acc;
    (void)i;
}

/* neighbour-cell visit: every particle of kind kind_p1 in cell j1 against
 * every particle of kinds ini_kind_p2..2 in cell j2, in list order; the
 * x-periodic correction uses the column flag lx2; begin and end around
 * each run of pairs of one i, batch on its pairs in range */
static inline __attribute__((always_inline)) void
visit_neighbour_cells_runs(struct sph_state *s, struct sph_visit_acc *acc,
                           int j1, int j2, int kind_p1, int ini_kind_p2,
                           int lx2, sph_pair_fn pair, sph_batch_fn batch,
                           sph_run_fn begin, sph_run_fn end,
                           struct sph_combo c)
{
    int periodic = s->ii->i_periodicOBs[0] == 1;
    float fourh2 = s->cr->fourh2;
    const int *list1 = sph_cell_list(s, j1, kind_p1);
    int n1 = *sph_nc(s, j1, kind_p1);
    const xz_t *xp = s->xp, *zp = s->zp;
    for (int kind_p2 = ini_kind_p2; kind_p2 <= 2; kind_p2++) {
        int n2 = *sph_nc(s, j2, kind_p2);
        if (n2 == 0)
            continue;
        const int *list2 = sph_cell_list(s, j2, kind_p2);
        for (int ii = 1; ii <= n1; ii++) {
            int i = list1[ii];
            xz_t xi = xp[i], zi = zp[i];
            begin(s, acc, i);
            for (int j0 = 1; j0 <= n2; j0 += VISIT_CHUNK) {
                int jn = n2 - j0 < VISIT_CHUNK ? n2 : j0 + VISIT_CHUNK - 1;
                struct visit_batch b;
                b.n = 0;
                for (int jj = j0; jj <= jn; jj++) {
                    int j = list2[jj];
                    xz_t drx = xi - xp[j];
                    xz_t drz = zi - zp[j];
                    if (periodic)
                        periodicitycorrection_2d(s, i, j, &drx, lx2);
                    visit_batch_test(&b, j, drx, drz, fourh2);
                }
                batch(s, acc, &b, i, pair, c);
            }
            end(s, acc, i);
        }
    }
}

static inline __attribute__((always_inline)) void
visit_neighbour_cells(struct sph_state *s, struct sph_visit_acc *acc, int j1,
                      int j2, int kind_p1, int ini_kind_p2, int lx2,
                      sph_pair_fn pair, struct sph_combo c)
{
    visit_neighbour_cells_runs(s, acc, j1, j2, kind_p1, ini_kind_p2, lx2, pair,
                               visit_batch_pairs, visit_i_none, visit_i_none,
                               c);
}

/* same-cell visit of cell j1: kind_p1 = 1 gives every boundary-fluid pair,
 * kind_p1 = 2 every fluid pair with j after i in the list; no periodic
 * correction; begin and end around each run of pairs of one i, batch on
 * its pairs in range */
static inline __attribute__((always_inline)) void
visit_same_cell_runs(struct sph_state *s, struct sph_visit_acc *acc, int j1,
                     int kind_p1, sph_pair_fn pair, sph_batch_fn batch,
                     sph_run_fn begin, sph_run_fn end, struct sph_combo c)
{
    float fourh2 = s->cr->fourh2;
    const int *list1 = sph_cell_list(s, j1, kind_p1);
    const int *list2 = sph_cell_list(s, j1, 2);
    int n1 = *sph_nc(s, j1, kind_p1);
    int n2 = *sph_nc(s, j1, 2);
    const xz_t *xp = s->xp, *zp = s->zp;
    for (int ii = 1; ii <= n1; ii++) {
        int i = list1[ii];
        xz_t xi = xp[i], zi = zp[i];
        begin(s, acc, i);
        for (int j0 = kind_p1 == 1 ? 1 : ii + 1; j0 <= n2; j0 += VISIT_CHUNK) {
            int jn = n2 - j0 < VISIT_CHUNK ? n2 : j0 + VISIT_CHUNK - 1;
            struct visit_batch b;
            b.n = 0;
            for (int jj = j0; jj <= jn; jj++) {
                int j = list2[jj];
                visit_batch_test(&b, j, xi - xp[j], zi - zp[j], fourh2);
            }
            batch(s, acc, &b, i, pair, c);
        }
        end(s, acc, i);
    }
}

static inline __attribute__((always_inline)) void
visit_same_cell(struct sph_state *s, struct sph_visit_acc *acc, int j1,
                int kind_p1, sph_pair_fn pair, struct sph_combo c)
{
    visit_same_cell_runs(s, acc, j1, kind_p1, pair, visit_batch_pairs,
                         visit_i_none, visit_i_none, c);
}

/* same-cell visit of the boundary particles of cell j1 among themselves,
 * every pair with j after i in the list (the floating-body variants'
 * first part of a pass-A self visit, floating-bodies.md 3.1) */
static inline __attribute__((always_inline)) void
visit_same_cell_boundary(struct sph_state *s, struct sph_visit_acc *acc, int j1,
                         sph_pair_fn pair, struct sph_combo c)
{
    float fourh2 = s->cr->fourh2;
    const int *list1 = sph_cell_list(s, j1, 1);
    int n1 = *sph_nc(s, j1, 1);
    for (int ii = 1; ii <= n1; ii++) {
        int i = list1[ii];
        for (int jj = ii + 1; jj <= n1; jj++) {
            int j = list1[jj];
            xz_t drx = s->xp[i] - s->xp[j];
            xz_t drz = s->zp[i] - s->zp[j];
            float rr2 = (float)(drx * drx + drz * drz);
            if (rr2 < fourh2 && rr2 > 1.e-18f)
                pair(s, acc, c, i, j, drx, drz, rr2);
        }
    }
}

#endif /* MSPH_CELL_VISIT_H */
