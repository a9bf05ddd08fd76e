/* sph_state.h -- the solver's shared state as the C modules see it.
 *
 * One description serves both C programs:
 *  - in a hybrid build (make hybrid) the pointers point into legacy_f's
 *    COMMON blocks (compat/bind/common_state.c), with the legacy capacities;
 *  - in msph the same pointers point to storage allocated from the input
 *    (sph_state_reserve), so there is no fixed particle or cell limit.
 * Arrays indexed by particle, boundary particle or cell use the Fortran
 * index (element 0 unused), as the COMMON arrays of legacy_f/common.2D
 * are declared from 0.  Kind-dependent: compile with MSPH_XZ_KIND. */
#ifndef MSPH_SPH_STATE_H
#define MSPH_SPH_STATE_H

#include "msph_error.h"
#include "sph_blocks.h"
#include "xz_kind.h"

/* The members made from the table (sph_fields.h): a block of scalars is
 * reached through a pointer to its struct (s->ii->np, s->cr->eta2); an
 * array block gives one pointer per array, with its type (xz_t *xp,
 * float *up, int *iflag, ...; sph_fields.h has each one's meaning and
 * unit).  Particle arrays hold 1..np, boundary arrays 1..nb; the cell
 * arrays (nc, nc_keep, ibox) are read through the accessors below. */
#define SPH_SCALAR_STORAGE(block, member, LIST) struct sph_##block member;
#define SPH_SCALAR_POINTER(block, member, LIST) struct sph_##block *member;
#define SPH_ARRAY_POINTERS(block, LIST) LIST(SPH_POINTER)

/* the last snapshot number of the 4-digit names PART_nnnn, DETPART_nnnn
 * (the legacy's I4.4 prints **** beyond it) */
#define SPH_SNAPSHOTS_MAX 9999

struct sph_scalars { /* storage of the scalar blocks in msph */
    SPH_BLOCKS(SPH_SCALAR_STORAGE, SPH_SKIP)
};

struct sph_state {
    /* the scalar blocks: struct sph_indat_i *ii, ... (SPH_BLOCKS) */
    SPH_BLOCKS(SPH_SCALAR_POINTER, SPH_SKIP)
    /* the arrays of the array blocks, in the order of common.2D */
    SPH_BLOCKS(SPH_SKIP, SPH_ARRAY_POINTERS)

    int np_cap;     /* particle arrays hold indices 0..np_cap */
    int nb_cap;     /* boundary arrays hold indices 0..nb_cap */
    int nct_cap;    /* cell arrays hold cells 0..nct_cap */
    int nplink;     /* a cell list holds at most nplink particles of a kind */
    int dynamic;    /* 1: storage grows (msph); 0: legacy COMMON capacities */
    int threads;    /* msph --threads: threads of the pair visits (0, 1: serial;
                       src_c/cell_pairs_threads_2d.h) */
    int threads_ran; /* threads of the last threaded pass (what ran) */
    int loop_min;   /* a per-particle loop takes threads from this many
                       elements per thread (sph_loop_threads; msph: 4096,
                       MSPH_LOOP_MIN overrides) */
    double compute_s; /* wall seconds in the steps and density filters,
                         outputs and start-up excluded (sphysics_2d.c) */
    int fast;       /* msph --fast: 1 allows the fast mode's variants, which
                       do not keep the bits (docs/performance.md) */
    msph_error err; /* the error of the last failing call */
    struct sph_scalars *own; /* msph: storage of the scalar blocks */
    void *arrays; /* msph: the one allocation holding every particle-sized
                     array (sph_state.c); NULL in a hybrid build */
};

/* number of particles of kind (1 boundary, 2 fluid) in cell c */
static inline int *sph_nc(const struct sph_state *s, int c, int kind)
{
    return &s->nc[(kind - 1) * (s->nct_cap + 1) + c];
}

/* the list of cell c, kind: list[k] for k = 1..*sph_nc(s, c, kind) */
static inline int *sph_cell_list(const struct sph_state *s, int c, int kind)
{
    return &s->ibox[((kind - 1) * (s->nct_cap + 1) + c) * (s->nplink + 1)];
}

/* the threads of a per-particle loop over n elements (docs/performance.md
 * "Per-particle loops in threads (issue 15)"): s->threads, fewer when the
 * loop has under s->loop_min elements per thread, 1 for serial runs and
 * hybrids (threads 0).  The loops taking it are element-wise, or reduce in
 * an order-free way (max, min with the serial tie rule), so any thread
 * count gives the serial bytes:
 *   int nt = sph_loop_threads(s, n);
 *   #pragma omp parallel for num_threads(nt) if (nt > 1) schedule(static) */
static inline int sph_loop_threads(const struct sph_state *s, int n)
{
    int t = s->threads, per = s->loop_min > 0 ? s->loop_min : 1;
    if (t <= 1 || n < 2 * per)
        return 1;
    return n / per < t ? n / per : t;
}

/* an empty msph state (dynamic storage, no particles yet); MSPH_ENOMEM */
int sph_state_init(struct sph_state *s);
void sph_state_free(struct sph_state *s);

/* makes room for np particles of which nb are boundary particles: msph
 * allocates zeroed arrays; over a legacy COMMON capacity it is
 * MSPH_ELIMIT. */
int sph_state_reserve(struct sph_state *s, int np, int nb);

/* makes room for nct cells and nplink particles of one kind per cell,
 * keeping the lists already built; MSPH_ELIMIT over a legacy capacity */
int sph_cells_reserve(struct sph_state *s, int nct, int nplink);

#endif /* MSPH_SPH_STATE_H */
