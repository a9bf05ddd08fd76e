/* envelope.c -- reads the envelope.txt layout of ../shared/sphysics-ref,
 * with further header lines for other column sets such as those of the
 * Micro-SPH side files (see envelope.h and docs/compare.md
 * "--envelope"). */
#define _POSIX_C_SOURCE 200809L

#include "envelope.h"
#include "legacy_files.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

static int token(const char **p, const char *end, const char **tok, int *len)
{
    const char *s = *p;
    while (s < end && is_space(*s))
        s++;
    if (s >= end)
        return 0;
    *tok = s;
    while (s < end && !is_space(*s))
        s++;
    *len = (int)(s - *tok);
    *p = s;
    return 1;
}

/* a header line "frame COL... (comment)" after its first token */
static int read_header(const char *path, long line, const char *q,
                       const char *eol, env_header *h, msph_error *e)
{
    const char *tok;
    int len;
    h->ncols = 0;
    while (token(&q, eol, &tok, &len) && tok[0] != '(') {
        if (h->ncols == ENV_MAXCOLS || len >= 16)
            return msph_error_set(e, MSPH_EINPUT, path, (int)line, NULL,
                                  "too many or too long column names");
        memcpy(h->col[h->ncols], tok, len);
        h->col[h->ncols][len] = '\0';
        h->ncols++;
    }
    if (h->ncols == 0)
        return msph_error_set(e, MSPH_EINPUT, path, (int)line, NULL,
                              "no column names");
    return MSPH_OK;
}

static int is_header(const char *tok, int len)
{
    return len == 5 && strncmp(tok, "frame", 5) == 0;
}

int env_read(const char *path, envelope *env, msph_error *e)
{
    char *b;
    long n;
    memset(env, 0, sizeof *env);
    snprintf(env->path, sizeof env->path, "%s", path);
    int st = util_read_file(path, &b, &n, e);
    if (st == MSPH_ENOENT) /* a missing envelope is an unusable input */
        e->status = st = MSPH_EINPUT;
    if (st != MSPH_OK)
        return st;
    const char *p = b, *end = b + n;
    long line = 0;
    int cap = 0;
    st = MSPH_OK;
    while (p < end && st == MSPH_OK) {
        const char *eol = memchr(p, '\n', end - p);
        if (!eol)
            eol = end;
        const char *q = p, *tok;
        int len;
        line++;
        if (line == 1) { /* title */
            p = eol + 1;
            continue;
        }
        int has = token(&q, eol, &tok, &len);
        int header = has && is_header(tok, len);
        if (line == 2 && !header) {
            st = msph_error_set(e, MSPH_EINPUT, path, 2, NULL,
                                "not an envelope header (expected \"frame x "
                                "z u w rho p ...\")");
            break;
        } else if (header) {
            if (env->nheaders == ENV_MAXHEADERS) {
                st = msph_error_set(e, MSPH_EINPUT, path, (int)line, NULL,
                                    "more than %d header lines",
                                    ENV_MAXHEADERS);
                break;
            }
            st = read_header(path, line, q, eol, &env->headers[env->nheaders],
                             e);
            env->nheaders++;
        } else if (has) { /* a frame row: its name is in tok */
            if (env->nrows == cap) {
                cap = cap ? 2 * cap : 64;
                env_row *r = realloc(env->rows, (long)cap * (long)sizeof *r);
                if (!r) {
                    st = msph_error_set(e, MSPH_ENOMEM, path, 0, NULL,
                                        "out of memory");
                    break;
                }
                env->rows = r;
            }
            env_row *r = &env->rows[env->nrows];
            const env_header *h = &env->headers[env->nheaders - 1];
            if (len >= (int)sizeof r->frame) {
                st = msph_error_set(e, MSPH_EINPUT, path, (int)line, NULL,
                                    "frame name too long");
                break;
            }
            memcpy(r->frame, tok, len);
            r->frame[len] = '\0';
            r->header = env->nheaders - 1;
            for (int c = 0; c < h->ncols; c++) {
                if (!token(&q, eol, &tok, &len)) {
                    st = msph_error_set(e, MSPH_EINPUT, path, (int)line, NULL,
                                        "%d values where the header names %d",
                                        c, h->ncols);
                    break;
                }
                if (lf_parse_number(tok, len, &r->v[c]) != 0 ||
                    !(r->v[c] >= 0) || isinf(r->v[c])) {
                    char qt[200];
                    util_quote(tok, len, qt, sizeof qt);
                    st = msph_error_set(e, MSPH_EINPUT, path, (int)line, NULL,
                                        "%s is not a non-negative number", qt);
                    break;
                }
            }
            if (st == MSPH_OK)
                env->nrows++;
        }
        p = eol + 1;
    }
    free(b);
    if (st == MSPH_OK && line < 2)
        st = msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                            "not an envelope file (no header line)");
    if (st != MSPH_OK)
        env_free(env);
    return st;
}

const env_row *env_find(const envelope *env, const char *frame)
{
    for (int i = 0; i < env->nrows; i++)
        if (!strcmp(env->rows[i].frame, frame))
            return &env->rows[i];
    return NULL;
}

int env_column(const envelope *env, const env_row *r, const char *name)
{
    const env_header *h = &env->headers[r->header];
    for (int c = 0; c < h->ncols; c++)
        if (!strcmp(h->col[c], name))
            return c;
    return -1;
}

void env_free(envelope *env)
{
    free(env->rows);
    env->rows = NULL;
    env->nrows = env->nheaders = 0;
}
