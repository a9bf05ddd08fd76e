/* diff.c -- one file of two runs compared (see diff.h; docs/compare.md
 * "Modes" and "Report").  ULP distances: the values of the text files are
 * decimals; each is rounded to the precision it was produced in (double
 * for x and z of particle files of a double-XZ run, float for everything
 * else) and the distance is the difference of the two rounded values
 * mapped to ordered integers.  Integer columns (RESTART itime, ngrab;
 * phase, label of the Micro-SPH side files) have |diff| as distance and
 * pass only when equal or within an --abs/--rel/envelope tolerance of
 * their own (--ulp does not loosen them).  Statistics per column with
 * GSL. */
#define _POSIX_C_SOURCE 200809L

#include "diff.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_statistics.h>
#include <gsl/gsl_vector.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static long long ord_float(float f)
{
    int32_t i;
    memcpy(&i, &f, sizeof i);
    return i < 0 ? (long long)INT32_MIN - i : i;
}

static long long ord_double(double d)
{
    int64_t i;
    memcpy(&i, &d, sizeof i);
    return i < 0 ? (long long)(INT64_MIN - i) : (long long)i;
}

static long ord_distance(long long a, long long b)
{
    if (a < b) {
        long long t = a;
        a = b;
        b = t;
    }
    if (b < 0 && a > LLONG_MAX + b) /* a - b overflows */
        return LONG_MAX;
    long long d = a - b;
    return d > LONG_MAX ? LONG_MAX : (long)d;
}

long diff_ulp_float(float a, float b)
{
    if (a == b || (isnan(a) && isnan(b)))
        return 0;
    if (isnan(a) || isnan(b) || isinf(a) || isinf(b))
        return LONG_MAX;
    return ord_distance(ord_float(a), ord_float(b));
}

long diff_ulp_double(double a, double b)
{
    if (a == b || (isnan(a) && isnan(b)))
        return 0;
    if (isnan(a) || isnan(b) || isinf(a) || isinf(b))
        return LONG_MAX;
    return ord_distance(ord_double(a), ord_double(b));
}

static const diff_tol *find_tol(const diff_tol *t, int n, const char *col)
{
    for (int i = 0; i < n; i++)
        if (!strcmp(t[i].col, col))
            return &t[i];
    return NULL;
}

static long first_differing_line(const char *a, long na, const char *b,
                                 long nb)
{
    long line = 1, n = na < nb ? na : nb;
    for (long i = 0; i < n; i++) {
        if (a[i] != b[i])
            return line;
        line += (a[i] == '\n');
    }
    return na == nb ? 0 : line;
}

/* the difference ref - test and its ULP distance for one value */
static void value_diff(double a, double b, int dbl, int periodic, double L,
                       double *d, long *ulp)
{
    if (a == b || (isnan(a) && isnan(b))) {
        *d = 0;
        *ulp = 0;
        return;
    }
    if (isnan(a) || isnan(b)) {
        *d = INFINITY;
        *ulp = LONG_MAX;
        return;
    }
    *d = a - b;
    int wrapped = 0;
    if (periodic && isfinite(*d)) {
        double m = remainder(*d, L);
        wrapped = (m != *d);
        *d = m;
    }
    if (!wrapped) {
        *ulp = dbl ? diff_ulp_double(a, b)
                   : diff_ulp_float(lf_to_float(a), lf_to_float(b));
        return;
    }
    /* across the period: |d| in units of the spacing at the larger of the
     * two values (the coarser of the two quantisations) */
    double sp;
    if (dbl) {
        double m = fmax(fabs(a), fabs(b));
        sp = nextafter(m, INFINITY) - m;
    } else {
        float m = fmaxf(fabsf(lf_to_float(a)), fabsf(lf_to_float(b)));
        sp = (double)nextafterf(m, INFINITY) - (double)m;
    }
    double u = nearbyint(fabs(*d) / sp);
    *ulp = (u >= (double)LONG_MAX || isnan(u)) ? LONG_MAX : (long)u;
}

/* |d| <= tol for the decimal values behind a, b and tol: the slack is
 * the largest error of parsing the three to double and subtracting, so a
 * text difference equal to the tolerance passes and nothing larger by
 * more than that error does */
static int within(double ad, double tol, double a, double b)
{
    return ad <= tol + DBL_EPSILON * (fabs(a) + fabs(b) + tol);
}

static void column_stats(diff_col *c, const double *d, const double *ad,
                         const long *u, long n)
{
    c->n = n;
    if (n == 0)
        return;
    c->max_abs = gsl_stats_max(ad, 1, n);
    c->mean = gsl_stats_mean(d, 1, n);
    c->max_ulp = gsl_stats_long_max(u, 1, n);
    if (isfinite(c->max_abs)) {
        gsl_vector_const_view v = gsl_vector_const_view_array(d, n);
        c->rms = gsl_blas_dnrm2(&v.vector) / sqrt((double)n);
    } else {
        c->rms = INFINITY;
    }
    if (c->max_abs > 0)
        c->worst_row = (long)gsl_stats_max_index(ad, 1, n) + 1;
}

int diff_files(const char *name, const lf_file *ref, const lf_file *test,
               int xz, const diff_opts *o, diff_result *r, msph_error *e)
{
    memset(r, 0, sizeof *r);
    snprintf(r->name, sizeof r->name, "%s", name);
    r->kind = ref->kind;
    r->nbytes_ref = ref->nbytes;
    r->nbytes_test = test->nbytes;
    r->bytes_equal = ref->nbytes == test->nbytes &&
                     memcmp(ref->bytes, test->bytes, ref->nbytes) == 0;
    r->in_envelope = -1;
    if (!r->bytes_equal)
        r->first_line = first_differing_line(ref->bytes, ref->nbytes,
                                             test->bytes, test->nbytes);
    if (!lf_is_numeric(ref->kind) || !ref->has_table || !test->has_table) {
        r->status = r->bytes_equal ? FD_AGREE : FD_DIFFER;
        if (!r->bytes_equal)
            snprintf(r->note, sizeof r->note,
                     "bytes differ from line %ld (REF %ld bytes, TEST %ld)",
                     r->first_line, ref->nbytes, test->nbytes);
        return MSPH_OK;
    }

    int nc = ref->ncols;
    long rows = ref->nrows < test->nrows ? ref->nrows : test->nrows;
    r->has_stats = 1;
    r->ncols = nc;
    r->rows_ref = ref->nrows;
    r->rows_test = test->nrows;
    const env_row *er = NULL;
    if (o->env) {
        er = env_find(o->env, util_basename(name));
        r->in_envelope = er != NULL;
    }
    double *d = malloc((long)sizeof(double) * (rows + 1));
    double *ad = malloc((long)sizeof(double) * (rows + 1));
    long *u = malloc((long)sizeof(long) * (rows + 1));
    if (!d || !ad || !u) {
        free(d);
        free(ad);
        free(u);
        return msph_error_set(e, MSPH_ENOMEM, NULL, 0, NULL,
                              "out of memory comparing %s", name);
    }
    long nbad = 0;
    for (int c = 0; c < nc; c++) {
        diff_col *col = &r->col[c];
        col->name = lf_column(ref->kind, c);
        lf_coltype type = lf_column_type(ref->kind, c);
        int dbl = type == LF_COL_XZ && xz == 8;
        int integer = type == LF_COL_INT;
        int per = o->periodic && type == LF_COL_XZ && !strcmp(col->name, "x");
        const diff_tol *ta = find_tol(o->abs, o->nabs, col->name);
        const diff_tol *tr = find_tol(o->rel, o->nrel, col->name);
        double tenv = -1;
        if (er) {
            int ec = env_column(o->env, er, col->name);
            if (ec >= 0)
                tenv = o->factor * er->v[ec];
        }
        col->ulp_double = dbl;
        col->integer = integer;
        for (long i = 0; i < rows; i++) {
            double a = ref->v[i * nc + c], b = test->v[i * nc + c];
            value_diff(a, b, dbl, per, o->period, &d[i], &u[i]);
            ad[i] = fabs(d[i]);
            if (integer) /* the distance of integers is |diff| itself */
                u[i] = ad[i] < (double)LONG_MAX ? (long)ad[i] : LONG_MAX;
            int ok = (integer ? u[i] == 0 : u[i] <= o->ulp) ||
                     (ta && within(ad[i], ta->v, a, b)) ||
                     (tr && within(ad[i], tr->v * fabs(a), a, b)) ||
                     (tenv >= 0 && within(ad[i], tenv, a, b));
            if (!ok) {
                if (col->nbad++ == 0)
                    col->first_bad_row = i + 1;
                nbad++;
            }
        }
        column_stats(col, d, ad, u, rows);
        if (col->worst_row > 0) {
            col->worst_ref = ref->v[(col->worst_row - 1) * nc + c];
            col->worst_test = test->v[(col->worst_row - 1) * nc + c];
        }
        if (col->nbad && (r->first_bad_row == 0 ||
                          col->first_bad_row < r->first_bad_row)) {
            r->first_bad_row = col->first_bad_row;
            r->first_bad_col = c;
        }
    }
    free(d);
    free(ad);
    free(u);

    int same_rows = ref->nrows == test->nrows;
    int same_header = ref->has_header == test->has_header &&
                      strcmp(ref->header, test->header) == 0;
    int values_ok = same_rows && same_header && nbad == 0;
    if (o->numeric)
        r->status = values_ok ? FD_AGREE : FD_DIFFER;
    else
        r->status = r->bytes_equal ? FD_AGREE : FD_DIFFER;

    char *n = r->note;
    int ns = (int)sizeof r->note, k = 0;
    if (!same_rows)
        k += snprintf(n + k, ns - k, "%sREF has %ld rows, TEST %ld",
                      k ? "; " : "", ref->nrows, test->nrows);
    if (!same_header && k < ns)
        k += snprintf(n + k, ns - k, "%sheader lines differ", k ? "; " : "");
    if (nbad && k < ns)
        k += snprintf(n + k, ns - k, "%s%ld value%s %s, first row %ld "
                      "column %s", k ? "; " : "", nbad, nbad == 1 ? "" : "s",
                      o->numeric ? "outside the tolerance"
                                 : (nbad == 1 ? "differs" : "differ"),
                      r->first_bad_row, r->col[r->first_bad_col].name);
    if (!o->numeric && !r->bytes_equal && values_ok && k < ns)
        k += snprintf(n + k, ns - k, "%sthe text differs from line %ld but "
                      "every number is the same at its production precision",
                      k ? "; " : "", r->first_line);
    if (r->in_envelope == 0 && k < ns)
        snprintf(n + k, ns - k, "%snot in the envelope: compared without "
                 "envelope tolerance", k ? "; " : "");
    return MSPH_OK;
}
