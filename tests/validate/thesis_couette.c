/* thesis_couette.c -- make validate's case 'couette' (issue 16;
 * docs/validation.md "couette"):
 *
 *   couette RUN OUTDIR
 *
 * Start-up of plane Couette flow: fluid at rest between a fixed floor
 * (y = 0) and a plate (the `ceiling U` lid, y = l) set moving at U at
 * t = 0, x-periodic, no body force.  The SPH velocity u of every fluid
 * particle of every snapshot against the series solution of the diffusion
 * equation u_t = nu u_yy with u(0, t) = 0, u(l, t) = U, u(y, 0) = 0:
 *
 *   u(y, t) = U y/l - sum_{n >= 1} (2 U/(n pi)) (-1)^(n+1) sin(n pi y/l)
 *                                  exp(-n^2 pi^2 nu t/l^2)
 *
 * (the steady profile minus the sine series of U y/l, each mode decaying
 * at its own rate; the start-up problem of Morris, Fox & Zhu 1997, J.
 * Comput. Phys. 136, section 4, and of any text on unsteady viscous flow,
 * e.g. Batchelor 1967, 4.3).  Metric:
 *
 *   rms_err_over_plate = sqrt(mean over the snapshots and the fluid
 *                        particles of (u_SPH - u)^2) / U
 *
 * over every snapshot (the start-up and the steady state).  The floor and
 * the plate are the inner wall layers found in the run (the highest
 * boundary particle below mid-height, the lowest above it; with a
 * wall_treatment the box sides of its MICROSPH line); U is the
 * largest u of a boundary particle; nu is INDAT's viscosity.
 *
 * Data for tests/validate/couette.gp (in OUTDIR):
 *   couette_particles.dat  y/l u/U of every fluid particle, one block per
 *                          plotted snapshot (the 1st, 2nd, 4th and last)
 *   couette_series.dat     y/l and the series u/U at those times
 *   couette_history.dat    t and the snapshot's rms error / U */
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "run_folder.h"
#include "validate.h"

#define CASE "couette"

/* the series; its terms are bounded by 2/(n pi) exp(-n^2 q): summed until
 * the bound is below 1e-12 (at t > 0 a few dozen terms at most) */
static double series(double y, double t, double U, double nu, double l)
{
    double u = U * y / l, q = M_PI * M_PI * nu * t / (l * l);
    for (long n = 1; n < 1000000; n++) {
        double bound = 2.0 / (n * M_PI) * exp(-(double)n * n * q);
        if (bound < 1e-12)
            break;
        double sgn = (n % 2 == 1) ? 1.0 : -1.0;
        u -= 2.0 * U / (n * M_PI) * sgn * sin(n * M_PI * y / l) *
             exp(-(double)n * n * q);
    }
    return u;
}

static int couette(const char *dir, const char *outdir, msph_error *e)
{
    struct rf_indat in;
    double *t = NULL;
    int nt, nf;
    lf_file p1;
    if (rf_read_indat(dir, &in, e) != MSPH_OK ||
        rf_read_times(dir, &t, &nt, e) != MSPH_OK)
        return e->status;
    nf = rf_count_frames(dir);
    if (nf < 2 || nt < nf) {
        free(t);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "%d snapshots and %d DT lines", nf, nt);
    }
    if (rf_load_part(dir, 1, in.np, &p1, e) != MSPH_OK) {
        free(t);
        return e->status;
    }
    double zmid = 0.5 * in.vlz, zlo = -INFINITY, zhi = INFINITY, U = 0.0;
    for (long i = 1; i <= in.nb; i++) {
        const double *p = rf_row(&p1, i);
        if (p[1] < zmid)
            zlo = fmax(zlo, p[1]);
        else
            zhi = fmin(zhi, p[1]);
        U = fmax(U, p[2]);
    }
    rf_free_part(&p1);
    /* wall_treatment walls tile the solid: the floor and the plate are
     * its box sides */
    struct rf_microsph ms;
    if (rf_read_microsph(dir, &ms, e) != MSPH_OK) {
        free(t);
        return e->status;
    }
    if (ms.wall_treatment > 0) {
        zlo = 0.0;
        zhi = ms.wall_box[1];
    }
    double l = zhi - zlo, nu = in.viscos;
    if (!isfinite(l) || !(U > 0.0) || !(nu > 0.0)) {
        free(t);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "needs a floor, a moving plate (U = %g) and "
                              "nu = %g > 0", U, nu);
    }
    FILE *part = vopen_data(outdir, "couette_particles.dat", e);
    FILE *ser = part ? vopen_data(outdir, "couette_series.dat", e) : NULL;
    FILE *hist = ser ? vopen_data(outdir, "couette_history.dat", e) : NULL;
    if (!hist) {
        if (part)
            fclose(part);
        if (ser)
            fclose(ser);
        free(t);
        return e->status;
    }
    fprintf(stderr, CASE ": floor z = %.6g m, plate z = %.6g m (l = %.6g m), "
            "U = %g m/s, nu = %g m^2/s, Re = U l/nu = %.4g, relaxation time "
            "l^2/(pi^2 nu) = %.4g s; %ld fluid particles, %d snapshots\n",
            zlo, zhi, l, U, nu, U * l / nu, l * l / (M_PI * M_PI * nu),
            in.np - in.nb, nf);
    fprintf(hist, "# t(s) rms(u_SPH - u)/U of the snapshot\n");
    int plotk[4] = {1, 2, 4, nf};
    double sum = 0.0, worst = 0.0, tworst = 0.0;
    long cnt = 0, nout = 0;
    int st = MSPH_OK;
    for (int k = 1; k <= nf && st == MSPH_OK; k++) {
        lf_file pk;
        if ((st = rf_load_part(dir, k, in.np, &pk, e)) != MSPH_OK)
            break;
        int plot = k == plotk[0] || k == plotk[1] || k == plotk[2] ||
                   k == plotk[3];
        if (plot)
            fprintf(part, "# snapshot %d, t = %.6g s: y/l u/U\n", k, t[k - 1]);
        double s = 0.0;
        long c = 0;
        for (long i = in.nb + 1; i <= in.np; i++) {
            const double *p = rf_row(&pk, i);
            double y = p[1] - zlo, u = p[2];
            double ue = y <= 0.0 ? 0.0 : y >= l ? U : series(y, t[k - 1], U, nu, l);
            if (y <= 0.0 || y >= l)
                nout++;
            s += (u - ue) * (u - ue);
            c++;
            if (plot)
                fprintf(part, "%.6f %.6f\n", y / l, u / U);
        }
        if (plot)
            fprintf(part, "\n\n");
        rf_free_part(&pk);
        double rk = sqrt(s / c) / U;
        if (rk > worst)
            worst = rk, tworst = t[k - 1];
        fprintf(hist, "%.6g %.6g\n", t[k - 1], rk);
        sum += s;
        cnt += c;
    }
    fprintf(ser, "# y/l u/U (series) at t = %.6g, %.6g, %.6g, %.6g s\n",
            t[plotk[0] - 1], t[plotk[1] - 1], t[plotk[2] - 1], t[plotk[3] - 1]);
    for (int i = 0; i <= 200 && st == MSPH_OK; i++) {
        double y = l * i / 200.0;
        fprintf(ser, "%.4f", y / l);
        for (int q = 0; q < 4; q++)
            fprintf(ser, " %.6f", series(y, t[plotk[q] - 1], U, nu, l) / U);
        fprintf(ser, "\n");
    }
    fclose(part);
    fclose(ser);
    fclose(hist);
    free(t);
    if (st != MSPH_OK)
        return e->status;
    if (nout)
        fprintf(stderr, CASE ": %ld particle-snapshots outside the plates "
                "(compared with the wall value)\n", nout);
    double rms = sqrt(sum / cnt) / U;
    fprintf(stderr, CASE ": rms over %d snapshots %.5f U; the largest of one "
            "snapshot %.5f U at t = %.4g s\n", nf, rms, worst, tworst);
    /* 2 % of U (issue 16), fixed before the run: a no-slip plane displaced
     * by d from a wall line changes the steady profile by at most d/l
     * (0.5 % for d = 0.2 dz at 40 rows), the start-up adds the same
     * diffusion error; the SPH Laplacian's own error is about (h/l)^2 =
     * 0.2 % at h = 1.84 dz */
    vrow(CASE, "rms_err_over_plate", rms, 0.0, 0.02);
    return MSPH_OK;
}

int cmd_couette(int n, char **arg, msph_error *e)
{
    (void)n;
    return couette(arg[0], arg[1], e);
}
