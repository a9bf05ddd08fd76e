/* thesis_droplet.c -- the thesis cases 'droplet' and 'interface_profiles'
 * of make validate (issue 6; thesis 3.3.1 and 3.3.2, spec microsph.md 6;
 * docs/validation.md):
 *
 *   droplet OUTDIR RUN [RUN RUN]   square drop oscillation (thesis Figs.
 *                                  38-39): the drop's diameter against time
 *                                  for each run (coarse to fine) and the
 *                                  final diameter of the finest run against
 *                                  the disc of the same area
 *   profiles RUN OUTDIR            colour, |n|, curvature and |F| across
 *                                  the interface of a square drop, along its
 *                                  midline and its diagonal (thesis Figs.
 *                                  35-36), first snapshot
 *
 * The drop is the coloured phase of the run (MICROSPH coloured_phase); its
 * side L is sqrt(N dx dz), N its number of particles (the decks fill the
 * square on an offset lattice, N dx dz = L^2 exactly).  The tolerances are
 * physics tolerances fixed here before the results were seen, argued in
 * the comments and in docs/validation.md; they are not fitted. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run_folder.h"
#include "validate.h"

/* ------------------------------------------------------------- droplet */

/* the measures of the drop in one snapshot */
struct dmeas {
    double t;
    double dx_ext, dz_ext; /* max x - min x, max z - min z of the drop */
    double deq;            /* area-equivalent diameter sqrt(4 A/pi) */
    double umax;           /* largest fluid speed */
    long ndrop;
};

static void measure_frame(const struct rf_frame *f, const struct rf_indat *in,
                          int phase, struct dmeas *m)
{
    double xlo = INFINITY, xhi = -INFINITY, zlo = INFINITY, zhi = -INFINITY;
    double area = 0.0, umax = 0.0;
    long nd = 0;
    for (long i = in->nb + 1; i <= in->np; i++) {
        const double *p = rf_row(&f->part, i), *c = rf_row(&f->cpart, i);
        umax = fmax(umax, hypot(p[2], p[3]));
        if ((int)c[0] != phase)
            continue;
        nd++;
        xlo = fmin(xlo, p[0]), xhi = fmax(xhi, p[0]);
        zlo = fmin(zlo, p[1]), zhi = fmax(zhi, p[1]);
        area += p[6] / p[4];
    }
    m->dx_ext = xhi - xlo;
    m->dz_ext = zhi - zlo;
    m->deq = sqrt(4.0 * area / M_PI);
    m->umax = umax;
    m->ndrop = nd;
}

/* the final measures of one run */
struct dfinal {
    double L, dx, c0, dref;
    int nres;          /* L/dx */
    long nfluid, ndrop;
    double dx_ext, dz_ext, deq; /* means over the final window */
    double spread;     /* max - min of dx_ext over the final window */
    double t0, t1;     /* the final window */
    int nwin;
    double mach;       /* largest fluid speed / c0 over the run */
    int nshape;        /* the shapes written (finest run only) */
    double tshape[8];  /* and their times */
};

/* the snapshots of the finest run shown as shapes (thesis Fig. 38: 0, 0.2,
 * 0.6, 1.4 s; and the final one) */
static const double shape_times[] = {0.0, 0.2, 0.6, 1.4};
#define NSHAPES (int)(sizeof shape_times / sizeof shape_times[0])

static int droplet_run(const char *dir, const char *outdir, int idx,
                       int shapes, struct dfinal *r, msph_error *e)
{
    struct rf_indat in;
    struct rf_microsph ms;
    double *t = NULL;
    int nt = 0;
    if (rf_read_indat(dir, &in, e) != MSPH_OK ||
        rf_read_microsph(dir, &ms, e) != MSPH_OK ||
        rf_read_times(dir, &t, &nt, e) != MSPH_OK)
        return e->status;
    int nf = rf_count_frames(dir);
    if (nf > nt)
        nf = nt;
    if (nf < 10) {
        free(t);
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "%d snapshots, the droplet case needs at least "
                              "10", nf);
    }
    char name[64];
    snprintf(name, sizeof name, "droplet_%d.dat", idx);
    FILE *dat = vopen_data(outdir, name, e);
    FILE *shp = NULL;
    if (dat && shapes)
        shp = vopen_data(outdir, "droplet_shapes.dat", e);
    if (!dat || (shapes && !shp)) {
        if (dat)
            fclose(dat);
        free(t);
        return e->status;
    }
    int P = ms.coloured_phase;
    memset(r, 0, sizeof *r);
    r->dx = in.dx;
    r->c0 = sqrt(7.0 * in.B / in.rho0);
    r->nfluid = in.np - in.nb;
    /* the final window: the last tenth of the run, so that the measure is
     * a mean over about ten snapshots, not one particle's jitter */
    r->t0 = 0.9 * t[nf - 1];
    r->t1 = t[nf - 1];
    double *win = malloc(sizeof(double) * nf);
    double sx = 0.0, sz = 0.0, se = 0.0, mach = 0.0;
    int nwin = 0, ishape = 0, st = MSPH_OK;
    for (int k = 1; k <= nf; k++) {
        struct rf_frame f;
        if ((st = rf_load_frame(dir, k, in.np, &f, e)) != MSPH_OK)
            break;
        struct dmeas m;
        measure_frame(&f, &in, P, &m);
        if (k == 1) {
            r->ndrop = m.ndrop;
            r->L = sqrt(m.ndrop * in.dx * in.dz);
            r->dref = 2.0 * r->L / sqrt(M_PI);
            r->nres = (int)lround(r->L / in.dx);
            fprintf(dat, "# %s: dx = L/%d, %ld fluid particles, %ld in the drop,"
                    " L = %.6g m, c0 = %.6g m/s\n", dir, r->nres, r->nfluid,
                    m.ndrop, r->L, r->c0);
            fprintf(dat, "# t/s (max x - min x)/L (max z - min z)/L D_area/L "
                    "max_speed/c0\n");
        }
        if (m.ndrop != r->ndrop || m.ndrop == 0) {
            st = msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                                "%s snapshot %d: %ld particles of the drop "
                                "(phase %d), %ld in the first", dir, k,
                                m.ndrop, P, r->ndrop);
            rf_free_frame(&f);
            break;
        }
        double tk = t[k - 1];
        fprintf(dat, "%.6g %.6f %.6f %.6f %.5f\n", tk, m.dx_ext / r->L,
                m.dz_ext / r->L, m.deq / r->L, m.umax / r->c0);
        mach = fmax(mach, m.umax / r->c0);
        if (tk >= r->t0) {
            win[nwin++] = m.dx_ext;
            sx += m.dx_ext, sz += m.dz_ext, se += m.deq;
        }
        /* the shapes: the first snapshot at or after each shape time, and
         * the last snapshot */
        if (shp) {
            int want = k == nf;
            while (ishape < NSHAPES && tk >= shape_times[ishape] - 1e-9) {
                want = 1;
                ishape++;
            }
            if (want && r->nshape < 8) {
                r->tshape[r->nshape++] = tk;
                fprintf(shp, "# t = %.4g s: (x - xc)/L (z - zc)/L of the "
                        "drop's particles (xc, zc: the box centre)\n", tk);
                for (long i = in.nb + 1; i <= in.np; i++) {
                    const double *p = rf_row(&f.part, i);
                    if ((int)rf_row(&f.cpart, i)[0] == P)
                        fprintf(shp, "%.5f %.5f\n", (p[0] - 0.5 * in.vlx) / r->L,
                                (p[1] - 0.5 * in.vlz) / r->L);
                }
                fprintf(shp, "\n\n");
            }
        }
        rf_free_frame(&f);
    }
    fclose(dat);
    if (shp)
        fclose(shp);
    free(t);
    if (st != MSPH_OK) {
        free(win);
        return e->status;
    }
    r->nwin = nwin;
    r->dx_ext = sx / nwin;
    r->dz_ext = sz / nwin;
    r->deq = se / nwin;
    r->spread = gsl_stats_max(win, 1, nwin) - gsl_stats_min(win, 1, nwin);
    r->mach = mach;
    free(win);
    return MSPH_OK;
}

static int droplet(int n, char **arg, msph_error *e)
{
    const char *outdir = arg[0];
    int nrun = n - 1;
    struct dfinal r[3];
    for (int i = 0; i < nrun; i++)
        if (droplet_run(arg[1 + i], outdir, i + 1, i == nrun - 1, &r[i], e) !=
            MSPH_OK)
            return e->status;
    FILE *lab = vopen_data(outdir, "droplet_labels.gp", e);
    FILE *fin = lab ? vopen_data(outdir, "droplet_final.dat", e) : NULL;
    if (!fin) {
        if (lab)
            fclose(lab);
        return e->status;
    }
    fprintf(lab, "nrun = %d\ndref = %.6f\nnshape = %d\n", nrun,
            r[nrun - 1].dref / r[nrun - 1].L, r[nrun - 1].nshape);
    for (int k = 0; k < r[nrun - 1].nshape; k++)
        fprintf(lab, "tshape%d = %.4g\n", k, r[nrun - 1].tshape[k]);
    fprintf(fin, "# dx/L (max x - min x)/L (max z - min z)/L D_area/L "
            "((max x - min x) + dx)/L  (means over the final window)\n");
    for (int i = 0; i < nrun; i++) {
        fprintf(lab, "lab%d = \"dx = L/%d (%ld fluid particles)\"\n", i + 1,
                r[i].nres, r[i].nfluid);
        fprintf(fin, "%.6g %.6f %.6f %.6f %.6f\n", r[i].dx / r[i].L,
                r[i].dx_ext / r[i].L, r[i].dz_ext / r[i].L, r[i].deq / r[i].L,
                (r[i].dx_ext + r[i].dx) / r[i].L);
        fprintf(stderr, "droplet: %s: dx = L/%d, %ld fluid (%ld drop), c0 = "
                "%.4g m/s; final window t = %.4g .. %.4g s (%d snapshots): "
                "(max x - min x)/L = %.5f (spread %.2g), (max z - min z)/L = "
                "%.5f, D_area/L = %.5f, (max x - min x + dx)/L = %.5f; "
                "reference 2/sqrt(pi) = %.5f; largest speed/c0 = %.3f\n",
                arg[1 + i], r[i].nres, r[i].nfluid, r[i].ndrop, r[i].c0,
                r[i].t0, r[i].t1, r[i].nwin, r[i].dx_ext / r[i].L,
                r[i].spread / r[i].L, r[i].dz_ext / r[i].L, r[i].deq / r[i].L,
                (r[i].dx_ext + r[i].dx) / r[i].L, r[i].dref / r[i].L,
                r[i].mach);
    }
    fclose(lab);
    fclose(fin);
    const struct dfinal *f = &r[nrun - 1];
    /* the thesis' measure (max x - min x of the drop's particles) of the
     * finest run against the disc of the same area, 2L/sqrt(pi): 3 %, the
     * issue's tolerance.  Physics: the final disc is a circle to within
     * the remaining oscillation (decayed, see the spread) and the
     * compression of the drop by its Laplace pressure (sigma/R_eq over
     * rho0 c0^2 = 1 % in area by the choice of c0, 0.5 % in diameter);
     * the particle-centre extent of a disc of particles falls short of D
     * by about one spacing (2.2 % at L/40), which the 3 % must absorb. */
    vrow("droplet", "diameter_rel_err", f->dx_ext / f->dref - 1.0, 0.0, 0.03);
    /* the area-equivalent diameter sqrt(4 sum(m/rho)/pi): the drop's area
     * is L^2 at the start and changes only by compression: the Laplace
     * pressure compresses it by about 1 % (delta = 0.01 of thesis Eq. 9),
     * 0.5 % in diameter; 1 % allows twice that.  A lost particle, a wrong
     * mass or a density drift fails it. */
    vrow("droplet", "area_diameter_rel_err", f->deq / f->dref - 1.0, 0.0, 0.01);
    return MSPH_OK;
}

/* ---------------------------------------------------- interface profiles */

struct ppt {
    double s;                 /* abscissa along the cut, from the centre */
    double c, nabs, k, fabs;  /* colour, |n|, curvature, |F| */
    int flagged;
};

static int cmp_ppt(const void *a, const void *b)
{
    double d = ((const struct ppt *)a)->s - ((const struct ppt *)b)->s;
    return (d > 0) - (d < 0);
}

/* sorts p[0..n-1] by s and merges the points of equal s (within tol) by
 * averaging; returns the new count */
static long sort_merge(struct ppt *p, long n, double tol)
{
    qsort(p, n, sizeof *p, cmp_ppt);
    long m = 0;
    for (long i = 0; i < n;) {
        long j = i;
        struct ppt a = {0};
        while (j < n && p[j].s - p[i].s < tol) {
            a.s += p[j].s, a.c += p[j].c, a.nabs += p[j].nabs;
            a.k += p[j].k, a.fabs += p[j].fabs;
            a.flagged |= p[j].flagged;
            j++;
        }
        double w = (double)(j - i);
        a.s /= w, a.c /= w, a.nabs /= w, a.k /= w, a.fabs /= w;
        p[m++] = a;
        i = j;
    }
    return m;
}

/* The continuum profiles of a straight interface with the run's cubic
 * spline kernel (SPHysics 2D, W = 10/(7 pi h^2) f(r/h), spec algorithm.md
 * 3): with W1 the kernel integrated along the interface, the smoothed colour
 * c = chi * W is c(u) = integral_u^inf W1 (u the signed distance outwards
 * from the edge) and n = grad(c) estimated by SPH is grad(chi * W * W), so
 * |n|(u) = (W1 * W1)(u).  W1 is tabulated on [-2h, 2h] with GSL, the rest
 * by Simpson sums on the table. */
#define NREF 4000 /* intervals of the W1 table (even) */

struct kref {
    double h, w1[NREF + 1], du;
};

static double cubic_w(double r, double h)
{
    double q = r / h, a = 10.0 / (7.0 * M_PI * h * h);
    if (q < 1.0)
        return a * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0)
        return a * 0.25 * gsl_pow_3(2.0 - q);
    return 0.0;
}

struct w1arg {
    double x, h;
};

static double w1_integrand(double z, void *p)
{
    const struct w1arg *a = p;
    return cubic_w(hypot(a->x, z), a->h);
}

static int kref_init(struct kref *k, double h, msph_error *e)
{
    k->h = h;
    k->du = 4.0 * h / NREF;
    gsl_integration_workspace *w = gsl_integration_workspace_alloc(100);
    int st = GSL_SUCCESS;
    for (int i = 0; i <= NREF && st == GSL_SUCCESS; i++) {
        struct w1arg a = {-2.0 * h + i * k->du, h};
        double zmax = sqrt(fmax(0.0, 4.0 * h * h - a.x * a.x)), v = 0.0, err;
        k->w1[i] = 0.0;
        if (zmax <= 0.0)
            continue;
        gsl_function f = {w1_integrand, &a};
        if (fabs(a.x) < h) { /* the branch point r = h */
            double pts[3] = {0.0, sqrt(h * h - a.x * a.x), zmax};
            st = gsl_integration_qagp(&f, pts, 3, 1e-12, 1e-10, 100, w, &v, &err);
        } else
            st = gsl_integration_qag(&f, 0.0, zmax, 1e-12, 1e-10, 100,
                                     GSL_INTEG_GAUSS21, w, &v, &err);
        k->w1[i] = 2.0 * v;
    }
    gsl_integration_workspace_free(w);
    if (st != GSL_SUCCESS) {
        return msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                              "reference profile of the cubic kernel: %s",
                              gsl_strerror(st));
    }
    return MSPH_OK;
}

/* W1 at u by linear interpolation in the table (0 outside [-2h, 2h]) */
static double kref_w1(const struct kref *k, double u)
{
    double s = (u + 2.0 * k->h) / k->du;
    if (s <= 0.0 || s >= NREF)
        return 0.0;
    int i = (int)s;
    return k->w1[i] + (s - i) * (k->w1[i + 1] - k->w1[i]);
}

/* c(u) = integral_u^2h W1 (Simpson on the table's nodes from u on) */
static double kref_colour(const struct kref *k, double u)
{
    double a = fmax(u, -2.0 * k->h), b = 2.0 * k->h;
    if (a >= b)
        return 0.0;
    int n = 2 * (int)ceil((b - a) / (2.0 * k->du));
    double d = (b - a) / n, s = kref_w1(k, a) + kref_w1(k, b);
    for (int i = 1; i < n; i++)
        s += (i % 2 ? 4.0 : 2.0) * kref_w1(k, a + i * d);
    return s * d / 3.0;
}

/* |n|(u) = (W1 * W1)(u) */
static double kref_normal(const struct kref *k, double u)
{
    double a = fmax(-2.0 * k->h, u - 2.0 * k->h), b = fmin(2.0 * k->h, u + 2.0 * k->h);
    if (a >= b)
        return 0.0;
    int n = 2 * (int)ceil((b - a) / (2.0 * k->du));
    double d = (b - a) / n, s = 0.0;
    for (int i = 0; i <= n; i++) {
        double y = a + i * d;
        s += (i == 0 || i == n ? 1.0 : i % 2 ? 4.0 : 2.0) * kref_w1(k, y) *
             kref_w1(k, u - y);
    }
    return s * d / 3.0;
}

/* INDAT line 1, the kernel (spec file-formats.md 2.1); 0 when unreadable */
static int indat_kernel(const char *dir)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/INDAT", dir);
    FILE *f = fopen(path, "r");
    int k = 0;
    if (f) {
        if (fscanf(f, "%d", &k) != 1)
            k = 0;
        fclose(f);
    }
    return k;
}

static int profiles(const char *dir, const char *outdir, msph_error *e)
{
    struct rf_indat in;
    struct rf_microsph ms;
    struct rf_frame f;
    if (rf_read_indat(dir, &in, e) != MSPH_OK ||
        rf_read_microsph(dir, &ms, e) != MSPH_OK)
        return e->status;
    if (indat_kernel(dir) != 3)
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "kernel %d, the reference profiles are those of "
                              "the cubic spline (INDAT line 1 = 3)",
                              indat_kernel(dir));
    static struct kref kr;
    if (kref_init(&kr, in.h, e) != MSPH_OK ||
        rf_load_frame(dir, 1, in.np, &f, e) != MSPH_OK)
        return e->status;
    int P = ms.coloured_phase;
    double h = in.h, dx = in.dx, dz = in.dz;
    /* the drop: its centre and side */
    double xc = 0.0, zc = 0.0;
    long nd = 0;
    for (long i = in.nb + 1; i <= in.np; i++)
        if ((int)rf_row(&f.cpart, i)[0] == P) {
            xc += rf_row(&f.part, i)[0];
            zc += rf_row(&f.part, i)[1];
            nd++;
        }
    long nfl = in.np - in.nb;
    FILE *fld = nd ? vopen_data(outdir, "profiles_field.dat", e) : NULL;
    if (!fld) {
        rf_free_frame(&f);
        if (nd) /* vopen_data filled the record */
            return e->status;
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "no particle of the coloured phase %d", P);
    }
    xc /= nd, zc /= nd;
    double L = sqrt(nd * dx * dz), half = 0.5 * L, fs = ms.sigma / (L * h);
    struct ppt *mid = malloc(sizeof *mid * nfl), *dia = malloc(sizeof *dia * nfl);
    long nmid = 0, ndia = 0, nflag = 0;
    double turn = 0.0, quad[4] = {0, 0, 0, 0};
    fprintf(fld, "# (x - xc)/L (z - zc)/L colour |F|/(sigma/(L h)) (first "
            "snapshot, the fluid particles within L of the centre)\n");
    for (long i = in.nb + 1; i <= in.np; i++) {
        const double *p = rf_row(&f.part, i), *c = rf_row(&f.cpart, i);
        double x = p[0] - xc, z = p[1] - zc, V = p[6] / p[4];
        int flagged = c[3] * c[3] + c[4] * c[4] > 0.5;
        struct ppt q = {0.0, c[1], c[2], c[5], c[6], flagged};
        if (fabs(z) < 0.75 * dz) { /* the two rows either side of the midline */
            q.s = x;
            mid[nmid++] = q;
        }
        if (fabs(x - z) < 0.25 * dx) { /* the diagonal x - xc = z - zc */
            q.s = (x >= 0 ? 1.0 : -1.0) * hypot(x, z);
            dia[ndia++] = q;
        }
        if (flagged) {
            /* k |n| V over the interface band: the integral of the
             * curvature along the interface times that of |n| across it
             * (the colour jump) */
            double w = c[5] * c[2] * V;
            turn += w;
            quad[(x >= 0) + 2 * (z >= 0)] += w;
            nflag++;
        }
        if (fabs(x) < L && fabs(z) < L)
            fprintf(fld, "%.5f %.5f %.6f %.6g\n", x / L, z / L, c[1], c[6] / fs);
    }
    fclose(fld);
    rf_free_frame(&f);
    nmid = sort_merge(mid, nmid, 0.25 * dx);
    ndia = sort_merge(dia, ndia, 0.25 * dx);
    FILE *fm = vopen_data(outdir, "profiles_midline.dat", e);
    FILE *fd = fm ? vopen_data(outdir, "profiles_diagonal.dat", e) : NULL;
    FILE *fl = fd ? vopen_data(outdir, "profiles_labels.gp", e) : NULL;
    if (!fl) {
        if (fm)
            fclose(fm);
        if (fd)
            fclose(fd);
        free(mid), free(dia);
        return e->status;
    }
    fprintf(fm, "# midline z = zc: (x - xc)/L colour |n|*h curvature*L "
            "|F|/(sigma/(L h)) flagged colour_ref |n|_ref*h\n");
    fprintf(fd, "# diagonal x - xc = z - zc: signed distance from the centre/L "
            "colour |n|*h curvature*L |F|/(sigma/(L h)) flagged\n");
    /* the midline checks against the straight-interface profiles (the
     * midline crosses the sides L/2 from the corners, far beyond 2h) */
    double cdev = 0.0, ndev = 0.0, kflat = 0.0;
    for (long i = 0; i < nmid; i++) {
        double u = fabs(mid[i].s) - half; /* outwards from the edge */
        double cref = kref_colour(&kr, u), nref = kref_normal(&kr, u);
        cdev = fmax(cdev, fabs(mid[i].c - cref));
        ndev = fmax(ndev, fabs(mid[i].nabs - nref) * h);
        if (mid[i].flagged)
            kflat = fmax(kflat, fabs(mid[i].k) * h);
        fprintf(fm, "%.5f %.6f %.6f %.6f %.6f %d %.6f %.6f\n", mid[i].s / L,
                mid[i].c, mid[i].nabs * h, mid[i].k * L, mid[i].fabs / fs,
                mid[i].flagged, cref, nref * h);
    }
    for (long i = 0; i < ndia; i++)
        fprintf(fd, "%.5f %.6f %.6f %.6f %.6f %d\n", dia[i].s / L, dia[i].c,
                dia[i].nabs * h, dia[i].k * L, dia[i].fabs / fs, dia[i].flagged);
    fprintf(fl, "hL = %.6f\nlabdrop = \"square drop L = %.4g m, dx = L/%ld, "
            "h = %.3f dx, t = first snapshot\"\n", h / L, L, lround(L / dx),
            h / dx);
    fclose(fm);
    fclose(fd);
    fclose(fl);

    /* each half of the midline from the centre outwards (side -1 left, +1
     * right): monotone colour, the integral of |n|, the |n| peak */
    double mono = 0.0, worst_int = 1.0, peak_off = 0.0;
    struct ppt *q = malloc(sizeof *q * (nmid + 1));
    for (int side = -1; side <= 1; side += 2) {
        long n = 0;
        for (long i = 0; i < nmid; i++)
            if (side * mid[i].s > 0) {
                q[n] = mid[i];
                q[n].s = side * mid[i].s;
                n++;
            }
        qsort(q, n, sizeof *q, cmp_ppt);
        double integral = 0.0, nmax = -1.0, speak = 0.0;
        for (long i = 0; i < n; i++) {
            integral += q[i].nabs * dx;
            if (q[i].nabs > nmax)
                nmax = q[i].nabs, speak = q[i].s;
            if (i > 0)
                mono = fmax(mono, q[i].c - q[i - 1].c);
        }
        if (fabs(integral - 1.0) > fabs(worst_int - 1.0))
            worst_int = integral;
        peak_off = fmax(peak_off, fabs(speak - half) / h);
        fprintf(stderr, "interface_profiles: midline %s: integral of |n| dx "
                "%.5f, |n| peak %.4f/h at %+.3f h from the edge\n",
                side < 0 ? "left" : "right", integral, nmax * h,
                (speak - half) / h);
    }
    free(q);
    free(mid), free(dia);
    fprintf(stderr, "interface_profiles: drop of %ld particles, L = %.5g m, "
            "centre (%.5g, %.5g), h = %.4f dx; %ld flagged particles; "
            "largest |c - c_ref| %.3g, largest ||n| - |n|_ref| h %.3g on the "
            "midline; sum k|n|V = %.5f = %.4f (2 pi); quadrants %.4f %.4f "
            "%.4f %.4f (pi/2)\n", nd, L, xc, zc, h / dx, nflag, cdev, ndev,
            turn, turn / (2.0 * M_PI), quad[0] / M_PI_2, quad[1] / M_PI_2,
            quad[2] / M_PI_2, quad[3] / M_PI_2);
    /* the colour on the midline against the continuum colour of a straight
     * interface with the run's kernel: 0.02 of the jump, which a missing
     * self term (0.13), a wrong kernel constant or width fails.  The lattice
     * sum of a kernel 1.84 dx wide differs from the integral by about 1e-4
     * in the bulk (0.9999, spec microsph.md 2) and, next to an edge half a
     * spacing away, by the end error of the midpoint rule, of order
     * (dx/h)^2/24 = 1e-2 (this second estimate was written after the first
     * run, which gave 0.009; the tolerance was fixed before and is
     * unchanged) */
    vrow("interface_profiles", "colour_profile_max_dev", cdev, 0.0, 0.02);
    /* the smoothed colour of a convex region falls monotonically along a
     * line from inside to outside: the largest outward rise, against 0,
     * 0.01 of the jump (single precision gives 1e-6) */
    vrow("interface_profiles", "colour_monotone_violation", mono, 0.0, 0.01);
    /* |n| on the midline against (W1 * W1), the SPH gradient of the
     * smoothed colour (a second smoothing): 0.02/h, 4 % of the peak
     * (about 0.47/h) */
    vrow("interface_profiles", "normal_profile_max_dev_h", ndev, 0.0, 0.02);
    /* the integral of |n| = |grad c| across a straight interface is the
     * colour jump, 1: the SPH gradient is exact for linear fields up to the
     * lattice's first-moment error (< 1 % at h = 1.84 dx) and the sum of a
     * profile 2h wide on dx is near exact; 3 % (the worse edge) */
    vrow("interface_profiles", "normal_integral_midline", worst_int, 1.0, 0.03);
    /* |n| peaks at the interface: within h of the edge (the check;
     * the lattice puts the peak dx/2 = 0.27 h from it) */
    vrow("interface_profiles", "normal_peak_offset_over_h", peak_off, 0.0, 1.0);
    /* curvature on the flat sides: 0 (n^ is the same at every neighbour of
     * a straight interface); 0.01/h (a radius of curvature of 100 h) */
    vrow("interface_profiles", "midline_curvature_max_h", kflat, 0.0, 0.01);
    /* the total turning of the interface: the integral of the curvature
     * along a simple closed convex curve is 2 pi, here carried by the four
     * corners; sum k |n| V over the interface band approximates it times
     * the colour jump (1).  The flag |n| > eps_n/h drops the tails of the
     * |n| profile (a few %), and the corners, rounded to a radius of order
     * h, are resolved by a few particles: 10 %.  The sign checks the
     * convention (k > 0 for a coloured convex drop, spec microsph.md 2): a
     * sign error gives -1. */
    vrow("interface_profiles", "total_turning_over_2pi", turn / (2.0 * M_PI),
         1.0, 0.10);
    return MSPH_OK;
}

int cmd_droplet(int n, char **arg, msph_error *e)
{
    return droplet(n, arg, e);
}

int cmd_profiles(int n, char **arg, msph_error *e)
{
    (void)n;
    return profiles(arg[0], arg[1], e);
}
