/* microsph_cases.c -- the Micro-SPH rows of make validate (issue 5,
 * docs/validation.md):
 *
 *   kernels OUTDIR        adhesion kernels against their closed forms
 *                         (spec microsph.md 3)
 *   disc RUN OUTDIR       static disc: normals and curvature of the first
 *                         snapshot (microsph.md 2)
 *   laplace RUN OUTDIR    Laplace pressure jump of the disc relaxed to rest
 *                         (last third of the snapshots)
 *
 * The tolerances are physics tolerances fixed here and argued in
 * docs/validation.md, not fitted to results. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adhesion_kernel.h"
#include "run_folder.h"
#include "validate.h"

/* ------------------------------------------------------------- kernels */

/* the closed forms of spec microsph.md 3 in double precision, the first
 * (thesis) form for model 1 */
static double kernel_closed(int model, double r, double H)
{
    double s = r / H;
    if (model == 1) {
        if (s <= 0.5 || s > 1.0)
            return 0.0;
        double rad = -4.0 * r * r / H + 6.0 * r - 2.0 * H;
        return 0.007 / pow(H, 2.25) * pow(fmax(rad, 0.0), 0.25);
    }
    double c = 32.0 / M_PI / (H * H * H), t = gsl_pow_3(1.0 - s) * gsl_pow_3(s);
    if (s > 0.5 && s <= 1.0)
        return c * t;
    if (s > 0.0 && s <= 0.5)
        return c * (2.0 * t - 1.0 / 64.0);
    return 0.0;
}

/* the C solver's kernel (src_c/adhesion_kernel.c) with support H = 2h */
struct kstate {
    struct sph_msph_i mi;
    struct sph_msph_r mr;
    struct sph_state s;
};

static void kstate_init(struct kstate *k, int model, float h)
{
    memset(k, 0, sizeof *k);
    k->mi.i_adhesion_model = model;
    adhesion_kernel_constants(&k->mr, h);
    k->s.mi = &k->mi;
    k->s.mr = &k->mr;
}

static double kernel_c(const struct kstate *k, double r)
{
    float a;
    adhesion_kernel(&k->s, (float)r, &a);
    return a;
}

/* integrand 2 pi r A(r) of the area integral */
static double area_integrand(double r, void *p)
{
    return 2.0 * M_PI * r * kernel_c(p, r);
}

static int area_integral(const struct kstate *k, double *v, msph_error *e)
{
    /* the integrand is single precision: ask for 1e-6 relative */
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
    gsl_function f = {area_integrand, (void *)k};
    double H = k->mr.h_adh, pts[3] = {0.0, 0.5 * H, H}, err;
    int st = gsl_integration_qagp(&f, pts, 3, 0.0, 1e-6, 200, w, v, &err);
    gsl_integration_workspace_free(w);
    if (st != GSL_SUCCESS) {
        return msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                              "adhesion kernel area integral: %s",
                              gsl_strerror(st));
    }
    return MSPH_OK;
}

/* check values of spec microsph.md 3 at H = 1 */
static const struct {
    int model;
    double s, a;
} check_values[] = {
    {1, 0.5, 0.0},       {1, 0.55, 0.0038341}, {1, 0.6, 0.0044272},
    {1, 0.75, 0.0049497}, {1, 0.9, 0.0044272},  {1, 1.0, 0.0},
    {2, 0.1, -0.144304}, {2, 0.25, -0.024868}, {2, 0.5, 0.159155},
    {2, 0.75, 0.067143}, {2, 1.0, 0.0},
};

static int kernels(const char *outdir, msph_error *e)
{
    FILE *dat = vopen_data(outdir, "adhesion_kernel.dat", e);
    if (!dat)
        return e->status;
    /* H = 1 (the check values' support), a SPHysics support 2h at
     * dx = 0.02 m, and a micro-scale one at dx = 1e-5 m */
    const float hs[] = {0.5f, 0.0367695f, 1.8e-5f};
    double max_abs = 0.0, max_scaled = 0.0;
    fprintf(dat, "# s  A_model1(H=1)  A_model2(H=1)  closed_model1  closed_model2\n");
    for (int ih = 0; ih < 3; ih++) {
        struct kstate k[2];
        kstate_init(&k[0], 1, hs[ih]);
        kstate_init(&k[1], 2, hs[ih]);
        double H = k[0].mr.h_adh;
        for (int m = 0; m < 2; m++) {
            double amax = 0.0, dmax = 0.0;
            for (int i = 0; i <= 120; i++) {
                double r = (double)(float)(i * 0.01 * H);
                double ac = kernel_c(&k[m], r), ax = kernel_closed(m + 1, r, H);
                amax = fmax(amax, fabs(ax));
                dmax = fmax(dmax, fabs(ac - ax));
            }
            if (ih == 0)
                max_abs = fmax(max_abs, dmax);
            max_scaled = fmax(max_scaled, dmax / amax);
        }
        if (ih == 0)
            for (int i = 0; i <= 120; i++) {
                double s = i * 0.01;
                fprintf(dat, "%.4f %.9g %.9g %.9g %.9g\n", s, kernel_c(&k[0], s),
                        kernel_c(&k[1], s), kernel_closed(1, s, 1.0),
                        kernel_closed(2, s, 1.0));
            }
    }
    struct kstate k1[2];
    kstate_init(&k1[0], 1, 0.5f);
    kstate_init(&k1[1], 2, 0.5f);
    FILE *chk = vopen_data(outdir, "adhesion_kernel_check.dat", e);
    if (!chk) {
        fclose(dat);
        return e->status;
    }
    for (size_t i = 0; i < sizeof check_values / sizeof check_values[0]; i++) {
        double a = kernel_c(&k1[check_values[i].model - 1], check_values[i].s);
        max_abs = fmax(max_abs, fabs(a - check_values[i].a));
        fprintf(chk, "%d %.4f %.7g\n", check_values[i].model, check_values[i].s,
                check_values[i].a);
    }
    fclose(chk);
    fclose(dat);
    /* the check values carry 6 decimals (rounding 5e-7): 1e-6 */
    vrow("adhesion_kernel", "max_abs_err", max_abs, 0.0, 1e-6);
    /* the same comparison at three supports H, relative to the kernel's
     * largest magnitude: single precision allows a few 1e-7 */
    vrow("adhesion_kernel", "max_err_over_peak_all_H", max_scaled, 0.0, 1e-6);
    /* area integrals: model 1's is 0.0101933 whatever H (spec 3); model
     * 2's is (209/1120)/H, from the polynomial (exact) */
    double worst1 = 0.0, worst2 = 0.0;
    for (int ih = 0; ih < 3; ih++) {
        struct kstate k[2];
        kstate_init(&k[0], 1, hs[ih]);
        kstate_init(&k[1], 2, hs[ih]);
        double v1, v2;
        if (area_integral(&k[0], &v1, e) || area_integral(&k[1], &v2, e))
            return e->status;
        double H = k[0].mr.h_adh;
        worst1 = fmax(worst1, fabs(v1 / 0.0101933 - 1.0));
        worst2 = fmax(worst2, fabs(v2 * H / (209.0 / 1120.0) - 1.0));
    }
    /* 0.0101933 is given to 6 digits: relative 1e-5 */
    vrow("adhesion_kernel", "model1_area_rel_err_all_H", worst1, 0.0, 1e-5);
    vrow("adhesion_kernel", "model2_area_times_H_rel_err_all_H", worst2, 0.0,
        1e-5);
    return MSPH_OK;
}

/* ------------------------------------------------------------ the disc */

/* the run's INDAT and MICROSPH, with a disc region */
struct disc_run {
    struct rf_indat in;
    struct rf_microsph ms;
    int sgn; /* +1 when the disc is the coloured phase, else -1 */
};

static int open_disc_run(const char *dir, struct disc_run *d, msph_error *e)
{
    int st = rf_read_indat(dir, &d->in, e);
    if (st == MSPH_OK)
        st = rf_read_microsph(dir, &d->ms, e);
    if (st == MSPH_OK && d->ms.ndisc == 0)
        st = msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                            "%s/MICROSPH: no circle region (the disc)", dir);
    d->sgn = d->ms.disc.phase == d->ms.coloured_phase ? 1 : -1;
    return st;
}

/* fluid particle i of a frame relative to the disc centre */
struct pview {
    double x, z, r, erx, erz, V;
    int phase;
};

static struct pview pview(const struct disc_run *d, const struct rf_frame *f,
                          long i)
{
    const double *p = rf_row(&f->part, i), *c = rf_row(&f->cpart, i);
    struct pview v;
    v.x = p[0];
    v.z = p[1];
    double dx = v.x - d->ms.disc.xc, dz = v.z - d->ms.disc.zc;
    v.r = hypot(dx, dz);
    v.erx = v.r > 0 ? dx / v.r : 0.0;
    v.erz = v.r > 0 ? dz / v.r : 0.0;
    v.V = p[6] / p[4];
    v.phase = (int)c[0];
    return v;
}

static int disc(const char *dir, const char *outdir, msph_error *e)
{
    struct disc_run d;
    struct rf_frame f;
    if (open_disc_run(dir, &d, e) != MSPH_OK ||
        rf_load_frame(dir, 1, d.in.np, &f, e) != MSPH_OK)
        return e->status;
    FILE *dat = vopen_data(outdir, "static_disc.dat", e);
    if (!dat) {
        rf_free_frame(&f);
        return e->status;
    }
    double R = d.ms.disc.R, sigma = d.ms.sigma;
    long n = d.in.np - d.in.nb, m = 0;
    double *kw = malloc(sizeof(double) * n), *w = malloc(sizeof(double) * n),
           *ang = malloc(sizeof(double) * n);
    double mincos = 1.0, fin = 0.0, fx = 0.0, fz = 0.0, fabs_sum = 0.0;
    long nwall = 0;
    fprintf(dat, "# r/R colour interface theta_deg kR_expected_sign kR cos_normal\n");
    for (long i = d.in.nb + 1; i <= d.in.np; i++) {
        struct pview v = pview(&d, &f, i);
        const double *c = rf_row(&f.cpart, i);
        double nabs = c[2], nx = c[3], nz = c[4], k = c[5], fa = c[6];
        /* interface particles of the disc: flagged (n^ /= 0) and within
         * 3h of r = R.  A coloured phase that touches a wall is flagged
         * along the wall too (boundary particles are not in the colour
         * sums, spec microsph.md 2): those are not the disc's. */
        int flagged = nx * nx + nz * nz > 0.5;
        int iface = flagged && fabs(v.r - R) < 3.0 * d.in.h;
        nwall += flagged && !iface;
        double cosn = 0.0, th = atan2(v.erz, v.erx) * 180.0 / M_PI;
        if (iface) {
            /* expected unit normal: into the disc (-e_r) for a coloured
             * disc, outwards otherwise (spec microsph.md 2) */
            cosn = -d.sgn * (nx * v.erx + nz * v.erz);
            mincos = fmin(mincos, cosn);
            ang[m] = acos(fmax(-1.0, fmin(1.0, cosn))) * 180.0 / M_PI;
            kw[m] = d.sgn * k;
            w[m] = nabs * v.V;
            m++;
            /* F = sigma k n: its direction is sign(k) n^ */
            double sx = (k >= 0 ? fa : -fa) * nx, sz = (k >= 0 ? fa : -fa) * nz;
            fin += -(sx * v.erx + sz * v.erz) * v.V;
            fx += sx * v.V;
            fz += sz * v.V;
            fabs_sum += fa * v.V;
        }
        fprintf(dat, "%.6f %.6f %d %.3f %.6f %.6f %.6f\n", v.r / R, c[1], iface,
                th, iface ? d.sgn * k * R : 0.0, k * R, cosn);
    }
    fclose(dat);
    rf_free_frame(&f);
    if (m == 0) {
        free(kw), free(w), free(ang);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "no interface particle in CPART_0001");
    }
    double kmean = gsl_stats_wmean(w, 1, kw, 1, m);
    double amean = gsl_stats_mean(ang, 1, m);
    free(kw), free(w), free(ang);
    fprintf(stderr, "static_disc: %ld interface particles (%ld more flagged "
            "away from the disc), R/dx = %.1f, weighted mean curvature %.6g "
            "(expected %+.6g)\n", m, nwall, R / d.in.dx, d.sgn * kmean,
            d.sgn / R);
    /* spec microsph.md 2, static checks: the |n|V-weighted mean curvature
     * within 5 % of 1/R, n^.(-e_r) >= 0.95 at every interface particle,
     * the radial force integral within 7 % of sigma/R */
    vrow("static_disc", "curvature_rel_err", fabs(kmean * R - 1.0), 0.0, 0.05);
    /* the spec's bound per particle (cos >= 0.95) allows 18 degrees; a
     * disc resolved by R/dx >= 20 must do much better on average: 5
     * degrees (docs/validation.md) */
    vrow("static_disc", "normal_angle_err_deg", amean, 0.0, 5.0);
    vrow("static_disc", "normal_min_cos", mincos, 1.0, 0.05);
    vrow("static_disc", "force_integral_rel_err",
        fabs(fin / (2.0 * M_PI * R) / (sigma / R) - 1.0), 0.0, 0.07);
    /* a closed interface exerts no net force: 1 % of the total magnitude */
    vrow("static_disc", "net_force_ratio", hypot(fx, fz) / fabs_sum, 0.0, 0.01);
    return MSPH_OK;
}

static int laplace(const char *dir, const char *outdir, msph_error *e)
{
    struct disc_run d;
    if (open_disc_run(dir, &d, e) != MSPH_OK)
        return e->status;
    int nf = rf_count_frames(dir);
    if (nf < 3)
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "%d snapshots, the Laplace case needs at least "
                              "3", nf);
    FILE *hist = vopen_data(outdir, "laplace_history.dat", e);
    FILE *prof = hist ? vopen_data(outdir, "laplace_profile.dat", e) : NULL;
    if (!prof) {
        if (hist)
            fclose(hist);
        return e->status;
    }
    double R = d.ms.disc.R, sigma = d.ms.sigma, h = d.in.h;
    int first = nf - nf / 3; /* the last third of the snapshots */
    double *dp = malloc(sizeof(double) * nf), *spd = malloc(sizeof(double) * nf);
    double Reff = R, xlo = 0, xhi = 0, zlo = 0, zhi = 0;
    int navg = 0, st = MSPH_OK;
    fprintf(hist, "# t dp/(sigma/R_eff) mean_speed/u_cap averaged\n");
    fprintf(prof, "# r/R_eff p/(sigma/R_eff) phase (last snapshot)\n");
    for (int k = 1; k <= nf && st == MSPH_OK; k++) {
        struct rf_frame f;
        if ((st = rf_load_frame(dir, k, d.in.np, &f, e)) != MSPH_OK)
            break;
        /* the extent of the fluid, the disc's area (its equivalent radius) */
        double area = 0.0, spsum = 0.0;
        xlo = zlo = INFINITY;
        xhi = zhi = -INFINITY;
        for (long i = d.in.nb + 1; i <= d.in.np; i++) {
            struct pview v = pview(&d, &f, i);
            const double *p = rf_row(&f.part, i);
            xlo = fmin(xlo, v.x), xhi = fmax(xhi, v.x);
            zlo = fmin(zlo, v.z), zhi = fmax(zhi, v.z);
            if (v.phase == d.ms.disc.phase)
                area += v.V;
            spsum += hypot(p[2], p[3]);
        }
        Reff = sqrt(area / M_PI);
        /* inside: r < R - 3h; outside: r > R + 3h and 3h from the walls;
         * the interface band (kernel support 2h) and the wall layer are
         * left out */
        double pin = 0.0, pout = 0.0;
        long nin = 0, nout = 0;
        for (long i = d.in.nb + 1; i <= d.in.np; i++) {
            struct pview v = pview(&d, &f, i);
            double p = rf_row(&f.part, i)[5];
            if (v.r < Reff - 3.0 * h) {
                pin += p;
                nin++;
            } else if (v.r > Reff + 3.0 * h && v.x > xlo + 3.0 * h &&
                       v.x < xhi - 3.0 * h && v.z > zlo + 3.0 * h &&
                       v.z < zhi - 3.0 * h) {
                pout += p;
                nout++;
            }
            if (k == nf)
                fprintf(prof, "%.6f %.6f %d\n", v.r / Reff,
                        p / (sigma / Reff), v.phase);
        }
        rf_free_frame(&f);
        if (nin == 0 || nout == 0) {
            st = msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                                "%s snapshot %d: no particle %s the disc away "
                                "from the interface and the walls", dir, k,
                                nin == 0 ? "inside" : "outside");
            break;
        }
        double ucap = sqrt(sigma / (d.in.rho0 * Reff));
        double jump = (pin / nin - pout / nout) / (sigma / Reff);
        double speed = spsum / (d.in.np - d.in.nb) / ucap;
        fprintf(hist, "%.6g %.6f %.6g %d\n", k * d.in.out, jump, speed,
                k >= first);
        if (k >= first) {
            dp[navg] = jump;
            spd[navg] = speed;
            navg++;
        }
    }
    fclose(hist);
    fclose(prof);
    if (st != MSPH_OK) {
        free(dp), free(spd);
        return e->status;
    }
    double jump = gsl_stats_mean(dp, 1, navg);
    double jsd = navg > 1 ? gsl_stats_sd(dp, 1, navg) : 0.0;
    double smax = gsl_stats_max(spd, 1, navg);
    free(dp), free(spd);
    fprintf(stderr, "laplace: R_eff = %.6g (R = %.6g), dp/(sigma/R_eff) = %.5f "
            "+- %.5f over %d snapshots from t = %.4g\n", Reff, R, jump, jsd, navg,
            first * d.in.out);
    /* the jump integrates the surface-tension force across the interface:
     * the force integral's 7 % (static checks) plus the acoustic and
     * spurious-current noise of a weakly compressible run: 10 % */
    vrow("laplace", "dp_rel_err", fabs(jump - 1.0), 0.0, 0.10);
    /* at rest: the mean speed a small fraction of the capillary velocity
     * sqrt(sigma/(rho0 R)) */
    vrow("laplace", "mean_speed_over_capillary", smax, 0.0, 0.05);
    return MSPH_OK;
}

int cmd_kernels(int n, char **arg, msph_error *e)
{
    (void)n;
    return kernels(arg[0], e);
}
int cmd_disc(int n, char **arg, msph_error *e)
{
    (void)n;
    return disc(arg[0], arg[1], e);
}
int cmd_laplace(int n, char **arg, msph_error *e)
{
    (void)n;
    return laplace(arg[0], arg[1], e);
}
