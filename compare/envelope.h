/* envelope.h -- the compiler-noise envelope files of ../shared/sphysics-ref
 * (its README, "What matching means" item 2: the envelope.txt of each
 * folder): per frame and column, the largest absolute difference that
 * reordered arithmetic gives.
 * Layout: a title line, a header line "frame COL... (comment)", then one
 * row per frame "FRAME v... [rel: ...]" (the rel part is ignored).  A
 * later line "frame COL..." starts a new header for the rows below it
 * (e.g. the columns of the Micro-SPH side files for CPART_nnnn rows). */
#ifndef MSPH_ENVELOPE_H
#define MSPH_ENVELOPE_H

#include "util.h"

#define ENV_MAXCOLS 8
#define ENV_MAXHEADERS 16

typedef struct {
    int ncols;
    char col[ENV_MAXCOLS][16];
} env_header;

typedef struct {
    char frame[64];
    int header;      /* index in envelope.headers */
    double v[ENV_MAXCOLS];
} env_row;

typedef struct {
    char path[4096];
    int nheaders;
    env_header headers[ENV_MAXHEADERS];
    int nrows;
    env_row *rows;
} envelope;

int env_read(const char *path, envelope *env, msph_error *e);
const env_row *env_find(const envelope *env, const char *frame);
/* index of column name in the header of row r, or -1 */
int env_column(const envelope *env, const env_row *r, const char *name);
void env_free(envelope *env);

#endif /* MSPH_ENVELOPE_H */
