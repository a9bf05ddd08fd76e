/* fortran_format.c -- gfortran's output layouts (fortran_format.h; spec
 * file-formats.md 1.1, 1.2).  The digits come from the C library's
 * correctly rounded conversion (%e), as in libgfortran; E16.8, the layout
 * of the particle files, has a fast path of its own that gives the same
 * bytes (proof at e16_digits_fast) and leaves every doubtful value to the
 * %e reference. */
#include "fortran_format.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* right-justifies text in a field of width w (out has w+1 bytes); a text
 * that does not fit gives asterisks, like a Fortran field overflow */
static void rjust(char *out, const char *text, int w)
{
    int n = (int)strlen(text);
    if (n > w) {
        memset(out, '*', (size_t)w);
    } else {
        memset(out, ' ', (size_t)(w - n));
        memcpy(out + (w - n), text, (size_t)n);
    }
    out[w] = '\0';
}

/* the n significant digits of |v| (finite, nonzero) and the decimal
 * exponent of the first one: |v| = d.ddd... x 10^(*e) after rounding */
static void sig_digits(double v, int n, char *dig, int *e)
{
    char m[64];
    snprintf(m, sizeof m, "%.*e", n - 1, fabs(v));
    char *p = m;
    int k = 0;
    for (; *p != 'e'; p++)
        if (*p != '.')
            dig[k++] = *p;
    dig[k] = '\0';
    *e = atoi(p + 1);
}

static int special(double v, char *out, int w)
{
    if (isnan(v)) {
        rjust(out, "NaN", w);
        return 1;
    }
    if (isinf(v)) {
        rjust(out, v < 0 ? "-Infinity" : "Infinity", w);
        return 1;
    }
    return 0;
}

void fort_e16_8_ref(double v, char out[17])
{
    if (special(v, out, 16))
        return;
    const char *sign = signbit(v) ? "-" : "";
    char body[40];
    if (v == 0) {
        snprintf(body, sizeof body, "%s0.00000000E+00", sign);
    } else {
        char dig[16];
        int e10;
        sig_digits(v, 8, dig, &e10);
        int e = e10 + 1; /* 0.dddddddd x 10^e */
        int ae = abs(e);
        char es = e < 0 ? '-' : '+';
        if (ae <= 99)
            snprintf(body, sizeof body, "%s0.%sE%c%02d", sign, dig, es, ae);
        else
            snprintf(body, sizeof body, "%s0.%s%c%03d", sign, dig, es, ae);
    }
    rjust(out, body, 16);
}

/* -- the fast E16.8 (fort_e16_8); fort_e16_8_ref above is the reference.
 *
 * For finite normal a = |v| with decimal exponent E (10^E <= a < 10^(E+1))
 * the eight digits are N = round(a * 10^(7-E)), 10^7 <= N <= 10^8 (10^8:
 * "0.10000000" one decade up), rounded to nearest from the exact value.
 * The fast path computes s' = fl(a * 10^k) or fl(a / 10^-k), k = 7 - e10:
 * 10^|k| is exact in double for |k| <= 22 (5^22 < 2^53), so s' has one
 * rounding, |s' - s| <= 2^-53 s < 1.2e-8 for s < 1.0000001e8.  round(s')
 * can differ from round(s) only if a half-integer lies between s and s',
 * i.e. within 1.2e-8 of s'.  The fraction f = s' - floor(s') is exact
 * (s' < 2^27: f is a multiple of ulp(s') below 1), and every s' with
 * |f - 1/2| < TIE_MARGIN = 2^-20 (about 80 times the error bound) goes to
 * the reference, as do exact ties (f = 1/2).
 *
 * The decade: e10 starts at an estimate from the binary exponent (E or
 * E - 1) and is accepted when 10^7 - 0.01 <= s' < 10^8.
 *  - e10 = E - 1: s >= 10^8, so s' >= 10^8 (rounding is monotone and 10^8
 *    is a double): never accepted, e10 goes up.
 *  - e10 = E: s in [10^7, 10^8); s' >= 10^8 only when s > 10^8 - 1.2e-8,
 *    where the right answer is N = 10^8 and e10 = E + 1 gives it (below).
 *  - e10 = E + 1, s' in [10^7 - 0.01, 10^7]: the true 8-digit scaling is
 *    10 s >= 10^8 - 0.1 - 1.2e-7 > 10^8 - 1/2, so N = 10^8 at E, i.e.
 *    "0.10000000" at E + 2: the same text as round(s') = 10^7 at E + 1.
 *    Below 10^7 - 0.01 e10 goes down to E, where s' < 10^8 - 0.09.
 * So at most two corrections; a third, |k| > 22, subnormals, NaN and Inf
 * go to the reference (zero is written directly, as the reference does).
 * The output exponent E + 1 then lies in [-14, 30]: always two digits. */
#define TIE_MARGIN (1.0 / 1048576.0)

/* 10^0 .. 10^22, all exact in double */
static const double pow10_exact[23] = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* the 8 digits N (10^7 <= N < 10^8) and the E16.8 exponent of a > 0
 * finite; 0 = done, 1 = leave it to the reference */
static int e16_digits_fast(double a, unsigned *digits, int *exp_out)
{
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);
    int be = (int)((bits >> 52) & 0x7ff);
    if (be == 0 || be == 0x7ff)
        return 1; /* zero, subnormal, Inf, NaN */
    be -= 1023;   /* 2^be <= a < 2^(be+1) */
    /* floor(be log10 2) is E or E - 1 */
    double t = be * 0.30102999566398120;
    int e10 = (int)t; /* truncated; floor below */
    e10 -= e10 > t;
    for (int tries = 0; tries < 3; tries++) {
        int k = 7 - e10;
        if (k > 22 || k < -22)
            return 1;
        double s = k >= 0 ? a * pow10_exact[k] : a / pow10_exact[-k];
        if (s >= 1e8) {
            e10++;
            continue;
        }
        if (s < 1e7 - 0.01) {
            e10--;
            continue;
        }
        unsigned n = (unsigned)s; /* floor: s > 0 */
        double f = s - (double)n;
        if (fabs(f - 0.5) < TIE_MARGIN)
            return 1;
        n += f > 0.5;
        if (n >= 100000000u) { /* rounds up to the next decade */
            n = 10000000u;
            e10++;
        }
        *digits = n;
        *exp_out = e10 + 1;
        return 0;
    }
    return 1;
}

void fort_e16_8(double v, char out[17])
{
    unsigned n;
    int e;
    if (v == 0) { /* "  0.00000000E+00", " -0.00000000E+00" */
        n = 0;
        e = 0;
    } else if (e16_digits_fast(fabs(v), &n, &e) != 0) {
        fort_e16_8_ref(v, out);
        return;
    }
    /* "  0.ddddddddE+xx" / " -0.ddddddddE-xx" */
    out[0] = ' ';
    out[1] = signbit(v) ? '-' : ' ';
    out[2] = '0';
    out[3] = '.';
    for (int k = 11; k >= 4; k--) {
        out[k] = (char)('0' + n % 10u);
        n /= 10u;
    }
    out[12] = 'E';
    out[13] = e < 0 ? '-' : '+';
    int ae = e < 0 ? -e : e;
    out[14] = (char)('0' + ae / 10);
    out[15] = (char)('0' + ae % 10);
    out[16] = '\0';
}

int fort_e16_8_record(const double *v, int n, char *out)
{
    char f[17];
    for (int k = 0; k < n; k++) {
        fort_e16_8(v[k], f);
        memcpy(out + 16 * k, f, 16);
    }
    out[16 * n] = '\n';
    return 16 * n + 1;
}

void fort_es13_7(double v, char out[14])
{
    if (special(v, out, 13))
        return;
    char body[40];
    if (v == 0) {
        snprintf(body, sizeof body, "%s0.0000000E+00", signbit(v) ? "-" : "");
    } else {
        char dig[16];
        int e;
        sig_digits(v, 8, dig, &e);
        const char *sign = v < 0 ? "-" : "";
        if (abs(e) <= 99)
            snprintf(body, sizeof body, "%s%c.%sE%c%02d", sign, dig[0], dig + 1,
                     e < 0 ? '-' : '+', abs(e));
        else /* no room for the E: "1.0000000+100" */
            snprintf(body, sizeof body, "%s%c.%s%c%03d", sign, dig[0], dig + 1,
                     e < 0 ? '-' : '+', abs(e));
    }
    rjust(out, body, 13);
}

void fort_g15_7(float v, char out[16])
{
    if (special(v, out, 15))
        return;
    const char *sign = signbit(v) ? "-" : "";
    char body[40];
    if (v == 0) {
        snprintf(body, sizeof body, "%s0.000000", sign);
        rjust(out, body, 11);
        memcpy(out + 11, "    ", 5);
        return;
    }
    /* gfortran's G rule in the precision of the value: F with e digits
     * before the point when b(e-1) <= |v| < b(e), b(k) = 10^k (1 - 0.5e-7)
     * rounded to REAL(4), e = 0..7; E15.7 outside [b(-1), b(7)) */
    float m = fabsf(v);
    int e = -1;
    for (int k = -1; k <= 7; k++) {
        float b = (float)((k < 0 ? 0.1 : pow(10.0, k)) * (1.0 - 0.5e-7));
        if (m < b) {
            e = k;
            break;
        }
    }
    if (e >= 0) {
        char num[24];
        snprintf(num, sizeof num, "%.*f", 7 - e, (double)m);
        /* %.0f drops the point that F11.0 keeps: "9999999." */
        snprintf(body, sizeof body, "%s%s%s", sign, num, e == 7 ? "." : "");
        rjust(out, body, 11);
        memcpy(out + 11, "    ", 5);
        return;
    }
    char dig[16];
    int e10;
    sig_digits(v, 7, dig, &e10);
    int ex = e10 + 1; /* 0.ddddddd x 10^ex */
    int ae = abs(ex);
    char es = ex < 0 ? '-' : '+';
    if (ae <= 99)
        snprintf(body, sizeof body, "%s0.%sE%c%02d", sign, dig, es, ae);
    else
        snprintf(body, sizeof body, "%s0.%s%c%03d", sign, dig, es, ae);
    rjust(out, body, 15);
}

void fort_i8(long v, char out[9])
{
    char body[32];
    snprintf(body, sizeof body, "%ld", v);
    rjust(out, body, 8);
}

void fort_iw(long v, int w, char *out)
{
    char body[32];
    snprintf(body, sizeof body, "%ld", v);
    rjust(out, body, w);
}

void fort_list_int(long v, char out[13])
{
    char body[32];
    snprintf(body, sizeof body, "%ld", v);
    out[0] = ' ';
    rjust(out + 1, body, 11);
}

/* list-directed real with nsig significant digits: fixed form for 0 and
 * 0.1 <= |x| < 10^nsig, right-justified in wfix then ntrail blanks; else
 * exponent form with expw exponent digits right-justified in wexp.  The
 * field starts with one blank. */
static void list_real(double v, int nsig, int wfix, int ntrail, int wexp,
                      int expw, char *out)
{
    out[0] = ' ';
    if (special(v, out + 1, wfix + ntrail))
        return;
    const char *sign = signbit(v) ? "-" : "";
    char body[72], num[64];
    char dig[32];
    int e10 = 0;
    if (v != 0)
        sig_digits(v, nsig, dig, &e10);
    else {
        memset(dig, '0', (size_t)nsig);
        dig[nsig] = '\0';
        e10 = -1; /* zero prints as 0.000... with nsig-1 decimals */
    }
    if (v == 0 || (e10 >= -1 && e10 <= nsig - 1)) {
        if (v == 0) {
            snprintf(num, sizeof num, "0.%.*s", nsig - 1, dig);
        } else if (e10 == -1) {
            snprintf(num, sizeof num, "0.%s", dig);
        } else {
            int nint = e10 + 1;
            snprintf(num, sizeof num, "%.*s.%s", nint, dig, dig + nint);
        }
        snprintf(body, sizeof body, "%s%s", sign, num);
        rjust(out + 1, body, wfix);
        memset(out + 1 + wfix, ' ', (size_t)ntrail);
        out[1 + wfix + ntrail] = '\0';
    } else {
        snprintf(body, sizeof body, "%s%c.%sE%c%0*d", sign, dig[0], dig + 1,
                 e10 < 0 ? '-' : '+', expw, abs(e10));
        rjust(out + 1, body, wexp);
    }
}

void fort_list_real4(float v, char out[18])
{
    list_real((double)v, 9, 12, 4, 16, 2, out);
}

void fort_list_real8(double v, char out[27])
{
    list_real(v, 17, 20, 5, 25, 3, out);
}

void fort_list_char(const char *s, char *out, int outsz)
{
    snprintf(out, (size_t)outsz, " %s", s);
}
