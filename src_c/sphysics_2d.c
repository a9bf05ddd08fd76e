/* sphysics_2d.c -- the main loop: snapshot decision on the old time, one
 * step, n := n + 1, t := t + dt (the next step's dt), PART and RESTART
 * output, density filter, ENERGY and DETPART records, EPART at the end
 * (spec algorithm.md 14, file-formats.md 4), with the watchdog
 * check_state_2d after each step (issue 17) (twin of
 * legacy_f/SPHYSICS_2D.f).  The steps and filters are timed
 * (s->compute_s: msph's summary, make bench). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */

#include "sphysics_2d.h"

#include <stdio.h>
#include <time.h>

#include "atomic_file.h"
#include "check_state_2d.h"
#include "densityfilter_mls_2d.h"
#include "densityfilter_shepard_2d.h"
#include "divide_2d.h"
#include "dump_state_2d.h"
#include "energy_2d.h"
#include "fortran_format.h"
#include "getdata_2d.h"
#include "ini_divide_2d.h"
#include "keep_list_2d.h"
#include "poute_2d.h"
#include "step_predictor_corrector_2d.h"
#include "step_predictor_corrector_conservative_2d.h"
#include "step_symplectic_conservative_2d.h"
#include "step_symplectic_2d.h"
#include "step_verlet_2d.h"

/* creates (or empties) a file; with header, writes it as a list-directed
 * character record */
static int create_file(struct sph_state *s, const char *name, const char *mode,
                       const char *header)
{
    FILE *fp = fopen(name, mode);
    if (fp == NULL)
        return msph_error_set(&s->err, MSPH_EIO, name, 0, NULL,
                              "cannot create the file");
    if (header != NULL) {
        char rec[128];
        fort_list_char(header, rec, sizeof rec);
        fprintf(fp, "%s\n", rec);
    }
    if (fclose(fp) != 0)
        return msph_error_set(&s->err, MSPH_EIO, name, 0, NULL, "write error");
    return MSPH_OK;
}

static int write_restart(struct sph_state *s)
{
    atomic_file f;
    if (atomic_open(&f, "RESTART", &s->err) != MSPH_OK)
        return s->err.status;
    char i1[9], t[17], i2[9], d[17];
    fort_i8(s->si->itime, i1);
    fort_e16_8(s->sr->time, t);
    fort_i8(s->si->ngrab, i2);
    fort_e16_8(s->ir->dt, d);
    fprintf(f.fp, "%s%s%s%s\n", i1, t, i2, d);
    return atomic_close(&f, &s->err);
}

static int step(struct sph_state *s)
{
    if (s->ii->iRiemannSolver == 1) /* riemann-and-corrections.md 7.7, 7.8 */
        return s->ii->i_algorithm == 1 ? step_predictor_corrector_conservative_2d(s)
                                       : step_symplectic_conservative_2d(s);
    switch (s->ii->i_algorithm) {
    case 1:
        return step_predictor_corrector_2d(s);
    case 2:
        return step_verlet_2d(s);
    default:
        return step_symplectic_2d(s);
    }
}

/* the monotonic clock in seconds */
static double clock_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int filter(struct sph_state *s)
{
    if (s->ii->i_densityFilter == 1) {
        densityfilter_shepard_2d(s);
        return MSPH_OK;
    }
    return densityfilter_mls_2d(s);
}

/* the start-up after getdata_2D: counters, ENERGY's first record, the
 * cell lists, DT and MovingBodyHistory.out */
static int start_up(struct sph_state *s)
{
    struct sph_step_i *si = s->si;
    struct sph_step_r *sr = s->sr;
    const struct sph_indat_i *ii = s->ii;
    int st;
    si->nlost = 0;
    sr->E_acc = 0.0f;
    sr->D_acc = 0.0f;
    sr->visc_dt = 0.0f;

    /* ENERGY is always created anew; DT is appended to on a restart */
    if ((st = create_file(s, "ENERGY", "w", NULL)) != MSPH_OK ||
        (st = energy_2d(s)) != MSPH_OK)
        return st;
    ini_divide_2d(s, 1);
    if ((st = divide_2d(s, 1, ii->nbf, 1)) != MSPH_OK)
        return st;
    keep_list_2d(s, 1);
    if (ii->i_restartRun == 1 || ii->i_restartRun == 3)
        st = create_file(s, "DT", "a", NULL);
    else
        st = create_file(s, "DT", "w", "time dt1 dt2 dt_new");
    if (st != MSPH_OK)
        return st;
    /* the watchdog's floor (check_state_2d; a resume restores it) */
    s->sr->dt_floor = SPH_DT_FLOOR_FRACTION * s->ir->dt;
    return create_file(s, "MovingBodyHistory.out", "w", NULL);
}

int sphysics_2d_run(struct sph_state *s, const struct sph_run_hooks *hooks)
{
    static const struct sph_run_hooks none;
    const struct sph_run_hooks *h = hooks != NULL ? hooks : &none;
    int st = getdata_2d(s);
    if (st != MSPH_OK)
        return st;
    struct sph_step_i *si = s->si;
    struct sph_step_r *sr = s->sr;
    const struct sph_indat_i *ii = s->ii;
    const struct sph_indat_r *ir = s->ir;
    st = h->resume != NULL ? h->resume(s, h->data) : start_up(s);
    if (st != MSPH_OK)
        return st;

    while (sr->time < ir->tmax) {
        sr->visc_dt = 0.0f;
        si->iSnapshot =
            (sr->time - ir->trec_ini) - ir->out * (float)si->ngrab >= ir->out
                ? 1
                : 0;
        double t0 = clock_s();
        if ((st = step(s)) != MSPH_OK)
            return st;
        s->compute_s += clock_s() - t0;
        float dt_used = ir->dt;
        float time_before = sr->time;
        si->itime = si->itime + 1;
        sr->time = sr->time + dt_used;
        if ((st = check_state_2d(s, time_before)) != MSPH_OK)
            return st;

        if (si->iSnapshot == 1) {
            si->ngrab = si->ngrab + 1;
            if ((st = poute_2d(s, 1)) != MSPH_OK ||
                (st = write_restart(s)) != MSPH_OK)
                return st;
        }
        int dumping = s->du->ndump > 0;
        if (ii->i_densityFilter > 0 && si->itime % ii->ndt_FilterPerform == 0) {
            if (dumping && (st = dump_state_2d(s, 1)) != MSPH_OK)
                return st;
            double t1 = clock_s();
            if ((st = filter(s)) != MSPH_OK)
                return st;
            s->compute_s += clock_s() - t1;
            if (dumping && (st = dump_state_2d(s, 2)) != MSPH_OK)
                return st;
        } else if (dumping && (st = dump_state_2d(s, 0)) != MSPH_OK) {
            return st;
        }

        if (sr->E_acc > ir->out || sr->time == ir->trec_ini) {
            if ((st = energy_2d(s)) != MSPH_OK)
                return st;
            sr->E_acc = 0.0f;
        } else {
            sr->E_acc = sr->E_acc + ir->dt;
        }
        sr->D_acc = sr->D_acc + ir->dt;
        if (sr->time >= ir->t_sta_det && sr->time <= ir->t_end_det &&
            sr->D_acc >= ir->dtrec_det) {
            si->ngrabdet = si->ngrabdet + 1;
            if ((st = poute_2d(s, 2)) != MSPH_OK)
                return st;
            sr->D_acc = 0.0f;
        }
        if (si->iSnapshot == 1 && h->snapshot != NULL &&
            (st = h->snapshot(s, h->data)) != MSPH_OK)
            return st;
        if (h->progress != NULL)
            h->progress(s, h->data);
    }
    return poute_2d(s, 3);
}

int sphysics_2d(struct sph_state *s)
{
    return sphysics_2d_run(s, NULL);
}
