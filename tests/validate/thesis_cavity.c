/* thesis_cavity.c -- make validate's thesis case 'cavity_re100' (issue 6;
 * thesis 3.1.2, spec microsph.md 6, docs/validation.md):
 *
 *   cavity RUN OUTDIR GHIA_TSV
 *
 * Lid-driven square cavity at Re = U l/nu = 100 against Ghia, Ghia & Shin
 * (1982), Tables I and II (GHIA_TSV: ../shared/validation-data/
 * ghia1982_re100.tsv, tables u_centre_x0.5 and v_centre_y0.5): the
 * horizontal velocity u along the vertical centreline x = l/2 and the
 * vertical velocity w along the horizontal centreline z = l/2, both over
 * the lid speed U, at Ghia's coordinates.
 *
 * Geometry from the run: the walls are the inner layers of the boundary
 * particles (left / right wall: the boundary particles nearest to the
 * cavity in x among those at mid-height; floor / lid likewise in z); the
 * cavity is x = 0 .. l, z = 0 .. l in units of those lines (a square is
 * required).  U is the largest u of a boundary particle (the lid's,
 * `ceiling U`), nu INDAT's viscosity.
 *
 * Interpolation: at a point P, a kernel-weighted linear least-squares fit
 * (first-order moving least squares) u(x) = a + b.(x - P) to the fluid
 * particles within 2h of P, weights the cubic spline W(|x - P|, h); the
 * value is a.  The linear fit has no first-order bias where the
 * neighbourhood is one-sided (near the lid and the walls), which a plain
 * Shepard average has; with fewer than 6 neighbours or a singular system
 * the Shepard average is used (counted on stderr).
 *
 * Time: the snapshots with t U/l >= T_AVG (7.5; the run goes to 10) are
 * averaged, point by point, before the comparison.  Ghia's end points
 * (coordinate 0 or 1) are the wall and lid velocities, boundary conditions
 * rather than results: they are left out, which leaves 15 + 15 points.
 *
 * Row rms_err_over_lid: sqrt(mean over the 30 points of (v_SPH/U -
 * v_Ghia)^2).  stderr: each line's RMS and largest deviation, the RMS
 * change between the first and last averaged snapshot (steadiness), the
 * fluid particles outside the cavity, the lid's boundary densities.
 *
 * Data for tests/validate/cavity_re100.gp (in OUTDIR):
 *   cavity_u.dat        z/l, u/U along x = l/2 (averaged), 99 points
 *   cavity_w.dat        x/l, w/U along z = l/2 (averaged), 99 points
 *   cavity_ghia_u.dat   z/l, u/U of Ghia, u/U of SPH at Ghia's points
 *   cavity_ghia_w.dat   x/l, w/U of Ghia, w/U of SPH
 *   cavity_history.dat  t U/l, RMS against Ghia of the snapshot alone,
 *                       mean fluid speed/U, largest lid density/rho0,
 *                       averaged (1/0) */
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run_folder.h"
#include "validate.h"

#define CASE "cavity_re100"

/* the averaging window: t U/l from 7.5 (the deck runs to 10; the slowest
 * Stokes mode of the square decays in l^2/(52.34 nu) = 1.9 l/U at Re = 100,
 * so the start-up is below 2 % from t U/l = 7.5) */
static const double T_AVG = 7.5;

#define MAXPTS 64
#define NLINE 99 /* plot points along each centreline: 0.01 .. 0.99 */

struct ghia {
    int n;           /* points (interior only) */
    int line[MAXPTS]; /* 0: u along x = l/2 (coord = z/l); 1: w along z = l/2 (coord = x/l) */
    double coord[MAXPTS], vel[MAXPTS];
};

static int read_ghia(const char *path, struct ghia *g, msph_error *e)
{
    char *text;
    long n;
    int st = util_read_file(path, &text, &n, e);
    if (st != MSPH_OK)
        return st;
    g->n = 0;
    int lineno = 0, nu = 0, nw = 0;
    for (char *p = text, *next; p < text + n; p = next) {
        char *end = strchr(p, '\n');
        next = end ? end + 1 : text + n;
        if (end)
            *end = '\0';
        lineno++;
        char table[64];
        double c, v;
        if (p[strspn(p, " \t\r")] == '#' || p[strspn(p, " \t\r")] == '\0')
            continue;
        if (sscanf(p, "%63s %lf %lf", table, &c, &v) != 3) {
            msph_error_set(e, MSPH_EINPUT, path, lineno, NULL,
                           "expected 'table coord velocity'");
            free(text);
            return MSPH_EINPUT;
        }
        int line = !strcmp(table, "u_centre_x0.5")   ? 0
                   : !strcmp(table, "v_centre_y0.5") ? 1
                                                     : -1;
        if (line < 0) {
            msph_error_set(e, MSPH_EINPUT, path, lineno, NULL,
                           "unknown table '%s'", table);
            free(text);
            return MSPH_EINPUT;
        }
        if (c <= 0.0 || c >= 1.0)
            continue; /* the wall and lid values: boundary conditions */
        if (g->n == MAXPTS) {
            msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                           "more than %d points", MAXPTS);
            free(text);
            return MSPH_EINPUT;
        }
        g->line[g->n] = line;
        g->coord[g->n] = c;
        g->vel[g->n] = v;
        g->n++;
        line ? nw++ : nu++;
    }
    free(text);
    if (nu == 0 || nw == 0) {
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                              "no interior points of %s",
                              nu ? "v_centre_y0.5" : "u_centre_x0.5");
    }
    return MSPH_OK;
}

/* the cubic spline's shape (normalisation cancels in the fit) */
static double wcubic(double q)
{
    if (q < 1.0)
        return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
    if (q < 2.0)
        return 0.25 * gsl_pow_3(2.0 - q);
    return 0.0;
}

struct cav {
    struct rf_indat in;
    double x0, z0, l, U, h;
    long nlost;
    int nshepard;
};

/* the velocity component comp (2 u, 3 w) interpolated at (px, pz), in
 * cavity coordinates (walls at 0 and l) */
static double interp(const struct cav *c, const lf_file *part, double px,
                     double pz, int comp, int *shepard)
{
    double A[9] = {0}, b[3] = {0}, sw = 0.0, swu = 0.0;
    int nn = 0;
    for (long i = c->in.nb + 1; i <= c->in.np; i++) {
        const double *p = rf_row(part, i);
        double dx = p[0] - c->x0 - px, dz = p[1] - c->z0 - pz;
        double q = hypot(dx, dz) / c->h;
        if (q >= 2.0)
            continue;
        double w = wcubic(q), v = p[comp], phi[3] = {1.0, dx / c->h, dz / c->h};
        for (int r = 0; r < 3; r++) {
            for (int s = 0; s < 3; s++)
                A[3 * r + s] += w * phi[r] * phi[s];
            b[r] += w * phi[r] * v;
        }
        sw += w;
        swu += w * v;
        nn++;
    }
    if (nn == 0)
        return NAN;
    if (nn >= 6) {
        gsl_matrix_view m = gsl_matrix_view_array(A, 3, 3);
        gsl_vector_view bv = gsl_vector_view_array(b, 3);
        gsl_vector *x = gsl_vector_alloc(3);
        gsl_permutation *perm = gsl_permutation_alloc(3);
        int sgn;
        double a = NAN;
        /* reciprocal condition number from the LU factors' diagonal: a
         * plain check that the neighbourhood spans two dimensions */
        if (gsl_linalg_LU_decomp(&m.matrix, perm, &sgn) == GSL_SUCCESS) {
            double dmin = INFINITY, dmax = 0.0;
            for (int r = 0; r < 3; r++) {
                double d = fabs(gsl_matrix_get(&m.matrix, r, r));
                dmin = fmin(dmin, d);
                dmax = fmax(dmax, d);
            }
            if (dmin > 1e-8 * dmax &&
                gsl_linalg_LU_solve(&m.matrix, perm, &bv.vector, x) == GSL_SUCCESS)
                a = gsl_vector_get(x, 0);
        }
        gsl_vector_free(x);
        gsl_permutation_free(perm);
        if (isfinite(a))
            return a;
    }
    (*shepard)++;
    return swu / sw;
}

/* the cavity's walls from the boundary particles of PART_1 */
static int walls(const char *dir, struct cav *c, msph_error *e)
{
    lf_file p1;
    int st = rf_load_part(dir, 1, c->in.np, &p1, e);
    if (st != MSPH_OK)
        return st;
    double xl = -INFINITY, xr = INFINITY, zb = -INFINITY, zt = INFINITY;
    double xm = 0.5 * c->in.vlx, zm = 0.5 * c->in.vlz, U = 0.0;
    for (long i = 1; i <= c->in.nb; i++) {
        const double *p = rf_row(&p1, i);
        if (fabs(p[1] - zm) < 0.25 * c->in.vlz)
            p[0] < xm ? (xl = fmax(xl, p[0])) : (xr = fmin(xr, p[0]));
        if (fabs(p[0] - xm) < 0.25 * c->in.vlx)
            p[1] < zm ? (zb = fmax(zb, p[1])) : (zt = fmin(zt, p[1]));
        U = fmax(U, p[2]);
    }
    rf_free_part(&p1);
    if (!isfinite(xl) || !isfinite(xr) || !isfinite(zb) || !isfinite(zt)) {
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "the boundary particles do not close the "
                              "cavity (side walls, floor and lid needed)");
    }
    if (fabs((xr - xl) - (zt - zb)) > 0.01 * (xr - xl)) {
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "the cavity is %g x %g m, not square", xr - xl,
                              zt - zb);
    }
    if (!(U > 0.0)) {
        return msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                              "no boundary particle moves (no lid)");
    }
    /* wall_treatment walls tile the solid: the cavity is its box */
    struct rf_microsph ms;
    if (rf_read_microsph(dir, &ms, e) != MSPH_OK)
        return e->status;
    if (ms.wall_treatment > 0) {
        xl = 0.0;
        zb = 0.0;
        xr = ms.wall_box[0];
        zt = ms.wall_box[1];
    }
    c->x0 = xl;
    c->z0 = zb;
    c->l = xr - xl;
    c->U = U;
    return MSPH_OK;
}

static double rms_of(const struct ghia *g, const double *v, int line)
{
    double s = 0.0;
    int n = 0;
    for (int j = 0; j < g->n; j++)
        if (line < 0 || g->line[j] == line) {
            s += gsl_pow_2(v[j] - g->vel[j]);
            n++;
        }
    return sqrt(s / n);
}

static int cavity(const char *dir, const char *outdir, const char *ghia_path,
                  msph_error *e)
{
    struct cav c = {0};
    struct ghia g;
    double *t = NULL;
    int nt;
    if (rf_read_indat(dir, &c.in, e) != MSPH_OK || walls(dir, &c, e) != MSPH_OK ||
        read_ghia(ghia_path, &g, e) != MSPH_OK ||
        rf_read_times(dir, &t, &nt, e) != MSPH_OK)
        return e->status;
    c.h = c.in.h;
    int nf = rf_count_frames(dir), first = 0, navg = 0;
    if (nt < nf)
        nf = nt;
    for (int k = nf; k >= 1 && t[k - 1] * c.U / c.l >= T_AVG; k--)
        first = k, navg++;
    if (navg < 2) {
        msph_error_set(e, MSPH_EINPUT, dir, 0, NULL,
                       "%d snapshots with t U/l >= %g (the last at t U/l = "
                       "%.3g): the run is too short", navg, T_AVG,
                       nf ? t[nf - 1] * c.U / c.l : 0.0);
        free(t);
        return e->status;
    }
    FILE *hist = vopen_data(outdir, "cavity_history.dat", e);
    if (!hist) {
        free(t);
        return e->status;
    }
    fprintf(stderr, CASE ": cavity l = %.6g m, lid U = %.6g m/s, nu = %g m^2/s, "
            "Re = U l/nu = %.4g; %ld fluid particles, h = %.4g m; averaging %d "
            "snapshots from t U/l = %.3g to %.3g\n", c.l, c.U, c.in.viscos,
            c.U * c.l / c.in.viscos, c.in.np - c.in.nb, c.h, navg,
            t[first - 1] * c.U / c.l, t[nf - 1] * c.U / c.l);
    fprintf(hist, "# tU/l rms_vs_ghia mean_speed/U max_lid_rho/rho0 averaged\n");
    double avg[MAXPTS] = {0}, firstv[MAXPTS] = {0}, lastv[MAXPTS] = {0};
    double lu[NLINE] = {0}, lw[NLINE] = {0};
    int st = MSPH_OK;
    for (int k = 1; k <= nf; k++) {
        lf_file part;
        if ((st = rf_load_part(dir, k, c.in.np, &part, e)) != MSPH_OK)
            break;
        double v[MAXPTS], speed = 0.0, lidrho = 0.0;
        long lost = 0;
        for (int j = 0; j < g.n; j++) {
            double s = g.coord[j] * c.l, mid = 0.5 * c.l;
            v[j] = (g.line[j] == 0 ? interp(&c, &part, mid, s, 2, &c.nshepard)
                                   : interp(&c, &part, s, mid, 3, &c.nshepard)) /
                   c.U;
        }
        for (long i = c.in.nb + 1; i <= c.in.np; i++) {
            const double *p = rf_row(&part, i);
            double x = p[0] - c.x0, z = p[1] - c.z0;
            if (x < 0.0 || x > c.l || z < 0.0 || z > c.l)
                lost++;
            speed += hypot(p[2], p[3]);
        }
        for (long i = 1; i <= c.in.nb; i++) {
            const double *p = rf_row(&part, i);
            if (p[2] > 0.0)
                lidrho = fmax(lidrho, p[4]);
        }
        int inwin = k >= first;
        if (inwin) {
            for (int j = 0; j < g.n; j++) {
                avg[j] += v[j] / navg;
                if (k == first)
                    firstv[j] = v[j];
                lastv[j] = v[j];
            }
            for (int j = 0; j < NLINE; j++) {
                double s = (j + 1) * c.l / (NLINE + 1), mid = 0.5 * c.l;
                int dummy = 0;
                lu[j] += interp(&c, &part, mid, s, 2, &dummy) / c.U / navg;
                lw[j] += interp(&c, &part, s, mid, 3, &dummy) / c.U / navg;
            }
            c.nlost = lost > c.nlost ? lost : c.nlost;
        }
        fprintf(hist, "%.5g %.6g %.6g %.6g %d\n", t[k - 1] * c.U / c.l,
                rms_of(&g, v, -1), speed / (c.in.np - c.in.nb) / c.U,
                lidrho / c.in.rho0, inwin);
        rf_free_part(&part);
    }
    fclose(hist);
    free(t);
    if (st != MSPH_OK)
        return e->status;
    FILE *fu = vopen_data(outdir, "cavity_u.dat", e);
    FILE *fw = fu ? vopen_data(outdir, "cavity_w.dat", e) : NULL;
    FILE *gu = fw ? vopen_data(outdir, "cavity_ghia_u.dat", e) : NULL;
    FILE *gw = gu ? vopen_data(outdir, "cavity_ghia_w.dat", e) : NULL;
    if (!gw) {
        FILE *f[3] = {fu, fw, gu};
        for (int i = 0; i < 3; i++)
            if (f[i])
                fclose(f[i]);
        return e->status;
    }
    fprintf(fu, "# z/l u/U along x = l/2 (averaged snapshots)\n");
    fprintf(fw, "# x/l w/U along z = l/2 (averaged snapshots)\n");
    for (int j = 0; j < NLINE; j++) {
        double s = (j + 1.0) / (NLINE + 1);
        fprintf(fu, "%.4f %.6f\n", s, lu[j]);
        fprintf(fw, "%.4f %.6f\n", s, lw[j]);
    }
    fprintf(gu, "# z/l u/U(Ghia) u/U(SPH)\n");
    fprintf(gw, "# x/l w/U(Ghia) w/U(SPH)\n");
    double worst[2] = {0}, where[2] = {0};
    for (int j = 0; j < g.n; j++) {
        int L = g.line[j];
        fprintf(L ? gw : gu, "%.4f %.5f %.6f\n", g.coord[j], g.vel[j], avg[j]);
        if (fabs(avg[j] - g.vel[j]) > worst[L])
            worst[L] = fabs(avg[j] - g.vel[j]), where[L] = g.coord[j];
    }
    fclose(fu);
    fclose(fw);
    fclose(gu);
    fclose(gw);
    double rms = rms_of(&g, avg, -1), drift = 0.0;
    for (int j = 0; j < g.n; j++)
        drift += gsl_pow_2(lastv[j] - firstv[j]) / g.n;
    fprintf(stderr, CASE ": RMS/U: u along x = l/2 %.4f (largest %.4f at z/l = "
            "%.4f), w along z = l/2 %.4f (largest %.4f at x/l = %.4f), both "
            "%.4f; RMS change over the averaged snapshots %.4f U; %ld fluid "
            "particles outside the cavity; %d Shepard fall-backs\n",
            rms_of(&g, avg, 0), worst[0], where[0], rms_of(&g, avg, 1), worst[1],
            where[1], rms, sqrt(drift), c.nlost, c.nshepard);
    /* 0.05 U (issue 6), argued: a weakly compressible run at Mach U/c0 =
     * 0.1 has density and pressure fluctuations of about 1 % and the lid
     * corners are singular; with 39 particles across, the first fluid row
     * sits l/78 from the lid, where u falls from U to about 0.8 U, so the
     * no-slip planes of a particle wall (known to a fraction of a spacing,
     * 0.013 l) shift the steep part of the profile by a few per cent of U.
     * 5 % of U is what a converged second-order solution at this
     * resolution must stay within, and small enough that a wrong vortex
     * (position or strength) fails: the centreline minimum of u is -0.21 U. */
    vrow(CASE, "rms_err_over_lid", rms, 0.0, 0.05);
    return MSPH_OK;
}

int cmd_cavity(int n, char **arg, msph_error *e)
{
    (void)n;
    return cavity(arg[0], arg[1], arg[2], e);
}
