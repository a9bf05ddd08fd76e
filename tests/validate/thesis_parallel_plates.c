/* thesis_parallel_plates.c -- make validate case parallel_plates (issue 6,
 * docs/validation.md): thesis 3.4.1, Fig. 42, Table 6; spec microsph.md 6.
 *
 *   parallel_plates OUTDIR RUN...
 *
 * RUN... are the run folders of inputs/thesis/parallel_plates/, in any
 * order: each run's adhesion model and beta are read from its MICROSPH
 * file (adhesion_model, beta of phase 1).  A run with beta = 0 has no
 * adhesion and belongs to both models (the common beta = 0 run); the other
 * runs are grouped by model and sorted by beta.  Each run is a square drop
 * (side w) filling the gap between a floor and a ceiling, sigma = 0, g = 0;
 * the final snapshot (t = 5 s) is measured.
 *
 * Definitions (final snapshot):
 *  - the plates: the floor's inner layer z_f (the highest boundary
 *    particles below mid-gap away from the side walls) and the ceiling's
 *    inner layer z_t (the lowest above mid-gap); the gap w = z_t - z_f;
 *  - main drop: the largest set of fluid particles connected by links
 *    shorter than 1.5 dx; a run whose main drop holds fewer than 95 % of
 *    the fluid particles has broken up (a blow-up, thesis 4: strong beta
 *    gives large pressure gradients) and has no interface radius (NaN);
 *  - interface particles: in every row of height dz of the main drop the
 *    leftmost (left meniscus) and the rightmost (right meniscus) particle;
 *  - radius of each meniscus: circle fit of its interface particles (Kasa
 *    algebraic fit refined by the geometric least-squares fit, GSL
 *    multifit_nlinear).  Signed curvature kappa = +1/R when the circle's
 *    centre lies outside the liquid (a receding, concave interface, thesis
 *    Table 6), -1/R when inside (a bulging one).  The interface is flat,
 *    kappa = 0 and R = inf, when the fitted arc's sagitta over the gap,
 *    R - sqrt(R^2 - (w/2)^2), is below dx/2 (a deviation from a straight
 *    line smaller than half a particle spacing is not resolved); the
 *    radius of the drop is R = 2/(kappa_left + kappa_right).
 *
 * Rows (reference 1, tolerance 0), one per adhesion model and the
 * issue's row for both:
 *   radius_monotone_model1, radius_monotone_model2 = 1 when kappa strictly
 *   increases (R strictly decreases from inf) over beta = 0, 2, 5, 10 (the
 *   thesis' claim, 3.4.1 and Table 6: "decreasing as the increasing of
 *   beta"; spec microsph.md 6 compares the trend and R/w, not absolute
 *   radii, because beta does not transfer between models or resolutions,
 *   spec microsph.md 3).  A broken-up run makes its model's row 0.
 *   radius_monotone = 1 when both model rows are 1.  There
 *   is no tolerance to argue on a yes/no property.  R, R/w, kappa, the
 *   fit rms, H = 2h, the largest density deviation and speed, and the
 *   particles outside the main drop are printed (stderr) per run, beside
 *   Table 6 (inf, 1.3872, 0.6647, 0.4603, attributed to Model 1).
 *
 * Plot data in OUTDIR: pp_shapes.dat (one block per panel, model 1 beta
 * rising, then model 2: x z interface), pp_fits.dat (the fitted circles,
 * one block per panel), pp_summary.dat (model beta R_left R_right R R/w
 * kappa broken H w/R). */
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

#define CASE "parallel_plates"
#define MAXRUN 16

/* Table 6 of the thesis, beta = 0, 2, 5, 10 (Model 1 by spec decision) */
static const double table6_beta[4] = {0, 2, 5, 10};
static const double table6_R[4] = {INFINITY, 1.3872, 0.6647, 0.4603};

/* ------------------------------------------------------- the run */

/* adhesion_model and the beta of phase 1 from MICROSPH */
static int read_adhesion(const char *dir, int *model, double *beta,
                         msph_error *e)
{
    char path[1024], *text;
    long n;
    snprintf(path, sizeof path, "%s/MICROSPH", dir);
    int st = util_read_file(path, &text, &n, e);
    if (st != MSPH_OK)
        return st;
    int got = 0;
    for (char *p = text; p && *p; p = strchr(p, '\n') ? strchr(p, '\n') + 1 : NULL) {
        if (sscanf(p, " adhesion_model %d", model) == 1)
            got |= 1;
        else if (sscanf(p, " beta %lf", beta) == 1)
            got |= 2;
    }
    free(text);
    if (got != 3) {
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                              "no adhesion_model or beta line");
    }
    return MSPH_OK;
}

struct menisc {
    double xc, zc, R, rms, kappa;
    double mx; /* mean x of the interface particles */
    long n;
};

struct run {
    const char *dir;
    int model;
    double beta, t, H, dx, w, zf, zt;
    long nf, nmain;
    double drho_max, speed_max;
    int broken;
    struct menisc side[2]; /* 0 left, 1 right */
    double R, kappa;
    /* the final shape for the plot */
    double *x, *z;
    int *iface;
};

static void fit_side(struct run *r, const double *px, const double *pz,
                     size_t n, int side)
{
    struct menisc *m = &r->side[side];
    m->n = (long)n;
    m->mx = NAN;
    m->kappa = NAN;
    m->R = NAN;
    if (sf_circle_fit(px, pz, n, &m->xc, &m->zc, &m->R, &m->rms) != 0)
        return;
    double half = r->w / 2.0;
    double sag = !isfinite(m->R) ? 0.0
                 : m->R > half ? m->R - sqrt(m->R * m->R - half * half) : m->R;
    if (sag < r->dx / 2.0) {
        m->kappa = 0.0;
        m->R = INFINITY;
        return;
    }
    /* the interface's x at mid-height against the centre's x */
    double mx = 0;
    for (size_t i = 0; i < n; i++)
        mx += px[i] / n;
    m->mx = mx;
    int outside = side == 1 ? m->xc > mx : m->xc < mx;
    m->kappa = (outside ? 1.0 : -1.0) / m->R;
}

static int measure_run(struct run *r, msph_error *e)
{
    struct rf_indat in;
    double *t = NULL;
    int nt, st;
    if ((st = rf_read_indat(r->dir, &in, e)) != MSPH_OK ||
        (st = read_adhesion(r->dir, &r->model, &r->beta, e)) != MSPH_OK ||
        (st = rf_read_times(r->dir, &t, &nt, e)) != MSPH_OK)
        return st;
    int k = rf_count_frames(r->dir);
    if (k < 1 || k > nt) {
        free(t);
        return msph_error_set(e, MSPH_EINPUT, r->dir, 0, NULL,
                              "%d snapshots, %d DT lines", k, nt);
    }
    r->t = t[k - 1];
    free(t);
    lf_file part;
    if ((st = rf_load_part(r->dir, k, in.np, &part, e)) != MSPH_OK)
        return st;
    r->H = 2.0 * in.h;
    r->dx = in.dx;
    r->nf = in.np - in.nb;
    r->zf = -INFINITY;
    r->zt = INFINITY;
    for (long i = 1; i <= in.nb; i++) {
        const double *q = rf_row(&part, i);
        if (q[0] <= in.dx || q[0] >= in.vlx - in.dx)
            continue; /* side walls */
        if (q[1] < in.vlz / 2)
            r->zf = fmax(r->zf, q[1]);
        else
            r->zt = fmin(r->zt, q[1]);
    }
    r->w = r->zt - r->zf;
    long nf = r->nf;
    r->x = malloc(nf * sizeof *r->x);
    r->z = malloc(nf * sizeof *r->z);
    r->iface = calloc(nf, sizeof *r->iface);
    int *inmain = malloc(nf * sizeof *inmain);
    for (long f = 0; f < nf; f++) {
        const double *q = rf_row(&part, in.nb + 1 + f);
        r->x[f] = q[0];
        r->z[f] = q[1];
        r->drho_max = fmax(r->drho_max, fabs(q[4] / in.rho0 - 1.0));
        r->speed_max = fmax(r->speed_max, hypot(q[2], q[3]));
    }
    rf_free_part(&part);
    r->nmain = sf_largest_cluster(r->x, r->z, nf, 1.5 * in.dx, inmain);
    r->broken = r->nmain < 0.95 * nf;
    /* the row extremes of the main drop */
    long nr = (long)ceil((r->zt - r->zf) / in.dz) + 4;
    long *lo = malloc(nr * sizeof *lo), *hi = malloc(nr * sizeof *hi);
    for (long k2 = 0; k2 < nr; k2++)
        lo[k2] = hi[k2] = -1;
    for (long i = 0; i < nf; i++) {
        if (!inmain[i])
            continue;
        long b = (long)floor((r->z[i] - r->zf) / in.dz + 0.5);
        if (b < 0 || b >= nr)
            continue;
        if (lo[b] < 0 || r->x[i] < r->x[lo[b]])
            lo[b] = i;
        if (hi[b] < 0 || r->x[i] > r->x[hi[b]])
            hi[b] = i;
    }
    double *px = malloc(nr * sizeof *px), *pz = malloc(nr * sizeof *pz);
    for (int side = 0; side < 2; side++) {
        size_t n = 0;
        for (long k2 = 0; k2 < nr; k2++) {
            long i = side ? hi[k2] : lo[k2];
            if (i < 0)
                continue;
            r->iface[i] = 1;
            px[n] = r->x[i];
            pz[n++] = r->z[i];
        }
        fit_side(r, px, pz, n, side);
    }
    free(px);
    free(pz);
    free(lo);
    free(hi);
    free(inmain);
    if (r->broken) {
        r->kappa = NAN;
        r->R = NAN;
    } else {
        r->kappa = 0.5 * (r->side[0].kappa + r->side[1].kappa);
        r->R = r->kappa == 0.0 ? INFINITY : 1.0 / r->kappa;
    }
    return MSPH_OK;
}

static void write_panel(FILE *fs, FILE *fc, const struct run *r)
{
    fprintf(fs, "# model %d beta %g: x z interface\n", r->model, r->beta);
    for (long i = 0; i < r->nf; i++)
        fprintf(fs, "%.6g %.6g %d\n", r->x[i], r->z[i], r->iface[i]);
    fprintf(fs, "\n\n");
    fprintf(fc, "# model %d beta %g: fitted circles\n", r->model, r->beta);
    for (int side = 0; side < 2; side++) {
        const struct menisc *m = &r->side[side];
        int gap = 1; /* single blank lines only: two end a gnuplot block */
        if (isfinite(m->R) && m->R > 0)
            for (int q = 0; q <= 2000; q++) {
                double a = q * 2.0 * M_PI / 2000;
                double x = m->xc + m->R * cos(a), z = m->zc + m->R * sin(a);
                /* the arc between the plates on the interface's side */
                if (z >= r->zf && z <= r->zt && (x - m->xc) * (m->mx - m->xc) > 0) {
                    fprintf(fc, "%.6g %.6g\n", x, z);
                    gap = 0;
                } else if (!gap) {
                    fprintf(fc, "\n");
                    gap = 1;
                }
            }
        if (!gap)
            fprintf(fc, "\n");
    }
    fprintf(fc, "0 NaN\n\n\n"); /* a block is never empty */
}

static const char *fmt_R(double R, char *buf)
{
    if (isnan(R))
        return "none (broken up)";
    if (isinf(R))
        return "inf";
    snprintf(buf, 32, "%.4f", R);
    return buf;
}

int cmd_parallel_plates(int narg, char **arg, msph_error *e)
{
    const char *outdir = arg[0];
    int nrun = narg - 1, st = MSPH_OK;
    struct run run[MAXRUN];
    memset(run, 0, sizeof run);
    FILE *fs = vopen_data(outdir, "pp_shapes.dat", e),
         *fc = fs ? vopen_data(outdir, "pp_fits.dat", e) : NULL,
         *fy = fc ? vopen_data(outdir, "pp_summary.dat", e) : NULL;
    if (!fy) {
        st = e->status;
        goto done;
    }
    for (int r = 0; r < nrun; r++) {
        run[r].dir = arg[1 + r];
        if ((st = measure_run(&run[r], e)) != MSPH_OK)
            goto done;
        struct run *q = &run[r];
        char b1[32], b2[32], b3[32];
        double tab = NAN;
        for (int k = 0; k < 4; k++)
            if (q->beta == table6_beta[k])
                tab = table6_R[k];
        fprintf(stderr,
                "parallel_plates: model %d beta %g (H = 2h = %.5f m, dx = %g m),"
                " t = %.3f s, gap w = %.4f m: main drop %ld of %ld fluid "
                "particles%s; largest |rho/rho0 - 1| %.4f, largest speed "
                "%.4f m/s; left meniscus R = %s (kappa %.4f /m, rms %.4f m, "
                "%ld particles), right R = %s (kappa %.4f /m, rms %.4f m); "
                "R = %s, R/w = %.4f; thesis Table 6 R = %g (R/w with w = "
                "%.4f: %.4f)\n",
                q->model, q->beta, q->H, q->dx, q->t, q->w, q->nmain, q->nf,
                q->broken ? " (BROKEN UP: below 95 %)" : "", q->drho_max,
                q->speed_max, fmt_R(q->side[0].R, b1), q->side[0].kappa,
                q->side[0].rms, q->side[0].n, fmt_R(q->side[1].R, b2),
                q->side[1].kappa, q->side[1].rms, fmt_R(q->R, b3), q->R / q->w,
                tab, q->w, tab / q->w);
    }
    fprintf(fy, "# model beta R_left R_right R R/w kappa broken H w/R\n");
    int both = 1; /* the row: both models monotone */
    for (int model = 1; model <= 2; model++) {
        /* this model's runs and the beta = 0 ones, beta rising */
        int idx[MAXRUN], n = 0;
        for (int r = 0; r < nrun; r++)
            if (run[r].beta == 0.0 || run[r].model == model)
                idx[n++] = r;
        for (int a = 1; a < n; a++)
            for (int b = a; b > 0 && run[idx[b]].beta < run[idx[b - 1]].beta; b--) {
                int s = idx[b];
                idx[b] = idx[b - 1];
                idx[b - 1] = s;
            }
        int mono = n >= 2;
        for (int a = 0; a < n; a++) {
            const struct run *q = &run[idx[a]];
            write_panel(fs, fc, q);
            fprintf(fy, "%d %g %.6g %.6g %.6g %.6g %.6g %d %.6g %.6g\n",
                    model, q->beta, q->side[0].R, q->side[1].R, q->R,
                    q->R / q->w, q->kappa, q->broken, q->H, q->kappa * q->w);
            if (q->broken || isnan(q->kappa))
                mono = 0;
            if (a > 0 && !(q->kappa > run[idx[a - 1]].kappa))
                mono = 0;
            if (a > 0 && q->beta == run[idx[a - 1]].beta)
                mono = 0;
        }
        fprintf(fy, "\n\n");
        char metric[64];
        snprintf(metric, sizeof metric, "radius_monotone_model%d", model);
        vrow(CASE, metric, mono, 1, 0);
        both = both && mono;
    }
    vrow(CASE, "radius_monotone", both, 1, 0);
done:
    for (int r = 0; r < nrun; r++) {
        free(run[r].x);
        free(run[r].z);
        free(run[r].iface);
    }
    if (fs) fclose(fs);
    if (fc) fclose(fc);
    if (fy) fclose(fy);
    return st;
}
