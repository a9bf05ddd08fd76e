/* thesis_drop_on_surface.c -- make validate case drop_on_surface (issue 6,
 * docs/validation.md): thesis 3.3.3, Fig. 41, spec microsph.md 6.
 *
 *   drop_on_surface OUTDIR RUN1 RUN2 RUN3 RUN4
 *
 * RUN1..RUN4 are the run folders of inputs/thesis/drop_on_surface/ in the
 * order of rising sigma (sigma100, sigma500, sigma1000, sigma5000); the
 * sigma of each is read from its MICROSPH file and must rise.  Each is a
 * single-phase free-surface drop (R = 0.5 m) that fell 0.5 m onto the
 * floor of a Dalrymple box; the final snapshot (t = 5 s) is measured.
 *
 * Definitions (all on the final snapshot, fluid particles only):
 *  - main drop: the largest set of fluid particles connected by links
 *    shorter than 1.5 dx (splashed particles and droplets left out);
 *  - surface particles: the outer contour of the main drop, i.e. the
 *    highest particle of every column of width dx and the leftmost and
 *    rightmost particle of every row of height dz (drops and puddles are
 *    convex along x and z; the interior voids that a neighbour-gap or a
 *    colour test flags are left out);
 *  - contact band: the particles of the main drop within one spacing dz
 *    above its lowest particle (z_min); the drop touches the floor when
 *    z_min is less than 3 dz above the floor's inner layer (z = 0);
 *  - contact (spread) width W: max x - min x over the contact band, 0 when
 *    the drop does not touch the floor; its two end particles are the
 *    contact points;
 *  - contact angle, three estimates, all measured inside the liquid from
 *    the contact plane z = z_min:
 *      theta_arc (the contact angle reported): for each contact point a
 *        circle fitted (below) to the surface particles within 8 dx of it,
 *        the angle of the circle's tangent where it meets z = z_min (or at
 *        its point nearest to the contact point when it does not meet it),
 *        mean of left and right;
 *      theta_loc: the same with a straight line (principal axis of the
 *        surface particles within 6 dx), a check of theta_arc;
 *      both local angles are NaN (not measurable) when the drop is lower
 *        than their window, 8 dx: the window then holds the film's top as
 *        well as its end;
 *      theta_cap: one circle fitted to all the surface particles above the
 *        contact band (the circular-cap model of the whole drop);
 *        theta = acos((z_min - z_centre)/R_fit); meaningful only when the
 *        rms distance of the fit is small against R (a drop much smaller
 *        than the capillary length), which is printed with it.
 *    Circle fits: Kasa's algebraic fit (GSL linear least squares), refined
 *    by the geometric least-squares fit (GSL multifit_nlinear).
 *
 * Row (reference 1, tolerance 0): spread_monotone = 1 when W strictly
 * decreases as sigma rises over the four runs (thesis 3.3.3: "fluid with
 * low surface tension has better wetting ability, and droplet tends to
 * spread much wider"; spec microsph.md 6: "spreading decreases as sigma
 * rises").  The trend is the thesis' only quantitative claim, so the row is
 * the trend; there is no tolerance to argue on a yes/no property.  The
 * widths, angles, fit quality, the drift of the drop and its residual speed
 * are printed (stderr) for docs/validation.md, with the free-surface
 * calibration of spec microsph.md 2 (effective sigma about 0.2 sigma).
 *
 * Plot data in OUTDIR: drop_shapes.dat (one block per run, every fluid
 * particle: x z surface main),
 * drop_caps.dat (the fitted circles, one block per run), drop_width.dat
 * (one block per run: t W), drop_summary.dat (sigma W Wmax theta_cap
 * theta_loc). */
#include <gsl/gsl_blas.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run_folder.h"
#include "shape_fit.h"
#include "validate.h"

#define CASE "drop_on_surface"
#define NRUN 4

/* ---------------------------------------------------------- geometry */

struct cloud {
    long nf, nb;       /* fluid, boundary counts */
    double *x, *z;     /* fluid positions */
    double *u, *w;     /* fluid velocities */
    double *bx, *bz;   /* boundary positions */
    int *main;         /* 1: in the main drop */
    int *surf;         /* 1: surface particle (main drop only) */
    long nmain;
};

static void cloud_free(struct cloud *c)
{
    free(c->x); free(c->z); free(c->u); free(c->w);
    free(c->bx); free(c->bz); free(c->main); free(c->surf);
    memset(c, 0, sizeof *c);
}

/* the main drop: largest component of the fluid graph with links < 1.5 dx */
static void find_main(struct cloud *c, double dx)
{
    c->nmain = sf_largest_cluster(c->x, c->z, c->nf, 1.5 * dx, c->main);
}

/* surface (outer contour) particles of the main drop: the highest
 * particle of every column of width dx, and the leftmost and the
 * rightmost particle of every row of height dz (a drop or puddle is
 * convex along x and z, so these are its outline; interior voids, which a
 * neighbour-gap or colour test would flag, are not) */
static void find_surface(struct cloud *c, double dx, double dz)
{
    double x0 = INFINITY, z0 = INFINITY, x1 = -INFINITY, z1 = -INFINITY;
    for (long i = 0; i < c->nf; i++) {
        c->surf[i] = 0;
        if (!c->main[i])
            continue;
        x0 = fmin(x0, c->x[i]);
        x1 = fmax(x1, c->x[i]);
        z0 = fmin(z0, c->z[i]);
        z1 = fmax(z1, c->z[i]);
    }
    long nc = (long)((x1 - x0) / dx) + 1, nr = (long)((z1 - z0) / dz) + 1;
    long *top = malloc(nc * sizeof *top), *lo = malloc(nr * sizeof *lo),
         *hi = malloc(nr * sizeof *hi);
    for (long k = 0; k < nc; k++)
        top[k] = -1;
    for (long k = 0; k < nr; k++)
        lo[k] = hi[k] = -1;
    for (long i = 0; i < c->nf; i++) {
        if (!c->main[i])
            continue;
        long a = (long)((c->x[i] - x0) / dx), b = (long)((c->z[i] - z0) / dz);
        if (top[a] < 0 || c->z[i] > c->z[top[a]])
            top[a] = i;
        if (lo[b] < 0 || c->x[i] < c->x[lo[b]])
            lo[b] = i;
        if (hi[b] < 0 || c->x[i] > c->x[hi[b]])
            hi[b] = i;
    }
    for (long k = 0; k < nc; k++)
        if (top[k] >= 0)
            c->surf[top[k]] = 1;
    for (long k = 0; k < nr; k++) {
        if (lo[k] >= 0)
            c->surf[lo[k]] = 1;
        if (hi[k] >= 0)
            c->surf[hi[k]] = 1;
    }
    free(top);
    free(lo);
    free(hi);
}

static int load_cloud(const char *dir, int k, const struct rf_indat *in,
                      struct cloud *c, msph_error *e)
{
    lf_file part;
    memset(c, 0, sizeof *c);
    int st = rf_load_part(dir, k, in->np, &part, e);
    if (st != MSPH_OK)
        return st;
    c->nb = in->nb;
    c->nf = in->np - in->nb;
    c->x = malloc(c->nf * sizeof *c->x);
    c->z = malloc(c->nf * sizeof *c->z);
    c->u = malloc(c->nf * sizeof *c->u);
    c->w = malloc(c->nf * sizeof *c->w);
    c->bx = malloc(c->nb * sizeof *c->bx);
    c->bz = malloc(c->nb * sizeof *c->bz);
    c->main = calloc(c->nf, sizeof *c->main);
    c->surf = calloc(c->nf, sizeof *c->surf);
    for (long i = 1; i <= in->np; i++) {
        const double *r = rf_row(&part, i);
        if (i <= in->nb) {
            c->bx[i - 1] = r[0];
            c->bz[i - 1] = r[1];
        } else {
            long f = i - in->nb - 1;
            c->x[f] = r[0];
            c->z[f] = r[1];
            c->u[f] = r[2];
            c->w[f] = r[3];
        }
    }
    rf_free_part(&part);
    find_main(c, in->dx);
    return MSPH_OK;
}

/* the circle fit, with a straight set of points (R = inf) taken as no fit */
static int circle_fit(const double *x, const double *z, size_t n, double *xc,
                      double *zc, double *R, double *rms)
{
    return sf_circle_fit(x, z, n, xc, zc, R, rms) == 0 && isfinite(*R) ? 0 : -1;
}

/* ---------------------------------------------------- the measurement */

struct shape {
    int touches;
    double zmin, W, Wmax, height, xl, xr;
    double cxc, czc, cR, crms, theta_cap; /* cap fit */
    long ncap;
    double theta_l, theta_r, theta_loc;
    double arc_l, arc_r, theta_arc;
    double xbar, ubar;                     /* centroid x, mean speed */
};

/* angle (degrees, inside the liquid) of the principal axis of the surface
 * particles within ell of the contact point (x0, z0); side -1 left, +1
 * right; NaN with fewer than 3 points */
static double local_angle(const struct cloud *c, double x0, double z0,
                          double ell, int side)
{
    double sx = 0, sz = 0, n = 0;
    for (long i = 0; i < c->nf; i++)
        if (c->surf[i] && hypot(c->x[i] - x0, c->z[i] - z0) <= ell) {
            sx += c->x[i];
            sz += c->z[i];
            n++;
        }
    if (n < 3)
        return NAN;
    sx /= n;
    sz /= n;
    double cxx = 0, cxz = 0, czz = 0;
    for (long i = 0; i < c->nf; i++)
        if (c->surf[i] && hypot(c->x[i] - x0, c->z[i] - z0) <= ell) {
            double a = c->x[i] - sx, b = c->z[i] - sz;
            cxx += a * a;
            cxz += a * b;
            czz += b * b;
        }
    /* principal axis of the 2x2 covariance */
    double th = 0.5 * atan2(2.0 * cxz, cxx - czz);
    double dxv = cos(th), dzv = sin(th);
    if (dzv < 0) {
        dxv = -dxv;
        dzv = -dzv;
    }
    /* angle from the floor direction pointing into the liquid */
    double ang = side < 0 ? atan2(dzv, dxv) : atan2(dzv, -dxv);
    return ang * 180.0 / M_PI;
}

/* theta_arc of one contact point (x0, z0): circle fit of the surface
 * particles within ell of it; the tangent where the circle meets the
 * contact plane z = zp (the crossing nearest to x0), oriented towards the
 * fitted points; degrees inside the liquid, side -1 left, +1 right; NaN
 * with fewer than 4 points or a failed fit */
static double arc_angle(const struct cloud *c, double x0, double z0, double zp,
                        double ell, int side)
{
    double *px = malloc(c->nf * sizeof *px), *pz = malloc(c->nf * sizeof *pz);
    size_t n = 0;
    double mx = 0, mz = 0;
    for (long i = 0; i < c->nf; i++)
        if (c->surf[i] && hypot(c->x[i] - x0, c->z[i] - z0) <= ell) {
            px[n] = c->x[i];
            pz[n] = c->z[i];
            mx += px[n];
            mz += pz[n++];
        }
    double xc, zc, R, rms, ang = NAN;
    if (n >= 4 && circle_fit(px, pz, n, &xc, &zc, &R, &rms) == 0) {
        mx /= n;
        mz /= n;
        double qx, qz, d = R * R - (zp - zc) * (zp - zc);
        if (d >= 0) {
            double xa = xc - sqrt(d), xb = xc + sqrt(d);
            qx = fabs(xa - x0) < fabs(xb - x0) ? xa : xb;
            qz = zp;
        } else {
            double l = hypot(x0 - xc, z0 - zc);
            qx = xc + R * (x0 - xc) / l;
            qz = zc + R * (z0 - zc) / l;
        }
        double tx = -(qz - zc), tz = qx - xc; /* tangent at q */
        if (tx * (mx - qx) + tz * (mz - qz) < 0) {
            tx = -tx;
            tz = -tz;
        }
        ang = (side < 0 ? atan2(tz, tx) : atan2(tz, -tx)) * 180.0 / M_PI;
        if (ang < 0)
            ang = ang < -90.0 ? 180.0 : 0.0;
    }
    free(px);
    free(pz);
    return ang;
}

static void measure_shape(struct cloud *c, const struct rf_indat *in,
                          struct shape *s, int full)
{
    memset(s, 0, sizeof *s);
    double dx = in->dx, dz = in->dz;
    s->zmin = INFINITY;
    double zmax = -INFINITY, xmin = INFINITY, xmax = -INFINITY, su = 0;
    for (long i = 0; i < c->nf; i++) {
        if (!c->main[i])
            continue;
        s->zmin = fmin(s->zmin, c->z[i]);
        zmax = fmax(zmax, c->z[i]);
        xmin = fmin(xmin, c->x[i]);
        xmax = fmax(xmax, c->x[i]);
        s->xbar += c->x[i];
        su += hypot(c->u[i], c->w[i]);
    }
    s->xbar /= c->nmain;
    s->ubar = su / c->nmain;
    s->Wmax = xmax - xmin;
    s->height = zmax - s->zmin;
    s->touches = s->zmin < 3.0 * dz;
    s->xl = INFINITY;
    s->xr = -INFINITY;
    double zl = 0, zr = 0;
    for (long i = 0; i < c->nf; i++)
        if (c->main[i] && c->z[i] <= s->zmin + dz) {
            if (c->x[i] < s->xl) {
                s->xl = c->x[i];
                zl = c->z[i];
            }
            if (c->x[i] > s->xr) {
                s->xr = c->x[i];
                zr = c->z[i];
            }
        }
    s->W = s->touches ? s->xr - s->xl : 0.0;
    if (!full)
        return;
    find_surface(c, dx, dz);
    /* the ends of the contact band are contact points, surface or not */
    for (long i = 0; i < c->nf; i++)
        if (c->main[i] && ((c->x[i] == s->xl && c->z[i] == zl) ||
                           (c->x[i] == s->xr && c->z[i] == zr)))
            c->surf[i] = 1;
    double *px = malloc(c->nf * sizeof *px), *pz = malloc(c->nf * sizeof *pz);
    size_t n = 0;
    for (long i = 0; i < c->nf; i++)
        if (c->surf[i] && c->z[i] > s->zmin + dz) {
            px[n] = c->x[i];
            pz[n++] = c->z[i];
        }
    s->ncap = (long)n;
    s->theta_cap = NAN;
    if (circle_fit(px, pz, n, &s->cxc, &s->czc, &s->cR, &s->crms) == 0) {
        double q = (s->zmin - s->czc) / s->cR;
        s->theta_cap = acos(fmax(-1.0, fmin(1.0, q))) * 180.0 / M_PI;
    }
    free(px);
    free(pz);
    s->theta_l = local_angle(c, s->xl, zl, 6.0 * dx, -1);
    s->theta_r = local_angle(c, s->xr, zr, 6.0 * dx, +1);
    s->theta_loc = 0.5 * (s->theta_l + s->theta_r);
    s->arc_l = arc_angle(c, s->xl, zl, s->zmin, 8.0 * dx, -1);
    s->arc_r = arc_angle(c, s->xr, zr, s->zmin, 8.0 * dx, +1);
    s->theta_arc = 0.5 * (s->arc_l + s->arc_r);
    /* the windows of the local fits (8 dx) must hold one rising branch of
     * the surface: no local angle for a film thinner than the window */
    if (s->height < 8.0 * dx)
        s->theta_l = s->theta_r = s->theta_loc = s->arc_l = s->arc_r =
            s->theta_arc = NAN;
    if (!s->touches)
        s->theta_cap = s->theta_l = s->theta_r = s->theta_loc = s->arc_l =
            s->arc_r = s->theta_arc = 180.0;
}

int cmd_drop_on_surface(int narg, char **arg, msph_error *e)
{
    const char *outdir = arg[0];
    struct rf_indat in[NRUN];
    struct rf_microsph ms[NRUN];
    struct shape fin[NRUN];
    int st = MSPH_OK;
    (void)narg;
    FILE *fs = vopen_data(outdir, "drop_shapes.dat", e),
         *fc = vopen_data(outdir, "drop_caps.dat", e),
         *fw = vopen_data(outdir, "drop_width.dat", e),
         *fy = vopen_data(outdir, "drop_summary.dat", e);
    if (!fs || !fc || !fw || !fy) {
        st = e->status;
        goto done;
    }
    fprintf(fy, "# sigma W Wmax theta_cap theta_loc theta_arc height t_final\n");
    for (int r = 0; r < NRUN; r++) {
        const char *dir = arg[1 + r];
        double *t = NULL;
        int nt = 0;
        if ((st = rf_read_indat(dir, &in[r], e)) != MSPH_OK ||
            (st = rf_read_microsph(dir, &ms[r], e)) != MSPH_OK ||
            (st = rf_read_times(dir, &t, &nt, e)) != MSPH_OK)
            goto done;
        if (r > 0 && !(ms[r].sigma > ms[r - 1].sigma)) {
            st = msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                                "sigma %g does not rise above %g (give the "
                                "runs in the order of rising sigma)",
                                ms[r].sigma, ms[r - 1].sigma);
            free(t);
            goto done;
        }
        int nk = rf_count_frames(dir);
        if (nk < 1 || nk > nt) {
            st = msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                                "%d snapshots, %d DT lines", nk, nt);
            free(t);
            goto done;
        }
        /* the contact width against time (every snapshot) */
        fprintf(fw, "# sigma %g: t W\n", ms[r].sigma);
        double W1s = NAN; /* W one second before the end */
        for (int k = 1; k <= nk; k++) {
            struct cloud c;
            struct shape s;
            if ((st = load_cloud(dir, k, &in[r], &c, e)) != MSPH_OK) {
                free(t);
                goto done;
            }
            measure_shape(&c, &in[r], &s, k == nk);
            fprintf(fw, "%.6g %.6g\n", t[k - 1], s.W);
            if (t[k - 1] <= t[nk - 1] - 1.0 + 1e-6)
                W1s = s.W;
            if (k == nk) {
                fin[r] = s;
                fprintf(fs, "# sigma %g t %g: x z surface main\n", ms[r].sigma,
                        t[k - 1]);
                for (long i = 0; i < c.nf; i++)
                    fprintf(fs, "%.6g %.6g %d %d\n", c.x[i], c.z[i], c.surf[i],
                            c.main[i]);
                fprintf(fc, "# sigma %g: circle fit xc %g zc %g R %g\n",
                        ms[r].sigma, s.cxc, s.czc, s.cR);
                int gap = 1; /* single blank lines: two end a block */
                if (s.cR > 0)
                    for (int q = 0; q <= 3600; q++) {
                        double a = q * M_PI / 1800.0;
                        double x = s.cxc + s.cR * cos(a), z = s.czc + s.cR * sin(a);
                        if (z >= s.zmin) {
                            fprintf(fc, "%.6g %.6g\n", x, z);
                            gap = 0;
                        } else if (!gap) {
                            fprintf(fc, "\n");
                            gap = 1;
                        }
                    }
                fprintf(fc, "0 NaN\n"); /* a block is never empty */
                double sigma = ms[r].sigma, sig_eff = 0.2 * sigma;
                double lc = sqrt(sig_eff / (in[r].rho0 * 9.81));
                fprintf(stderr,
                        "drop_on_surface: sigma %g (effective about %g, "
                        "capillary length sqrt(0.2 sigma/(rho0 g)) = %.3f m), "
                        "t = %.3f s, H = 2h = %.5f m, dx = %g m: %ld of %ld "
                        "fluid particles in the main drop; touches the floor "
                        "%s (z_min = %.4f m); contact width W = %.4f m "
                        "(%.4f m one second earlier), largest width %.4f m, "
                        "height %.4f m; cap fit of %ld surface particles: "
                        "centre (%.4f, %.4f), R = %.4f m, rms %.4f m, "
                        "theta_cap = %.1f deg; contact angle theta_arc (circle "
                        "over 8 dx): left %.1f, right %.1f, mean %.1f deg; "
                        "theta_loc (line over 6 dx): left "
                        "%.1f, right %.1f, mean %.1f deg; centroid x %.4f m "
                        "(released at %.4f), mean speed %.4f m/s\n",
                        sigma, sig_eff, lc, t[k - 1], 2.0 * in[r].h, in[r].dx,
                        c.nmain, c.nf, s.touches ? "yes" : "no", s.zmin, s.W,
                        W1s, s.Wmax, s.height, s.ncap, s.cxc, s.czc, s.cR,
                        s.crms, s.theta_cap, s.arc_l, s.arc_r, s.theta_arc, s.theta_l, s.theta_r, s.theta_loc,
                        s.xbar, in[r].vlx / 2.0, s.ubar);
                fprintf(fy, "%g %.6g %.6g %.4g %.4g %.4g %.6g %.6g\n", sigma,
                        s.W, s.Wmax, s.theta_cap, s.theta_loc, s.theta_arc,
                        s.height, t[k - 1]);
                fprintf(fs, "\n\n");
                fprintf(fc, "\n\n");
            }
            cloud_free(&c);
        }
        fprintf(fw, "\n\n");
        free(t);
    }
    int mono = 1;
    for (int r = 1; r < NRUN; r++)
        mono &= fin[r].W < fin[r - 1].W;
    vrow(CASE, "spread_monotone", mono, 1, 0);
done:
    if (fs) fclose(fs);
    if (fc) fclose(fc);
    if (fw) fclose(fw);
    if (fy) fclose(fy);
    return st;
}
