/* shape_fit.c -- circle fit and main-cluster search of the thesis cases
 * (shape_fit.h). */
#include "shape_fit.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <math.h>
#include <stdlib.h>

struct pts {
    const double *x, *z;
    size_t n;
};

static int circ_f(const gsl_vector *p, void *data, gsl_vector *f)
{
    const struct pts *d = data;
    double a = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1),
           r = gsl_vector_get(p, 2);
    for (size_t i = 0; i < d->n; i++)
        gsl_vector_set(f, i, hypot(d->x[i] - a, d->z[i] - b) - r);
    return GSL_SUCCESS;
}

static int circ_df(const gsl_vector *p, void *data, gsl_matrix *J)
{
    const struct pts *d = data;
    double a = gsl_vector_get(p, 0), b = gsl_vector_get(p, 1);
    for (size_t i = 0; i < d->n; i++) {
        double q = hypot(d->x[i] - a, d->z[i] - b);
        if (q == 0.0)
            q = 1e-300;
        gsl_matrix_set(J, i, 0, -(d->x[i] - a) / q);
        gsl_matrix_set(J, i, 1, -(d->z[i] - b) / q);
        gsl_matrix_set(J, i, 2, -1.0);
    }
    return GSL_SUCCESS;
}

int sf_circle_fit(const double *x, const double *z, size_t n, double *xc,
                  double *zc, double *R, double *rms)
{
    if (n < 3)
        return -1;
    gsl_matrix *X = gsl_matrix_alloc(n, 3), *cov = gsl_matrix_alloc(3, 3);
    gsl_vector *y = gsl_vector_alloc(n), *c = gsl_vector_alloc(3);
    double mx = 0, mz = 0;
    for (size_t i = 0; i < n; i++) {
        mx += x[i] / n;
        mz += z[i] / n;
    }
    /* centred coordinates keep the algebraic fit well conditioned */
    for (size_t i = 0; i < n; i++) {
        double a = x[i] - mx, b = z[i] - mz;
        gsl_matrix_set(X, i, 0, a);
        gsl_matrix_set(X, i, 1, b);
        gsl_matrix_set(X, i, 2, 1.0);
        gsl_vector_set(y, i, a * a + b * b);
    }
    gsl_multifit_linear_workspace *lw = gsl_multifit_linear_alloc(n, 3);
    double chi2;
    int st = gsl_multifit_linear(X, y, c, cov, &chi2, lw);
    gsl_multifit_linear_free(lw);
    double a = gsl_vector_get(c, 0) / 2, b = gsl_vector_get(c, 1) / 2;
    double r2 = gsl_vector_get(c, 2) + a * a + b * b;
    gsl_matrix_free(X);
    gsl_matrix_free(cov);
    gsl_vector_free(y);
    gsl_vector_free(c);
    if (st != GSL_SUCCESS || !(r2 > 0) || !isfinite(r2)) {
        *xc = *zc = NAN;
        *R = INFINITY;
        *rms = NAN;
        return 0;
    }
    double p0[3] = {a + mx, b + mz, sqrt(r2)};
    struct pts d = {x, z, n};
    if (n > 3) {
        gsl_multifit_nlinear_fdf fdf = {circ_f, circ_df, NULL, n, 3, &d, 0, 0, 0};
        gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
        gsl_multifit_nlinear_workspace *w =
            gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, 3);
        gsl_vector_view v = gsl_vector_view_array(p0, 3);
        int info;
        if (gsl_multifit_nlinear_init(&v.vector, &fdf, w) == GSL_SUCCESS &&
            gsl_multifit_nlinear_driver(200, 1e-12, 1e-12, 1e-12, NULL, NULL,
                                        &info, w) == GSL_SUCCESS) {
            const gsl_vector *s = gsl_multifit_nlinear_position(w);
            for (int k = 0; k < 3; k++)
                p0[k] = gsl_vector_get(s, k);
            p0[2] = fabs(p0[2]);
        }
        gsl_multifit_nlinear_free(w);
    }
    double ss = 0;
    for (size_t i = 0; i < n; i++)
        ss += gsl_pow_2(hypot(x[i] - p0[0], z[i] - p0[1]) - p0[2]);
    *xc = p0[0];
    *zc = p0[1];
    *R = p0[2];
    *rms = sqrt(ss / n);
    return 0;
}

static long uf_find(long *p, long i)
{
    while (p[i] != i) {
        p[i] = p[p[i]];
        i = p[i];
    }
    return i;
}

long sf_largest_cluster(const double *x, const double *z, long n, double link,
                        int *member)
{
    if (n <= 0)
        return 0;
    long *p = malloc(n * sizeof *p), *cnt = calloc(n, sizeof *cnt);
    double l2 = link * link;
    for (long i = 0; i < n; i++)
        p[i] = i;
    for (long i = 0; i < n; i++)
        for (long j = i + 1; j < n; j++)
            if (gsl_pow_2(x[i] - x[j]) + gsl_pow_2(z[i] - z[j]) < l2) {
                long a = uf_find(p, i), b = uf_find(p, j);
                if (a != b)
                    p[a] = b;
            }
    long best = 0;
    for (long i = 0; i < n; i++)
        cnt[uf_find(p, i)]++;
    for (long i = 0; i < n; i++)
        if (cnt[i] > cnt[best])
            best = i;
    long nbest = cnt[best];
    for (long i = 0; i < n; i++)
        member[i] = uf_find(p, i) == best;
    free(p);
    free(cnt);
    return nbest;
}
