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
                       const char *eol, env_header *h, mc_error *e)
{
    const char *tok;
    int len;
    h->ncols = 0;
    while (token(&q, eol, &tok, &len) && tok[0] != '(') {
        if (h->ncols == ENV_MAXCOLS || len >= 16) {
            mc_seterr(e, "%s line %ld: too many or too long column names",
                      path, line);
            return MC_EINPUT;
        }
        memcpy(h->col[h->ncols], tok, len);
        h->col[h->ncols][len] = '\0';
        h->ncols++;
    }
    if (h->ncols == 0) {
        mc_seterr(e, "%s line %ld: no column names", path, line);
        return MC_EINPUT;
    }
    return MC_OK;
}

static int is_header(const char *tok, int len)
{
    return len == 5 && strncmp(tok, "frame", 5) == 0;
}

int env_read(const char *path, envelope *env, mc_error *e)
{
    char *b;
    long n;
    memset(env, 0, sizeof *env);
    snprintf(env->path, sizeof env->path, "%s", path);
    int st = util_read_file(path, &b, &n, e);
    if (st != MC_OK)
        return st == MC_ENOENT ? MC_EINPUT : st;
    const char *p = b, *end = b + n;
    long line = 0;
    int cap = 0;
    st = MC_OK;
    while (p < end && st == MC_OK) {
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
            mc_seterr(e, "%s line 2: not an envelope header (expected "
                      "\"frame x z u w rho p ...\")", path);
            st = MC_EINPUT;
            break;
        } else if (header) {
            if (env->nheaders == ENV_MAXHEADERS) {
                mc_seterr(e, "%s line %ld: more than %d header lines", path,
                          line, ENV_MAXHEADERS);
                st = MC_EINPUT;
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
                    mc_seterr(e, "%s: out of memory", path);
                    st = MC_ESYS;
                    break;
                }
                env->rows = r;
            }
            env_row *r = &env->rows[env->nrows];
            const env_header *h = &env->headers[env->nheaders - 1];
            if (len >= (int)sizeof r->frame) {
                mc_seterr(e, "%s line %ld: frame name too long", path, line);
                st = MC_EINPUT;
                break;
            }
            memcpy(r->frame, tok, len);
            r->frame[len] = '\0';
            r->header = env->nheaders - 1;
            for (int c = 0; c < h->ncols; c++) {
                if (!token(&q, eol, &tok, &len)) {
                    mc_seterr(e, "%s line %ld: %d values where the header "
                              "names %d", path, line, c, h->ncols);
                    st = MC_EINPUT;
                    break;
                }
                if (lf_parse_number(tok, len, &r->v[c]) != 0 ||
                    !(r->v[c] >= 0) || isinf(r->v[c])) {
                    char qt[200];
                    util_quote(tok, len, qt, sizeof qt);
                    mc_seterr(e, "%s line %ld: %s is not a non-negative "
                              "number", path, line, qt);
                    st = MC_EINPUT;
                    break;
                }
            }
            if (st == MC_OK)
                env->nrows++;
        }
        p = eol + 1;
    }
    free(b);
    if (st == MC_OK && line < 2) {
        mc_seterr(e, "%s: not an envelope file (no header line)", path);
        st = MC_EINPUT;
    }
    if (st != MC_OK)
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
