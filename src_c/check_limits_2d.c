/* check_limits_2d.c -- fluid particles beyond the container are wrapped
 * (x-periodic, above the floor) or parked at (xtrash, 0) with zero
 * velocity and excluded from then on; the number of cell rows grows to
 * cover the highest fluid particle or returns to its initial value (spec
 * algorithm.md 11, 12, 17.15; twin of legacy_f/check_limits_2D.f). */
#include "check_limits_2d.h"

#include <stdio.h>

#include "cell_grid.h"
#include "check_limits_wrap_2d.h"

/* fluid particle i is in the domain and beyond the container */
static inline int check_limits_out(const struct sph_state *s, int i)
{
    const struct sph_grid_r *gr = s->gr;
    return s->iflag[i] == 1 &&
           (s->xp[i] > gr->xmax_container || s->xp[i] < gr->xmin_container ||
            s->zp[i] < gr->zmin_container);
}

/* the height of the highest fluid particle (at least 0; a NaN never
 * compares) and the number of fluid particles beyond the container, on
 * threads: a max and a count, which no order changes.  Only the particle
 * itself is changed when it is wrapped or parked, after its height was
 * taken, so the scan before the changes gives the serial values. */
static float check_limits_scan(const struct sph_state *s, int *nout)
{
    int nb = s->ii->nb, np = s->ii->np, out = 0;
    int nt = sph_loop_threads(s, np - nb);
    float zmax = 0.0f;
#pragma omp parallel num_threads(nt) if (nt > 1)
    {
        float mine = 0.0f;
#pragma omp for schedule(static) reduction(+ : out)
        for (int i = nb + 1; i <= np; i++) {
            if (s->zp[i] > mine)
                mine = (float)s->zp[i];
            out += check_limits_out(s, i);
        }
#pragma omp critical
        if (mine > zmax)
            zmax = mine;
    }
    *nout = out;
    return zmax;
}

/* the rows the highest fluid particle asks for refused (cell_grid.h) */
static int grid_runaway(struct sph_state *s, float spanz)
{
    int i = s->ii->nb + 1;
    for (int k = s->ii->nb + 2; k <= s->ii->np; k++)
        if (!(s->zp[k] <= s->zp[i]))
            i = k;
    char rows[32];
    if (sph_grid_span_ok(spanz))
        snprintf(rows, sizeof rows, "%d", (int)spanz + 1);
    else
        snprintf(rows, sizeof rows, "more than %.0f", (double)SPH_GRID_SPAN_MAX);
    return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "cells",
                          "step %d, time %g s: fluid particle %d rose to z = "
                          "%g m (at x = %g): the cell grid would need %s rows "
                          "of %d cells, out of proportion to the %d particles "
                          "(at most %lld cells): the run stops",
                          s->si->itime, (double)s->sr->time, i,
                          (double)s->zp[i], (double)s->xp[i], rows,
                          s->gi->ncx, s->ii->np, sph_grid_cells_max(s));
}

int check_limits_2d(struct sph_state *s)
{
    const struct sph_indat_i *ii = s->ii;
    const struct sph_grid_r *gr0 = s->gr;
    int periodic = ii->i_periodicOBs[0] == 1;
    int nout;
    float zmax_fluid = check_limits_scan(s, &nout);
    int ilost = 0;
    for (int i = ii->nb + 1; nout > 0 && i <= ii->np; i++) {
        if (check_limits_out(s, i)) {
            if (periodic && s->zp[i] > gr0->zmin_container) {
                check_limits_wrap_2d(s, i);
            } else {
                ilost++;
                s->si->nlost++;
                printf(" Particle out of limits: %8d last X position: %16.8E"
                       " last Z-position: %16.8E\n",
                       i, (double)s->xp[i], (double)s->zp[i]);
                printf(" Number %8d time %16.8E\n", s->si->nlost,
                       (double)s->sr->time);
                if (s->ii->iRiemannSolver == 1 && s->si->nlost == 1)
                    printf("note: conservative Riemann solver: as the legacy, "
                           "a lost particle keeps its momentum and moves on "
                           "with its last velocity "
                           "(riemann-and-corrections.md 7.10, 11 #14)\n");
                s->iflag[i] = 0;
                s->xp[i] = gr0->xtrash;
                s->zp[i] = gr0->ztrash;
                s->up[i] = 0.0f;
                s->wp[i] = 0.0f;
                s->um1[i] = 0.0f;
                s->uo[i] = 0.0f;
                s->wm1[i] = 0.0f;
                s->wo[i] = 0.0f;
            }
        }
    }
    if (periodic) {
        for (int i = ii->nbf + 1; i <= ii->nb; i++) {
            if (s->zp[i] > zmax_fluid)
                zmax_fluid = (float)s->zp[i];
            if (s->xp[i] > gr0->xmax_container ||
                s->xp[i] < gr0->xmin_container)
                check_limits_wrap_2d(s, i);
        }
    }

    struct sph_grid_i *gi = s->gi;
    struct sph_grid_r *gr = s->gr;
    float dz_top = zmax_fluid - gr->zcontrol;
    if (dz_top > 0.0f) {
        float rows = dz_top * s->cr->one_over_2h;
        float zmax = 0.0f, spanz = SPH_GRID_SPAN_MAX;
        if (sph_grid_span_ok(rows)) {
            zmax = gr->zcontrol + s->cr->two_h * (float)((int)rows + 1);
            spanz = (zmax - gr->zmin) * s->cr->one_over_2h;
        }
        if (!sph_grid_span_ok(spanz) ||
            (s->dynamic &&
             (long long)gi->ncx * ((int)spanz + 1) > sph_grid_cells_max(s)))
            return grid_runaway(s, spanz);
        gr->zmax = zmax;
        gi->ncz = (int)spanz + 1;
        gi->nct = gi->ncx * gi->ncz;
        int st = sph_cells_reserve(s, gi->nct, s->nplink);
        if (st != MSPH_OK)
            return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "cells",
                                  "the cell grid grew to %d cells, over the "
                                  "limit of %d (fluid far above the "
                                  "container)",
                                  gi->nct, s->nct_cap);
        for (int c = gi->nct_ini + 1; c <= gi->nct; c++)
            *sph_nc(s, c, 1) = 0;
    } else {
        gr->zmax = gr->zcontrol;
        gi->nct = gi->nct_ini;
        gi->ncz = gi->ncz_ini;
    }
    if (ilost >= 100)
        return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "particles",
                              "%d particles left the domain in one step "
                              "(limit 100); stopping at time %g",
                              ilost, (double)s->sr->time);
    if (gi->ncz < 1)
        return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "cells",
                              "no cell rows left (ncz < 1)");
    return MSPH_OK;
}
