/* legacy_files.c -- readers and writers of the legacy SPHysics 2D text
 * files (spec file-formats.md 1.1 E16.8 and I8, 1.2 gfortran list-directed
 * REAL(4), 2.1 INDAT, 2.2/3.1 particle files, 3.2 VORT, 3.3 DT, 3.4 ENERGY,
 * 3.5 RESTART) and the Micro-SPH side files CPART_nnnn, CDETPART_nnnn,
 * CEPART (legacy_f/poute_microsph_2D.f), as one table of kinds and
 * columns; the XZ kind of a run folder (file-formats.md 5) and the
 * frames.txt of ../shared/sphysics-ref.  See legacy_files.h. */
#define _POSIX_C_SOURCE 200809L

#include "legacy_files.h"

#include "fortran_format.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------ kinds */

/* the field a column is written in */
typedef enum { FLD_NONE, FLD_E16_8, FLD_I3, FLD_I8, FLD_LIST_REAL4 } fld;

typedef struct {
    const char *name;
    lf_coltype type;
    fld field;
} coldef;

#define R4(n) {n, LF_COL_REAL4, FLD_E16_8}
static const coldef part_cols[] = {{"x", LF_COL_XZ, FLD_E16_8},
                                   {"z", LF_COL_XZ, FLD_E16_8},
                                   R4("u"), R4("w"), R4("rho"), R4("p"),
                                   R4("m")};
static const coldef energy_cols[] = {R4("time"),   R4("ekin_f"), R4("epot_f"),
                                     R4("eth_f"),  R4("ekin_b"), R4("epot_b"),
                                     R4("eth_b")};
static const coldef dt_cols[] = {{"time", LF_COL_REAL4, FLD_LIST_REAL4},
                                 {"dt1", LF_COL_REAL4, FLD_LIST_REAL4},
                                 {"dt2", LF_COL_REAL4, FLD_LIST_REAL4},
                                 {"dt_new", LF_COL_REAL4, FLD_LIST_REAL4}};
static const coldef restart_cols[] = {{"itime", LF_COL_INT, FLD_I8},
                                      R4("time"),
                                      {"ngrab", LF_COL_INT, FLD_I8},
                                      R4("dt")};
static const coldef vort_cols[] = {R4("vort")};
static const coldef indat_cols[] = {{"value", LF_COL_REAL4, FLD_NONE}};
/* Micro-SPH side files (legacy_f/poute_microsph_2D.f): (I3,6E16.8,I3),
 * every real REAL*4 whatever the XZ kind */
static const coldef microsph_cols[] = {{"phase", LF_COL_INT, FLD_I3},
                                       R4("colour"), R4("nabs"), R4("nx"),
                                       R4("nz"),     R4("curv"), R4("fabs"),
                                       {"label", LF_COL_INT, FLD_I3}};
#undef R4

typedef struct {
    const char *label;   /* kind attribute of archives, JSON "kind" */
    int ncols;
    const coldef *cols;
    const char *format;  /* row format attribute of archives */
} kinddef;

#define KIND(label, cols, format)                                          \
    {label, (int)(sizeof cols / sizeof cols[0]), cols, format}
static const kinddef kinds[] = {
    [LF_BYTES] = {"bytes", 0, NULL, ""},
    [LF_PART] = KIND("part", part_cols, "7E16.8"),
    [LF_ENERGY] = KIND("energy", energy_cols, "7E16.8"),
    [LF_DT] = KIND("dt", dt_cols,
                   "4 list-directed REAL(4) (17 characters each)"),
    [LF_RESTART] = KIND("restart", restart_cols, "I8,E16.8,I8,E16.8"),
    [LF_VORT] = KIND("vort", vort_cols, "E16.8"),
    [LF_INDAT] = KIND("indat", indat_cols, ""),
    [LF_MICROSPH] = KIND("microsph", microsph_cols, "I3,6E16.8,I3"),
};
#undef KIND
#define NKINDS ((int)(sizeof kinds / sizeof kinds[0]))

static const kinddef *kind_def(lf_kind k)
{
    return (int)k >= 0 && (int)k < NKINDS ? &kinds[k] : &kinds[LF_BYTES];
}

/* file names: exact, or a prefix followed by the output counter; group
 * and sub give the step order (a counted file sorts by its number, then
 * by sub: VORT_ and CPART_ after the PART_ of the same number) */
typedef struct {
    const char *name;
    int counted;
    lf_kind kind;
    int group, sub;
} name_rule;

static const name_rule name_rules[] = {
    {"INDAT", 0, LF_INDAT, 0, 0},       {"IPART", 0, LF_PART, 1, 0},
    {"PART_", 1, LF_PART, 2, 0},        {"VORT_", 1, LF_VORT, 2, 1},
    {"CPART_", 1, LF_MICROSPH, 2, 2},   {"DETPART_", 1, LF_PART, 3, 0},
    {"CDETPART_", 1, LF_MICROSPH, 3, 1}, {"EPART", 0, LF_PART, 4, 0},
    {"CEPART", 0, LF_MICROSPH, 4, 1},   {"DT", 0, LF_DT, 5, 0},
    {"ENERGY", 0, LF_ENERGY, 6, 0},     {"RESTART", 0, LF_RESTART, 7, 0},
};
#define NSUB 3 /* values of name_rule.sub */

static int is_digit(char c) { return c >= '0' && c <= '9'; }

/* the output counter of PART_/DETPART_/VORT_ names: digits, or the
 * asterisks of an I4.4 overflow */
static int is_counter(const char *s)
{
    if (!*s)
        return 0;
    for (; *s; s++)
        if (!is_digit(*s) && *s != '*')
            return 0;
    return 1;
}

/* the rule for a base name, NULL for none */
static const name_rule *rule_of(const char *b)
{
    for (int i = 0; i < (int)(sizeof name_rules / sizeof name_rules[0]); i++) {
        const name_rule *r = &name_rules[i];
        size_t n = strlen(r->name);
        if (r->counted ? !strncmp(b, r->name, n) && is_counter(b + n)
                       : !strcmp(b, r->name))
            return r;
    }
    return NULL;
}

lf_kind lf_kind_of_name(const char *name)
{
    const name_rule *r = rule_of(util_basename(name));
    return r ? r->kind : LF_BYTES;
}

const char *lf_kind_label(lf_kind k) { return kind_def(k)->label; }

int lf_kind_from_label(const char *label, lf_kind *k)
{
    for (int i = 0; i < NKINDS; i++)
        if (!strcmp(label, kinds[i].label)) {
            *k = (lf_kind)i;
            return 0;
        }
    return -1;
}

int lf_is_numeric(lf_kind k) { return kind_def(k)->ncols > 0; }

int lf_is_table(lf_kind k) { return lf_row_bytes(k) > 0; }

int lf_ncols(lf_kind k) { return kind_def(k)->ncols; }

const char *lf_column(lf_kind k, int c)
{
    if (c < 0 || c >= lf_ncols(k))
        return "?";
    return kind_def(k)->cols[c].name;
}

lf_coltype lf_column_type(lf_kind k, int c)
{
    if (c < 0 || c >= lf_ncols(k))
        return LF_COL_REAL4;
    return kind_def(k)->cols[c].type;
}

int lf_is_column_name(const char *name)
{
    for (int k = 0; k < NKINDS; k++)
        for (int c = 0; c < kinds[k].ncols; c++)
            if (!strcmp(name, kinds[k].cols[c].name))
                return 1;
    return 0;
}

const char *lf_row_format(lf_kind k) { return kind_def(k)->format; }

void lf_order_key(const char *name, int *group, long *num)
{
    *num = 0;
    if (strchr(name, '/')) { /* files of sub-folders come last */
        *group = 20;
        return;
    }
    const name_rule *r = rule_of(name);
    *group = r ? r->group : 10;
    if (!r)
        return;
    long v = 0;
    if (r->counted)
        for (const char *s = name + strlen(r->name); *s; s++)
            v = is_digit(*s) ? (v < 100000000 ? 10 * v + (*s - '0') : v)
                             : 999999999; /* PART_**** after all others */
    *num = NSUB * v + r->sub;
}

/* ------------------------------------------------------------ numbers */

static int ieq(const char *a, int n, const char *b)
{
    if ((int)strlen(b) != n)
        return 0;
    for (int i = 0; i < n; i++) {
        char c = a[i];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c != b[i])
            return 0;
    }
    return 1;
}

int lf_parse_number(const char *t, int len, double *v)
{
    char buf[96];
    int i = 0, k = 0, nd = 0;
    if (len <= 0 || len > 64)
        return -1;
    if (t[0] == '+' || t[0] == '-')
        buf[k++] = t[i++];
    int neg = (t[0] == '-');
    if (ieq(t + i, len - i, "nan")) {
        *v = neg ? -NAN : NAN;
        return 0;
    }
    if (ieq(t + i, len - i, "inf") || ieq(t + i, len - i, "infinity")) {
        *v = neg ? -INFINITY : INFINITY;
        return 0;
    }
    while (i < len && is_digit(t[i])) {
        buf[k++] = t[i++];
        nd++;
    }
    if (i < len && t[i] == '.') {
        buf[k++] = t[i++];
        while (i < len && is_digit(t[i])) {
            buf[k++] = t[i++];
            nd++;
        }
    }
    if (nd == 0)
        return -1;
    if (i < len) {
        char c = t[i];
        if (c == 'e' || c == 'E' || c == 'd' || c == 'D')
            i++;
        else if (c != '+' && c != '-')
            return -1;
        buf[k++] = 'e';
        if (i < len && (t[i] == '+' || t[i] == '-'))
            buf[k++] = t[i++];
        int ne = 0;
        while (i < len && is_digit(t[i])) {
            buf[k++] = t[i++];
            ne++;
        }
        if (ne == 0)
            return -1;
    }
    if (i != len)
        return -1;
    buf[k] = '\0';
    *v = strtod(buf, NULL);
    return 0;
}

float lf_to_float(double v)
{
    float f = (float)v;
    if (!isfinite(v) || (double)f == v || fabs(v) > FLT_MAX)
        return f;
    float lo = f, hi = f;
    if ((double)f < v)
        hi = nextafterf(f, INFINITY);
    else
        lo = nextafterf(f, -INFINITY);
    if ((double)hi - v == v - (double)lo) {
        /* v is exactly half-way between two floats: the decimal it came
         * from lies on one side; at 9 digits it prints back unchanged */
        char b[40];
        snprintf(b, sizeof b, "%.8e", v);
        f = strtof(b, NULL);
    }
    return f;
}

/* ------------------------------------------------------------ writers */

/* the field writers are compat/io/fortran_format's (gfortran's layouts) */
void lf_fmt_e16_8(double v, char out[17])
{
    fort_e16_8(v, out);
}

void lf_fmt_list_real4(double v, char out[18])
{
    fort_list_real4(lf_to_float(v), out);
}

static int fld_width(fld f)
{
    switch (f) {
    case FLD_E16_8: return 16;
    case FLD_I3: return 3;
    case FLD_I8: return 8;
    case FLD_LIST_REAL4: return 17;
    default: return 0;
    }
}

/* Iw of an integer-valued table entry; -1 if the value is not an integer
 * or does not fit in w characters */
static int fmt_int(double v, int w, char *out)
{
    double top = pow(10.0, w);
    if (!(v == floor(v)) || v >= top || v <= -top / 10)
        return -1;
    fort_iw((long)v, w, out);
    return 0;
}

/* one field of a row: w characters into out (plus a NUL); -1 when the
 * value cannot be written in the field */
static int fmt_field(fld f, double v, char *out)
{
    switch (f) {
    case FLD_E16_8: lf_fmt_e16_8(v, out); return 0;
    case FLD_LIST_REAL4: lf_fmt_list_real4(v, out); return 0;
    case FLD_I3:
    case FLD_I8: return fmt_int(v, fld_width(f), out);
    default: return -1;
    }
}

/* ------------------------------------------------------------ parsing */

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/* next whitespace-separated token of [p, end); 0 when none */
static int next_token(const char **p, const char *end, const char **tok,
                      int *len)
{
    const char *s = *p;
    while (s < end && is_space(*s))
        s++;
    if (s >= end) {
        *p = s;
        return 0;
    }
    const char *t = s;
    while (s < end && !is_space(*s))
        s++;
    *tok = t;
    *len = (int)(s - t);
    *p = s;
    return 1;
}

static int bad_number(const char *label, long line, const char *tok, int len,
                      msph_error *e)
{
    char q[200];
    util_quote(tok, len, q, sizeof q);
    return msph_error_set(e, MSPH_EINPUT, label, (int)line, NULL,
                          "%s is not a number", q);
}

/* a row in the production layout: the line is exactly the row's width
 * and every field holds one number.  Needed where fields touch (an I3 of
 * 100 after an E16.8); gives what the tokens give wherever those work.
 * 0 when it applies, -1 otherwise. */
static int parse_fields(lf_kind k, const char *p, const char *eol,
                        double *row)
{
    const kinddef *d = kind_def(k);
    if (lf_row_bytes(k) == 0 || eol - p != lf_row_bytes(k) - 1)
        return -1;
    for (int c = 0; c < d->ncols; c++) {
        int w = fld_width(d->cols[c].field);
        const char *q = p, *tok, *t2;
        int len, l2;
        if (!next_token(&q, p + w, &tok, &len) ||
            next_token(&q, p + w, &t2, &l2) ||
            lf_parse_number(tok, len, &row[c]) != 0)
            return -1;
        p += w;
    }
    return 0;
}

int lf_parse(lf_file *f, const char *label, msph_error *e)
{
    lf_kind k = f->kind;
    int ncols = lf_ncols(k);
    const char *b = f->bytes, *end = f->bytes + f->nbytes;
    long nlines = 0;
    f->has_table = 0;
    f->has_header = 0;
    f->header[0] = '\0';
    f->nrows = 0;
    f->ncols = ncols;
    free(f->v);
    f->v = NULL;
    if (ncols == 0)
        return msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                              "not a numeric legacy file");
    for (const char *s = b; s < end; s++)
        nlines += (*s == '\n');
    if (f->nbytes > 0 && end[-1] != '\n')
        return msph_error_set(e, MSPH_EINPUT, label, (int)(nlines + 1), NULL,
                              "incomplete last line (the file ends without "
                              "an end of line)");
    long cap = (k == LF_INDAT) ? f->nbytes / 2 + 1 : nlines + 1;
    f->v = malloc((long)sizeof(double) * cap * ncols);
    if (!f->v)
        return msph_error_set(e, MSPH_ENOMEM, label, 0, NULL, "out of memory");
    long line = 0, row = 0;
    const char *p = b;
    while (p < end) {
        const char *eol = memchr(p, '\n', end - p);
        const char *q = p, *tok;
        int len;
        line++;
        if (line == 1 && k == LF_DT) {
            double dummy;
            const char *q2 = p;
            if (next_token(&q2, eol, &tok, &len) &&
                lf_parse_number(tok, len, &dummy) != 0) {
                if (eol - p >= LF_HEADER_MAX)
                    return msph_error_set(e, MSPH_EINPUT, label, 1, NULL,
                                          "header line too long");
                memcpy(f->header, p, eol - p);
                f->header[eol - p] = '\0';
                f->has_header = 1;
                p = eol + 1;
                continue;
            }
        }
        if (k == LF_INDAT) {
            while (next_token(&q, eol, &tok, &len)) {
                if (lf_parse_number(tok, len, &f->v[row]) != 0)
                    return bad_number(label, line, tok, len, e);
                row++;
            }
        } else {
            double *v = &f->v[row * ncols];
            if (parse_fields(k, p, eol, v) != 0) {
                int c = 0;
                while (next_token(&q, eol, &tok, &len)) {
                    if (c < ncols && lf_parse_number(tok, len, &v[c]) != 0)
                        return bad_number(label, line, tok, len, e);
                    c++;
                }
                if (c != ncols)
                    return msph_error_set(e, MSPH_EINPUT, label, (int)line,
                                          NULL, "%d number%s where a %s file "
                                          "has %d per line", c,
                                          c == 1 ? "" : "s", lf_kind_label(k),
                                          ncols);
            }
            for (int c = 0; c < ncols; c++)
                if (lf_column_type(k, c) == LF_COL_INT &&
                    !(isfinite(v[c]) && v[c] == floor(v[c])))
                    return msph_error_set(e, MSPH_EINPUT, label, (int)line,
                                          NULL, "%.9g in column %s is not an "
                                          "integer", v[c], lf_column(k, c));
            row++;
        }
        p = eol + 1;
    }
    if (k == LF_INDAT && row == 0)
        return msph_error_set(e, MSPH_EINPUT, label, 0, NULL, "no values");
    f->nrows = row;
    f->has_table = 1;
    return MSPH_OK;
}

long lf_row_bytes(lf_kind k)
{
    const kinddef *d = kind_def(k);
    long n = 1; /* the end of line */
    for (int c = 0; c < d->ncols; c++) {
        int w = fld_width(d->cols[c].field);
        if (w == 0)
            return 0;
        n += w;
    }
    return d->ncols > 0 ? n : 0;
}

int lf_format(const lf_file *f, char **bytes, long *n, msph_error *e)
{
    lf_kind k = f->kind;
    const kinddef *d = kind_def(k);
    long per_line = lf_row_bytes(k);
    if (per_line == 0)
        return msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                              "no text writer for %s files", lf_kind_label(k));
    if (f->ncols != lf_ncols(k))
        return msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                              "%s table with %d columns instead of %d",
                              lf_kind_label(k), f->ncols, lf_ncols(k));
    long hl = f->has_header ? (long)strlen(f->header) + 1 : 0;
    long size = hl + per_line * f->nrows;
    char *out = malloc(size + 1);
    if (!out)
        return msph_error_set(e, MSPH_ENOMEM, NULL, 0, NULL, "out of memory");
    char *o = out;
    if (hl) {
        memcpy(o, f->header, hl - 1);
        o[hl - 1] = '\n';
        o += hl;
    }
    for (long r = 0; r < f->nrows; r++) {
        const double *v = f->v + r * f->ncols;
        for (int c = 0; c < f->ncols; c++) {
            char fld[20];
            int w = fld_width(d->cols[c].field);
            if (fmt_field(d->cols[c].field, v[c], fld) != 0) {
                free(out);
                return msph_error_set(e, MSPH_EINPUT, NULL, 0, NULL,
                                      "row %ld: %s = %g is not an I%d integer",
                                      r + 1, d->cols[c].name, v[c], w);
            }
            memcpy(o, fld, w);
            o += w;
        }
        *o++ = '\n';
    }
    *o = '\0';
    *bytes = out;
    *n = size;
    return MSPH_OK;
}

void lf_free(lf_file *f)
{
    free(f->bytes);
    free(f->v);
    f->bytes = NULL;
    f->v = NULL;
    f->nbytes = f->nrows = 0;
    f->has_table = 0;
}

/* ------------------------------------------------------------ folders */

/* first token of a line: the characters up to a blank, tab or comma */
static int first_token(const char *s, const char *end, char *out, int outsz)
{
    while (s < end && is_space(*s))
        s++;
    int k = 0;
    while (s < end && !is_space(*s) && *s != ',' && *s != '\n' &&
           k < outsz - 1)
        out[k++] = *s++;
    out[k] = '\0';
    return k;
}

int lf_folder_xz(const char *dir, int *xz, char *source, int sourcesz)
{
    char path[4200], tok[32];
    char *b;
    long n;
    msph_error e;
    snprintf(path, sizeof path, "%s/precision_kind.2D", dir);
    if (util_read_file(path, &b, &n, &e) == MSPH_OK) {
        first_token(b, b + n, tok, sizeof tok);
        free(b);
        if (!strcmp(tok, "4") || !strcmp(tok, "8")) {
            *xz = tok[0] - '0';
            snprintf(source, sourcesz, "precision_kind.2D");
            return 1;
        }
    }
    snprintf(path, sizeof path, "%s/deck.txt", dir);
    if (util_read_file(path, &b, &n, &e) == MSPH_OK) {
        const char *last = NULL, *p = b, *end = b + n;
        while (p < end) {
            const char *eol = memchr(p, '\n', end - p);
            if (!eol)
                eol = end;
            for (const char *s = p; s < eol; s++)
                if (!is_space(*s)) {
                    last = p;
                    break;
                }
            p = eol + 1;
        }
        tok[0] = '\0';
        if (last)
            first_token(last, end, tok, sizeof tok);
        free(b);
        if (!strcmp(tok, "1") || !strcmp(tok, "2")) {
            *xz = tok[0] == '1' ? 4 : 8;
            snprintf(source, sourcesz, "deck.txt");
            return 1;
        }
    }
    return 0;
}

int lf_frames_lookup(const char *text, long n, const char *name, long *step,
                     double *time)
{
    const char *p = text, *end = text + n;
    while (p < end) {
        const char *eol = memchr(p, '\n', end - p);
        if (!eol)
            eol = end;
        const char *q = p, *tok;
        int len;
        if (next_token(&q, eol, &tok, &len) && tok[0] != '#' &&
            len == (int)strlen(name) && !strncmp(tok, name, len)) {
            double s, t;
            const char *t1, *t2;
            int l1, l2;
            if (next_token(&q, eol, &t1, &l1) && next_token(&q, eol, &t2, &l2) &&
                lf_parse_number(t1, l1, &s) == 0 &&
                lf_parse_number(t2, l2, &t) == 0 && s == floor(s) &&
                fabs(s) < 1e15) {
                *step = (long)s;
                *time = t;
                return 1;
            }
            return 0;
        }
        p = eol + 1;
    }
    return 0;
}
