/* msph_solve.c -- one solver run on dynamically sized storage, with an
 * optional progress line (simulated time of tmax, steps, particles, wall
 * time, ETA).  Compiled per XZ kind; the kind-8 build's symbols get the
 * suffix _xz8 (Makefile), which gives msph_solve_xz8. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, kill */

#include "msph_solve.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "msph_checkpoint.h"
#include "sph_state.h"
#include "sphysics_2d.h"

/* a per-particle loop takes threads from this many elements per thread
 * (sph_loop_threads): a shorter loop takes a few microseconds, not much
 * more than waking the threads, and on a machine with fewer free cores
 * than threads every parallel region can wait a time slice for a thread
 * (docs/performance.md); MSPH_LOOP_MIN overrides it (tests: 1, so that
 * the small decks take the threaded loops) */
enum { MSPH_LOOP_MIN_DEFAULT = 4096 };

struct progress {
    struct timespec start;
    double last;
    int show;             /* 1: the progress line */
    int checkpoints;      /* checkpoints written by this process */
    int kill_before;      /* MSPH_TEST_KILL_BEFORE_CHECKPOINT (0: none) */
};

/* the snapshot hook of --checkpoint.  For tests only, the environment
 * variable MSPH_TEST_KILL_BEFORE_CHECKPOINT=k makes the process kill itself
 * (SIGKILL, as kill -9 does) where it would write its k-th checkpoint:
 * after that step's PART, DT, RESTART and ENERGY output, before the
 * checkpoint, the place a resume must cut the appended files back from */
static int snapshot(struct sph_state *s, void *data)
{
    struct progress *pg = data;
    if (++pg->checkpoints == pg->kill_before) {
        fflush(NULL);
        kill(getpid(), SIGKILL);
    }
    return msph_checkpoint_write(s);
}

static int resume(struct sph_state *s, void *data)
{
    (void)data;
    return msph_checkpoint_resume(s);
}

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
    if (!pg->show)
        return;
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
    const char *lm = getenv("MSPH_LOOP_MIN");
    s.loop_min = lm != NULL && atoi(lm) > 0 ? atoi(lm) : MSPH_LOOP_MIN_DEFAULT;
    /* a new run makes the folder's checkpoint stale: it no longer
     * describes the files (docs/checkpoint.md) */
    if (st == MSPH_OK && !opt->resume) {
        remove(MSPH_CHECKPOINT_FILE);
        remove(MSPH_CHECKPOINT_FILE ".partial");
    }
    if (st == MSPH_OK) {
        const char *kb = getenv("MSPH_TEST_KILL_BEFORE_CHECKPOINT");
        struct progress pg = {.last = -1,
                              .show = opt->progress,
                              .kill_before = kb != NULL ? atoi(kb) : 0};
        clock_gettime(CLOCK_MONOTONIC, &pg.start);
        struct sph_run_hooks hooks = {
            .progress = opt->progress ? show_progress : NULL,
            .resume = opt->resume ? resume : NULL,
            .snapshot = opt->checkpoint || opt->resume ? snapshot : NULL,
            .data = &pg};
        st = sphysics_2d_run(&s, &hooks);
        if (st == MSPH_OK && opt->summary) {
            printf("msph: %d steps to t = %.9g s, %d particles (%d boundary), "
                   "%d PART files, %.1f s, %s mode, %d thread%s\n",
                   s.si->itime, s.sr->time, s.ii->np, s.ii->nb, s.si->ngrab,
                   seconds_since(&pg.start), opt->fast ? "fast" : "exact",
                   s.threads_ran > 1 ? s.threads_ran : 1,
                   s.threads_ran > 1 ? "s" : "");
            /* the cost of the steps alone (make bench's per-pair figures) */
            printf("msph: steps and filters %.3f s (start-up and output "
                   "excluded)\n", s.compute_s);
        }
    }
    if (st != MSPH_OK && e != NULL)
        *e = s.err;
    sph_state_free(&s);
    return st;
}
