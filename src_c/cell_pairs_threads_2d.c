/* cell_pairs_threads_2d.c -- the pair visits of cell_pairs_2d (spec
 * algorithm.md 5.2, 12) on several threads, bit-identical to the serial
 * visit.
 *
 * Why the bits stay: every pair adds into its two particles only, so a
 * particle's result depends only on the order of the visits that touch
 * its cell.  The serial order is: row by row, in a row cell by cell, each
 * cell's E, N, NW, NE visits (cell_pairs_cell.h); then every cell's same-
 * cell visit; then the x-periodic visits.  A neighbour visit from cell
 * (x, z) touches the cells (x, z), (x+1, z) and (x-1..x+1, z+1).
 *
 * The threads split the grid into strips of columns (at least 3 wide,
 * balanced by particle count); thread t visits the cells of strip t row
 * by row, in the serial order within the strip.  Two strips t, t+1 touch
 * common cells only at their seam, and two rules put those visits in the
 * serial order:
 *   1. strip t+1 starts row z when strip t has finished row z (its last
 *      cell's visits touch the first cells of strip t+1, rows z and z+1);
 *   2. strip t visits its last two cells of row z when strip t+1 has done
 *      its first two cells of row z-1 (whose NW and N visits touch them).
 * Strips three columns wide keep strips t and t+2 apart.  So thread t+1
 * works on row z-1 while thread t is on row z: a wavefront over the strips
 * with two waits per row, and each strip's particles (the generator numbers
 * particles column by column) are mostly its own thread's memory.  The
 * same-cell visits touch their own cell only and run after all neighbour
 * visits, strip by strip; the few x-periodic visits run serially last.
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
 * before it sleeps; the narrowest strip */
enum { WAIT_SPINS = 200, STRIP_MIN = 3 };

/* a strip's progress: (z - 1) ncx + x of its last cell done, on a cache
 * line of its own */
struct strip_progress {
    atomic_int done;
    char pad[64 - sizeof(atomic_int)];
};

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

/* the strips: columns x0[k]..x0[k+1]-1 for k = 0..n-1, balanced by the
 * number of particles; returns n (1 when the grid is too narrow) */
static int make_strips(const struct sph_state *s, int nthr, int *x0)
{
    int ncx = s->gi->ncx, ncz = s->gi->ncz;
    int n = ncx / STRIP_MIN < nthr ? ncx / STRIP_MIN : nthr;
    if (n < 1)
        n = 1;
    long total = 0;
    for (int c = 1; c <= s->gi->nct; c++)
        total += *sph_nc(s, c, 1) + *sph_nc(s, c, 2);
    x0[0] = 1;
    long cum = 0;
    int k = 1;
    for (int x = 1; x <= ncx && k < n; x++) {
        for (int z = 1; z <= ncz; z++) {
            int c = x + (z - 1) * ncx;
            cum += *sph_nc(s, c, 1) + *sph_nc(s, c, 2);
        }
        /* strip k starts after column x once its share is reached, keeping
         * every strip STRIP_MIN wide and room for the strips after it */
        if (cum * n >= total * k && x + 1 - x0[k - 1] >= STRIP_MIN &&
            ncx - x >= (n - k) * STRIP_MIN)
            x0[k++] = x + 1;
    }
    n = k;
    x0[n] = ncx + 1;
    return n;
}

static void wait_done(const struct strip_progress *p, int need)
{
    wait_row(&p->done, need);
}

/* the neighbour visits of strip k (rules 1, 2 above) */
static void strip_visits(struct sph_state *ts, int iwhat, int kind_p1,
                         int ini_kind_p2, int k, int n, const int *x0,
                         struct strip_progress *prog)
{
    int ncx = ts->gi->ncx, ncz = ts->gi->ncz;
    int xa = x0[k], xb = x0[k + 1] - 1;
    for (int lz = 1; lz <= ncz; lz++) {
        int row = (lz - 1) * ncx;
        if (k > 0)
            wait_done(&prog[k - 1], row + xa - 1);
        for (int lx = xa; lx <= xb; lx++) {
            if (k + 1 < n && lz > 1 && lx >= xb - 1)
                wait_done(&prog[k + 1], row - ncx + xb + 2);
            if (*sph_nc(ts, lx + row, kind_p1) > 0)
                cell_pairs_cell(ts, iwhat, lx, lz, kind_p1, ini_kind_p2);
            atomic_store_explicit(&prog[k].done, row + lx,
                                  memory_order_release);
        }
    }
}

/* one pass (kind_p1) of neighbour and same-cell visits on the threads */
static void pass_threads(struct sph_state *s, int iwhat, int kind_p1,
                         int ini_kind_p2, int *x0, struct strip_progress *prog,
                         struct sph_step_r *sr_t, msph_error *err_t)
{
    int ncx = s->gi->ncx, ncz = s->gi->ncz;
    int n = make_strips(s, s->threads, x0);
    for (int k = 0; k < n; k++)
        atomic_init(&prog[k].done, 0);
#pragma omp parallel num_threads(n)
    {
        int t = omp_get_thread_num();
        struct sph_state ts = *s;
        sr_t[t] = *s->sr;
        ts.sr = &sr_t[t];
        strip_visits(&ts, iwhat, kind_p1, ini_kind_p2, t, n, x0, prog);
#pragma omp barrier
        for (int lz = 1; lz <= ncz; lz++)
            for (int lx = x0[t]; lx < x0[t + 1]; lx++) {
                int j1 = lx + (lz - 1) * ncx;
                if (*sph_nc(&ts, j1, kind_p1) > 0)
                    self_2d(&ts, iwhat, j1, kind_p1, ini_kind_p2);
            }
        err_t[t] = ts.err;
        if (t == 0)
            s->threads_ran = omp_get_num_threads();
    }
    for (int t = 0; t < n; t++) {
        float v = sr_t[t].visc_dt;
        s->sr->visc_dt = v > s->sr->visc_dt ? v : s->sr->visc_dt;
        if (err_t[t].status != MSPH_OK && s->err.status == MSPH_OK)
            s->err = err_t[t];
    }
}

int cell_pairs_threads_2d(struct sph_state *s, int iwhat)
{
    int nthr = s->threads;
    int *x0 = malloc((size_t)(nthr + 1) * sizeof *x0);
    struct strip_progress *prog = aligned_alloc(
        sizeof *prog, (size_t)nthr * sizeof *prog);
    struct sph_step_r *sr_t = malloc((size_t)nthr * sizeof *sr_t);
    msph_error *err_t = malloc((size_t)nthr * sizeof *err_t);
    if (x0 == NULL || prog == NULL || sr_t == NULL || err_t == NULL) {
        free(x0);
        free(prog);
        free(sr_t);
        free(err_t);
        return MSPH_ENOMEM;
    }
    int fluid_only = sph_pass_fluid_only(iwhat);
    for (int kind_p1 = fluid_only ? 2 : 1; kind_p1 <= 2; kind_p1++) {
        int ini_kind_p2 = (kind_p1 == 1 || fluid_only) ? 2 : 1;
        pass_threads(s, iwhat, kind_p1, ini_kind_p2, x0, prog, sr_t, err_t);
        if (s->ii->i_periodicOBs[0] == 1)
            ac_periodic_2d(s, iwhat, kind_p1, ini_kind_p2);
    }
    free(x0);
    free(prog);
    free(sr_t);
    free(err_t);
    return MSPH_OK;
}
