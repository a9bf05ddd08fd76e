/* cell_pairs_threads_2d.c -- the pair visits of cell_pairs_2d (spec
 * algorithm.md 5.2, 12) on several threads, bit-identical to the serial
 * visit.
 *
 * Why the bits stay: every pair adds into its two particles only, so a
 * particle's result depends only on the order of the visits that touch
 * its cell.  The serial order is: row by row, in a row cell by cell, each
 * cell's E, N, NW, NE visits (cell_pairs_cell.h); then every cell's same-
 * cell visit; then the x-periodic visits.  A neighbour visit from cell
 * (x, z) touches the cells (x, z), (x+1, z) and (x-1..x+1, z+1), so the
 * cells of row z are touched by the visits of rows z-1 and z only, row
 * z-1's coming first.  The threads take whole rows in increasing order;
 * before the visits of cell (x, z) a thread waits until row z-1 is done
 * up to cell x+2 (the last of row z-1 that touches (x, z) or (x+1, z));
 * it does so for a block of cells at a time (WAVE_BLOCK: waiting for more
 * than needed is safe, and fewer waits cost less).
 * The visits of a row stay in the row's order on one thread, and the
 * visits of row z-1 that touch a cell all come before row z's: each
 * particle gets its terms in the serial order (a wavefront over the
 * rows).  The same-cell visits touch their own cell only and run after
 * all neighbour visits; the few x-periodic visits run serially last.
 *
 * What a visit writes besides the particles' sums: the viscous monitor
 * (sph_step_r visc_dt, a maximum, which does not depend on the order) and
 * an error record; each thread has its own copy of both (a copy of the
 * state with its own step_r block), combined after the pass. */
#define _POSIX_C_SOURCE 200809L /* nanosleep */

#include "cell_pairs_threads_2d.h"

#include <sched.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <time.h>

#include <omp.h>

#include "ac_periodic_2d.h"
#include "cell_pairs_cell.h"
#include "self_2d.h"
#include "sph_pass.h"

/* busy checks before a waiting thread yields its core, and as many again
 * before it sleeps; the cells of a row a thread visits between two looks
 * at the row before (fewer looks, a longer lag between the rows) */
enum { WAIT_SPINS = 200, WAVE_BLOCK = 8 };

/* waits until row_done >= need: spinning first (the row ahead is usually
 * a few cells from done), then yielding the core, then sleeping 20 us at a
 * time, so that a machine with fewer free cores than threads still runs
 * the thread that is waited for */
static void wait_row(const atomic_int *row_done, int need)
{
    const struct timespec nap = {0, 20000};
    for (int spin = 0;
         atomic_load_explicit(row_done, memory_order_acquire) < need; spin++)
        if (spin >= 2 * WAIT_SPINS)
            nanosleep(&nap, NULL);
        else if (spin >= WAIT_SPINS)
            sched_yield();
}

/* one pass (kind_p1) of neighbour and same-cell visits on the threads;
 * row_done[lz] = the last cell of row lz whose visits are complete */
static void pass_threads(struct sph_state *s, int iwhat, int kind_p1,
                         int ini_kind_p2, atomic_int *row_done,
                         struct sph_step_r *sr_t, msph_error *err_t)
{
    int ncx = s->gi->ncx, ncz = s->gi->ncz, nct = s->gi->nct;
    atomic_int next_row;
    atomic_init(&next_row, 1);
    for (int lz = 0; lz <= ncz; lz++)
        atomic_init(&row_done[lz], lz == 0 ? ncx : 0);
#pragma omp parallel num_threads(s->threads)
    {
        int t = omp_get_thread_num();
        struct sph_state ts = *s;
        sr_t[t] = *s->sr;
        ts.sr = &sr_t[t];
        for (;;) {
            int lz = atomic_fetch_add(&next_row, 1);
            if (lz > ncz)
                break;
            /* a block of cells at a time: one wait (for the block's last
             * cell + 2) and one release per block */
            for (int bx = 1; bx <= ncx; bx += WAVE_BLOCK) {
                int ex = bx + WAVE_BLOCK - 1 < ncx ? bx + WAVE_BLOCK - 1 : ncx;
                wait_row(&row_done[lz - 1], ex + 2 < ncx ? ex + 2 : ncx);
                for (int lx = bx; lx <= ex; lx++)
                    if (*sph_nc(&ts, lx + (lz - 1) * ncx, kind_p1) > 0)
                        cell_pairs_cell(&ts, iwhat, lx, lz, kind_p1,
                                        ini_kind_p2);
                atomic_store_explicit(&row_done[lz], ex, memory_order_release);
            }
        }
#pragma omp barrier
#pragma omp for schedule(dynamic, 16)
        for (int j1 = 1; j1 <= nct; j1++)
            if (*sph_nc(&ts, j1, kind_p1) > 0)
                self_2d(&ts, iwhat, j1, kind_p1, ini_kind_p2);
        err_t[t] = ts.err;
        if (t == 0)
            s->threads_ran = omp_get_num_threads();
    }
    for (int t = 0; t < s->threads; t++) {
        float v = sr_t[t].visc_dt;
        s->sr->visc_dt = v > s->sr->visc_dt ? v : s->sr->visc_dt;
        if (err_t[t].status != MSPH_OK && s->err.status == MSPH_OK)
            s->err = err_t[t];
    }
}

int cell_pairs_threads_2d(struct sph_state *s, int iwhat)
{
    int ncz = s->gi->ncz;
    int nthr = s->threads;
    atomic_int *row_done = malloc((size_t)(ncz + 1) * sizeof *row_done);
    struct sph_step_r *sr_t = malloc((size_t)nthr * sizeof *sr_t);
    msph_error *err_t = malloc((size_t)nthr * sizeof *err_t);
    if (row_done == NULL || sr_t == NULL || err_t == NULL) {
        free(row_done);
        free(sr_t);
        free(err_t);
        return MSPH_ENOMEM;
    }
    int fluid_only = sph_pass_fluid_only(iwhat);
    for (int kind_p1 = fluid_only ? 2 : 1; kind_p1 <= 2; kind_p1++) {
        int ini_kind_p2 = (kind_p1 == 1 || fluid_only) ? 2 : 1;
        pass_threads(s, iwhat, kind_p1, ini_kind_p2, row_done, sr_t, err_t);
        if (s->ii->i_periodicOBs[0] == 1)
            ac_periodic_2d(s, iwhat, kind_p1, ini_kind_p2);
    }
    free(row_done);
    free(sr_t);
    free(err_t);
    return MSPH_OK;
}
