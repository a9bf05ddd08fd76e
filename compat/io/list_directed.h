/* list_directed.h -- gfortran's list-directed READ, as a reader object
 * over a text held in memory (spec deck-format.md 1; docs/decks.md 1).
 *
 * The C twin of the legacy_f deck reader (legacy_f/gen/deck_read.f,
 * deck_nextline.f, deck_conv.f): the same rules, the same limits and the
 * same messages, so that msph gen refuses exactly the decks that
 * SPHYSICSgen_2D refuses, naming the same line and item.  In short:
 *   - every read starts on a new record (line); a record ends at a line
 *     feed only (a CR is a blank);
 *   - values are separated by blanks, tabs, CRs, commas or semicolons;
 *     once the read has all its values the rest of the line is ignored;
 *   - a line with fewer values and nothing else continues on the next
 *     line; further text on it is taken as the next value;
 *   - r*c is r copies of c (all to targets of one type);
 *   - null values and a '/' before the last value are refused (the
 *     legacy would leave the target undefined), with gfortran 12's rules
 *     for what counts as a null value;
 *   - an integer target refuses a decimal point or exponent; a REAL*4
 *     target is rounded directly from the decimal text (strtof), a REAL*8
 *     one with strtod; exponent letters E, D, Q (either case), or a sign
 *     right after the digits; non-finite values are refused;
 *   - a record longer than LD_LINE_MAX characters is cut there, an error
 *     only when the values are not complete within it; a value longer
 *     than LD_TOKEN_MAX characters is refused.
 * Used by the C generator for the deck; meant for the solver's
 * list-directed files too (INDAT etc., one value per record: ld_read_int,
 * ld_read_real4, ld_read_real8).
 *
 * Errors: the functions return MSPH_OK or MSPH_EINPUT (bad or missing
 * value) and fill the msph_error with the reader's file name, the line
 * and the item being read; they print nothing. */
#ifndef MSPH_LIST_DIRECTED_H
#define MSPH_LIST_DIRECTED_H

#include "msph_error.h"

#define LD_MAX_VALUES 8  /* values of one read (max_dk) */
#define LD_LINE_MAX 4096 /* characters of a record kept (len_dk) */
#define LD_TOKEN_MAX 256 /* characters of one value */

typedef struct ld_reader {
    const char *text; /* the whole file (not NUL-terminated) */
    long size;        /* its length in bytes */
    long next;        /* offset of the next record */
    const char *file; /* name used in messages */
    int lineno;       /* number of the current record, 0 before the first */
    const char *line; /* current record (its first len bytes) */
    int len;          /* its length, at most LD_LINE_MAX */
    int trunc;        /* 1 when the record was longer than LD_LINE_MAX */
    int pos;          /* 0-based position in the record */
    /* results of the last ld_read, value j = 0 .. len(types)-1 */
    int vi[LD_MAX_VALUES];    /* type 'I' */
    float vr[LD_MAX_VALUES];  /* type 'R' */
    double vd[LD_MAX_VALUES]; /* type 'D' */
    int ln[LD_MAX_VALUES];    /* line that held value j */
} ld_reader;

/* A reader over text[0..size-1]; file names it in messages.  Neither is
 * copied: both must outlive the reader. */
void ld_init(ld_reader *rd, const char *text, long size, const char *file);

/* The next record (up to a line feed; one longer than LD_LINE_MAX is cut,
 * rd->trunc) becomes the current line: 0, or 1 at the end of the text
 * (nothing changes then). */
int ld_next_record(ld_reader *rd);

/* "" or the hint of the end-of-input messages when the current record
 * holds a CR followed by more text (a deck with CR-only line ends is one
 * record) */
const char *ld_cr_hint(const ld_reader *rd);

/* One list-directed READ of strlen(types) values (at most LD_MAX_VALUES),
 * types[j] = 'I' (INTEGER), 'R' (REAL*4) or 'D' (REAL*8), starting on the
 * next record.  item names the answer in messages. */
int ld_read(ld_reader *rd, const char *types, const char *item, msph_error *e);

/* one value read by ld_read (the solver's one-value-per-line files) */
int ld_read_int(ld_reader *rd, const char *item, int *v, msph_error *e);
int ld_read_real4(ld_reader *rd, const char *item, float *v, msph_error *e);
int ld_read_real8(ld_reader *rd, const char *item, double *v, msph_error *e);

/* Conversion of one value (t[0..n-1], no separators) as gfortran's
 * list-directed READ does it: 0 = converted, 1 = not a valid value of
 * that type (for integers also: out of range).  Non-finite reals (inf,
 * nan, overflow) are converted; the caller decides. */
int ld_conv_int(const char *t, int n, int *v);
int ld_conv_real4(const char *t, int n, float *v);
int ld_conv_real8(const char *t, int n, double *v);

/* One value of a READ (deck_conv): val[0..lv-1] (no separators, no
 * repeat count) converted to type 'I', 'R' or 'D' into rd->vi / vr / vd
 * [j - 1], its line into rd->ln[j - 1]; an error names "value j of nval
 * ('val')", or "value j ('val')" when nval is 0 (the Micro-SPH block).
 * Refused: '*', more than LD_TOKEN_MAX characters, a decimal point or
 * exponent in an integer, non-finite reals. */
int ld_conv_value(ld_reader *rd, char type, const char *val, int lv, int j,
                  int nval, const char *item, msph_error *e);

/* Reads the file at path whole into a new buffer (*text, free() it; a NUL
 * is added after the *size bytes).  MSPH_EIO with a message naming path
 * when it cannot be read, MSPH_ENOMEM. */
int ld_load_file(const char *path, char **text, long *size, msph_error *e);

#endif /* MSPH_LIST_DIRECTED_H */
