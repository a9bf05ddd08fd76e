/* fortran_format.c -- gfortran's output layouts (fortran_format.h; spec
 * file-formats.md 1.1, 1.2).  The digits come from the C library's
 * correctly rounded conversion (%e), as in libgfortran. */
#include "fortran_format.h"

#include <math.h>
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

void fort_e16_8(double v, char out[17])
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
