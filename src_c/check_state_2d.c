/* check_state_2d.c -- the numerical watchdog, after each step and before
 * its snapshot (issue 17; docs/robustness.md "Watchdog"): every particle's
 * density finite and positive, its pressure, position and velocity finite;
 * the next time step finite and at least SPH_DT_FLOOR_FRACTION of the
 * run's first one (sr->dt_floor, set by sphysics_2d); the time advanced.
 * Otherwise the run stops with the step, the time, the particle and the
 * quantity, before a snapshot or RESTART of the bad state is written, so
 * the last snapshot and the RESTART that names it stay those of a good
 * state.  It only reads the state: the bytes of a run are unchanged.
 * Twin of legacy_f/check_state_2D.f. */
#include "check_state_2d.h"

#include <float.h>
#include <stdio.h>

static int finite(double v) { return v >= -DBL_MAX && v <= DBL_MAX; }

static int stop(struct sph_state *s, const char *what)
{
    char last[40] = "no snapshot yet";
    if (s->si->ngrab >= 1)
        snprintf(last, sizeof last, "PART_%04d and RESTART are kept",
                 s->si->ngrab);
    return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "watchdog",
                          "step %d, time %.8E s: %s: the run stops (%s; a "
                          "smaller CFL number, INDAT line 38, or time step, "
                          "line 30, may hold it)",
                          s->si->itime, (double)s->sr->time, what, last);
}

int check_state_2d(struct sph_state *s, float time_before)
{
    char what[160];
    for (int i = 1; i <= s->ii->np; i++) {
        const char *q = NULL;
        double v = 0.0;
        if (!(s->rhop[i] > 0.0f) || !finite(s->rhop[i]))
            q = "density", v = s->rhop[i];
        else if (!finite(s->p[i]))
            q = "pressure", v = s->p[i];
        else if (!finite(s->xp[i]) || !finite(s->zp[i]))
            q = "position", v = finite(s->xp[i]) ? s->zp[i] : s->xp[i];
        else if (!finite(s->up[i]) || !finite(s->wp[i]))
            q = "velocity", v = finite(s->up[i]) ? s->wp[i] : s->up[i];
        if (q != NULL) {
            snprintf(what, sizeof what, "particle %d (%s): %s %g", i,
                     i <= s->ii->nb ? "boundary" : "fluid", q, v);
            return stop(s, what);
        }
    }
    float dt = s->ir->dt;
    if (!(dt >= s->sr->dt_floor) || !finite(dt)) {
        snprintf(what, sizeof what,
                 "the time step %g s is below %g of the first one (%g s) "
                 "or not finite",
                 (double)dt, (double)SPH_DT_FLOOR_FRACTION,
                 (double)(s->sr->dt_floor / SPH_DT_FLOOR_FRACTION));
        return stop(s, what);
    }
    if (!(s->sr->time > time_before)) {
        snprintf(what, sizeof what,
                 "the time did not advance (the time step %g s is below "
                 "the rounding of the time)",
                 (double)dt);
        return stop(s, what);
    }
    return MSPH_OK;
}
