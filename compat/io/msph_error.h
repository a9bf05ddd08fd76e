/* msph_error.h -- status codes and the error record of the C code.
 *
 * Library code (src_c, compat) returns a status and fills an msph_error
 * naming the file, the line and the item; only the programs' top level
 * (msph, msph-compare, the Fortran wrappers of hybrid builds) prints it
 * and exits (GSL's convention). */
#ifndef MSPH_MSPH_ERROR_H
#define MSPH_MSPH_ERROR_H

#include <stddef.h> /* NULL for the optional arguments */

enum msph_status {
    MSPH_OK = 0,
    MSPH_EINPUT = 1, /* malformed or out-of-range input (deck, INDAT, ...) */
    MSPH_ESCOPE = 2, /* a legacy option outside the supported scope */
    MSPH_ELIMIT = 3, /* a fixed (legacy) capacity exceeded */
    MSPH_EIO = 4,    /* a file cannot be opened, read or written */
    MSPH_ENOMEM = 5, /* out of memory */
    MSPH_ERUN = 6,   /* the run cannot go on (legacy stop during a run) */
    MSPH_ENOENT = 7  /* the named file is not there (a caller may take that
                      * as "missing" rather than as an error: msph-compare's
                      * file of REF that TEST lacks) */
};

typedef struct msph_error {
    int status;
    char file[256]; /* file the error is about ("" when none) */
    int line;       /* 1-based line in that file, 0 when none */
    char item[128]; /* the item (question, field, parameter), "" when none */
    char msg[512];  /* what is wrong */
} msph_error;

/* Fills *e (when e is not NULL) and returns status.  file and item may be
 * NULL; msg is a printf format. */
int msph_error_set(msph_error *e, int status, const char *file, int line,
                   const char *item, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));

/* "PROG: FILE line N: ITEM: MSG" (parts left out when empty), no newline */
void msph_error_format(const msph_error *e, const char *prog, char *out,
                       int outsz);

/* the same without "PROG: ": "FILE line N: ITEM: MSG", for a record that
 * goes into another text (a report line, a note) */
void msph_error_text(const msph_error *e, char *out, int outsz);

/* the exit status a program uses for an error record (1 for input and
 * scope errors, 2 for I/O, missing files and memory, 3 for limits and run
 * stops) */
int msph_error_exit_code(const msph_error *e);

#endif /* MSPH_MSPH_ERROR_H */
