/* thesis_cylinder.c -- make validate's case 'cylinder' (issue 6; thesis
 * sec. 3.2.1.1, Fig. 23-26; spec microsph.md 6): Stokes flow (Re about 1)
 * around a cylinder of boundary particles in an x-periodic channel with
 * no-slip floor and ceiling, driven by a body force, the parameters of
 * Morris et al. 1997 (inputs/thesis/cylinder/cylinder.txt).
 *
 *   msph-validate cylinder RUN OUTDIR
 *
 * Reference: at steady state the force of the fluid on all the boundary
 * particles (cylinder and walls) balances the body force on the fluid,
 * F sum m_f (spec microsph.md 6).
 *
 * The force on the boundary, from each snapshot, with the solver's own pair
 * formulas in double precision (spec algorithm.md 5.4, 5.5, 17.5, 17.7,
 * Dalrymple boundaries, no kernel correction): for every pair of a
 * boundary particle b and a fluid particle f in the domain with
 * 1e-18 < r^2 < 4h^2 (x separation by the minimum image of the period,
 * spec algorithm.md 12),
 *     grad_b W = F(r) (x_b - x_f)                  the run's kernel (sec. 3)
 *     P = p_b/rho_b^2 + p_f/rho_f^2  (+ the tensile term (R_b + R_f) f^4
 *                                     with the Gaussian and cubic kernels)
 *     a_b = -m_f P grad_b W                         pressure (step 9)
 *         + m_f K (v_b - v_f),  K = 4 nu (x_bf . grad_b W) /
 *               ((rho_b + rho_f)(r^2 + eta^2))     laminar viscosity (5.5)
 *       or  - m_f Pi grad_b W,  Pi = -alpha cbar mu / rhobar (v.r <= 0)
 *                                                   artificial viscosity
 *     D += m_b a_b
 * with eta^2 = (0.1 h)^2, c = c0 (rho/rho0)^3, c0 = sqrt(7 B/rho0).  These
 * are all the pair terms that change momentum (the continuity, energy and
 * XSPH terms do not).  Each pair term is antisymmetric (m_b a_b = -m_f a_f),
 * so D is minus the force of the boundary on the fluid, and the fluid's
 * momentum obeys dP/dt = F M - D (M = the fluid mass in the domain).
 *
 * Window: the snapshots with t >= 0.8 t_last (steady by then: the slowest
 * viscous mode of the 0.1 m channel decays as exp(-pi^2 nu t / H^2),
 * time constant about 1000 s; decided before the result was seen).
 *
 * Rows:
 *   drag_balance_rel_err  |<D_x> / (F M) - 1|, <D_x> the mean over the
 *                         window.  Tolerance 0.05 (the drag
 *                         balance): the balance is exact for the solver's
 *                         own pair forces at steady state; what remains is
 *                         the unsteadiness (the next row), the acoustic
 *                         noise of a weakly compressible run (thesis Eq. 9
 *                         sizes c0 for density changes of about 1 %, and
 *                         the pressure forces of single snapshots move
 *                         with them: the window mean averages them) and
 *                         the 8 digits of the snapshot values.
 *   momentum_rate_rel     |dP/dt| / (F M), dP/dt the slope of a least-
 *                         squares line of the fluid momentum over the
 *                         window.  Tolerance 0.01: a fifth of the balance's
 *                         tolerance, so that a drag mismatch beyond it
 *                         cannot be unsteadiness.
 * Informative (stderr, plot): the history of the mean fluid velocity and of
 * D_x/(F M); D_z; the cylinder's share of the drag; velocity profiles
 * u(x) along z = 0.05 m (through the cylinder's centre) and z = 0.1 m (the
 * thesis' y = 0.05 and 0.1; in this channel z = 0.1 is the ceiling, so the
 * second profile is the fluid within dz of it), averaged over the window. */
#include <gsl/gsl_fit.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run_folder.h"
#include "validate.h"

#define CY_TOL_DRAG 0.05
#define CY_TOL_RATE 0.01
#define CY_WINDOW 0.8 /* the window: t >= CY_WINDOW t_last */

/* what the measurement needs from INDAT and MICROSPH */
struct cyl_run {
    int kernel, visc, ibc, periodic, lattice, kcorr;
    double B, rho0, viscos, dx, dz, h, tmax, out;
    long np, nb;
    double fx, fz;        /* body force (MICROSPH body_force) */
    double xc0, xc1;      /* container x limits (spec algorithm.md 17.1) */
    double period;        /* x period (0: not periodic) */
    double c0, eta2;
    double wdp;           /* tensile correction: W at the reference spacing */
};

static int read_run(const char *dir, struct cyl_run *r, msph_error *e)
{
    memset(r, 0, sizeof *r);
    struct rf_indat in;
    struct rf_microsph ms;
    int st;
    if ((st = rf_read_indat(dir, &in, e)) != MSPH_OK ||
        (st = rf_read_microsph(dir, &ms, e)) != MSPH_OK)
        return st;
    r->kernel = in.kernel;
    r->visc = in.viscosity;
    r->ibc = in.ibc;
    r->periodic = in.periodic_x;
    r->lattice = in.lattice;
    r->B = in.B;
    r->rho0 = in.rho0;
    r->viscos = in.viscos;
    r->dx = in.dx;
    r->dz = in.dz;
    r->h = in.h;
    r->np = in.np;
    r->nb = in.nb;
    r->tmax = in.tmax;
    r->out = in.out;
    r->kcorr = in.kernel_correction;
    r->fx = ms.body_force[0];
    r->fz = ms.body_force[1];
    if (r->ibc != 2 || r->kcorr == 2 || (r->visc != 1 && r->visc != 2) ||
        (r->kernel != 1 && r->kernel != 2 && r->kernel != 3 &&
         r->kernel != 5)) {
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "the force on the boundary is computed for "
                              "Dalrymple boundaries (IBC 2, found %d), no "
                              "gradient correction (found %d), artificial or "
                              "laminar viscosity (found %d) and kernels 1, 2, "
                              "3, 5 (found %d)",
                              r->ibc, r->kcorr, r->visc, r->kernel);
    }
    if (!(r->fx > 0.0)) {
        return msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                              "%s/MICROSPH: the body force in x must be "
                              "positive", dir);
    }
    r->c0 = sqrt(7.0 * r->B / r->rho0);
    r->eta2 = (0.1 * r->h) * (0.1 * r->h);
    double h = r->h, pi = M_PI;
    if (r->kernel == 1)
        r->wdp = 1.0 / (pi * h * h) * exp(-0.5);
    else if (r->kernel == 3) {
        double d = 1.0 / 1.5;
        r->wdp = 10.0 / (7.0 * pi * h * h) *
                 (1.0 - 1.5 * d * d + 0.75 * d * d * d);
    }
    return MSPH_OK;
}

/* the run's kernel (spec algorithm.md 3, in double): W and F, grad W = F x */
static void kernel(const struct cyl_run *r, double rr, double *W, double *F)
{
    double h = r->h, q = rr / h, pi = M_PI;
    switch (r->kernel) {
    case 1: {
        double a2 = 1.0 / (pi * h * h), ex = exp(-q * q);
        *W = a2 * ex;
        *F = -2.0 / (pi * h * h * h) * q * ex / rr;
        break;
    }
    case 2: {
        double a1 = 10.0 / (7.0 * pi);
        *W = 21.0 * (a1 / (h * h)) / 20.0 * (0.25 * q * q - q + 1.0);
        *F = 21.0 * (a1 / (h * h * h)) / 20.0 * (0.5 * q - 1.0) / rr;
        break;
    }
    case 3: {
        double a1 = 10.0 / (7.0 * pi), a2 = a1 / (h * h), aa = a1 / (h * h * h);
        if (q <= 1.0) {
            *W = a2 * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
            *F = (-3.0 * aa * q + 9.0 * aa / 4.0 * q * q) / rr;
        } else {
            double t = 2.0 - q;
            *W = 0.25 * a2 * t * t * t;
            *F = -0.75 * aa * t * t / rr;
        }
        break;
    }
    default: { /* 5, Wendland with the legacy's rounded constants */
        double t = 1.0 - 0.5 * q;
        *W = 0.557 / (h * h) * (2.0 * q + 1.0) * t * t * t * t;
        *F = -2.7852 / (h * h * h) * q * t * t * t / rr;
        break;
    }
    }
}

/* x separation by the minimum image of the period */
static double sep_x(const struct cyl_run *r, double d)
{
    if (r->period > 0.0) {
        if (d > 0.5 * r->period)
            d -= r->period;
        else if (d < -0.5 * r->period)
            d += r->period;
    }
    return d;
}

static int in_domain(const struct cyl_run *r, const double *p)
{
    /* lost particles sit at x = 2 x_max of the grid (spec algorithm.md 11) */
    return p[0] >= r->xc0 - r->dx && p[0] <= r->xc1 + r->dx;
}

/* the force of the fluid on the boundary particles of one snapshot:
 * total (dx_, dz_) and the part on the cylinder (boundary particles not in
 * the floor or ceiling rows: zb strictly between zlo and zhi) */
static void boundary_force(const struct cyl_run *r, const lf_file *p,
                           double zlo, double zhi, double *Dx, double *Dz,
                           double *Dcyl)
{
    double sx = 0.0, sz = 0.0, sc = 0.0, h4 = 4.0 * r->h * r->h;
    for (long b = 1; b <= r->nb; b++) {
        const double *pb = rf_row(p, b);
        double Pb = pb[5] / (pb[4] * pb[4]);
        double cb = r->c0 * pow(pb[4] / r->rho0, 3.0);
        double ax = 0.0, az = 0.0;
        for (long f = r->nb + 1; f <= r->np; f++) {
            const double *pf = rf_row(p, f);
            double ddz = pb[1] - pf[1];
            if (ddz * ddz >= h4 || !in_domain(r, pf))
                continue;
            double ddx = sep_x(r, pb[0] - pf[0]);
            double r2 = ddx * ddx + ddz * ddz;
            if (!(r2 < h4 && r2 > 1e-18))
                continue;
            double W, F;
            kernel(r, sqrt(r2), &W, &F);
            double gx = F * ddx, gz = F * ddz;
            double Pf = pf[5] / (pf[4] * pf[4]), P = Pb + Pf;
            if (r->kernel == 1 || r->kernel == 3) {
                double t = W / r->wdp;
                t = t * t;
                t = t * t;
                double Rb = pb[5] > 0 ? 0.01 * Pb : 0.2 * fabs(Pb);
                double Rf = pf[5] > 0 ? 0.01 * Pf : 0.2 * fabs(Pf);
                P += (Rb + Rf) * t;
            }
            double mf = pf[6], du = pb[2] - pf[2], dw = pb[3] - pf[3];
            ax -= mf * P * gx;
            az -= mf * P * gz;
            if (r->visc == 2) {
                double K = 4.0 * r->viscos * (ddx * gx + ddz * gz) /
                           ((pb[4] + pf[4]) * (r2 + r->eta2));
                ax += mf * K * du;
                az += mf * K * dw;
            } else {
                double vr = ddx * du + ddz * dw;
                if (vr <= 0.0) {
                    double cf = r->c0 * pow(pf[4] / r->rho0, 3.0);
                    double mu = r->h * vr / (r2 + r->eta2);
                    double Pi = -r->viscos * 0.5 * (cb + cf) * mu /
                                (0.5 * (pb[4] + pf[4]));
                    ax -= mf * Pi * gx;
                    az -= mf * Pi * gz;
                }
            }
        }
        sx += pb[6] * ax;
        sz += pb[6] * az;
        if (pb[1] > zlo && pb[1] < zhi)
            sc += pb[6] * ax;
    }
    *Dx = sx;
    *Dz = sz;
    *Dcyl = sc;
}

/* band profile: mean u of the fluid within dz of z0, in nbin x bins */
static void profile_add(const struct cyl_run *r, const lf_file *p, double z0,
                        int nbin, double *su, long *cnt)
{
    for (long f = r->nb + 1; f <= r->np; f++) {
        const double *pf = rf_row(p, f);
        if (!in_domain(r, pf) || fabs(pf[1] - z0) > r->dz)
            continue;
        double s = (pf[0] - r->xc0) / r->period;
        s -= floor(s);
        int k = (int)(s * nbin);
        if (k >= nbin)
            k = nbin - 1;
        su[k] += pf[2];
        cnt[k]++;
    }
}

static int cylinder(const char *dir, const char *outdir, msph_error *e)
{
    struct cyl_run r;
    double *times = NULL;
    int ntimes = 0;
    if (read_run(dir, &r, e) != MSPH_OK ||
        rf_read_times(dir, &times, &ntimes, e) != MSPH_OK)
        return e->status;
    int nf = rf_count_frames(dir);
    if (nf < 5 || ntimes < nf) {
        free(times);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "%d snapshots and %d DT lines (need 5 or more, "
                              "one DT line per snapshot)", nf, ntimes);
    }
    lf_file p;
    if (rf_load_part(dir, 1, r.np, &p, e) != MSPH_OK) {
        free(times);
        return e->status;
    }
    /* container limits from the boundary particles (algorithm.md 17.1) */
    double zb0 = HUGE_VAL, zb1 = -HUGE_VAL;
    r.xc0 = HUGE_VAL;
    r.xc1 = -HUGE_VAL;
    for (long b = 1; b <= r.nb; b++) {
        const double *pb = rf_row(&p, b);
        r.xc0 = fmin(r.xc0, pb[0]);
        r.xc1 = fmax(r.xc1, pb[0]);
        zb0 = fmin(zb0, pb[1]);
        zb1 = fmax(zb1, pb[1]);
    }
    rf_free_part(&p);
    if (r.periodic) {
        r.xc1 += (r.lattice == 2 ? 0.5 : 1.0) * r.dx;
        r.period = r.xc1 - r.xc0;
    }
    /* the floor and ceiling: the two layers at each z extreme */
    double zlo = zb0 + 0.75 * r.dz, zhi = zb1 - 0.75 * r.dz;
    double tlast = times[nf - 1];
    int nbin = r.period > 0 ? (int)lround(r.period / r.dx) : 1;
    double *su1 = calloc(nbin, sizeof *su1), *su2 = calloc(nbin, sizeof *su2);
    long *c1 = calloc(nbin, sizeof *c1), *c2 = calloc(nbin, sizeof *c2);
    double *tw = malloc(nf * sizeof *tw), *Pw = malloc(nf * sizeof *Pw);
    int nw = 0;
    double sumD = 0.0, sumDz = 0.0, sumDc = 0.0, M = 0.0, umax = 0.0;
    long nlost = 0;
    FILE *hist = vopen_data(outdir, "cylinder_history.dat", e);
    if (!hist)
        return e->status;
    fprintf(hist, "# t_s mean_u_m/s Dx/(F M) Dz/(F M) Dcyl/(F M) "
            "fluid_momentum_kg_m/s\n");
    for (int k = 1; k <= nf; k++) {
        if (rf_load_part(dir, k, r.np, &p, e) != MSPH_OK) {
            fclose(hist);
            return e->status;
        }
        double m = 0.0, P = 0.0, um = 0.0;
        long lost = 0;
        for (long f = r.nb + 1; f <= r.np; f++) {
            const double *pf = rf_row(&p, f);
            if (!in_domain(&r, pf)) {
                lost++;
                continue;
            }
            m += pf[6];
            P += pf[6] * pf[2];
            um = fmax(um, hypot(pf[2], pf[3]));
        }
        double Dx, Dz, Dc;
        boundary_force(&r, &p, zlo, zhi, &Dx, &Dz, &Dc);
        double FM = r.fx * m;
        fprintf(hist, "%.6g %.6g %.6g %.6g %.6g %.6g\n", times[k - 1], P / m,
                Dx / FM, Dz / FM, Dc / FM, P);
        if (times[k - 1] >= CY_WINDOW * tlast) {
            tw[nw] = times[k - 1];
            Pw[nw++] = P;
            sumD += Dx;
            sumDz += Dz;
            sumDc += Dc;
            M = m; /* the fluid mass is constant while no particle is lost */
            umax = fmax(umax, um);
            nlost = lost > nlost ? lost : nlost;
            if (r.period > 0) {
                profile_add(&r, &p, 0.05, nbin, su1, c1);
                profile_add(&r, &p, 0.1, nbin, su2, c2);
            }
        }
        rf_free_part(&p);
    }
    fclose(hist);
    double FM = r.fx * M, Dmean = sumD / nw;
    double c0, c1f, cov00, cov01, cov11, sumsq;
    double rate = NAN;
    if (nw >= 2 && gsl_fit_linear(tw, 1, Pw, 1, nw, &c0, &c1f, &cov00, &cov01,
                                  &cov11, &sumsq) == 0)
        rate = c1f;
    FILE *prof = vopen_data(outdir, "cylinder_profiles.dat", e);
    if (!prof)
        return e->status;
    fprintf(prof, "# x_m (from the container's left limit + xmin) "
            "u_at_z=0.05 u_at_z=0.1 (m/s, mean over the window; NaN: no "
            "fluid in the bin)\n");
    fprintf(stderr, "cylinder: profiles u(x) (mean over the window, fluid "
            "within dz of the line), x  u(z=0.05)  u(z=0.1):\n");
    for (int k = 0; k < nbin; k++) {
        double x = r.xc0 + (k + 0.5) * r.period / nbin;
        double u1 = c1[k] ? su1[k] / c1[k] : NAN, u2 = c2[k] ? su2[k] / c2[k] : NAN;
        fprintf(prof, "%.6g %.6g %.6g\n", x, u1, u2);
        fprintf(stderr, "cylinder:   %.4f  %.4e  %.4e\n", x, u1, u2);
    }
    fclose(prof);
    double ubar = Pw[nw - 1] / M;
    fprintf(stderr,
            "cylinder: kernel %d, viscosity option %d (nu %g), c0 = %.4g m/s, "
            "h = %.4g m, dx = %g m, period %.6g m, F = %g m/s^2; %ld fluid "
            "particles, %ld lost; window t >= %.0f s (%d snapshots of %d, to "
            "t = %.0f s)\n",
            r.kernel, r.visc, r.viscos, r.c0, r.h, r.dx, r.period, r.fx,
            r.np - r.nb, nlost, CY_WINDOW * tlast, nw, nf, tlast);
    fprintf(stderr,
            "cylinder: F M = %.6e N/m, <D_x> = %.6e (ratio %.5f), <D_z>/(F M) "
            "= %.3e, cylinder share of D_x %.4f, walls %.4f; dP/dt/(F M) = "
            "%.3e; mean u at the end %.4e m/s, largest speed %.4e m/s, Re = "
            "U 2R / nu with U the mean u and R = 0.02 m: %.3f\n",
            FM, Dmean, Dmean / FM, sumDz / nw / FM, sumDc / sumD,
            1.0 - sumDc / sumD, rate / FM, ubar, umax,
            ubar * 0.04 / r.viscos);
    free(times), free(tw), free(Pw), free(su1), free(su2), free(c1), free(c2);
    vrow("cylinder", "drag_balance_rel_err", fabs(Dmean / FM - 1.0), 0.0,
         CY_TOL_DRAG);
    vrow("cylinder", "momentum_rate_rel", fabs(rate / FM), 0.0, CY_TOL_RATE);
    return MSPH_OK;
}

int cmd_cylinder(int n, char **arg, msph_error *e)
{
    (void)n;
    return cylinder(arg[0], arg[1], e);
}
