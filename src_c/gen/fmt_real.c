/* fmt_real.c -- a REAL(4) as left-adjusted text for messages
 * (legacy_f/gen/fmt_real.f: G15.7, adjustl, trimmed by the callers;
 * compat/io/fortran_format.h fort_g15_7). */
#include <string.h>

#include "fortran_format.h"
#include "gen_msg.h"

struct fmt_txt fmt_real(float rval)
{
    struct fmt_txt t;
    char buf[16];
    fort_g15_7(rval, buf);
    const char *p = buf;
    while (*p == ' ')
        p++;
    size_t n = strlen(p);
    while (n > 0 && p[n - 1] == ' ')
        n--;
    memcpy(t.s, p, n);
    t.s[n] = '\0';
    return t;
}
