/* fortran_read.c -- formatted real and integer input (fortran_read.h;
 * spec file-formats.md 2.2).  The reference path rewrites the field for
 * strtof/strtod (normalise); a fast path (quick_decimal) reads the plain
 * fields the legacy writes itself and converts them exactly where that is
 * provably the correctly rounded result, else it leaves the field to the
 * reference. */
#include "fortran_read.h"

#include <ctype.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the field without blanks, rewritten as "[-]digits.digitsE[-]exp" for
 * strtof/strtod; 0 = ok, 1 = not a number, 2 = zero (a blank field, or a
 * sign or point without digits) */
static int normalise(const char *field, int w, int d, char *out, int outsz)
{
    char t[128];
    int n = 0;
    for (int k = 0; k < w && field[k] != '\0' && field[k] != '\n'; k++)
        if (field[k] == '\t' || field[k] == '\r') {
            return 1; /* gfortran refuses them inside a field (issue 17) */
        } else if (field[k] != ' ') {
            if (n >= (int)sizeof t - 1)
                return 1;
            t[n++] = field[k];
        }
    t[n] = '\0';
    if (n == 0)
        return 2;
    int p = 0;
    char sign = 0;
    if (t[p] == '+' || t[p] == '-')
        sign = t[p++];
    char mant[96];
    int nm = 0, ndig = 0, point = 0;
    while (isdigit((unsigned char)t[p]) || t[p] == '.') {
        if (t[p] == '.') {
            if (point)
                return 1;
            point = 1;
        } else {
            ndig++;
        }
        if (nm >= (int)sizeof mant - 1)
            return 1;
        mant[nm++] = t[p++];
    }
    mant[nm] = '\0';
    if (ndig == 0)
        return t[p] == '\0' ? 2 : 1; /* "+" or "." alone reads as 0 */
    long ex = 0;
    if (t[p] != '\0') {
        if (strchr("EeDdQq", t[p]) != NULL)
            p++;
        else if (t[p] != '+' && t[p] != '-')
            return 1;
        int esign = 1;
        if (t[p] == '+' || t[p] == '-')
            esign = t[p++] == '-' ? -1 : 1;
        if (!isdigit((unsigned char)t[p]))
            return 1;
        while (isdigit((unsigned char)t[p])) {
            if (ex < 100000)
                ex = ex * 10 + (t[p] - '0');
            p++;
        }
        if (t[p] != '\0')
            return 1;
        ex *= esign;
    }
    if (!point)
        ex -= d; /* d implied decimals */
    snprintf(out, (size_t)outsz, "%s%se%ld", sign == '-' ? "-" : "", mant, ex);
    return 0;
}

int fort_read_real4_ref(const char *field, int w, int d, float *v)
{
    char s[160];
    int r = normalise(field, w, d, s, sizeof s);
    if (r == 2) {
        *v = 0.0f;
        return 0;
    }
    if (r != 0)
        return 1;
    *v = strtof(s, NULL);
    return 0;
}

int fort_read_real8_ref(const char *field, int w, int d, double *v)
{
    char s[160];
    int r = normalise(field, w, d, s, sizeof s);
    if (r == 2) {
        *v = 0.0;
        return 0;
    }
    if (r != 0)
        return 1;
    *v = strtod(s, NULL);
    return 0;
}

/* -- the fast path.
 *
 * The canonical E16.8 text that gfortran and fort_e16_8 write,
 * "  0.ddddddddE+xx" or " -0.ddddddddE-xx", read at fixed columns (the
 * common case of quick_decimal, with the same result); 0 = read, 1 = not
 * this layout */
static int e16_8_layout(const char *f, uint64_t *m, int *q, int *neg)
{
    /* the columns in order, so that a field ending early (a NUL) is left
     * at its end */
    if (f[0] != ' ' || (f[1] != ' ' && f[1] != '-') || f[2] != '0' ||
        f[3] != '.')
        return 1;
    uint32_t mant = 0;
    for (int k = 4; k < 12; k++) {
        unsigned c = (unsigned)(f[k] - '0');
        if (c > 9)
            return 1;
        mant = mant * 10u + c;
    }
    if (f[12] != 'E' || (f[13] != '+' && f[13] != '-'))
        return 1;
    unsigned e1 = (unsigned)(f[14] - '0');
    if (e1 > 9)
        return 1;
    unsigned e0 = (unsigned)(f[15] - '0');
    if (e0 > 9)
        return 1;
    int ex = (int)(e1 * 10u + e0);
    *m = mant;
    *q = (f[13] == '-' ? -ex : ex) - 8;
    *neg = f[1] == '-';
    return 0;
}

/* The fields the fast path takes: fields of the form
 *   blanks [sign] digits [. digits] [(E|e) [sign] digits | sign digits] blanks
 * (the field may end early at a NUL or newline, as in normalise) with at
 * least one mantissa digit, at most 19 significant ones and at most 4
 * exponent digits; everything else (blanks inside, tabs, D or Q exponents,
 * a lone sign, junk) goes to the reference, which then accepts or refuses
 * it exactly as before.  The value is m x 10^q with m the integer of the
 * mantissa digits. */
static int quick_decimal(const char *f, int w, int d, uint64_t *m, int *q,
                         int *neg)
{
    if (w == 16 && e16_8_layout(f, m, q, neg) == 0)
        return 0;
    int p = 0;
    while (p < w && f[p] == ' ')
        p++;
    *neg = 0;
    if (p < w && (f[p] == '+' || f[p] == '-'))
        *neg = f[p++] == '-';
    uint64_t mant = 0;
    int nsig = 0, ndig = 0, nfrac = 0, point = 0;
    for (; p < w; p++) {
        char c = f[p];
        if (c >= '0' && c <= '9') {
            ndig++;
            nfrac += point;
            if (mant != 0 || c != '0') {
                if (++nsig > 19)
                    return 1;
                mant = mant * 10u + (uint64_t)(c - '0');
            }
        } else if (c == '.' && !point) {
            point = 1;
        } else {
            break;
        }
    }
    if (ndig == 0)
        return 1;
    int ex = 0;
    if (p < w && (f[p] == 'E' || f[p] == 'e' || f[p] == '+' || f[p] == '-')) {
        if (f[p] == 'E' || f[p] == 'e')
            p++;
        int eneg = 0;
        if (p < w && (f[p] == '+' || f[p] == '-'))
            eneg = f[p++] == '-';
        int nex = 0;
        for (; p < w && f[p] >= '0' && f[p] <= '9'; p++) {
            if (++nex > 4)
                return 1;
            ex = ex * 10 + (f[p] - '0');
        }
        if (nex == 0)
            return 1;
        if (eneg)
            ex = -ex;
    }
    for (; p < w && f[p] != '\0' && f[p] != '\n'; p++)
        if (f[p] != ' ')
            return 1;
    *m = mant;
    *q = ex - nfrac - (point ? 0 : d);
    return 0;
}

/* 10^0 .. 10^22, exact in double */
static const double pow10_exact[23] = {
    1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/* m x 10^q correctly rounded to double when m <= 2^53 and |q| <= 22: m and
 * 10^|q| are exact doubles, so the one product or quotient is the
 * correctly rounded value (Clinger's fast path); 0 = done, 1 = not */
static int quick_double(const char *field, int w, int d, double *v)
{
    uint64_t m;
    int q, neg;
    if (quick_decimal(field, w, d, &m, &q, &neg) != 0)
        return 1;
    double x;
    if (m == 0)
        x = 0.0;
    else if (m > (UINT64_C(1) << 53) || q > 22 || q < -22)
        return 1;
    else
        x = q >= 0 ? (double)m * pow10_exact[q] : (double)m / pow10_exact[-q];
    *v = neg ? -x : x;
    return 0;
}

int fort_read_real8_quick(const char *field, int w, int d, double *v)
{
    return quick_double(field, w, d, v);
}

/* the float: the correctly rounded double x rounded again to float is the
 * correctly rounded float of the decimal unless x lies exactly halfway
 * between two floats (then the decimal may be on either side of x); such x,
 * and x outside the normal float range, go to strtof */
int fort_read_real4_quick(const char *field, int w, int d, float *v)
{
    double x;
    if (quick_double(field, w, d, &x) != 0)
        return 1;
    double a = fabs(x);
    if (a != 0.0) {
        if (a < FLT_MIN || a > FLT_MAX)
            return 1;
        uint64_t bits;
        memcpy(&bits, &x, sizeof bits);
        /* float keeps 23 of the double's 52 fraction bits: halfway means
         * the 29 dropped bits are exactly 1000...0 */
        if ((bits & ((UINT64_C(1) << 29) - 1)) == (UINT64_C(1) << 28))
            return 1;
    }
    *v = (float)x;
    return 0;
}

int fort_read_real4(const char *field, int w, int d, float *v)
{
    if (fort_read_real4_quick(field, w, d, v) == 0)
        return 0;
    return fort_read_real4_ref(field, w, d, v);
}

int fort_read_real8(const char *field, int w, int d, double *v)
{
    if (fort_read_real8_quick(field, w, d, v) == 0)
        return 0;
    return fort_read_real8_ref(field, w, d, v);
}

int fort_read_int(const char *field, int w, long *v)
{
    char t[64];
    int n = 0;
    for (int k = 0; k < w && field[k] != '\0' && field[k] != '\n'; k++)
        if (field[k] == '\t' || field[k] == '\r') {
            return 1; /* gfortran refuses them inside a field (issue 17) */
        } else if (field[k] != ' ') {
            if (n >= (int)sizeof t - 1)
                return 1;
            t[n++] = field[k];
        }
    t[n] = '\0';
    if (n == 0) {
        *v = 0;
        return 0;
    }
    int p = (t[0] == '+' || t[0] == '-') ? 1 : 0;
    if (t[p] == '\0')
        return 1;
    for (int k = p; t[k] != '\0'; k++)
        if (!isdigit((unsigned char)t[k]))
            return 1;
    *v = strtol(t, NULL, 10);
    return 0;
}
