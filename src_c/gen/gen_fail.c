/* gen_fail.c -- stop of the generator on a bad or unsupported deck
 * answer or a legacy stop (legacy_f/gen/gen_fail.f; docs/decks.md 5,
 * spec deck-format.md 8).  The Fortran prints
 *   SPHYSICSgen_2D: <stdin> line N: <item>: <what is wrong>
 * and exits 1; here the record is filled (file = the deck path) and the
 * status returned, and msph prints "msph: <deck> line N: <item>: ...". */
#include <stdarg.h>
#include <stdio.h>

#include "gen_msg.h"

int gen_fail(struct gen_state *g, int status, int iline, const char *item,
             const char *fmt, ...)
{
    char what[sizeof g->err->msg];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return msph_error_set(g->err, status, g->deck, iline, item, "%s", what);
}
