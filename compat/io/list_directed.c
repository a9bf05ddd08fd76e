/* list_directed.c -- gfortran's list-directed READ over a text in memory
 * (list_directed.h; spec deck-format.md 1, docs/decks.md 1 and 3).
 *
 * ld_read_int and ld_read_real4 are the C twins of the solver's
 * legacy_f/read_int_2D.f and read_real_2D.f (src_c/twins.tsv).
 *
 * ld_read is the C twin of legacy_f/gen/deck_read.f, ld_nextline of
 * deck_nextline.f and ld_conv of deck_conv.f: same states, same checks in
 * the same order, same messages.  ld_conv_int / ld_conv_real* follow the
 * syntax that libgfortran's list-directed integer and real input accepts
 * (checked against gfortran's own READ by tests/test_c_deck_reader.sh). */
#include "list_directed.h"

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LD_EOF (-1)

void ld_init(ld_reader *rd, const char *text, long size, const char *file)
{
    memset(rd, 0, sizeof *rd);
    rd->text = text;
    rd->size = size;
    rd->next = 0;
    rd->file = file;
    rd->lineno = 0;
    rd->line = text;
    rd->len = 0;
    rd->trunc = 0;
    rd->pos = 0;
}

static int fail(const ld_reader *rd, int line, const char *item, msph_error *e,
                const char *fmt, ...) __attribute__((format(printf, 5, 6)));

static int fail(const ld_reader *rd, int line, const char *item, msph_error *e,
                const char *fmt, ...)
{
    char msg[sizeof e->msg];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return msph_error_set(e, MSPH_EINPUT, rd->file, line, item, "%s", msg);
}

/* ------------------------------------------------------------ records */

const char *ld_cr_hint(const ld_reader *rd)
{
    for (int j = 0; j < rd->len - 1; j++) {
        if (rd->line[j] != '\r')
            continue;
        for (int k = j + 1; k < rd->len; k++)
            if (rd->line[k] != ' ')
                return "; the deck seems to use CR-only line ends: "
                       "convert them to LF or CRLF";
    }
    return "";
}

int ld_next_record(ld_reader *rd)
{
    if (rd->next >= rd->size)
        return 1;
    const char *start = rd->text + rd->next;
    long rest = rd->size - rd->next;
    const char *lf = memchr(start, '\n', (size_t)rest);
    long reclen = lf ? (long)(lf - start) : rest;
    rd->line = start;
    rd->trunc = reclen > LD_LINE_MAX;
    rd->len = (int)(rd->trunc ? LD_LINE_MAX : reclen);
    rd->next += reclen + (lf ? 1 : 0);
    rd->lineno += 1;
    rd->pos = 0;
    return 0;
}

/* deck_nextline: the next record (up to a line feed) becomes the current
 * line; the end of the text is an error naming the answer being read. */
static int ld_nextline(ld_reader *rd, const char *item, msph_error *e)
{
    const char *hint = ld_cr_hint(rd);
    if (ld_next_record(rd) != 0)
        return fail(rd, rd->lineno + 1, item, e,
                    "end of input: the deck ends before this answer "
                    "(missing line or truncated deck)%s",
                    hint);
    return MSPH_OK;
}

/* ------------------------------------------------------ conversions */

static int is_digit(int c)
{
    return c >= '0' && c <= '9';
}

static int at(const char *t, int n, int i)
{
    return i < n ? (unsigned char)t[i] : LD_EOF;
}

int ld_conv_int(const char *t, int n, int *v)
{
    int i = 0, neg = 0;
    int c = at(t, n, 0);
    if (c == '+' || c == '-') {
        neg = c == '-';
        i = 1;
    }
    if (!is_digit(at(t, n, i)))
        return 1;
    for (int j = i; j < n; j++)
        if (!is_digit((unsigned char)t[j]))
            return 1;
    /* range of INTEGER(4); -2147483648 is accepted */
    unsigned long long max = (unsigned long long)INT_MAX + (neg ? 1u : 0u);
    unsigned long long val = 0;
    for (int j = i; j < n; j++) {
        unsigned d = (unsigned)(t[j] - '0');
        if (val > max / 10)
            return 1;
        val *= 10;
        if (val > max - d)
            return 1;
        val += d;
    }
    if (neg)
        *v = val == (unsigned long long)INT_MAX + 1u ? INT_MIN : -(int)val;
    else
        *v = (int)val;
    return 0;
}

enum { SR_NUM = 0, SR_BAD = 1, SR_INF = 2, SR_NAN = 3 };

static int is_exp_letter(int c)
{
    return c == 'E' || c == 'e' || c == 'D' || c == 'd' || c == 'Q' || c == 'q';
}

static int lower(int c)
{
    return (c >= 'A' && c <= 'Z') ? c + 32 : c;
}

/* libgfortran's read_real syntax: the text given to strtod/strtof goes
 * to buf (exponent letter made 'e', a sign-only exponent given its 'e').
 * Returns SR_NUM, SR_BAD, or SR_INF / SR_NAN (*neg: sign). */
static int scan_real(const char *t, int n, char *buf, int *neg)
{
    int i = 0, k = 0, seen_dp = 0, c;
    *neg = 0;
#define PUSH(ch) (buf[k++] = (char)(ch))
    c = at(t, n, i++);
    if (is_digit(c)) {
        PUSH(c);
    } else if (c == '.') {
        PUSH(c);
        seen_dp = 1;
    } else if (c == '+' || c == '-') {
        goto got_sign;
    } else if (lower(c) == 'i' || lower(c) == 'n') {
        i--;
        goto inf_nan;
    } else {
        return SR_BAD;
    }
    /* the digit string that might have been a repeat count */
    for (;;) {
        c = at(t, n, i++);
        if (is_digit(c)) {
            PUSH(c);
        } else if (c == '.') {
            if (seen_dp)
                return SR_BAD;
            seen_dp = 1;
            PUSH(c);
            goto real_loop;
        } else if (is_exp_letter(c)) {
            goto exp1;
        } else if (c == '+' || c == '-') {
            PUSH('e');
            PUSH(c);
            c = at(t, n, i++);
            goto exp2;
        } else if (c == LD_EOF) {
            goto done;
        } else {
            return SR_BAD;
        }
    }
got_sign:
    *neg = c == '-';
    PUSH(c);
    c = at(t, n, i++);
    if (!is_digit(c) && c != '.') {
        if (lower(c) == 'i' || lower(c) == 'n') {
            i--;
            k = 0;
            goto inf_nan;
        }
        return SR_BAD;
    }
    if (c == '.') {
        if (seen_dp)
            return SR_BAD;
        seen_dp = 1;
    }
    PUSH(c);
real_loop:
    for (;;) {
        c = at(t, n, i++);
        if (is_digit(c)) {
            PUSH(c);
        } else if (c == LD_EOF) {
            goto done;
        } else if (c == '.') {
            if (seen_dp)
                return SR_BAD;
            seen_dp = 1;
            PUSH(c);
        } else if (is_exp_letter(c)) {
            goto exp1;
        } else if (c == '+' || c == '-') {
            PUSH('e');
            PUSH(c);
            c = at(t, n, i++);
            goto exp2;
        } else {
            return SR_BAD;
        }
    }
exp1:
    PUSH('e');
    c = at(t, n, i++);
    if (c != '+' && c != '-') {
        PUSH('+');
    } else {
        PUSH(c);
        c = at(t, n, i++);
    }
exp2:
    if (!is_digit(c))
        return SR_BAD;
    PUSH(c);
    for (;;) {
        c = at(t, n, i++);
        if (is_digit(c))
            PUSH(c);
        else if (c == LD_EOF)
            goto done;
        else
            return SR_BAD;
    }
done:
    buf[k] = '\0';
    return SR_NUM;

inf_nan:
    /* "inf", "infinity" or "nan", any case; "nan(...)" with anything
     * but a separator between the parentheses */
    c = lower(at(t, n, i++));
    if (c == 'i') {
        if (lower(at(t, n, i++)) != 'n' || lower(at(t, n, i++)) != 'f')
            return SR_BAD;
        c = at(t, n, i++);
        if (c != LD_EOF) {
            const char *rest = "inity";
            if (lower(c) != 'i')
                return SR_BAD;
            for (int j = 1; j < 5; j++)
                if (lower(at(t, n, i++)) != rest[j])
                    return SR_BAD;
            c = at(t, n, i++);
        }
        if (c != LD_EOF)
            return SR_BAD;
        return SR_INF;
    }
    if (lower(at(t, n, i++)) != 'a' || lower(at(t, n, i++)) != 'n')
        return SR_BAD;
    c = at(t, n, i++);
    if (c == '(') {
        for (c = at(t, n, i++); c != ')'; c = at(t, n, i++))
            if (c == LD_EOF)
                return SR_BAD;
        c = at(t, n, i++);
    }
    if (c != LD_EOF)
        return SR_BAD;
    return SR_NAN;
#undef PUSH
}

int ld_conv_real4(const char *t, int n, float *v)
{
    char buf[LD_TOKEN_MAX + 8];
    int neg;
    if (n > LD_TOKEN_MAX)
        return 1;
    int k = scan_real(t, n, buf, &neg);
    if (k == SR_BAD)
        return 1;
    if (k == SR_INF) {
        *v = neg ? -HUGE_VALF : HUGE_VALF;
        return 0;
    }
    if (k == SR_NAN) {
        *v = neg ? -nanf("") : nanf("");
        return 0;
    }
    char *end;
    float r = strtof(buf, &end);
    if (end == buf)
        return 1;
    *v = r;
    return 0;
}

int ld_conv_real8(const char *t, int n, double *v)
{
    char buf[LD_TOKEN_MAX + 8];
    int neg;
    if (n > LD_TOKEN_MAX)
        return 1;
    int k = scan_real(t, n, buf, &neg);
    if (k == SR_BAD)
        return 1;
    if (k == SR_INF) {
        *v = neg ? -HUGE_VAL : HUGE_VAL;
        return 0;
    }
    if (k == SR_NAN) {
        *v = neg ? -nan("") : nan("");
        return 0;
    }
    char *end;
    double r = strtod(buf, &end);
    if (end == buf)
        return 1;
    *v = r;
    return 0;
}

/* deck_conv (legacy_f/gen/deck_conv.f) */
int ld_conv_value(ld_reader *rd, char type, const char *val, int lv, int j,
                  int nval, const char *item, msph_error *e)
{
    char what[128];
    int lshow = lv > 40 ? 40 : lv;
    if (nval > 0)
        snprintf(what, sizeof what, "value %d of %d ('%.*s')", j, nval, lshow,
                 val);
    else
        snprintf(what, sizeof what, "value %d ('%.*s')", j, lshow, val);
    rd->ln[j - 1] = rd->lineno;
    if (lv > LD_TOKEN_MAX || memchr(val, '*', (size_t)lv) != NULL)
        goto bad;
    if (type == 'I') {
        int iv;
        double dv;
        if (ld_conv_int(val, lv, &iv) != 0) {
            if (ld_conv_real8(val, lv, &dv) == 0)
                return fail(rd, rd->lineno, item, e,
                            "%s is not an integer: %s without decimal point "
                            "or exponent (or the integer is out of range)",
                            what,
                            nval > 0 ? "this answer must be written"
                                     : "write it");
            goto bad;
        }
        rd->vi[j - 1] = iv;
    } else if (type == 'R') {
        float rv;
        if (ld_conv_real4(val, lv, &rv) != 0)
            goto bad;
        if (rv != rv || (rv < 0 ? -rv : rv) > FLT_MAX)
            return fail(rd, rd->lineno, item, e,
                        "%s is not a finite single-precision number", what);
        rd->vr[j - 1] = rv;
    } else {
        double dv;
        if (ld_conv_real8(val, lv, &dv) != 0)
            goto bad;
        if (dv != dv || (dv < 0 ? -dv : dv) > DBL_MAX)
            return fail(rd, rd->lineno, item, e, "%s is not a finite number",
                        what);
        rd->vd[j - 1] = dv;
    }
    return MSPH_OK;
bad:
    return fail(rd, rd->lineno, item, e, "%s is not %s", what,
                type == 'I' ? "an integer" : "a number");
}

/* --------------------------------------------------------------- read */

static int is_blank(int c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

static int is_sep(int c)
{
    return is_blank(c) || c == ',' || c == ';' || c == '/';
}

/* states of ld_read (deck_read.f): start of the read / after a value /
 * after a comma / after a line end that followed the start, a value or an
 * absorbed comma / after a comma absorbed by such a line end */
enum { IST_S, IST_V, IST_C, IST_E, IST_X };

int ld_read(ld_reader *rd, const char *types, const char *item, msph_error *e)
{
    int nval = (int)strlen(types);
    int nitem = 0, istate = IST_S, aeol = 0, slashed = 0, rc;
    if (nval < 1 || nval > LD_MAX_VALUES)
        return msph_error_set(e, MSPH_EINPUT, rd->file, rd->lineno, item,
                              "internal error: %d values in one read", nval);
    if ((rc = ld_nextline(rd, item, e)) != MSPH_OK)
        return rc;

    for (;;) {
        /* skip blanks, tabs and carriage returns */
        while (rd->pos < rd->len && is_blank((unsigned char)rd->line[rd->pos]))
            rd->pos++;
        if (rd->pos >= rd->len) {
            if (rd->trunc)
                return fail(rd, rd->lineno, item, e,
                            "line longer than %d characters and the answer "
                            "is not complete",
                            LD_LINE_MAX);
            /* end of the line: the read goes on with the next line */
            if (istate != IST_C)
                istate = IST_E;
            aeol = 1;
            if ((rc = ld_nextline(rd, item, e)) != MSPH_OK)
                return rc;
            continue;
        }

        int c = (unsigned char)rd->line[rd->pos];
        if (c == ',' || c == ';') {
            rd->pos++;
            if (c == ',' && istate == IST_E) {
                istate = IST_X;
                aeol = 0;
                continue;
            }
            if (istate != IST_V)
                return fail(rd, rd->lineno, item, e,
                            "value %d of %d is empty (null value between "
                            "separators); the legacy would leave it "
                            "undefined",
                            nitem + 1, nval);
            istate = IST_C;
            aeol = 0;
            continue;
        }
        int value_follows = 0;
        if (c == '/' && aeol) {
            /* gfortran quirk: the value right after the '/' is still read */
            slashed = 1;
            rd->pos++;
            if (rd->pos < rd->len && !is_sep((unsigned char)rd->line[rd->pos]))
                value_follows = 1;
        }
        if (!value_follows && (c == '/' || slashed))
            return fail(rd, rd->lineno, item, e,
                        "'/' ends the answer after %d of %d values; the "
                        "legacy would leave the rest undefined",
                        nitem, nval);

        /* a value: everything up to the next separator */
        int ist = rd->pos;
        while (rd->pos < rd->len && !is_sep((unsigned char)rd->line[rd->pos]))
            rd->pos++;
        istate = IST_V;
        aeol = 0;
        int ltok = rd->pos - ist;
        const char *tok = rd->line + ist;
        if (ltok > LD_TOKEN_MAX)
            return fail(rd, rd->lineno, item, e,
                        "value %d of %d ('%.40s...') is not a number",
                        nitem + 1, nval, tok);

        /* repeat count r*c */
        long irep = 1;
        const char *val = tok;
        int lval = ltok;
        const char *star = memchr(tok, '*', (size_t)ltok);
        if (star != NULL) {
            int ip = (int)(star - tok) + 1; /* 1-based, as index() */
            int badrep = ip == 1 || ip > 10;
            for (int j = 0; !badrep && j < ip - 1; j++)
                if (!is_digit((unsigned char)tok[j]))
                    badrep = 1;
            if (!badrep) {
                irep = 0;
                for (int j = 0; j < ip - 1; j++)
                    irep = 10 * irep + (tok[j] - '0');
                if (irep == 0)
                    return fail(rd, rd->lineno, item, e,
                                "zero repeat count in '%.*s'", ltok, tok);
                if (ip == ltok)
                    return fail(rd, rd->lineno, item, e,
                                "value %d of %d is empty (null value "
                                "'%.*s'); the legacy would leave it "
                                "undefined",
                                nitem + 1, nval, ltok, tok);
                val = tok + ip;
                lval = ltok - ip;
                if (memchr(val, '*', (size_t)lval) != NULL)
                    badrep = 1;
            }
            if (badrep) {
                /* ld_conv refuses a value holding '*' */
                if ((rc = ld_conv_value(rd, types[nitem], tok, ltok, nitem + 1, nval,
                                  item, e)) != MSPH_OK)
                    return rc;
                return fail(rd, rd->lineno, item, e,
                            "bad repeat count in '%.*s'", ltok, tok);
            }
        }

        /* copies beyond the values of this read are ignored */
        for (long k = 1; k <= irep && nitem < nval; k++) {
            nitem++;
            /* gfortran refuses a repeated value for targets of another
             * type or kind than the first one */
            if (k > 1 && types[nitem - 1] != types[nitem - 2])
                return fail(rd, rd->lineno, item, e,
                            "the repeat count in '%.*s' covers values of "
                            "different types (integer/real)",
                            ltok, tok);
            if ((rc = ld_conv_value(rd, types[nitem - 1], val, lval, nitem, nval,
                              item, e)) != MSPH_OK)
                return rc;
        }
        if (slashed && nitem < nval)
            return fail(rd, rd->lineno, item, e,
                        "'/' ends the answer after %d of %d values; the "
                        "legacy would leave the rest undefined",
                        nitem, nval);
        if (nitem >= nval)
            return MSPH_OK;
    }
}

int ld_read_int(ld_reader *rd, const char *item, int *v, msph_error *e)
{
    int rc = ld_read(rd, "I", item, e);
    if (rc == MSPH_OK)
        *v = rd->vi[0];
    return rc;
}

int ld_read_real4(ld_reader *rd, const char *item, float *v, msph_error *e)
{
    int rc = ld_read(rd, "R", item, e);
    if (rc == MSPH_OK)
        *v = rd->vr[0];
    return rc;
}

int ld_read_real8(ld_reader *rd, const char *item, double *v, msph_error *e)
{
    int rc = ld_read(rd, "D", item, e);
    if (rc == MSPH_OK)
        *v = rd->vd[0];
    return rc;
}

/* ------------------------------------------------------------- files */

int ld_load_file(const char *path, char **text, long *size, msph_error *e)
{
    *text = NULL;
    *size = 0;
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return msph_error_set(e, MSPH_EIO, path, 0, NULL,
                              "cannot open this file: %s", strerror(errno));
    long cap = 65536, n = 0;
    char *buf = malloc((size_t)cap + 1);
    if (buf == NULL) {
        fclose(f);
        return msph_error_set(e, MSPH_ENOMEM, path, 0, NULL,
                              "out of memory reading this file");
    }
    for (;;) {
        if (n == cap) {
            if (cap > LONG_MAX / 2 - 1) {
                free(buf);
                fclose(f);
                return msph_error_set(e, MSPH_ENOMEM, path, 0, NULL,
                                      "file too large");
            }
            char *nb = realloc(buf, (size_t)cap * 2 + 1);
            if (nb == NULL) {
                free(buf);
                fclose(f);
                return msph_error_set(e, MSPH_ENOMEM, path, 0, NULL,
                                      "out of memory reading this file");
            }
            buf = nb;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, (size_t)(cap - n), f);
        n += (long)got;
        if (got == 0)
            break;
    }
    int err = ferror(f);
    fclose(f);
    if (err) {
        free(buf);
        return msph_error_set(e, MSPH_EIO, path, 0, NULL,
                              "cannot read this file (I/O error; is it a "
                              "folder?)");
    }
    buf[n] = '\0';
    *text = buf;
    *size = n;
    return MSPH_OK;
}
