/* msph_isnum.c -- Micro-SPH block: is the field tok[0..n-1] (no
 * separators) a value rather than comment text?  A real that gfortran's
 * list-directed READ accepts (non-finite ones included; compat
 * ld_conv_real4), or r*... with r made of 1 to 9 digits (a repeat count).
 * Fields longer than LD_TOKEN_MAX characters are not values, nor is a '/'
 * (legacy_f/gen/msph_isnum.f: for READ it would end the input). */
#include <string.h>

#include "gen_msph.h"

int msph_isnum(const char *tok, int n)
{
    float v;
    if (n < 1 || n > LD_TOKEN_MAX || memchr(tok, '/', (size_t)n) != NULL)
        return 0;
    const char *star = memchr(tok, '*', (size_t)n);
    if (star != NULL) {
        int ip = (int)(star - tok) + 1; /* 1-based, as index() */
        if (ip == 1 || ip > 10)
            return 0;
        for (int j = 0; j < ip - 1; j++)
            if (tok[j] < '0' || tok[j] > '9')
                return 0;
        return 1;
    }
    return ld_conv_real4(tok, n, &v) == 0;
}
