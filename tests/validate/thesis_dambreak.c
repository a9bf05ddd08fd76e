/* thesis_dambreak.c -- make validate's case 'dambreak' (issue 6; thesis
 * sec. 3.2.2.1, Fig. 31; spec microsph.md 6): the collapse of a water
 * column, the SPHysics Case1 geometry (inputs/thesis/dambreak/dambreak.txt),
 * against Martin & Moyce 1952, n^2 = 2 (shared/validation-data/
 * martin_moyce1952_n2_2.tsv).
 *
 *   msph-validate dambreak RUN OUTDIR MARTIN_MOYCE_TSV
 *
 * Column width a = 1 m (the deck's column, from the left wall at x = 0 to
 * the fill's XMax = 1 m; the fill's first column is at x = 0.03 m, one
 * spacing from the wall, Case1), height 2a, g = 9.81 m/s^2 (the legacy
 * solver's gravity).
 *
 * Front: the largest x of the fluid particles in the domain.  Particles
 * lost from the domain are moved by the solver to x = 2 x_max of the grid
 * with z = 0 and zero velocity (spec algorithm.md 11), beyond the right
 * wall: fluid particles with x beyond the largest x of the boundary
 * particles are left out (and counted).
 * Z_sph(T) = x_front/a at T = t sqrt(2g/a), linear in t between the
 * snapshots (IPART at t = 0, then PART_k at DT line k).
 *
 * Row front_rms_rel_err: RMS over the Martin & Moyce "front" points of
 * (Z_sph(T) - Z_ref)/Z_ref, over the points with 0 < T <= T of the last
 * snapshot and Z_ref < LX/a (the tank is LX = 4a wide: their point Z = 4.11
 * lies beyond its right wall and cannot be reached; the point T = 0 is the
 * initial column, equal by construction, not a measurement of the
 * collapse).  Decided before the result was looked at.
 *
 * Tolerance 0.10 (the dam-break front tolerance), argued from the
 * reference, not fitted: Martin & Moyce read the front from photographs of
 * a column released by removing a paper diaphragm, which takes a finite
 * time (their early fronts lag the inviscid collapse), and the floor
 * friction and surface tension of their 2.25 in column slow the thin
 * surge; an inviscid weakly compressible run has none of these.  Their
 * two column sizes differ by several percent in Z at the same T; 10 % RMS
 * is the agreement one can ask of a 2-D inviscid model against these data.
 *
 * Informative (stderr, plot): the residual height H = eta/(2a) at the back
 * wall against tau = t sqrt(g/a) ("height" series), eta the largest z of
 * the fluid particles within 0.1 a of the left wall (x <= 0.1 m: the three
 * lattice columns next to it); its RMS relative error over the reference
 * points within the run (no pass/fail). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run_folder.h"
#include "validate.h"

#define DB_A 1.0      /* column width a (m) */
#define DB_G 9.81     /* the legacy solver's gravity (m/s^2) */
#define DB_BAND 0.1   /* eta: fluid within DB_BAND*a of the left wall */
#define DB_TOL 0.10   /* front_rms_rel_err tolerance (see above) */

/* one reference series of the tsv: (time, value) pairs */
struct series {
    int n;
    double t[64], v[64];
};

static int read_reference(const char *path, struct series *front,
                          struct series *height, msph_error *e)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return msph_error_set(e, errno == ENOENT ? MSPH_ENOENT : MSPH_EIO,
                              path, 0, NULL, "cannot be read (%s)",
                              strerror(errno));
    front->n = height->n = 0;
    char line[512];
    int ln = 0;
    while (fgets(line, sizeof line, f)) {
        ln++;
        if (line[0] == '#' || strspn(line, " \t\r\n") == strlen(line))
            continue;
        char name[32];
        double t, v;
        if (sscanf(line, "%31s %lf %lf", name, &t, &v) != 3)
            continue; /* the header "series time value" */
        struct series *s = !strcmp(name, "front")    ? front
                           : !strcmp(name, "height") ? height
                                                     : NULL;
        if (!s)
            continue;
        if (s->n == 64) {
            msph_error_set(e, MSPH_EINPUT, path, ln, NULL,
                           "more than 64 points");
            fclose(f);
            return MSPH_EINPUT;
        }
        s->t[s->n] = t;
        s->v[s->n++] = v;
    }
    fclose(f);
    if (front->n < 2 || height->n < 2) {
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                              "no front or height series");
    }
    return MSPH_OK;
}

/* front and back-wall height of one snapshot (columns x z u w rho p m) */
static void frame_measure(const lf_file *p, long nb, double xwall_min,
                          double xwall_max, double *front, double *eta,
                          long *nlost)
{
    double xf = -HUGE_VAL, zt = -HUGE_VAL;
    long lost = 0;
    for (long i = nb + 1; i <= p->nrows; i++) {
        const double *r = rf_row(p, i);
        if (r[0] > xwall_max || r[0] < xwall_min) {
            lost++;
            continue;
        }
        if (r[0] > xf)
            xf = r[0];
        if (r[0] <= xwall_min + DB_BAND * DB_A && r[1] > zt)
            zt = r[1];
    }
    *front = xf;
    *eta = zt;
    *nlost = lost;
}

/* linear interpolation of y(x) at xq, x ascending; NaN outside */
static double interp(const double *x, const double *y, int n, double xq)
{
    if (n < 2 || xq < x[0] || xq > x[n - 1])
        return NAN;
    int k = 0;
    while (k < n - 2 && x[k + 1] < xq)
        k++;
    double w = (xq - x[k]) / (x[k + 1] - x[k]);
    return y[k] + w * (y[k + 1] - y[k]);
}

static int dambreak(const char *dir, const char *outdir, const char *ref,
                    msph_error *e)
{
    struct rf_indat in;
    struct series sf, sh;
    double *times = NULL;
    int ntimes = 0;
    if (rf_read_indat(dir, &in, e) != MSPH_OK ||
        read_reference(ref, &sf, &sh, e) != MSPH_OK ||
        rf_read_times(dir, &times, &ntimes, e) != MSPH_OK)
        return e->status;
    int nframes = rf_count_frames(dir);
    if (nframes < 2 || ntimes < nframes) {
        free(times);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "%d snapshots and %d DT lines (need 2 or more, "
                              "one DT line per snapshot)", nframes, ntimes);
    }
    lf_file p;
    if (rf_load_ipart(dir, in.np, &p, e) != MSPH_OK) {
        free(times);
        return e->status;
    }
    /* the walls: the x range of the boundary particles */
    double xw0 = HUGE_VAL, xw1 = -HUGE_VAL;
    for (long i = 1; i <= in.nb; i++) {
        double x = rf_row(&p, i)[0];
        xw0 = fmin(xw0, x);
        xw1 = fmax(xw1, x);
    }
    int n = nframes + 1;
    double *T = malloc(n * sizeof *T), *Z = malloc(n * sizeof *Z),
           *tau = malloc(n * sizeof *tau), *H = malloc(n * sizeof *H);
    double sq2 = sqrt(2.0 * DB_G / DB_A), sq1 = sqrt(DB_G / DB_A);
    long lost = 0, maxlost = 0;
    double xf, eta;
    for (int k = 0; k < n; k++) {
        if (k > 0 && rf_load_part(dir, k, in.np, &p, e) != MSPH_OK) {
            free(times), free(T), free(Z), free(tau), free(H);
            return e->status;
        }
        frame_measure(&p, in.nb, xw0, xw1, &xf, &eta, &lost);
        rf_free_part(&p);
        double t = k == 0 ? 0.0 : times[k - 1];
        T[k] = t * sq2;
        Z[k] = xf / DB_A;
        tau[k] = t * sq1;
        H[k] = eta / (2.0 * DB_A);
        if (lost > maxlost)
            maxlost = lost;
    }
    double zwall = xw1 / DB_A;
    fprintf(stderr, "dambreak: a = %g m, walls x = %g .. %g m, %ld fluid "
            "particles, initial front x = %.4f m (Z = %.4f), initial eta = "
            "%.4f m; %d snapshots to t = %.4f s (T = %.3f); at most %ld "
            "particles lost from the domain\n",
            DB_A, xw0, xw1, in.np - in.nb, Z[0] * DB_A, Z[0], 2.0 * H[0],
            nframes, times[nframes - 1], T[n - 1], maxlost);

    FILE *df = vopen_data(outdir, "dambreak_sph.dat", e);
    FILE *dr = df ? vopen_data(outdir, "dambreak_ref.dat", e) : NULL;
    if (!dr) {
        if (df)
            fclose(df);
        free(times), free(T), free(Z), free(tau), free(H);
        return e->status;
    }
    fprintf(df, "# t_s T=t*sqrt(2g/a) Z=x_front/a tau=t*sqrt(g/a) H=eta/(2a)\n");
    for (int k = 0; k < n; k++)
        fprintf(df, "%.6g %.6g %.6g %.6g %.6g\n", k == 0 ? 0.0 : times[k - 1],
                T[k], Z[k], tau[k], H[k]);
    fclose(df);

    /* the front: RMS relative error over the points in range */
    fprintf(dr, "# Martin & Moyce 1952 n^2 = 2 (index 0: front T Z_ref Z_sph "
            "used; index 1: height tau H_ref H_sph)\n");
    double s2 = 0.0;
    int m = 0;
    fprintf(stderr, "dambreak: front      T   Z_ref   Z_sph  rel_err\n");
    for (int j = 0; j < sf.n; j++) {
        double zs = interp(T, Z, n, sf.t[j]);
        int used = sf.t[j] > 0.0 && sf.v[j] < zwall && !isnan(zs);
        fprintf(dr, "%.6g %.6g %.6g %d\n", sf.t[j], sf.v[j], zs, used);
        if (!used)
            continue;
        double r = (zs - sf.v[j]) / sf.v[j];
        fprintf(stderr, "dambreak:        %5.2f  %6.3f  %6.3f  %+.4f\n",
                sf.t[j], sf.v[j], zs, r);
        s2 += r * r;
        m++;
    }
    fprintf(dr, "\n\n");
    double rms = m > 0 ? sqrt(s2 / m) : NAN;
    /* the arrival at the right wall: first snapshot with the front within
     * 2 spacings of the wall's inner layer */
    for (int k = 0; k < n; k++)
        if (Z[k] * DB_A >= xw1 - 2.0 * in.dx) {
            fprintf(stderr, "dambreak: front within 2 dx of the right wall "
                    "from t = %.3f s (T = %.3f)\n", T[k] / sq2, T[k]);
            break;
        }
    /* the residual height: informative */
    double h2 = 0.0;
    int mh = 0;
    fprintf(stderr, "dambreak: height   tau   H_ref   H_sph  rel_err\n");
    for (int j = 0; j < sh.n; j++) {
        double hs = interp(tau, H, n, sh.t[j]);
        fprintf(dr, "%.6g %.6g %.6g %d\n", sh.t[j], sh.v[j], hs, !isnan(hs));
        if (isnan(hs))
            continue;
        double r = (hs - sh.v[j]) / sh.v[j];
        fprintf(stderr, "dambreak:        %5.2f  %6.3f  %6.3f  %+.4f\n",
                sh.t[j], sh.v[j], hs, r);
        h2 += r * r;
        mh++;
    }
    fclose(dr);
    fprintf(stderr, "dambreak: front: %d reference points used, RMS relative "
            "error %.4f; height (informative): %d points, RMS relative error "
            "%.4f\n", m, rms, mh, mh > 0 ? sqrt(h2 / mh) : NAN);
    vrow("dambreak", "front_rms_rel_err", rms, 0.0, DB_TOL);
    free(times), free(T), free(Z), free(tau), free(H);
    return MSPH_OK;
}

int cmd_dambreak(int n, char **arg, msph_error *e)
{
    (void)n;
    return dambreak(arg[0], arg[1], arg[2], e);
}
