/* fast_io_test.c -- the fast E16.8 writer and the fast fixed-field reader
 * of compat/io (issue 15; spec file-formats.md 1.1, 2.2) against their
 * slow, obvious references fort_e16_8_ref and fort_read_real4/8_ref (the C
 * library's correctly rounded %e and strtof/strtod), on millions of values:
 *  - writer: random float bit patterns (every exponent), random doubles
 *    (bit patterns and log-uniform over the fast range), exact and near
 *    ties of the 8th digit, powers of ten and their neighbours, values
 *    that round up to the next decade, zeros, subnormals, NaN, Inf;
 *  - reader: the writer's own fields of random values, random fields
 *    "0.ddddddddE+xx" over every exponent, float rounding midpoints,
 *    unusual fields (blanks inside, D exponents, no point, junk), compared
 *    in the return code and the bits;
 *  - the files named on the command line (the stored gfortran outputs,
 *    tests/test_c_fast_io.sh): every 16-column field read both ways, and
 *    written back from its double, which must give the field itself
 *    (gfortran's bytes).
 * One PASS/FAIL line per group. */
#include "fortran_format.h"
#include "fortran_read.h"

#include <float.h>
#include <inttypes.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "unit.h"

static uint64_t rng_state = 0x9E3779B97F4A7C15u;

static uint64_t rnd(void) /* splitmix64 */
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

static double rnd_unit(void) { return (double)(rnd() >> 11) * 0x1p-53; }

static float f_of_bits(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static double d_of_bits(uint64_t b)
{
    double d;
    memcpy(&d, &b, sizeof d);
    return d;
}

/* -- writer */
static long w_count, w_bad;
static char w_first[160];

static void w_check(double v)
{
    char a[17], b[17];
    fort_e16_8(v, a);
    fort_e16_8_ref(v, b);
    w_count++;
    if (memcmp(a, b, 17) != 0 && w_bad++ == 0)
        snprintf(w_first, sizeof w_first, "%.17g: fast \"%s\", reference \"%s\"",
                 v, a, b);
}

/* v and its neighbours up to k ulps either side, as double and as float */
static void w_around(double v, int k)
{
    double lo = v, hi = v;
    float flo = (float)v, fhi = (float)v;
    w_check(v);
    w_check(-v);
    w_check(flo);
    for (int j = 0; j < k; j++) {
        lo = nextafter(lo, -INFINITY);
        hi = nextafter(hi, INFINITY);
        flo = nextafterf(flo, -INFINITY);
        fhi = nextafterf(fhi, INFINITY);
        w_check(lo);
        w_check(hi);
        w_check(flo);
        w_check(fhi);
    }
}

static void w_report(const char *name)
{
    char d[200];
    snprintf(d, sizeof d, "%ld of %ld values differ, first %s", w_bad, w_count,
             w_first);
    char n[120];
    snprintf(n, sizeof n, "%s (%ld values)", name, w_count);
    check_true(n, w_bad == 0 && w_count > 0, d);
    w_count = w_bad = 0;
}

static void writer_tests(void)
{
    for (long i = 0; i < 3000000; i++)
        w_check(f_of_bits((uint32_t)rnd()));
    w_report("E16.8 fast = reference: random float bit patterns");

    for (long i = 0; i < 1000000; i++)
        w_check(d_of_bits(rnd()));
    for (long i = 0; i < 2000000; i++) /* log-uniform over 1e-20 .. 1e35 */
        w_check(pow(10.0, -20.0 + 55.0 * rnd_unit()) * (rnd() & 1 ? -1 : 1));
    for (long i = 0; i < 1000000; i++) /* the same as floats */
        w_check((float)pow(10.0, -20.0 + 55.0 * rnd_unit()));
    w_report("E16.8 fast = reference: random doubles");

    /* exact ties: 9-digit integers ending in 5, times 10^j (exact) and
     * divided by 10^j (near ties); floats m/4 with 7 integer digits */
    for (long i = 0; i < 200000; i++) {
        double t = (double)(10000000 + rnd() % 90000000) * 10.0 + 5.0;
        int j = (int)(rnd() % 8);
        w_around(t * pow(10.0, j), 2);
        w_around(t / pow(10.0, j + 1), 2);
        uint32_t m = (uint32_t)(4000000 + rnd() % (16777216 - 4000000));
        w_around((float)m / 4.0f, 2);
    }
    /* near ties from the decimal side: (N + 1/2) 10^e rounded */
    for (long i = 0; i < 200000; i++) {
        double n = (double)(10000000 + rnd() % 90000000) + 0.5;
        int e = (int)(rnd() % 50) - 25;
        char s[40];
        snprintf(s, sizeof s, "%.1fe%d", n, e);
        w_around(strtod(s, NULL), 3);
        w_check(strtof(s, NULL));
    }
    w_report("E16.8 fast = reference: ties and near ties");

    for (int e = -45; e <= 45; e++) {
        char s[40];
        snprintf(s, sizeof s, "1e%d", e);
        w_around(strtod(s, NULL), 40);
        w_around(strtof(s, NULL), 40);
        /* rounds up to the next decade: 9.99999995e-3 and neighbours */
        snprintf(s, sizeof s, "9.99999995e%d", e);
        w_around(strtod(s, NULL), 40);
        w_around(strtof(s, NULL), 40);
        snprintf(s, sizeof s, "9.9999999e%d", e);
        w_around(strtod(s, NULL), 40);
        snprintf(s, sizeof s, "1.00000005e%d", e);
        w_around(strtod(s, NULL), 40);
    }
    w_report("E16.8 fast = reference: powers of ten, next decade");

    double sp[] = {0.0,      -0.0,    INFINITY,        -INFINITY, NAN,
                   -NAN,     DBL_MIN, DBL_TRUE_MIN,    DBL_MAX,   FLT_MIN,
                   FLT_MAX,  1e-100,  -1e-100,         1e100,     1e-99,
                   9.99e99,  1e99,    FLT_TRUE_MIN,    1e-38,     3e38,
                   5e-324,   1e300,   0.1,             0.5,       1.0};
    for (size_t i = 0; i < sizeof sp / sizeof sp[0]; i++)
        w_around(sp[i], 3);
    for (long i = 0; i < 100000; i++) /* subnormals */
        w_check(d_of_bits(rnd() & 0x000fffffffffffffu));
    w_report("E16.8 fast = reference: zeros, subnormals, 3-digit exponents, NaN, Inf");
}

/* -- reader */
static long r_count, r_bad;
static char r_first[200];

static void r_check(const char *field, int w)
{
    float fa = 1.5f, fb = 1.5f;
    double da = 2.5, db = 2.5;
    int ra4 = fort_read_real4(field, w, 8, &fa);
    int rb4 = fort_read_real4_ref(field, w, 8, &fb);
    int ra8 = fort_read_real8(field, w, 8, &da);
    int rb8 = fort_read_real8_ref(field, w, 8, &db);
    r_count++;
    int bad = ra4 != rb4 || ra8 != rb8 || (ra4 == 0 && memcmp(&fa, &fb, 4) != 0) ||
              (ra8 == 0 && memcmp(&da, &db, 8) != 0);
    /* the quick path never takes what the reference refuses, nor blanks */
    float fq;
    double dq;
    if (fort_read_real4_quick(field, w, 8, &fq) == 0 &&
        (rb4 != 0 || memcmp(&fq, &fb, 4) != 0 || strspn(field, " ") >= (size_t)w))
        bad = 1;
    if (fort_read_real8_quick(field, w, 8, &dq) == 0 &&
        (rb8 != 0 || memcmp(&dq, &db, 8) != 0))
        bad = 1;
    if (bad && r_bad++ == 0)
        snprintf(r_first, sizeof r_first,
                 "\"%.*s\": fast %d %.9g %.17g, reference %d %.9g %.17g", w,
                 field, ra4, fa, da, rb4, fb, db);
}

static void r_report(const char *name)
{
    char d[300];
    snprintf(d, sizeof d, "%ld of %ld fields differ, first %s", r_bad, r_count,
             r_first);
    char n[120];
    snprintf(n, sizeof n, "%s (%ld fields)", name, r_count);
    check_true(n, r_bad == 0 && r_count > 0, d);
    r_count = r_bad = 0;
}

static void reader_tests(void)
{
    char f[40];
    for (long i = 0; i < 1500000; i++) {
        fort_e16_8(f_of_bits((uint32_t)rnd()), f);
        r_check(f, 16);
        fort_e16_8(pow(10.0, -25.0 + 60.0 * rnd_unit()), f);
        r_check(f, 16);
    }
    r_report("E16.8 input fast = reference: the writer's fields");

    for (long i = 0; i < 1500000; i++) {
        int e = (int)(rnd() % 100);
        snprintf(f, sizeof f, "%s0.%08" PRIu64 "E%c%02d", rnd() & 1 ? " -" : "  ",
                 rnd() % 100000000u, rnd() & 1 ? '-' : '+', e);
        r_check(f, 16);
    }
    for (long i = 0; i < 200000; i++) { /* 3-digit exponents */
        snprintf(f, sizeof f, "  0.%08" PRIu64 "%c%03d", rnd() % 100000000u,
                 rnd() & 1 ? '-' : '+', (int)(rnd() % 400));
        r_check(f, 16);
    }
    r_report("E16.8 input fast = reference: random fields, every exponent");

    /* float rounding midpoints: integers 2^24 + odd and their neighbours,
     * and midpoints written with 16 digits */
    for (long i = 0; i < 200000; i++) {
        uint64_t m = (UINT64_C(1) << 24) + (rnd() % (UINT64_C(1) << 24));
        int sh = (int)(rnd() % 6);
        double mid = (double)(m | 1) * (double)(UINT64_C(1) << sh);
        snprintf(f, sizeof f, "%16.1f", mid);
        r_check(f, 16);
        snprintf(f, sizeof f, "%16.0f.", mid);
        r_check(f + 1, 16);
        snprintf(f, sizeof f, "%16.15e", mid);
        r_check(f, 16);
        snprintf(f, sizeof f, "%16.15e", nextafter(mid, 0));
        r_check(f, 16);
        float x = f_of_bits((uint32_t)rnd() & 0x7f7fffffu);
        double md = ((double)x + (double)nextafterf(x, INFINITY)) / 2;
        snprintf(f, sizeof f, "%16.9e", md);
        r_check(f, 16);
        snprintf(f, sizeof f, "%16.10e", md);
        r_check(f, 16);
        /* a midpoint in [10^j, 10^(j+1)) written with 15 digits in 16
         * columns: now and then within half a double ulp of the midpoint
         * without being it, the case the double-to-float step gets wrong */
        int j = (int)(rnd() % 7);
        float y = (float)(pow(10.0, j) * (1.0 + 9.0 * rnd_unit()));
        double my = ((double)y + (double)nextafterf(y, INFINITY)) / 2;
        snprintf(f, sizeof f, "%16.*f", 14 - j, my);
        r_check(f, 16);
    }
    r_report("E16.8 input fast = reference: float rounding midpoints");

    static const char *odd[] = {
        "                ", "  0.1 2345678E+02", "  0.12345678D+02", "1.5",
        "  -3", "+", "-", ".", "-.", "  1.5E", "1.5E+", "1.5+-4", "1.5e-4",
        "1.2.3", "abc", "  0.1E+00000005", "\t0.5", "0.5\t", "0.5\r", " 1 5 ",
        "1.5q3", "1.5Q3", "1.5d3", "  0.10000000+101", "0.1-101", "E5",
        "  0.00000000E+00", " -0.00000000E+00", "-0", "+0.", "0.0E+9999",
        "99999999999999999999", "0.99999999999999999999", "12345678901234567",
        "9007199254740993", "9007199254740992", "1e22", "1e23", "1e-22",
        "1e-23", "3.4028236e38", "3.4028235e38", "1.17549435e-38",
        "1.4e-45", "0.7e-45", "1e-46", "nan", "inf", "  1.0E+03  x", "1.5\n9",
        "0x10", "1,5", "  .5E1", "5.E-1", "+.5", "-5.",
    };
    for (size_t i = 0; i < sizeof odd / sizeof odd[0]; i++) {
        char b[40];
        memset(b, ' ', sizeof b);
        size_t n = strlen(odd[i]);
        memcpy(b, odd[i], n);
        b[16] = '\0';
        r_check(b, 16);
        r_check(odd[i], (int)(n < 16 ? n : 16));
    }
    char nul[17] = "  1.5           "; /* a NUL inside the field */
    nul[6] = '9';
    nul[5] = '\0';
    r_check(nul, 16);
    for (int k = 2; k < 16; k++) { /* the E16.8 layout cut short by a NUL */
        char cut[17] = " -0.12345678E+05";
        cut[k] = '\0';
        r_check(cut, 16);
    }
    r_report("E16.8 input fast = reference: unusual fields");
}

/* -- the stored files: every 16-column field of every line */
static void file_tests(int nfiles, char **names)
{
    long fields = 0, bad_rt = 0;
    char first_rt[200] = "";
    for (int a = 0; a < nfiles; a++) {
        FILE *fp = fopen(names[a], "r");
        if (fp == NULL) {
            check_true(names[a], 0, "cannot open");
            continue;
        }
        char line[512];
        while (fgets(line, sizeof line, fp)) {
            size_t n = strcspn(line, "\n");
            for (size_t k = 0; k + 16 <= n; k += 16) {
                char fld[17];
                memcpy(fld, line + k, 16);
                fld[16] = '\0';
                r_check(fld, 16);
                fields++;
                double d;
                float x;
                if (fort_read_real8_ref(fld, 16, 8, &d) != 0)
                    continue;
                fort_read_real4_ref(fld, 16, 8, &x);
                w_check(d);
                w_check(x);
                char back[17];
                fort_e16_8(d, back);
                if (strcmp(back, fld) != 0 && bad_rt++ == 0)
                    snprintf(first_rt, sizeof first_rt, "\"%s\" written back as \"%s\"",
                             fld, back);
            }
        }
        fclose(fp);
    }
    if (nfiles == 0)
        return;
    r_report("stored files: input fast = reference");
    w_report("stored files: E16.8 fast = reference on their values");
    char d[300], n[120];
    snprintf(d, sizeof d, "%ld of %ld fields differ, first %s", bad_rt, fields,
             first_rt);
    snprintf(n, sizeof n, "stored files: each field written back gives gfortran's bytes (%ld fields)",
             fields);
    check_true(n, bad_rt == 0 && fields > 0, d);
}

int main(int argc, char **argv)
{
    writer_tests();
    reader_tests();
    file_tests(argc - 1, argv + 1);
    return unit_failures;
}
