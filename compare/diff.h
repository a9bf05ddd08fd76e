/* diff.h -- comparison of one legacy file of two runs (issue 3; modes,
 * statistics and verdicts in docs/compare.md): bytes in the exact mode,
 * numbers within ULP / absolute / relative / envelope tolerances in the
 * numeric modes, per column the largest absolute difference, the largest
 * ULP distance, RMS and mean of the differences (GSL) and the worst row. */
#ifndef MSPH_DIFF_H
#define MSPH_DIFF_H

#include "envelope.h"
#include "legacy_files.h"

#define DIFF_MAXTOL 32

typedef struct {
    char col[16];
    double v;
} diff_tol;

typedef struct {
    int numeric;          /* 1: compare numbers, 0: exact (bytes) */
    long ulp;             /* allowed ULP distance (0 when not given) */
    int nabs, nrel;
    diff_tol abs[DIFF_MAXTOL], rel[DIFF_MAXTOL];
    const envelope *env;  /* NULL without --envelope */
    double factor;        /* envelope factor K */
    int periodic;
    double period;        /* --periodic-x L */
} diff_opts;

typedef struct {
    const char *name;
    long n;               /* values compared */
    double max_abs, rms, mean;
    long max_ulp;         /* LONG_MAX: NaN against a number, or overflow */
    int ulp_double;       /* 1: ULPs of double, 0: of float */
    int integer;          /* integer column: max_ulp is the max |diff| */
    long worst_row;       /* 1-based row of the largest |diff|, 0 if none */
    double worst_ref, worst_test;
    long nbad;            /* values outside the tolerance */
    long first_bad_row;   /* 1-based, 0 if none */
} diff_col;

typedef enum { FD_AGREE, FD_DIFFER, FD_MISSING, FD_ERROR } diff_status;

typedef struct {
    char name[4096];
    lf_kind kind;
    diff_status status;
    int bytes_equal;
    long nbytes_ref, nbytes_test;
    long first_line;      /* first line whose bytes differ, 0 if none */
    int has_stats;        /* numeric comparison done: fields below */
    long rows_ref, rows_test;
    int ncols;
    diff_col col[LF_MAXCOLS];
    long first_bad_row;   /* first value outside tolerance (row order) */
    int first_bad_col;
    int in_envelope;      /* -1 no --envelope, 0 no row for it, 1 row */
    char note[600];
    char error[1200];     /* FD_ERROR: why the file cannot be used */
} diff_result;

/* compares ref and test (both loaded, numeric kinds parsed) of the file
 * name; xz: 4 or 8, the XZ kind of the reference run. */
int diff_files(const char *name, const lf_file *ref, const lf_file *test,
               int xz, const diff_opts *o, diff_result *r, msph_error *e);

/* ULP distance of two floats / doubles (ordered-integer mapping); 0 for
 * equal values and for two NaNs, LONG_MAX for a NaN or an infinity
 * against anything else */
long diff_ulp_float(float a, float b);
long diff_ulp_double(double a, double b);

#endif /* MSPH_DIFF_H */
