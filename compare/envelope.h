/* envelope.h -- the compiler-noise envelope files of ../shared/sphysics-ref
 * (its README, "What matching means" item 2: the envelope.txt of each
 * folder): per frame and column, the largest absolute difference that
 * reordered arithmetic gives.
 * Layout: a title line, a header line "frame COL... (comment)", then one
 * row per frame "FRAME v... [rel: ...]" (the rel part is ignored). */
#ifndef MSPH_COMPARE_ENVELOPE_H
#define MSPH_COMPARE_ENVELOPE_H

#include "util.h"

#define ENV_MAXCOLS 8

typedef struct {
    char frame[64];
    double v[ENV_MAXCOLS];
} env_row;

typedef struct {
    char path[4096];
    int ncols;
    char col[ENV_MAXCOLS][16];
    int nrows;
    env_row *rows;
} envelope;

int env_read(const char *path, envelope *env, mc_error *e);
const env_row *env_find(const envelope *env, const char *frame);
int env_column(const envelope *env, const char *name); /* index or -1 */
void env_free(envelope *env);

#endif
