/* msph_solve.c -- one solver run on dynamically sized storage, with an
 * optional progress line (simulated time of tmax, steps, particles, wall
 * time, ETA).  Compiled per XZ kind; the kind-8 build's symbols get the
 * suffix _xz8 (Makefile), which gives msph_solve_xz8. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */

#include "msph_solve.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "msph_checkpoint.h"
#include "sph_state.h"
#include "sphysics_2d.h"

struct progress {
    struct timespec start;
    double last;
};

static double seconds_since(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) +
           1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

static void show_progress(const struct sph_state *s, void *data)
{
    struct progress *pg = data;
    double wall = seconds_since(&pg->start);
    double t = s->sr->time, tmax = s->ir->tmax;
    int done = t >= tmax;
    if (!done && wall - pg->last < 0.5)
        return;
    pg->last = wall;
    double eta = t > 0 ? wall * (tmax - t) / t : 0;
    if (eta < 0)
        eta = 0;
    fprintf(stderr,
            "\rmsph: t = %.4g of %.4g s, %d steps, %d particles, "
            "%.0f s, ETA %.0f s   ",
            t, tmax, s->si->itime, s->ii->np, wall, eta);
    if (done)
        fputc('\n', stderr);
    fflush(stderr);
}

int msph_solve(const struct msph_solve_options *opt, msph_error *e)
{
    struct sph_state s;
    int st = sph_state_init(&s);
    s.threads = opt->threads;
    s.fast = opt->fast;
    if (st == MSPH_OK) {
        struct progress pg = {.last = -1};
        clock_gettime(CLOCK_MONOTONIC, &pg.start);
        struct sph_run_hooks hooks = {
            .progress = opt->progress ? show_progress : NULL,
            .resume = opt->resume ? msph_checkpoint_resume : NULL,
            .snapshot = opt->checkpoint || opt->resume ? msph_checkpoint_write
                                                      : NULL,
            .data = &pg};
        st = sphysics_2d_run(&s, &hooks);
        if (st == MSPH_OK && opt->summary)
            printf("msph: %d steps to t = %.9g s, %d particles (%d boundary), "
                   "%d PART files, %.1f s, %s mode, %d thread%s\n",
                   s.si->itime, s.sr->time, s.ii->np, s.ii->nb, s.si->ngrab,
                   seconds_since(&pg.start), opt->fast ? "fast" : "exact",
                   s.threads_ran > 1 ? s.threads_ran : 1,
                   s.threads_ran > 1 ? "s" : "");
    }
    if (st != MSPH_OK && e != NULL)
        *e = s.err;
    sph_state_free(&s);
    return st;
}
