/* thesis_poiseuille.c -- make validate's thesis case 'poiseuille' (issue 6;
 * thesis 3.1.1, spec microsph.md 6, docs/validation.md):
 *
 *   poiseuille RUN OUTDIR
 *
 * Start-up of the body-force driven flow between two plates: the SPH
 * velocities u of every fluid particle against the series solution
 *
 *   u(y, t) = F/(2 nu) y (l - y)
 *             - sum_n 4 F l^2/(nu pi^3 k^3) sin(k pi y/l) exp(-k^2 pi^2 nu t/l^2),
 *   k = 2n + 1
 *
 * (thesis Eq. 31 with its sign corrected, spec microsph.md 6), with the
 * thesis' L2 relative error norm (Eq. 32)
 *
 *   L2 = sqrt( sum_i (u_SPH(i) - u_exact(y_i, t))^2 / sum_i u_exact(y_i, t)^2 )
 *
 * over all fluid particles of one snapshot, at the snapshot nearest to
 * t = 1 s (steady: 10 relaxation times l^2/(pi^2 nu) = 0.101 s) and at the
 * one nearest to t = 0.05 s (half a relaxation time, the start-up).
 *
 * The plates are the inner layers of the two walls: y = z - z_floor with
 * z_floor the highest boundary particle below mid-height (the floor's inner
 * layer) and l = z_ceiling - z_floor, z_ceiling the lowest boundary
 * particle above mid-height (the ceiling's inner layer); with a
 * wall_treatment (docs/microsph.md) the box sides z = 0 and L dz of its
 * MICROSPH line, where its walls end.  nu is INDAT's
 * viscosity (line 17), F the x component of MICROSPH's body_force.
 *
 * Data for tests/validate/poiseuille.gp (in OUTDIR):
 *   poiseuille_particles.dat  y/l u/u0 of every fluid particle, one block
 *                             per compared snapshot (early, then steady)
 *   poiseuille_series.dat     y/l and the series u/u0 at both times
 *   poiseuille_history.dat    t, L2 and the centre velocity u_c/u0 (SPH and
 *                             series) of every snapshot
 * with u0 = F l^2/(8 nu), the steady centre velocity. */
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <sys/stat.h>

#include "run_folder.h"
#include "validate.h"

#define CASE "poiseuille"

/* the compared times (s): steady state and start-up */
static const double T_STEADY = 1.0, T_EARLY = 0.05;

/* the series solution; the terms fall off at least as 1/k^3 and, for
 * t > 0, as exp(-k^2 pi^2 nu t/l^2): summed until a term's bound is below
 * 1e-17 of F l^2/nu (at t = 0 that takes about 10^6 terms, capped) */
static double series(double y, double t, double F, double nu, double l)
{
    double u = F / (2.0 * nu) * y * (l - y), a = 4.0 * F * l * l / (nu * M_PI * M_PI * M_PI);
    double q = M_PI * M_PI * nu * t / (l * l);
    for (long n = 0; n < 1000000; n++) {
        double k = 2.0 * n + 1.0, bound = exp(-k * k * q) / (k * k * k);
        if (bound < 1e-17 * 4.0 / (M_PI * M_PI * M_PI) && n > 0)
            break;
        u -= a / (k * k * k) * sin(k * M_PI * y / l) * exp(-k * k * q);
    }
    return u;
}

struct prun {
    struct rf_indat in;
    double F, nu, zlo, l, u0;
    double *t;
    int nt, nf;
};

/* the snapshot (1-based) whose time is nearest to t */
static int nearest(const struct prun *r, double t)
{
    int best = 1;
    for (int k = 1; k <= r->nf; k++)
        if (fabs(r->t[k - 1] - t) < fabs(r->t[best - 1] - t))
            best = k;
    return best;
}

/* L2 (Eq. 32) of snapshot k and its centre velocity (the mean u of the
 * fluid within dz of mid-channel: the two middle rows); writes the
 * particles to dat when dat is not NULL */
static int measure_snapshot(const char *dir, const struct prun *r, int k,
                            FILE *dat, double *l2, double *uc, msph_error *e)
{
    lf_file part;
    int st = rf_load_part(dir, k, r->in.np, &part, e);
    if (st != MSPH_OK)
        return st;
    double t = r->t[k - 1], num = 0.0, den = 0.0, usum = 0.0;
    long nc = 0, nout = 0;
    if (dat)
        fprintf(dat, "# snapshot %d, t = %.6g s: y/l u/u0\n", k, t);
    for (long i = r->in.nb + 1; i <= r->in.np; i++) {
        const double *p = rf_row(&part, i);
        double y = p[1] - r->zlo, u = p[2];
        if (y <= 0.0 || y >= r->l) {
            nout++; /* outside the channel: counted with the exact value 0 */
            num += u * u;
            continue;
        }
        double ue = series(y, t, r->F, r->nu, r->l);
        num += (u - ue) * (u - ue);
        den += ue * ue;
        if (fabs(y - 0.5 * r->l) < r->in.dz) {
            usum += u;
            nc++;
        }
        if (dat)
            fprintf(dat, "%.6f %.6f\n", y / r->l, u / r->u0);
    }
    if (dat)
        fprintf(dat, "\n\n");
    rf_free_part(&part);
    if (nout)
        fprintf(stderr, CASE ": snapshot %d: %ld fluid particles outside the "
                "plates\n", k, nout);
    if (den <= 0.0 || nc == 0) {
        msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                       "%s/PART_%04d: no fluid between the plates", dir, k);
        return MSPH_EINPUT;
    }
    *l2 = sqrt(num / den);
    *uc = usum / nc;
    return MSPH_OK;
}

static int poiseuille(const char *dir, const char *outdir, double *l2s_out,
                      double *l2e_out, msph_error *e)
{
    struct prun r = {0};
    struct rf_microsph ms;
    lf_file p1;
    if (rf_read_indat(dir, &r.in, e) != MSPH_OK ||
        rf_read_microsph(dir, &ms, e) != MSPH_OK ||
        rf_read_times(dir, &r.t, &r.nt, e) != MSPH_OK)
        return e->status;
    r.F = ms.body_force[0];
    r.nf = rf_count_frames(dir);
    if (r.nf < 2 || r.nt < r.nf) {
        free(r.t);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "%d snapshots and %d DT lines", r.nf, r.nt);
    }
    if (rf_load_part(dir, 1, r.in.np, &p1, e) != MSPH_OK) {
        free(r.t);
        return e->status;
    }
    /* the plates: the inner layers of floor and ceiling */
    double zmid = 0.5 * r.in.vlz, zlo = -INFINITY, zhi = INFINITY;
    for (long i = 1; i <= r.in.nb; i++) {
        double z = rf_row(&p1, i)[1];
        if (z < zmid)
            zlo = fmax(zlo, z);
        else
            zhi = fmin(zhi, z);
    }
    rf_free_part(&p1);
    if (!isfinite(zlo) || !isfinite(zhi)) {
        free(r.t);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "no boundary particles %s mid-height: the case "
                              "needs a floor and a ceiling",
                              isfinite(zlo) ? "above" : "below");
    }
    /* wall_treatment walls tile the solid: the plates are its box sides */
    if (ms.wall_treatment > 0) {
        zlo = 0.0;
        zhi = ms.wall_box[1];
    }
    r.zlo = zlo;
    r.l = zhi - zlo;
    r.nu = r.in.viscos;
    r.u0 = r.F * r.l * r.l / (8.0 * r.nu);
    if (!(r.F > 0.0) || !(r.nu > 0.0)) {
        free(r.t);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "body force F = %g and nu = %g must be positive",
                              r.F, r.nu);
    }
    int ks = nearest(&r, T_STEADY), ke = nearest(&r, T_EARLY);
    /* the snapshots must lie within one output interval of the times */
    if (fabs(r.t[ks - 1] - T_STEADY) > r.in.out ||
        fabs(r.t[ke - 1] - T_EARLY) > r.in.out) {
        msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                       "no snapshot near t = %g s or t = %g s (snapshots "
                       "%.4g .. %.4g s)", T_EARLY, T_STEADY, r.t[0],
                       r.t[r.nf - 1]);
        free(r.t);
        return e->status;
    }
    FILE *part = vopen_data(outdir, "poiseuille_particles.dat", e);
    FILE *ser = part ? vopen_data(outdir, "poiseuille_series.dat", e) : NULL;
    FILE *hist = ser ? vopen_data(outdir, "poiseuille_history.dat", e) : NULL;
    if (!hist) {
        if (part)
            fclose(part);
        if (ser)
            fclose(ser);
        free(r.t);
        return e->status;
    }
    fprintf(stderr, CASE ": plates at z = %.6g and %.6g m (l = %.6g m), F = %g "
            "m/s^2, nu = %g m^2/s, u0 = F l^2/(8 nu) = %.6g m/s, Re = u0 l/nu "
            "= %.4g; %ld fluid particles, %d snapshots\n", zlo, zhi, r.l, r.F,
            r.nu, r.u0, r.u0 * r.l / r.nu, r.in.np - r.in.nb, r.nf);
    fprintf(hist, "# t(s) L2 uc_sph/u0 uc_series/u0 (uc: mean u within dz of "
            "mid-channel)\n");
    double l2s = NAN, l2e = NAN, ucs = NAN;
    int st = MSPH_OK;
    for (int k = 1; k <= r.nf && st == MSPH_OK; k++) {
        double l2, uc;
        FILE *dat = (k == ke || k == ks) ? part : NULL;
        st = measure_snapshot(dir, &r, k, dat, &l2, &uc, e);
        if (st != MSPH_OK)
            break;
        fprintf(hist, "%.6g %.6g %.6g %.6g\n", r.t[k - 1], l2, uc / r.u0,
                series(0.5 * r.l, r.t[k - 1], r.F, r.nu, r.l) / r.u0);
        if (k == ks)
            l2s = l2, ucs = uc;
        if (k == ke)
            l2e = l2;
    }
    fprintf(ser, "# y/l u/u0 at t = %.6g s and t = %.6g s (series, Eq. 31 "
            "sign-corrected)\n", r.t[ke - 1], r.t[ks - 1]);
    for (int i = 0; i <= 200; i++) {
        double y = r.l * i / 200.0;
        fprintf(ser, "%.4f %.6f %.6f\n", y / r.l,
                series(y, r.t[ke - 1], r.F, r.nu, r.l) / r.u0,
                series(y, r.t[ks - 1], r.F, r.nu, r.l) / r.u0);
    }
    fclose(part);
    fclose(ser);
    fclose(hist);
    double ts = r.t[ks - 1], te = r.t[ke - 1];
    free(r.t);
    if (st != MSPH_OK)
        return e->status;
    /* where the no-slip planes act: the width of the parabola with the
     * measured centre velocity, u_c = F l_eff^2/(8 nu) (informative) */
    double leff = sqrt(8.0 * r.nu * ucs / r.F);
    fprintf(stderr, CASE ": t = %.4g s: L2 = %.5f; t = %.4g s: L2 = %.5f; "
            "steady centre velocity %.5f u0, i.e. an effective width l_eff = "
            "%.5f l: the no-slip planes %.3f dz outside the wall lines\n",
            te, l2e, ts, l2s, ucs / r.u0, leff / r.l,
            0.5 * (leff - r.l) / r.in.dz);
    *l2s_out = l2s;
    *l2e_out = l2e;
    return MSPH_OK;
}

int cmd_poiseuille(int n, char **arg, msph_error *e)
{
    double l2s, l2e, l2f = NAN, l2fe;
    if (poiseuille(arg[0], arg[1], &l2s, &l2e, e) != MSPH_OK)
        return e->status;
    if (n == 3) {
        /* the 40 x 80 run: its data in OUTDIR/40x80 */
        char sub[1024];
        snprintf(sub, sizeof sub, "%s/40x80", arg[1]);
        if (mkdir(sub, 0777) != 0 && errno != EEXIST)
            return msph_error_set(e, MSPH_EIO, sub, 0, NULL,
                                  "cannot create (%s)", strerror(errno));
        if (poiseuille(arg[2], sub, &l2f, &l2fe, e) != MSPH_OK)
            return e->status;
    }
    /* 1 % (issue 16; 2 % in issue 6), argued: the steady centre velocity
     * is F l_eff^2/(8 nu), so a no-slip plane displaced by d from the wall
     * line changes the profile by about 4 d/l; 1 % allows d = l/400 =
     * 0.1 dz at 40 rows.  The thesis reports 0.8 % at this resolution; the
     * discretisation error of the SPH Laplacian (about (h/l)^2 = 0.2 % at
     * h = 1.84 dz) is well inside. */
    vrow(CASE, "l2_rel_err_steady", l2s, 0.0, 0.01);
    /* 2 % at t = 0.05 s: the start-up is the same diffusion, the error
     * relative to a profile half as fast (u_c = 0.37 u0); the weakly
     * compressible start (the body force switched on at t = 0 while the
     * sound crosses l in l/c0 = 0.22 s) moves no fluid in z and adds no
     * error of its own in this x-invariant flow */
    vrow(CASE, "l2_rel_err_t0.05", l2e, 0.0, 0.02);
    if (n == 3) {
        /* the convergence: the 40 x 80 error at least 2.5 times
         * smaller (order log2(2.5) = 1.32 or more) */
        vrow(CASE, "l2_rel_err_steady_40x80", l2f, 0.0, l2s / 2.5);
        double order = log(l2s / l2f) / log(2.0);
        fprintf(stderr, CASE ": 40 x 80: steady L2 = %.5f, t = 0.05 s L2 = "
                "%.5f; convergence order log2(L2_20x40/L2_40x80) = %.3f\n",
                l2f, l2fe, order);
        /* order >= 1.3: the row's interval is 1.3 .. 21.3 */
        vrow(CASE, "convergence_order", order, 11.3, 10.0);
    }
    return MSPH_OK;
}
