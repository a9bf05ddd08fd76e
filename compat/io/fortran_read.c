/* fortran_read.c -- formatted real and integer input (fortran_read.h). */
#include "fortran_read.h"

#include <ctype.h>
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
        if (field[k] != ' ' && field[k] != '\t' && field[k] != '\r') {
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

int fort_read_real4(const char *field, int w, int d, float *v)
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

int fort_read_real8(const char *field, int w, int d, double *v)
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

int fort_read_int(const char *field, int w, long *v)
{
    char t[64];
    int n = 0;
    for (int k = 0; k < w && field[k] != '\0' && field[k] != '\n'; k++)
        if (field[k] != ' ' && field[k] != '\t' && field[k] != '\r') {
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
