/* sph_state.c -- storage of the solver state in msph (sph_state.h):
 * arrays sized from the input and grown on demand, zero-filled like the
 * COMMON blocks of legacy_f (the C twin of the BLOCK DATA unit
 * legacy_f/common_2D_blocks.f, src_c/twins.tsv).  Kind-dependent
 * (positions are xz_t). */
#include "sph_state.h"

#include <stdlib.h>
#include <string.h>

/* The number of elements msph allocates for an array of each index range
 * of sph_fields.h, for n1 = np + 1 particles and b1 = nb + 1 boundary
 * particles; 0 for the cell arrays, which sph_cells_reserve sizes and
 * grows.  (The scalar ranges do not occur in array blocks.) */
#define COUNT_PAR(n1, b1) (n1)
#define COUNT_PAR6(n1, b1) (6 * (n1))
#define COUNT_NB(n1, b1) (b1)
#define COUNT_FB(n1, b1) (NFB_MAX + 1)
#define COUNT_CELL(n1, b1) 0
#define COUNT_CELL2(n1, b1) 0
#define COUNT_LINK(n1, b1) 0

int sph_state_init(struct sph_state *s)
{
    memset(s, 0, sizeof *s);
    s->own = calloc(1, sizeof *s->own);
    if (s->own == NULL)
        return msph_error_set(&s->err, MSPH_ENOMEM, NULL, 0, NULL,
                              "out of memory");
#define OWN_BLOCK(block, member, LIST) s->member = &s->own->member;
    SPH_BLOCKS(OWN_BLOCK, SPH_SKIP)
#undef OWN_BLOCK
    s->dynamic = 1;
    s->np_cap = -1;
    s->nb_cap = -1;
    s->nct_cap = -1;
    s->nplink = 0;
    return MSPH_OK;
}

/* frees every array of the array blocks sized by particles and boundary
 * particles, and the cell arrays too when cells is 1 */
static void free_arrays(struct sph_state *s, int cells)
{
#define FREE_ARRAY(type, name, range, meaning, unit)                           \
    if (cells || COUNT_##range(1, 1) > 0) {                                    \
        free(s->name);                                                         \
        s->name = NULL;                                                        \
    }
#define FREE_BLOCK(block, LIST) LIST(FREE_ARRAY)
    SPH_BLOCKS(SPH_SKIP, FREE_BLOCK)
#undef FREE_BLOCK
#undef FREE_ARRAY
}

void sph_state_free(struct sph_state *s)
{
    if (!s->dynamic)
        return;
    free_arrays(s, 1);
    free(s->own);
    memset(s, 0, sizeof *s);
}

int sph_state_reserve(struct sph_state *s, int np, int nb)
{
    if (!s->dynamic) {
        if (np > s->np_cap || nb > s->nb_cap)
            return msph_error_set(&s->err, MSPH_ELIMIT, NULL, 0, "np, nb",
                                  "%d particles (%d boundary) exceed the "
                                  "legacy capacity %d (%d)",
                                  np, nb, s->np_cap, s->nb_cap);
        return MSPH_OK;
    }
    free_arrays(s, 0);
    size_t n1 = (size_t)np + 1, b1 = (size_t)nb + 1;
    int fail = 0;
#define ALLOC_ARRAY(type, name, range, meaning, unit)                          \
    if (COUNT_##range(n1, b1) > 0)                                             \
        fail |= (s->name = calloc(COUNT_##range(n1, b1), sizeof(type))) == NULL;
#define ALLOC_BLOCK(block, LIST) LIST(ALLOC_ARRAY)
    SPH_BLOCKS(SPH_SKIP, ALLOC_BLOCK)
#undef ALLOC_BLOCK
#undef ALLOC_ARRAY
    if (fail) {
        free_arrays(s, 0);
        return msph_error_set(&s->err, MSPH_ENOMEM, NULL, 0, NULL,
                              "out of memory for %d particles", np);
    }
    s->np_cap = np;
    s->nb_cap = nb;
    return MSPH_OK;
}

int sph_cells_reserve(struct sph_state *s, int nct, int nplink)
{
    if (nct <= s->nct_cap && nplink <= s->nplink)
        return MSPH_OK;
    if (!s->dynamic) {
        if (nct > s->nct_cap)
            return msph_error_set(&s->err, MSPH_ELIMIT, NULL, 0, "cells",
                                  "the cell grid needs %d cells, over the "
                                  "legacy limit of %d",
                                  nct, s->nct_cap);
        return msph_error_set(&s->err, MSPH_ELIMIT, NULL, 0, "cells",
                              "a cell would hold more than %d particles "
                              "of one kind (legacy limit)",
                              s->nplink);
    }
    /* grow geometrically so that repeated growth stays cheap */
    int ncap = nct > s->nct_cap ? (nct > 2 * s->nct_cap ? nct : 2 * s->nct_cap)
                                : s->nct_cap;
    int nl = nplink > s->nplink
                 ? (nplink > 2 * s->nplink ? nplink : 2 * s->nplink)
                 : s->nplink;
    size_t c1 = (size_t)ncap + 1, l1 = (size_t)nl + 1;
    int *nc = calloc(2 * c1, sizeof(int));
    int *keep = calloc(c1, sizeof(int));
    int *ibox = calloc(2 * c1 * l1, sizeof(int));
    if (nc == NULL || keep == NULL || ibox == NULL) {
        free(nc);
        free(keep);
        free(ibox);
        return msph_error_set(&s->err, MSPH_ENOMEM, NULL, 0, NULL,
                              "out of memory for %d cells", ncap);
    }
    /* copy what is there: counts, kept counts and lists of both kinds */
    for (int kind = 1; kind <= 2; kind++) {
        for (int c = 0; c <= s->nct_cap; c++) {
            int cnt = *sph_nc(s, c, kind);
            const int *old = sph_cell_list(s, c, kind);
            nc[(kind - 1) * c1 + c] = cnt;
            memcpy(&ibox[((kind - 1) * c1 + c) * l1], old,
                   ((size_t)cnt + 1) * sizeof(int));
        }
    }
    for (int c = 0; c <= s->nct_cap; c++)
        keep[c] = s->nc_keep[c];
    free(s->nc);
    free(s->nc_keep);
    free(s->ibox);
    s->nc = nc;
    s->nc_keep = keep;
    s->ibox = ibox;
    s->nct_cap = ncap;
    s->nplink = nl;
    return MSPH_OK;
}
