/* getdata_2d.c -- INDAT (47 values, one per line, list-directed), the
 * Micro-SPH options (MICROSPH), the restart information, the particles with p
 * and c recomputed by the EoS, the Monaghan normals, the object files; then the
 * derived constants in the legacy order and the domain and cell grid (spec
 * algorithm.md 2, 17.1; twin of legacy_f/getdata_2D.f). */
#include "getdata_2d.h"

#include <math.h>
#include <stdlib.h>

#include "cell_grid.h"
#include "check_dt_microsph_2d.h"
#include "check_indat_2d.h"
#include "color_index.h"
#include "eos_update.h"
#include "ini_conservative_2d.h"
#include "getdata_dumps_2d.h"
#include "list_directed.h"
#include "read_microsph_2d.h"
#include "read_normals_2d.h"
#include "read_objects_2d.h"
#include "read_particles_2d.h"
#include "read_restart_2d.h"
#include "updatenormals_2d.h"

/* the INDAT lines in order (deck-format.md 6) */
static int read_indat(struct sph_state *s)
{
    struct sph_indat_i *ii = s->ii;
    struct sph_indat_r *ir = s->ir;
    struct item {
        const char *name;
        int *iv;
        float *rv;
    } items[47] = {
        {"i_kernel", &ii->i_kernel, 0},
        {"i_algorithm", &ii->i_algorithm, 0},
        {"i_densityFilter", &ii->i_densityFilter, 0},
        {"i_viscos", &ii->i_viscos, 0},
        {"IBC", &ii->IBC, 0},
        {"i_periodicOBs(1)", &ii->i_periodicOBs[0], 0},
        {"i_periodicOBs(2)", &ii->i_periodicOBs[1], 0},
        {"i_periodicOBs(3)", &ii->i_periodicOBs[2], 0},
        {"lattice", &ii->lattice, 0},
        {"i_EoS", &ii->i_EoS, 0},
        {"h_SWL", 0, &ir->h_SWL},
        {"B", 0, &ir->B},
        {"gamma", 0, &ir->gamma},
        {"coef", 0, &ir->coef},
        {"eps", 0, &ir->eps},
        {"rho0", 0, &ir->rho0},
        {"viscos_val", 0, &ir->viscos_val},
        {"visc_wall", 0, &ir->visc_wall},
        {"vlx", 0, &ir->vlx},
        {"vly", 0, &ir->vly},
        {"vlz", 0, &ir->vlz},
        {"dx", 0, &ir->dx},
        {"dy", 0, &ir->dy},
        {"dz", 0, &ir->dz},
        {"h", 0, &ir->h},
        {"np", &ii->np, 0},
        {"nb", &ii->nb, 0},
        {"nbf", &ii->nbf, 0},
        {"ivar_dt", &ii->ivar_dt, 0},
        {"dt", 0, &ir->dt},
        {"tmax", 0, &ir->tmax},
        {"out", 0, &ir->out},
        {"trec_ini", 0, &ir->trec_ini},
        {"dtrec_det", 0, &ir->dtrec_det},
        {"t_sta_det", 0, &ir->t_sta_det},
        {"t_end_det", 0, &ir->t_end_det},
        {"i_restartRun", &ii->i_restartRun, 0},
        {"CFL_number", 0, &ir->CFL_number},
        {"TE0", 0, &ir->TE0},
        {"i_kernelcorrection", &ii->i_kernelcorrection, 0},
        {"iRiemannSolver", &ii->iRiemannSolver, 0},
        {"iTVD", &ii->iTVD, 0},
        {"beta_lim", 0, &ir->beta_lim},
        {"i_vort", &ii->i_vort, 0},
        {"ndt_VerletPerform", &ii->ndt_VerletPerform, 0},
        {"ndt_FilterPerform", &ii->ndt_FilterPerform, 0},
        {"ndt_DBCPerform", &ii->ndt_DBCPerform, 0},
    };
    msph_error *e = &s->err;
    char *text;
    long size;
    if (ld_load_file("INDAT", &text, &size, e) != MSPH_OK)
        return msph_error_set(e, MSPH_EIO, "INDAT", 0, NULL,
                              "cannot open the file (run the generator "
                              "here first)");
    ld_reader rd;
    ld_init(&rd, text, size, "INDAT");
    int st = MSPH_OK;
    for (int k = 0; k < 47 && st == MSPH_OK; k++) {
        if (items[k].iv != NULL)
            st = ld_read_int(&rd, items[k].name, items[k].iv, e);
        else
            st = ld_read_real4(&rd, items[k].name, items[k].rv, e);
    }
    free(text);
    return st;
}

/* derived constants after the particles and object files (17.1) */
static void constants(struct sph_state *s)
{
    struct sph_const_r *cr = s->cr;
    float h = s->ir->h, dx = s->ir->dx, dz = s->ir->dz;
    cr->deltap = sqrtf(dx * dx + dz * dz) / 2.0f;
    cr->Smag = (0.12f * cr->deltap) * (0.12f * cr->deltap);
    cr->Blin = ((2.0f / 3.0f) * 0.0066f * cr->deltap) * cr->deltap;
    cr->pi = 4.0f * atanf(1.0f);
    cr->twopi = 2.0f * cr->pi;
    cr->two_h = 2.0f * h;
    cr->four_h = 4.0f * h;
    cr->six_h = 6.0f * h;
    cr->h_100 = 0.01f * h;
    cr->h_1000 = 0.001f * h;
    cr->hh = h * h;
    cr->fourh2 = 4.0f * cr->hh;
    s->ci->i_tensile = 0;
    switch (s->ii->i_kernel) {
    case 1:
        cr->a1 = 1.0f / cr->pi;
        cr->a2 = cr->a1 / (h * h);
        cr->aa = cr->a1 / (h * h * h);
        cr->adh = cr->a2;
        cr->f1 = -2.0f * cr->aa / 1.0f;
        cr->Wdeltap = cr->a2 * expf(-0.5f / 1.0f);
        cr->od_Wdeltap = 1.0f / cr->Wdeltap;
        s->ci->i_tensile = 1;
        break;
    case 2:
        cr->a1 = 10.0f / (cr->pi * 7.0f);
        cr->a2 = cr->a1 / cr->hh;
        cr->aa = cr->a1 / (cr->hh * h);
        cr->b1 = 21.0f * cr->a2 / 20.0f;
        cr->e1 = 21.0f * cr->aa / 20.0f;
        cr->adh = cr->b1;
        break;
    case 3: {
        cr->a1 = 10.0f / (cr->pi * 7.0f);
        cr->a2 = cr->a1 / cr->hh;
        cr->aa = cr->a1 / (cr->hh * h);
        cr->adh = cr->a2;
        cr->a24 = 0.25f * cr->a2;
        cr->c1 = -3.0f * cr->aa;
        cr->d1 = 9.0f * cr->aa / 4.0f;
        cr->c2 = -(3.0f * cr->aa / 4.0f);
        float delta = 1.0f / 1.5f;
        cr->Wdeltap = cr->a2 * (1.0f - 1.5f * delta * delta +
                                0.75f * delta * delta * delta);
        cr->od_Wdeltap = 1.0f / cr->Wdeltap;
        s->ci->i_tensile = 1;
        break;
    }
    default:
        cr->Awen = 0.557f / cr->hh;
        cr->Bwen = -2.7852f / (cr->hh * h);
        cr->adh = cr->Awen;
        break;
    }
    cr->eta = 0.1f * h;
    if (s->mi->i_microsph == 1 && s->mr->visc_eta > 0.0f)
        cr->eta = s->mr->visc_eta * h; /* viscous_eta (docs/microsph.md) */
    cr->eta2 = cr->eta * cr->eta;
    if (s->mi->i_microsph == 0) {
        cr->grx = 0.0f;
        cr->grz = -9.81f;
    }
}

/* the initial grid refused (cell_grid.h): the spans in cells of side 2h,
 * the particle farthest from the others along the longer span */
static int grid_refused(struct sph_state *s, float spanx, float spanz,
                        int too_wide)
{
    int axis = spanz > spanx || spanz != spanz;
    int i = sph_grid_outlier(s, 1, s->ii->np, axis);
    const char *f = (s->ii->i_restartRun & 1) ? "the restart snapshot" : "IPART";
    if (too_wide)
        return msph_error_set(&s->err, MSPH_EINPUT, NULL, 0, "cells",
                              "the particles span %g x %g cells of side 2h = "
                              "%g m, beyond %.0f per direction: particle %d "
                              "(%s line %d) at (%g, %g) lies far from the "
                              "others",
                              (double)spanx, (double)spanz,
                              (double)s->cr->two_h, (double)SPH_GRID_SPAN_MAX,
                              i, f, i, (double)s->xp[i], (double)s->zp[i]);
    return msph_error_set(&s->err, MSPH_EINPUT, NULL, 0, "cells",
                          "the cell grid of %d x %d cells of side 2h = %g m "
                          "is out of proportion to the %d particles (at most "
                          "%lld cells, %d per particle): particle %d (%s line "
                          "%d) at (%g, %g) lies far from the others",
                          (int)spanx + 1, (int)spanz + 1, (double)s->cr->two_h,
                          s->ii->np, sph_grid_cells_max(s),
                          SPH_GRID_CELLS_PER_PARTICLE, i, f, i,
                          (double)s->xp[i], (double)s->zp[i]);
}

/* domain, container limits and cell grid (2 item 11, 17.1) */
static int grid(struct sph_state *s)
{
    struct sph_grid_r *gr = s->gr;
    struct sph_grid_i *gi = s->gi;
    const struct sph_indat_i *ii = s->ii;
    float h = s->ir->h;
    gr->xmin = gr->xmax = (float)s->xp[1];
    gr->zmin = gr->zmax = (float)s->zp[1];
    for (int pass = 0; pass < 2; pass++) {
        int i1 = pass == 0 ? 2 : ii->nb + 1, i2 = pass == 0 ? ii->nb : ii->np;
        for (int i = i1; i <= i2; i++) {
            if (s->xp[i] > gr->xmax)
                gr->xmax = (float)s->xp[i];
            if (s->xp[i] < gr->xmin)
                gr->xmin = (float)s->xp[i];
            if (s->zp[i] > gr->zmax)
                gr->zmax = (float)s->zp[i];
            if (s->zp[i] < gr->zmin)
                gr->zmin = (float)s->zp[i];
        }
        if (pass == 0) { /* container limits: boundary particles only */
            float xmax_b = gr->xmax;
            if (ii->i_periodicOBs[0] == 1)
                xmax_b = gr->xmax + s->cr->vnorm_mass * s->ir->dx;
            gr->xmax_container = xmax_b;
            gr->xmin_container = gr->xmin;
            gr->zmin_container = gr->zmin;
            s->gd->xmax_container_double = gr->xmax_container;
            s->gd->xmin_container_double = gr->xmin_container;
        }
    }
    if (ii->i_periodicOBs[0] != 1)
        gr->xmax = gr->xmax + 0.1f * h;
    gr->xmin = gr->xmin - 0.1f * h;
    gr->zmax = gr->zmax + 0.1f * h;
    gr->zmin = gr->zmin - 0.1f * h;
    if (s->bi->iopt_wavemaker == 1 && s->bi->i_paddleType == 2) {
        /* the flap's widening (moving-boundaries.md 4 item 2) */
        float xf = s->br->X_PaddleCentre - 1.5f * s->br->stroke;
        if (xf < gr->xmin)
            gr->xmin = xf;
    }
    gr->zmax_ini = gr->zmax;
    gr->xtrash = 2.0f * gr->xmax;
    gr->ztrash = 0.0f;
    s->cr->one_over_h = 1.0f / h;
    s->cr->one_over_2h = 1.0f / (2.0f * h);
    float o2h = s->cr->one_over_2h;
    float spanx = (gr->xmax - gr->xmin) * o2h;
    float spanz = (gr->zmax - gr->zmin) * o2h;
    float spanc = (gr->xmax_container - gr->xmin) * o2h;
    if (!sph_grid_span_ok(spanx) || !sph_grid_span_ok(spanz) ||
        (ii->i_periodicOBs[0] == 1 && !sph_grid_span_ok(spanc)))
        return grid_refused(s, spanx, spanz, 1);
    gi->ncx = (int)spanx + 1;
    gi->ncz = (int)spanz + 1;
    gr->zcontrol = gr->zmin + (float)(2 * gi->ncz) * h;
    if (ii->i_periodicOBs[0] == 1) {
        int n = (int)spanc;
        if (n < gi->ncx)
            gi->ncx = n;
    }
    if ((long long)gi->ncx * gi->ncz > sph_grid_cells_max(s) && s->dynamic)
        return grid_refused(s, spanx, spanz, 0);
    gi->nct = gi->ncx * gi->ncz;
    gi->ncz_ini = gi->ncz;
    gi->nct_ini = gi->nct;
    if (gi->ncx < 1)
        return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "cells",
                              "the cell grid is empty (%d x %d)", gi->ncx,
                              gi->ncz);
    int st = sph_cells_reserve(s, gi->nct, s->dynamic ? 16 : s->nplink);
    if (st != MSPH_OK)
        return msph_error_set(&s->err, st, NULL, 0, "cells",
                              "the cell grid of %d x %d = %d cells of side 2h "
                              "exceeds the legacy limit of %d cells",
                              gi->ncx, gi->ncz, gi->nct, s->nct_cap);
    return MSPH_OK;
}

int getdata_2d(struct sph_state *s)
{
    int st = read_indat(s);
    if (st != MSPH_OK || (st = check_indat_2d(s)) != MSPH_OK ||
        (st = read_microsph_2d(s)) != MSPH_OK)
        return st;
    struct sph_indat_i *ii = s->ii;
    struct sph_indat_r *ir = s->ir;
    if ((st = sph_state_reserve(s, ii->np, ii->nb)) != MSPH_OK)
        return st;

    s->cr->cs0 = sqrtf(ir->gamma * ir->B / ir->rho0);
    s->ci->i_gamma = (int)lroundf(ir->gamma);
    s->si->icount_DBC = 0;
    s->si->icount_Verlet = 0;
    s->cr->vnorm_mass = ii->lattice == 1 ? 1.0f : 0.5f;
    if (ii->IBC == 1) {
        s->cr->ovbeta = 1.0f / (ir->coef / 10.0f);
        s->cr->ovbeta2 = 1.0f / ((ir->coef / 10.0f) * (ir->coef / 10.0f));
    } else {
        s->cr->ovbeta = 0.0f;
        s->cr->ovbeta2 = 0.0f;
    }

    s->si->itime = 0;
    s->si->ngrab = 0;
    s->si->ngrabdet = 0;
    s->sr->time = 0.0f;
    if (ii->i_restartRun != 0 && (st = read_restart_2d(s)) != MSPH_OK)
        return st;
    if (s->si->itime > 0) {
        st = read_particles_2d(s, s->si->ngrab);
    } else {
        s->si->itime = 0;
        s->si->ngrab = 0;
        st = read_particles_2d(s, 0);
    }
    if (st != MSPH_OK)
        return st;

    for (int i = 1; i <= ii->np; i++) {
        s->TEp[i] = 0.0f;
        eos_update(s, i);
        s->iflag[i] = 1;
        s->pVol[i] = s->pm[i] / s->rhop[i];
    }
    if (ii->iRiemannSolver == 1)
        ini_conservative_2d(s);
    if (ii->i_algorithm == 2) {
        for (int i = 1; i <= ii->np; i++) {
            s->xo[i] = s->xp[i];
            s->zo[i] = s->zp[i];
            s->uo[i] = s->up[i];
            s->wo[i] = s->wp[i];
            s->rhoo[i] = s->rhop[i];
            s->TEo[i] = s->TEp[i];
            s->um1[i] = s->up[i];
            s->wm1[i] = s->wp[i];
            s->rhom1[i] = s->rhop[i];
            s->TEm1[i] = s->TEp[i];
        }
    }
    if (ii->IBC == 1) {
        if ((st = read_normals_2d(s)) != MSPH_OK)
            return st;
        updatenormals_2d(s, 1, ii->nb);
        s->ci->nstart = ii->nb + 1;
    } else {
        s->ci->nstart = 1;
    }
    ii->nbfm = 0;
    if ((st = read_objects_2d(s)) != MSPH_OK)
        return st;

    constants(s);
    if ((st = grid(s)) != MSPH_OK)
        return st;
    if (s->mi->i_microsph == 1 && ((st = color_index(s)) != MSPH_OK ||
                                   (st = check_dt_microsph_2d(s)) != MSPH_OK))
        return st;
    getdata_dumps_2d(s);
    return MSPH_OK;
}
