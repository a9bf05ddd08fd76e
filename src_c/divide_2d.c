/* divide_2d.c -- cell of a particle: column and row from the differences
 * to the grid origin times 1/(2h), clamped to the last column when
 * x-periodic (spec algorithm.md 5.1, 17.15; twin of legacy_f/divide_2D.f).
 * With msph --threads N the particles are binned on threads into the
 * same lists (divide_threads). */
#include "divide_2d.h"

#include <omp.h>
#include <stdlib.h>

/* the cell of particle k (1..nct when it lies in the grid) */
static inline int divide_cell(const struct sph_state *s, int k)
{
    const struct sph_grid_r *gr = s->gr;
    float o2h = s->cr->one_over_2h;
    int ncx = s->gi->ncx;
    float dxp = (float)(s->xp[k] - gr->xmin);
    float dzp = (float)(s->zp[k] - gr->zmin);
    int icell = (int)(dxp * o2h) + 1;
    int kcell = (int)(dzp * o2h) + 1;
    if (s->ii->i_periodicOBs[0] == 1 && icell > ncx)
        icell = ncx;
    return icell + (kcell - 1) * ncx;
}

/* particles n_start..n_end binned on nt threads into the lists of the
 * serial loop below: thread t takes the t-th block of particles and
 * counts them per cell; the counts, summed per cell over the blocks in
 * block order (after the particles the list already holds), give each
 * block its place in the list, so every list holds its particles in
 * increasing index as the serial appends leave them.  A particle outside
 * the grid or a list over its capacity leaves everything unchanged and
 * returns 1: the serial loop then reports or grows as it always does;
 * so does MSPH_ENOMEM (nothing changed) when the scratch cannot be had.
 * 0: the lists are built. */
static int divide_threads(struct sph_state *s, int n_start, int n_end,
                          int ikind, int nt)
{
    int nct = s->gi->nct, n = n_end - n_start + 1;
    size_t stride = (size_t)nct + 1;
    int *cell = malloc((size_t)n * sizeof *cell);
    int *cnt = calloc((size_t)nt * stride, sizeof *cnt);
    if (cell == NULL || cnt == NULL) {
        free(cell);
        free(cnt);
        return MSPH_ENOMEM;
    }
    int serial = 0;
#pragma omp parallel num_threads(nt)
    {
        int t = omp_get_thread_num(), nth = omp_get_num_threads();
        int lo = n_start + (int)((long long)n * t / nth);
        int hi = n_start + (int)((long long)n * (t + 1) / nth);
        int *mine = cnt + (size_t)t * stride;
        int bad = 0;
        for (int k = lo; k < hi; k++) {
            int c = 0; /* 0: not in the domain (iflag 0), not listed */
            if (s->iflag[k] != 0) {
                c = divide_cell(s, k);
                if (c < 1 || c > nct) {
                    bad = 1;
                    c = 0;
                }
            }
            cell[k - n_start] = c;
            if (c > 0)
                mine[c]++;
        }
        if (bad) {
#pragma omp atomic write
            serial = 1;
        }
#pragma omp barrier
        /* per cell: the blocks' counts become their first places */
#pragma omp for schedule(static)
        for (int c = 1; c <= nct; c++) {
            int at = *sph_nc(s, c, ikind);
            for (int u = 0; u < nth; u++) {
                int m = cnt[(size_t)u * stride + c];
                cnt[(size_t)u * stride + c] = at;
                at += m;
            }
            if (at > s->nplink) {
#pragma omp atomic write
                serial = 1;
            }
        }
        int go;
#pragma omp atomic read
        go = serial;
        go = !go;
        if (go) {
            for (int k = lo; k < hi; k++) {
                int c = cell[k - n_start];
                if (c > 0)
                    sph_cell_list(s, c, ikind)[++mine[c]] = k;
            }
        }
#pragma omp barrier
        /* the last block's places are the lists' lengths */
#pragma omp for schedule(static)
        for (int c = 1; c <= nct; c++)
            if (go)
                *sph_nc(s, c, ikind) = cnt[(size_t)(nth - 1) * stride + c];
    }
    free(cell);
    free(cnt);
    return serial;
}

int divide_2d(struct sph_state *s, int n_start, int n_end, int ikind)
{
    int nt = sph_loop_threads(s, n_end - n_start + 1);
    if (nt > 1 && divide_threads(s, n_start, n_end, ikind, nt) == 0)
        return MSPH_OK;
    for (int k = n_start; k <= n_end; k++) {
        if (s->iflag[k] == 0)
            continue;
        int ii = divide_cell(s, k);
        if (ii < 1 || ii > s->gi->nct)
            return msph_error_set(&s->err, MSPH_ERUN, NULL, 0, "cells",
                                  "particle %d at (%g, %g) falls in cell %d "
                                  "outside the grid 1..%d",
                                  k, (double)s->xp[k], (double)s->zp[k], ii,
                                  s->gi->nct);
        int *cnt = sph_nc(s, ii, ikind);
        if (*cnt >= s->nplink) {
            int st = sph_cells_reserve(s, s->nct_cap, s->nplink + 1);
            if (st != MSPH_OK)
                return msph_error_set(&s->err, st, NULL, 0, "cells",
                                      "cell %d already holds %d particles "
                                      "of one kind (legacy limit); "
                                      "particle %d",
                                      ii, s->nplink, k);
            cnt = sph_nc(s, ii, ikind);
        }
        *cnt = *cnt + 1;
        sph_cell_list(s, ii, ikind)[*cnt] = k;
    }
    return MSPH_OK;
}
