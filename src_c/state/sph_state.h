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

struct sph_scalars { /* storage of the scalar blocks in msph */
    struct sph_indat_i ii;
    struct sph_indat_r ir;
    struct sph_const_i ci;
    struct sph_const_r cr;
    struct sph_grid_i gi;
    struct sph_grid_r gr;
    struct sph_grid_d gd;
    struct sph_step_i si;
    struct sph_step_r sr;
    struct sph_dumps du;
    struct sph_msph_i mi;
    struct sph_msph_r mr;
};

struct sph_state {
    /* scalar blocks (common.2D, same names) */
    struct sph_indat_i *ii;
    struct sph_indat_r *ir;
    struct sph_const_i *ci;
    struct sph_const_r *cr;
    struct sph_grid_i *gi;
    struct sph_grid_r *gr;
    struct sph_grid_d *gd;
    struct sph_step_i *si;
    struct sph_step_r *sr;
    struct sph_dumps *du;
    struct sph_msph_i *mi; /* Micro-SPH options (/msph_i/, /msph_r/) */
    struct sph_msph_r *mr;

    /* particle arrays, index 1..np (COMMON /part_xz/, /part_r/, ...) */
    xz_t *xp, *zp, *xo, *zo;
    float *up, *wp, *rhop, *p, *pm, *cs, *pVol, *TEp, *pr;
    float *ax, *az, *ar, *aTE, *xcor, *zcor;
    float *udot, *wdot, *rdot, *TEdot, *ux, *wx, *xdot, *zdot;
    float *uo, *wo, *rhoo, *po, *TEo, *um1, *wm1, *rhom1, *TEm1;
    float *dudx, *dudz, *dwdx, *dwdz, *tau_xx, *tau_xz, *tau_zz;
    float *vort_a, *vort_b;
    float *sum_wab, *rhop_sum;
    float *A_MLS; /* 6 per particle: A_MLS[6*i + k - 1], k = 1..6 */
    float *beta0_MLS, *beta1x_MLS, *beta1z_MLS;
    float *ax_dump, *az_dump, *ar_dump;
    int *iflag;
    /* Micro-SPH per particle (COMMON /msph_pi/, /msph_pr/) */
    int *iphase, *i_interface;
    float *colour, *anx, *anz, *anorm, *unx, *unz;
    float *curv_num, *curv_den, *curv, *fst_x, *fst_z;
    /* boundary arrays, index 1..nb (COMMON /part_bc/, /part_i/) */
    float *xnb, *znb, *tnx, *tnz, *deltap_back, *deltap_fwd;
    int *iBP_prev, *iBP_next;
    /* cell lists (COMMON /cells/): use the accessors below */
    int *nc, *nc_keep, *ibox;

    int np_cap;     /* particle arrays hold indices 0..np_cap */
    int nb_cap;     /* boundary arrays hold indices 0..nb_cap */
    int nct_cap;    /* cell arrays hold cells 0..nct_cap */
    int nplink;     /* a cell list holds at most nplink particles of a kind */
    int dynamic;    /* 1: storage grows (msph); 0: legacy COMMON capacities */
    msph_error err; /* the error of the last failing call */
    struct sph_scalars *own; /* msph: storage of the scalar blocks */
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

#endif
