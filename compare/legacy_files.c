/* legacy_files.c -- readers and writers of the legacy SPHysics 2D text
 * files (spec file-formats.md 1.1 E16.8 and I8, 1.2 gfortran list-directed
 * REAL(4), 2.1 INDAT, 2.2/3.1 particle files, 3.2 VORT, 3.3 DT, 3.4 ENERGY,
 * 3.5 RESTART), the XZ kind of a run folder (file-formats.md 5) and the
 * frames.txt of ../shared/sphysics-ref.  See legacy_files.h. */
#define _POSIX_C_SOURCE 200809L

#include "legacy_files.h"

#include "fortran_format.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const part_cols[] = {"x", "z", "u", "w", "rho", "p", "m"};
static const char *const energy_cols[] = {"time",   "ekin_f", "epot_f",
                                          "eth_f",  "ekin_b", "epot_b",
                                          "eth_b"};
static const char *const dt_cols[] = {"time", "dt1", "dt2", "dt_new"};
static const char *const restart_cols[] = {"itime", "time", "ngrab", "dt"};
static const char *const vort_cols[] = {"vort"};
static const char *const indat_cols[] = {"value"};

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

lf_kind lf_kind_of_name(const char *name)
{
    const char *b = util_basename(name);
    if (!strcmp(b, "IPART") || !strcmp(b, "EPART"))
        return LF_PART;
    if (!strncmp(b, "PART_", 5) && is_counter(b + 5))
        return LF_PART;
    if (!strncmp(b, "DETPART_", 8) && is_counter(b + 8))
        return LF_PART;
    if (!strncmp(b, "VORT_", 5) && is_counter(b + 5))
        return LF_VORT;
    if (!strcmp(b, "ENERGY"))
        return LF_ENERGY;
    if (!strcmp(b, "DT"))
        return LF_DT;
    if (!strcmp(b, "RESTART"))
        return LF_RESTART;
    if (!strcmp(b, "INDAT"))
        return LF_INDAT;
    return LF_BYTES;
}

const char *lf_kind_label(lf_kind k)
{
    switch (k) {
    case LF_PART: return "part";
    case LF_ENERGY: return "energy";
    case LF_DT: return "dt";
    case LF_RESTART: return "restart";
    case LF_VORT: return "vort";
    case LF_INDAT: return "indat";
    default: return "bytes";
    }
}

int lf_kind_from_label(const char *label, lf_kind *k)
{
    static const lf_kind all[] = {LF_BYTES, LF_PART,    LF_ENERGY, LF_DT,
                                  LF_RESTART, LF_VORT, LF_INDAT};
    for (int i = 0; i < (int)(sizeof all / sizeof all[0]); i++)
        if (!strcmp(label, lf_kind_label(all[i]))) {
            *k = all[i];
            return 0;
        }
    return -1;
}

int lf_is_numeric(lf_kind k) { return k != LF_BYTES; }

int lf_is_table(lf_kind k) { return k != LF_BYTES && k != LF_INDAT; }

int lf_ncols(lf_kind k)
{
    switch (k) {
    case LF_PART:
    case LF_ENERGY: return 7;
    case LF_DT:
    case LF_RESTART: return 4;
    case LF_VORT:
    case LF_INDAT: return 1;
    default: return 0;
    }
}

const char *lf_column(lf_kind k, int c)
{
    if (c < 0 || c >= lf_ncols(k))
        return "?";
    switch (k) {
    case LF_PART: return part_cols[c];
    case LF_ENERGY: return energy_cols[c];
    case LF_DT: return dt_cols[c];
    case LF_RESTART: return restart_cols[c];
    case LF_VORT: return vort_cols[c];
    case LF_INDAT: return indat_cols[c];
    default: return "?";
    }
}

int lf_is_column_name(const char *name)
{
    static const lf_kind all[] = {LF_PART, LF_ENERGY, LF_DT,
                                  LF_RESTART, LF_VORT, LF_INDAT};
    for (int i = 0; i < (int)(sizeof all / sizeof all[0]); i++)
        for (int c = 0; c < lf_ncols(all[i]); c++)
            if (!strcmp(name, lf_column(all[i], c)))
                return 1;
    return 0;
}

const char *lf_row_format(lf_kind k)
{
    switch (k) {
    case LF_PART:
    case LF_ENERGY: return "7E16.8";
    case LF_DT: return "4 list-directed REAL(4) (17 characters each)";
    case LF_RESTART: return "I8,E16.8,I8,E16.8";
    case LF_VORT: return "E16.8";
    default: return "";
    }
}

void lf_order_key(const char *name, int *group, long *num)
{
    const char *b = name;
    *num = 0;
    if (strchr(name, '/')) { /* files of sub-folders come last */
        *group = 20;
        return;
    }
    const char *digits = NULL;
    if (!strcmp(b, "INDAT")) {
        *group = 0;
    } else if (!strcmp(b, "IPART")) {
        *group = 1;
    } else if (!strncmp(b, "PART_", 5) && is_counter(b + 5)) {
        *group = 2;
        digits = b + 5;
    } else if (!strncmp(b, "VORT_", 5) && is_counter(b + 5)) {
        *group = 2; /* with the PART of the same number, after it */
        digits = b + 5;
    } else if (!strncmp(b, "DETPART_", 8) && is_counter(b + 8)) {
        *group = 3;
        digits = b + 8;
    } else if (!strcmp(b, "EPART")) {
        *group = 4;
    } else if (!strcmp(b, "DT")) {
        *group = 5;
    } else if (!strcmp(b, "ENERGY")) {
        *group = 6;
    } else if (!strcmp(b, "RESTART")) {
        *group = 7;
    } else {
        *group = 10;
    }
    if (digits) {
        long v = 0;
        for (const char *s = digits; *s; s++)
            v = is_digit(*s) ? (v < 100000000 ? 10 * v + (*s - '0') : v)
                             : 999999999; /* PART_**** after all others */
        *num = 2 * v + (b[0] == 'V');
    }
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

/* the field writers are compat/fortran_format's (gfortran's layouts) */
void lf_fmt_e16_8(double v, char out[17])
{
    fort_e16_8(v, out);
}

void lf_fmt_list_real4(double v, char out[18])
{
    fort_list_real4(lf_to_float(v), out);
}

/* I8 of an integer-valued table entry; -1 if the value is not one */
static int fmt_i8(double v, char out[9])
{
    if (!(v == floor(v)) || fabs(v) > 99999999.0) {
        return -1;
    }
    fort_i8((long)v, out);
    return 0;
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
                      mc_error *e)
{
    char q[200];
    util_quote(tok, len, q, sizeof q);
    mc_seterr(e, "%s line %ld: %s is not a number", label, line, q);
    return MC_EINPUT;
}

int lf_parse(lf_file *f, const char *label, mc_error *e)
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
    if (ncols == 0) {
        mc_seterr(e, "%s: not a numeric legacy file", label);
        return MC_EINPUT;
    }
    for (const char *s = b; s < end; s++)
        nlines += (*s == '\n');
    if (f->nbytes > 0 && end[-1] != '\n') {
        mc_seterr(e, "%s line %ld: incomplete last line (the file ends "
                  "without an end of line)", label, nlines + 1);
        return MC_EINPUT;
    }
    long cap = (k == LF_INDAT) ? f->nbytes / 2 + 1 : nlines + 1;
    f->v = malloc((long)sizeof(double) * cap * ncols);
    if (!f->v) {
        mc_seterr(e, "%s: out of memory", label);
        return MC_ESYS;
    }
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
                if (eol - p >= LF_HEADER_MAX) {
                    mc_seterr(e, "%s line 1: header line too long", label);
                    return MC_EINPUT;
                }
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
            int c = 0;
            while (next_token(&q, eol, &tok, &len)) {
                if (c < ncols &&
                    lf_parse_number(tok, len, &f->v[row * ncols + c]) != 0)
                    return bad_number(label, line, tok, len, e);
                c++;
            }
            if (c != ncols) {
                mc_seterr(e, "%s line %ld: %d number%s where a %s file has "
                          "%d per line", label, line, c, c == 1 ? "" : "s",
                          lf_kind_label(k), ncols);
                return MC_EINPUT;
            }
            row++;
        }
        p = eol + 1;
    }
    if (k == LF_INDAT && row == 0) {
        mc_seterr(e, "%s: no values", label);
        return MC_EINPUT;
    }
    f->nrows = row;
    f->has_table = 1;
    return MC_OK;
}

long lf_row_bytes(lf_kind k)
{
    switch (k) {
    case LF_PART:
    case LF_ENERGY: return 7 * 16 + 1;
    case LF_VORT: return 16 + 1;
    case LF_DT: return 4 * 17 + 1;
    case LF_RESTART: return 8 + 16 + 8 + 16 + 1;
    default: return 0;
    }
}

int lf_format(const lf_file *f, char **bytes, long *n, mc_error *e)
{
    lf_kind k = f->kind;
    long per_line = lf_row_bytes(k);
    if (per_line == 0) {
        mc_seterr(e, "no text writer for %s files", lf_kind_label(k));
        return MC_EINPUT;
    }
    if (f->ncols != lf_ncols(k)) {
        mc_seterr(e, "%s table with %d columns instead of %d",
                  lf_kind_label(k), f->ncols, lf_ncols(k));
        return MC_EINPUT;
    }
    long hl = f->has_header ? (long)strlen(f->header) + 1 : 0;
    long size = hl + per_line * f->nrows;
    char *out = malloc(size + 1);
    if (!out) {
        mc_seterr(e, "out of memory");
        return MC_ESYS;
    }
    char *o = out;
    if (hl) {
        memcpy(o, f->header, hl - 1);
        o[hl - 1] = '\n';
        o += hl;
    }
    for (long r = 0; r < f->nrows; r++) {
        const double *v = f->v + r * f->ncols;
        char fld[20];
        if (k == LF_DT) {
            for (int c = 0; c < 4; c++) {
                lf_fmt_list_real4(v[c], fld);
                memcpy(o, fld, 17);
                o += 17;
            }
        } else if (k == LF_RESTART) {
            for (int c = 0; c < 4; c++) {
                if (c % 2 == 0) {
                    if (fmt_i8(v[c], fld) != 0) {
                        free(out);
                        mc_seterr(e, "row %ld: %s = %g is not an I8 integer",
                                  r + 1, lf_column(k, c), v[c]);
                        return MC_EINPUT;
                    }
                    memcpy(o, fld, 8);
                    o += 8;
                } else {
                    lf_fmt_e16_8(v[c], fld);
                    memcpy(o, fld, 16);
                    o += 16;
                }
            }
        } else {
            for (int c = 0; c < f->ncols; c++) {
                lf_fmt_e16_8(v[c], fld);
                memcpy(o, fld, 16);
                o += 16;
            }
        }
        *o++ = '\n';
    }
    *o = '\0';
    *bytes = out;
    *n = size;
    return MC_OK;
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
    mc_error e;
    snprintf(path, sizeof path, "%s/precision_kind.2D", dir);
    if (util_read_file(path, &b, &n, &e) == MC_OK) {
        first_token(b, b + n, tok, sizeof tok);
        free(b);
        if (!strcmp(tok, "4") || !strcmp(tok, "8")) {
            *xz = tok[0] - '0';
            snprintf(source, sourcesz, "precision_kind.2D");
            return 1;
        }
    }
    snprintf(path, sizeof path, "%s/deck.txt", dir);
    if (util_read_file(path, &b, &n, &e) == MC_OK) {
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
