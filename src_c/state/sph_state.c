/* sph_state.c -- storage of the solver state in msph (sph_state.h):
 * arrays sized from the input and grown on demand, zero-filled like the
 * COMMON blocks of legacy_f (the C twin of the BLOCK DATA unit
 * legacy_f/common_2D_blocks.f, src_c/twins.tsv).  Kind-dependent
 * (positions are xz_t). */
#include "sph_state.h"

#include <stdint.h>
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

/* The particle-sized arrays (every array whose COUNT_ is not 0) live in
 * one zeroed block, s->arrays: array number k (in the order of
 * sph_fields.h) starts at a page boundary plus 64 k' bytes, k' = k mod 64,
 * and takes a whole number of pages.  A separate allocation per array
 * would, for large runs, give every array its own page-aligned mapping, so
 * that element i of the twenty-odd arrays a pair touches falls into one
 * cache set of the L1 (64 sets of 64 bytes: a 4096-byte period) and they
 * evict one another; staggered by 64 bytes they spread over the sets.
 * Nothing else changes: each array is still zeroed, has its own type and
 * does not overlap any other. */
enum { ARRAY_PAGE = 4096, ARRAY_LINE = 64, ARRAY_SETS = ARRAY_PAGE / ARRAY_LINE };

/* the byte size of the slot of array number k holding bytes bytes: its
 * stagger and its bytes, rounded up to whole pages */
static size_t array_slot(size_t bytes, int k)
{
    size_t lead = (size_t)(k % ARRAY_SETS) * ARRAY_LINE;
    return (lead + bytes + ARRAY_PAGE - 1) / ARRAY_PAGE * ARRAY_PAGE;
}

/* frees the block of the particle-sized arrays, and the cell arrays too
 * when cells is 1 */
static void free_arrays(struct sph_state *s, int cells)
{
#define FREE_ARRAY(type, name, range, meaning, unit)                           \
    if (COUNT_##range(1, 1) > 0) {                                             \
        s->name = NULL;                                                        \
    } else if (cells) {                                                        \
        free(s->name);                                                         \
        s->name = NULL;                                                        \
    }
#define FREE_BLOCK(block, LIST) LIST(FREE_ARRAY)
    SPH_BLOCKS(SPH_SKIP, FREE_BLOCK)
#undef FREE_BLOCK
#undef FREE_ARRAY
    free(s->arrays);
    s->arrays = NULL;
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
    /* the block's size, then one zeroed allocation aligned to a page */
    size_t total = 0;
    int k = 0;
#define SIZE_ARRAY(type, name, range, meaning, unit)                           \
    if (COUNT_##range(n1, b1) > 0)                                             \
        total += array_slot(COUNT_##range(n1, b1) * sizeof(type), k++);
#define SIZE_BLOCK(block, LIST) LIST(SIZE_ARRAY)
    SPH_BLOCKS(SPH_SKIP, SIZE_BLOCK)
#undef SIZE_BLOCK
#undef SIZE_ARRAY
    s->arrays = calloc(1, total + ARRAY_PAGE);
    if (s->arrays == NULL)
        return msph_error_set(&s->err, MSPH_ENOMEM, NULL, 0, NULL,
                              "out of memory for %d particles", np);
    char *base = (char *)s->arrays;
    base += (ARRAY_PAGE - (uintptr_t)base % ARRAY_PAGE) % ARRAY_PAGE;
    size_t at = 0;
    k = 0;
#define PLACE_ARRAY(type, name, range, meaning, unit)                          \
    if (COUNT_##range(n1, b1) > 0) {                                           \
        s->name = (type *)(void *)(base + at +                                 \
                                   (size_t)(k % ARRAY_SETS) * ARRAY_LINE);     \
        at += array_slot(COUNT_##range(n1, b1) * sizeof(type), k++);           \
    }
#define PLACE_BLOCK(block, LIST) LIST(PLACE_ARRAY)
    SPH_BLOCKS(SPH_SKIP, PLACE_BLOCK)
#undef PLACE_BLOCK
#undef PLACE_ARRAY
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
