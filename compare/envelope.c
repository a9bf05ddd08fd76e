/* envelope.c -- reads the envelope.txt layout of ../shared/sphysics-ref
 * (see envelope.h and docs/compare.md "--envelope"). */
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
        } else if (line == 2) {
            if (!token(&q, eol, &tok, &len) || len != 5 ||
                strncmp(tok, "frame", 5) != 0) {
                mc_seterr(e, "%s line 2: not an envelope header (expected "
                          "\"frame x z u w rho p ...\")", path);
                st = MC_EINPUT;
                break;
            }
            while (token(&q, eol, &tok, &len) && tok[0] != '(') {
                if (env->ncols == ENV_MAXCOLS || len >= 16) {
                    mc_seterr(e, "%s line 2: too many or too long column "
                              "names", path);
                    st = MC_EINPUT;
                    break;
                }
                memcpy(env->col[env->ncols], tok, len);
                env->col[env->ncols][len] = '\0';
                env->ncols++;
            }
            if (st == MC_OK && env->ncols == 0) {
                mc_seterr(e, "%s line 2: no column names", path);
                st = MC_EINPUT;
            }
        } else if (token(&q, eol, &tok, &len)) {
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
            if (len >= (int)sizeof r->frame) {
                mc_seterr(e, "%s line %ld: frame name too long", path, line);
                st = MC_EINPUT;
                break;
            }
            memcpy(r->frame, tok, len);
            r->frame[len] = '\0';
            for (int c = 0; c < env->ncols; c++) {
                if (!token(&q, eol, &tok, &len)) {
                    mc_seterr(e, "%s line %ld: %d values where the header "
                              "names %d", path, line, c, env->ncols);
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

int env_column(const envelope *env, const char *name)
{
    for (int c = 0; c < env->ncols; c++)
        if (!strcmp(env->col[c], name))
            return c;
    return -1;
}

void env_free(envelope *env)
{
    free(env->rows);
    env->rows = NULL;
    env->nrows = env->ncols = 0;
}
