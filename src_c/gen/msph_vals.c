/* msph_vals.c -- Micro-SPH block: the values of one keyword, read from
 * the current position on the current line only
 * (legacy_f/gen/msph_vals.f; docs/microsph.md, "Deck extension"):
 *   - separators as in the legacy deck: blanks, tabs, CRs, a comma or a
 *     semicolon; two commas/semicolons with no value between them are a
 *     null value (refused);
 *   - r*c is r copies of c; a '/' ends the values;
 *   - nmin to nmax (<= LD_MAX_VALUES) values of one type ('I', 'R' or
 *     'D', msph_conv); once nmin are read, a field that is not a number
 *     (msph_isnum) ends the values: it and the rest of the line are
 *     comment text; once nmax are read the next field must not be a
 *     number (too many values);
 *   - the position is left at the first field after the values. */
#include <string.h>

#include "gen_msg.h"
#include "gen_msph.h"

static int is_sep(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == ',' || c == ';' ||
           c == '/';
}

int msph_vals(struct gen_state *g, char type, int nmin, int nmax,
              const char *item, int *n)
{
    ld_reader *rd = &g->rd;
    int sepc = 0;
    *n = 0;
    for (;;) {
        msph_skipbl(g);
        if (rd->pos >= rd->len)
            break;
        char c = rd->line[rd->pos];
        if (c == ',' || c == ';') {
            rd->pos++;
            if (*n < nmax) {
                if (sepc)
                    return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                                    "value %d is empty (null value between "
                                    "separators)",
                                    *n + 1);
                sepc = 1;
            }
            continue;
        }
        if (c == '/') {
            rd->pos = rd->len;
            break;
        }

        /* a field: everything up to the next separator */
        int ist = rd->pos;
        while (rd->pos < rd->len && !is_sep(rd->line[rd->pos]))
            rd->pos++;
        int ltok = rd->pos - ist;
        const char *tok = rd->line + ist;
        if (*n >= nmin) {
            if (!msph_isnum(tok, ltok)) {
                /* comment text (or the next word) starts here */
                rd->pos = ist;
                break;
            }
            if (*n >= nmax)
                return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                                "takes %d value(s), found more: '%.*s' "
                                "(comment text after the values must not "
                                "start with a number)",
                                nmax, ltok > 40 ? 40 : ltok, tok);
        }
        if (ltok > LD_TOKEN_MAX)
            return msph_conv(g, type, tok, ltok, *n + 1, item);

        /* repeat count r*c */
        int irep = 1;
        const char *star = memchr(tok, '*', (size_t)ltok);
        int rc;
        if (star != NULL) {
            int ip = (int)(star - tok) + 1; /* 1-based, as index() */
            int bad = ip == 1 || ip > 10;
            for (int j = 0; !bad && j < ip - 1; j++)
                if (tok[j] < '0' || tok[j] > '9')
                    bad = 1;
            if (bad)
                return msph_conv(g, type, tok, ltok, *n + 1, item);
            irep = 0;
            for (int j = 0; j < ip - 1; j++)
                irep = 10 * irep + (tok[j] - '0');
            if (irep == 0)
                return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                                "zero repeat count in '%.*s'", ltok, tok);
            if (ip == ltok)
                return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                                "value %d is empty (null value '%.*s')", *n + 1,
                                ltok, tok);
            if (memchr(tok + ip, '*', (size_t)(ltok - ip)) != NULL)
                return msph_conv(g, type, tok, ltok, *n + 1, item);
            if (*n + irep > nmax)
                return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                                "the repeat count in '%.*s' gives more than "
                                "%d value(s)",
                                ltok, tok, nmax);
            rc = msph_conv(g, type, tok + ip, ltok - ip, *n + 1, item);
        } else {
            rc = msph_conv(g, type, tok, ltok, *n + 1, item);
        }
        if (rc != MSPH_OK)
            return rc;
        for (int k = 1; k < irep; k++) {
            rd->vi[*n + k] = rd->vi[*n];
            rd->vr[*n + k] = rd->vr[*n];
            if (type == 'D')
                rd->vd[*n + k] = rd->vd[*n];
            rd->ln[*n + k] = rd->ln[*n];
        }
        *n += irep;
        sepc = 0;
    }
    if (*n < nmin) {
        if (nmin == nmax)
            return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                            "expects %d value(s) on its line, found %d", nmin,
                            *n);
        return gen_fail(g, MSPH_EINPUT, rd->lineno, item,
                        "expects %d to %d values on its line, found %d", nmin,
                        nmax, *n);
    }
    return MSPH_OK;
}
