/* test_msph_allpairs.c -- the Micro-SPH passes against a slow, obvious
 * reference.  Run in a folder holding generator files with a MICROSPH
 * file: getdata_2d reads them (phases from the regions), the fluid lattice
 * is disordered by up to 0.45 dx as in test_allpairs.c and the densities
 * by up to 5 %, the cell lists are
 * built as sphysics_2d builds them, and the real modules color_function,
 * norm_function, div_function and cohesion_function (cell scan, periodic
 * visits, pair functions of pair_msph.h) compute colour, normal,
 * curvature and the adhesion/cohesion accelerations.  The reference
 * evaluates the formulas of spec microsph.md 2 and 3 in double precision
 * over all pairs within 2h (x distance through the periodic boundary in an
 * x-periodic run), each stage from the modules' previous stage (so that an
 * interface flag at the threshold cannot flip between the two).  Checks:
 * the largest difference of each quantity is below 1e-4 of its largest
 * magnitude (single-precision sums of a few dozen terms). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "adhesion_kernel.h"
#include "check_limits_2d.h"
#include "cohesion_function.h"
#include "color_function.h"
#include "div_function.h"
#include "divide_2d.h"
#include "getdata_2d.h"
#include "ini_divide_2d.h"
#include "kernel_2d.h"
#include "keep_list_2d.h"
#include "norm_function.h"
#include "rebuild_cells_2d.h"
#include "unit.h"

/* separation of i and j (x through the periodic boundary) */
static void sep(const struct sph_state *s, int i, int j, double L,
                double *dx, double *dz)
{
    *dx = (double)s->xp[i] - (double)s->xp[j];
    *dz = (double)s->zp[i] - (double)s->zp[j];
    if (s->ii->i_periodicOBs[0] == 1) {
        if (*dx > L / 2)
            *dx -= L;
        else if (*dx < -L / 2)
            *dx += L;
    }
}

/* the run's kernel for a pair (W, F with grad_i W = F x_ij) */
static int pair_kernel(struct sph_state *s, int i, int j, double L,
                       double *dx, double *dz, double *F, double *W)
{
    sep(s, i, j, L, dx, dz);
    double r2 = *dx * *dx + *dz * *dz;
    if (!(r2 < s->cr->fourh2) || r2 <= 1e-18)
        return 0;
    float frx, frz, wab;
    kernel_2d(s, (xz_t)*dx, (xz_t)*dz, (float)r2, &frx, &frz, &wab);
    *W = wab;
    *F = *dx != 0.0 ? frx / *dx : frz / *dz;
    return 1;
}

/* worst |a - b| over fluid particles, relative to the largest |b| */
static void compare(const char *what, const float *a, const double *b,
                    const struct sph_state *s)
{
    double dmax = 0.0, bmax = 0.0;
    int at = 0;
    for (int i = s->ii->nb + 1; i <= s->ii->np; i++) {
        bmax = fmax(bmax, fabs(b[i]));
        if (fabs(a[i] - b[i]) > dmax) {
            dmax = fabs(a[i] - b[i]);
            at = i;
        }
    }
    char detail[200];
    snprintf(detail, sizeof detail,
             "largest difference %.3g at particle %d (largest |value| %.3g)",
             dmax, at, bmax);
    char name[80];
    snprintf(name, sizeof name, "msph allpairs: %s", what);
    check_true(name, bmax > 0.0 && dmax <= 1e-4 * bmax, detail);
}

int main(void)
{
    struct sph_state s;
    int ok = sph_state_init(&s) == MSPH_OK && getdata_2d(&s) == MSPH_OK &&
             s.mi->i_microsph == 1;
    if (ok) {
        ini_divide_2d(&s, 1);
        ok = divide_2d(&s, 1, s.ii->nbf, 1) == MSPH_OK;
        keep_list_2d(&s, 1);
        /* disorder the positions (up to 0.45 dx) and the densities (up
         * to 5 %, so that the volumes differ: a sum that takes V_a for
         * V_b would show) */
        unsigned long long r = 12345;
        for (int i = s.ii->nb + 1; i <= s.ii->np; i++) {
            for (int c = 0; c < 3; c++) {
                r = r * 6364136223846793005ULL + 1442695040888963407ULL;
                double u = (double)(r >> 11) / 9007199254740992.0 - 0.5;
                if (c == 0)
                    s.xp[i] += (xz_t)(0.9 * u * s.ir->dx);
                else if (c == 1)
                    s.zp[i] += (xz_t)(0.9 * u * s.ir->dz);
                else
                    s.rhop[i] *= (float)(1.0 + 0.1 * u);
            }
            s.pVol[i] = s.pm[i] / s.rhop[i];
        }
    }
    if (!ok || check_limits_2d(&s) != MSPH_OK ||
        rebuild_cells_2d(&s) != MSPH_OK) {
        printf("FAIL msph allpairs: start-up (a Micro-SPH run folder?): %s\n",
               s.err.msg);
        return 1;
    }
    int np = s.ii->np, nb = s.ii->nb, P = s.mi->icolour_phase;
    double L = s.gd->xmax_container_double - s.gd->xmin_container_double;
    double W0 = s.cr->adh;
    for (int i = 1; i <= np; i++)
        s.ax[i] = s.az[i] = 0.0f;
    color_function(&s);
    norm_function(&s);
    div_function(&s);
    cohesion_function(&s);

    double *c = calloc((size_t)np + 1, sizeof *c);
    double *nx = calloc((size_t)np + 1, sizeof *nx);
    double *nz = calloc((size_t)np + 1, sizeof *nz);
    double *k = calloc((size_t)np + 1, sizeof *k);
    double *ax = calloc((size_t)np + 1, sizeof *ax);
    double *az = calloc((size_t)np + 1, sizeof *az);
    double *num = calloc((size_t)np + 1, sizeof *num);
    double *den = calloc((size_t)np + 1, sizeof *den);
    long ninterface = 0, nadh = 0;
    for (int i = nb + 1; i <= np; i++) {
        if (s.iflag[i] == 0)
            continue;
        c[i] = s.iphase[i] == P ? s.pVol[i] * W0 : 0.0;
        if (s.i_interface[i] == 1) {
            den[i] = s.pVol[i] * W0;
            ninterface++;
        }
        for (int j = 1; j <= np; j++) {
            double dx, dz, F, W;
            if (j == i || s.iflag[j] == 0 ||
                !pair_kernel(&s, i, j, L, &dx, &dz, &F, &W))
                continue;
            double rad = sqrt(dx * dx + dz * dz);
            float akern;
            adhesion_kernel(&s, (float)rad, &akern);
            if (j <= nb) { /* wall adhesion: pulled towards j */
                double beta = s.mr->beta_phase[s.iphase[i] - 1];
                ax[i] -= beta * s.pm[j] * akern * dx / rad;
                az[i] -= beta * s.pm[j] * akern * dz / rad;
                nadh += beta != 0.0 && akern != 0.0f;
                continue;
            }
            if (s.iphase[j] == s.iphase[i]) { /* cohesion */
                ax[i] -= s.mr->gamma_coh * s.pm[j] * akern * dx / rad;
                az[i] -= s.mr->gamma_coh * s.pm[j] * akern * dz / rad;
            }
            if (s.iphase[j] == P)
                c[i] += s.pVol[j] * W;
            /* n from the modules' colour, k from their n^ and flags */
            double dc = (double)s.colour[j] - s.colour[i];
            nx[i] += s.pVol[j] * dc * F * dx;
            nz[i] += s.pVol[j] * dc * F * dz;
            if (s.i_interface[i] == 1 && s.i_interface[j] == 1) {
                double dnx = (double)s.unx[j] - s.unx[i];
                double dnz = (double)s.unz[j] - s.unz[i];
                num[i] += s.pVol[j] * (dnx * F * dx + dnz * F * dz);
                den[i] += s.pVol[j] * W;
            }
        }
        if (s.i_interface[i] == 1)
            k[i] = -num[i] / den[i];
    }
    compare("colour", s.colour, c, &s);
    compare("normal x", s.anx, nx, &s);
    compare("normal z", s.anz, nz, &s);
    compare("curvature", s.curv, k, &s);
    int any_coh = s.mr->gamma_coh != 0.0f;
    for (int q = 0; q < s.mi->nphase; q++)
        any_coh |= s.mr->beta_phase[q] != 0.0f;
    if (any_coh) {
        compare("adhesion/cohesion x", s.ax, ax, &s);
        compare("adhesion/cohesion z", s.az, az, &s);
    }
    /* the interface flags follow from the modules' own |n| */
    long flag_bad = 0;
    float thr = s.mr->eps_n / s.ir->h;
    for (int i = nb + 1; i <= np; i++)
        flag_bad += (s.i_interface[i] == 1) != (s.anorm[i] > thr);
    char detail[120];
    snprintf(detail, sizeof detail, "%ld flags disagree with |n| > eps_n/h",
             flag_bad);
    check_true("msph allpairs: interface flags", flag_bad == 0 && ninterface > 0,
               detail);
    printf("  %d particles, %ld on the interface, %ld fluid-wall adhesion "
           "pairs%s\n", np, ninterface, nadh,
           s.ii->i_periodicOBs[0] == 1 ? ", x-periodic" : "");
    free(c), free(nx), free(nz), free(k), free(ax), free(az), free(num),
        free(den);
    sph_state_free(&s);
    return unit_failures;
}
