/* gen_msg.h -- messages of the C generator: the error record of a stop
 * (gen_fail, gen_fail_io), the value texts used in messages (fmt_int,
 * fmt_real) and the log lines (gen_log_*).  The wording of the messages
 * is that of legacy_f/gen (docs/decks.md 5); the log follows the Fortran's
 * standard output but is not compared byte for byte. */
#ifndef MSPH_GEN_MSG_H
#define MSPH_GEN_MSG_H

#include "gen_state.h"

/* a value as text (the Fortran character*24 functions, trimmed); use
 * .s within the expression that calls them */
struct fmt_txt {
    char s[25];
};

/* fmt_int.c: integer, I24 left-adjusted */
struct fmt_txt fmt_int(int ival);

/* fmt_real.c: REAL(4), G15.7 left-adjusted */
struct fmt_txt fmt_real(float rval);

/* gen_fail.c: a bad or unsupported deck answer, or a legacy stop:
 * fills g->err (file = the deck, line iline, item) and returns status
 * (MSPH_EINPUT, MSPH_ESCOPE, MSPH_ENOMEM).  Nothing is printed and no
 * file has been written at that point. */
int gen_fail(struct gen_state *g, int status, int iline, const char *item,
             const char *fmt, ...) __attribute__((format(printf, 5, 6)));

/* gen_fail_io.c: an output file cannot be written: MSPH_EIO, file = the
 * path of that file */
int gen_fail_io(struct gen_state *g, const char *path, const char *what);

/* gen_log.c: write(6,'(A)') text */
void gen_log_a(struct gen_state *g, const char *text);

/* gen_log.c: a formatted log line (printf format, newline added) */
void gen_log_printf(struct gen_state *g, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* gen_log.c: write(6,*) item, item, ... in gfortran's list-directed layout
 * (spec file-formats.md 1.2); types: 'c' text (const char *), 'i' int,
 * 'r' REAL(4) (passed as double), 'd' REAL(8) */
void gen_log_list(struct gen_state *g, const char *types, ...);

#endif /* MSPH_GEN_MSG_H */
