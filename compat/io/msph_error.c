/* msph_error.c -- the error record of the C code (msph_error.h): the C
 * twin of legacy_f/error_2D.f, which reports and stops; msph_error_set
 * records and the caller returns the status (src_c/twins.tsv). */
#include "msph_error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int msph_error_set(msph_error *e, int status, const char *file, int line,
                   const char *item, const char *fmt, ...)
{
    if (e == NULL)
        return status;
    e->status = status;
    snprintf(e->file, sizeof e->file, "%s", file ? file : "");
    e->line = line;
    snprintf(e->item, sizeof e->item, "%s", item ? item : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    va_end(ap);
    return status;
}

void msph_error_text(const msph_error *e, char *out, int outsz)
{
    char where[320] = "";
    if (e->file[0] != '\0' && e->line > 0)
        snprintf(where, sizeof where, "%s line %d: ", e->file, e->line);
    else if (e->file[0] != '\0')
        snprintf(where, sizeof where, "%s: ", e->file);
    char item[140] = "";
    if (e->item[0] != '\0' && strcmp(e->item, e->file) != 0)
        snprintf(item, sizeof item, "%s: ", e->item);
    snprintf(out, (size_t)outsz, "%s%s%s", where, item, e->msg);
}

void msph_error_format(const msph_error *e, const char *prog, char *out,
                       int outsz)
{
    char text[1024];
    msph_error_text(e, text, sizeof text);
    snprintf(out, (size_t)outsz, "%s: %s", prog, text);
}

int msph_error_exit_code(const msph_error *e)
{
    switch (e->status) {
    case MSPH_OK:
        return 0;
    case MSPH_EINPUT:
    case MSPH_ESCOPE:
        return 1;
    case MSPH_EIO:
    case MSPH_ENOENT:
    case MSPH_ENOMEM:
        return 2;
    default:
        return 3;
    }
}
