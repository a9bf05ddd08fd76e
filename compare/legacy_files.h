/* legacy_files.h -- the legacy SPHysics 2D text files as numeric tables
 * (spec file-formats.md 1.1, 1.2, 2.1, 2.2, 3.1-3.5) and the Micro-SPH
 * side files of each snapshot (legacy_f/poute_microsph_2D.f): kinds
 * recognised by file name, their columns, parsing, and writers that give
 * back the exact text (gfortran E16.8, I3, I8 and REAL(4) list-directed
 * fields). */
#ifndef MSPH_LEGACY_FILES_H
#define MSPH_LEGACY_FILES_H

#include "util.h"

typedef enum {
    LF_BYTES,   /* compared as bytes, stored as bytes */
    LF_PART,    /* IPART, PART_nnnn, DETPART_nnnn, EPART: 7E16.8 rows */
    LF_ENERGY,  /* ENERGY: 7E16.8 rows */
    LF_DT,      /* DT: header line, rows of 4 list-directed REAL(4) */
    LF_RESTART, /* RESTART: (I8,E16.8,I8,E16.8) */
    LF_VORT,    /* VORT_nnnn: one E16.8 per line */
    LF_INDAT,   /* INDAT: list-directed values (stored as bytes) */
    LF_MICROSPH /* CPART_nnnn, CDETPART_nnnn, CEPART: (I3,6E16.8,I3) rows */
} lf_kind;

/* what a column holds: a REAL(4), a position that follows the run's XZ
 * kind (x, z of particle files), or an integer (compared exactly) */
typedef enum { LF_COL_REAL4, LF_COL_XZ, LF_COL_INT } lf_coltype;

#define LF_MAXCOLS 8
#define LF_HEADER_MAX 160

/* one legacy file: its text and, for the numeric kinds, its values */
typedef struct {
    lf_kind kind;
    char *bytes;      /* the text (malloc'ed, NUL-terminated) */
    long nbytes;
    int has_table;    /* 1 when v/nrows/ncols hold the parsed values */
    double *v;        /* row-major, nrows x ncols */
    long nrows;
    int ncols;
    int has_header;   /* DT: first line is a header, kept verbatim */
    char header[LF_HEADER_MAX];
} lf_file;

lf_kind lf_kind_of_name(const char *name);   /* by the last path component */
const char *lf_kind_label(lf_kind k);        /* "part", "energy", ... */
int lf_kind_from_label(const char *label, lf_kind *k); /* 0 ok, -1 unknown */
int lf_is_numeric(lf_kind k);                /* parsed in every mode */
int lf_is_table(lf_kind k);                  /* stored as a table in archives */
int lf_ncols(lf_kind k);
const char *lf_column(lf_kind k, int c);     /* column name */
lf_coltype lf_column_type(lf_kind k, int c);
int lf_is_column_name(const char *name);     /* a column of some kind */
const char *lf_row_format(lf_kind k);        /* "7E16.8", ... (archive attribute) */

/* sort key of a file name in step order (docs/compare.md "Step order") */
void lf_order_key(const char *name, int *group, long *num);

/* parses f->bytes according to f->kind into the table; label names the
 * file in the error record (its file, with the line where there is one:
 * "LABEL line N: ...").  MSPH_EINPUT on malformed text. */
int lf_parse(lf_file *f, const char *label, msph_error *e);

/* writes the text of a table (f->kind, v, nrows, ncols, header) into a
 * new buffer; MSPH_EINPUT when a value cannot be written in the layout
 * (the record names no file: the caller knows it). */
int lf_format(const lf_file *f, char **bytes, long *n, msph_error *e);

/* characters per row written by lf_format (0 for kinds without a writer) */
long lf_row_bytes(lf_kind k);

void lf_free(lf_file *f);

/* one number of a legacy text file: Fortran E/D/ES/F/I forms, the
 * exponent-letter-less form 0.10000000+101, NaN and Infinity; 0 ok */
int lf_parse_number(const char *tok, int len, double *v);

/* field writers; out receives the field and a NUL */
void lf_fmt_e16_8(double v, char out[17]);
void lf_fmt_list_real4(double v, char out[18]);

/* rounds a value parsed from a decimal text of at most 9 significant
 * digits to the float that text denotes (no double rounding) */
float lf_to_float(double v);

/* XZ kind of a run folder: precision_kind.2D (first item 4 or 8), else the
 * last non-blank line of deck.txt (1 single, 2 double).  Returns 1 and
 * sets *xz and source when found, 0 when the folder does not say. */
int lf_folder_xz(const char *dir, int *xz, char *source, int sourcesz);

/* step and time of NAME in a frames.txt text (sphysics-ref layout: lines
 * "NAME step time dt", '#' comments); 1 found, 0 not */
int lf_frames_lookup(const char *text, long n, const char *name, long *step,
                     double *time);

#endif /* MSPH_LEGACY_FILES_H */
