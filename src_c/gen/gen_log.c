/* gen_log.c -- the log lines of the generator: what legacy_f/gen writes
 * on standard output with write(6,'(A)') and write(6,*) (list-directed,
 * gfortran layout of spec file-formats.md 1.2, compat/io/fortran_format.h).
 * No Fortran twin: these are the Fortran's WRITE statements.  Nothing is
 * written when the log is NULL. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fortran_format.h"
#include "gen_msg.h"

void gen_log_a(struct gen_state *g, const char *text)
{
    if (g->log != NULL)
        fprintf(g->log, "%s\n", text);
}

void gen_log_printf(struct gen_state *g, const char *fmt, ...)
{
    if (g->log == NULL)
        return;
    va_list ap;
    va_start(ap, fmt);
    vfprintf(g->log, fmt, ap);
    va_end(ap);
    fputc('\n', g->log);
}

void gen_log_list(struct gen_state *g, const char *types, ...)
{
    if (g->log == NULL)
        return;
    /* every item but a character item right after another one is
     * preceded by a blank; the numeric fields hold that blank already */
    int prev_char = 0, first = 1;
    char f[32];
    va_list ap;
    va_start(ap, types);
    for (const char *t = types; *t; t++) {
        switch (*t) {
        case 'c': {
            const char *s = va_arg(ap, const char *);
            if (first || !prev_char)
                fputc(' ', g->log);
            fputs(s, g->log);
            prev_char = 1;
            break;
        }
        case 'i':
            fort_list_int(va_arg(ap, int), f);
            fputs(f, g->log);
            prev_char = 0;
            break;
        case 'r':
            fort_list_real4((float)va_arg(ap, double), f);
            fputs(f, g->log);
            prev_char = 0;
            break;
        case 'd':
            fort_list_real8(va_arg(ap, double), f);
            fputs(f, g->log);
            prev_char = 0;
            break;
        default:
            break;
        }
        first = 0;
    }
    va_end(ap);
    fputc('\n', g->log);
}
