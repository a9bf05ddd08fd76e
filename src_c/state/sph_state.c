/* sph_state.c -- storage of the solver state in msph (sph_state.h):
 * arrays sized from the input and grown on demand, zero-filled like the
 * COMMON blocks of legacy_f.  Kind-dependent (positions are xz_t). */
#include "sph_state.h"

#include <stdlib.h>
#include <string.h>

/* the float arrays indexed by particle, listed once so that they are
 * allocated and freed together; returns their number (at most 64) */
static int particle_floats(struct sph_state *s, float **list[64])
{
    float **a[] = {&s->up,         &s->wp,         &s->rhop,     &s->p,
                   &s->pm,         &s->cs,         &s->pVol,     &s->TEp,
                   &s->pr,         &s->ax,         &s->az,       &s->ar,
                   &s->aTE,        &s->xcor,       &s->zcor,     &s->udot,
                   &s->wdot,       &s->rdot,       &s->TEdot,    &s->ux,
                   &s->wx,         &s->xdot,       &s->zdot,     &s->uo,
                   &s->wo,         &s->rhoo,       &s->po,       &s->TEo,
                   &s->um1,        &s->wm1,        &s->rhom1,    &s->TEm1,
                   &s->dudx,       &s->dudz,       &s->dwdx,     &s->dwdz,
                   &s->tau_xx,     &s->tau_xz,     &s->tau_zz,   &s->vort_a,
                   &s->vort_b,     &s->sum_wab,    &s->rhop_sum, &s->beta0_MLS,
                   &s->beta1x_MLS, &s->beta1z_MLS, &s->ax_dump,  &s->az_dump,
                   &s->ar_dump,    &s->colour,     &s->anx,      &s->anz,
                   &s->anorm,      &s->unx,        &s->unz,      &s->curv_num,
                   &s->curv_den,   &s->curv,       &s->fst_x,    &s->fst_z};
    int n = (int)(sizeof a / sizeof a[0]);
    memcpy(list, a, sizeof a);
    return n;
}

int sph_state_init(struct sph_state *s)
{
    memset(s, 0, sizeof *s);
    s->own = calloc(1, sizeof *s->own);
    if (s->own == NULL)
        return msph_error_set(&s->err, MSPH_ENOMEM, NULL, 0, NULL,
                              "out of memory");
    s->ii = &s->own->ii;
    s->ir = &s->own->ir;
    s->ci = &s->own->ci;
    s->cr = &s->own->cr;
    s->gi = &s->own->gi;
    s->gr = &s->own->gr;
    s->gd = &s->own->gd;
    s->si = &s->own->si;
    s->sr = &s->own->sr;
    s->du = &s->own->du;
    s->mi = &s->own->mi;
    s->mr = &s->own->mr;
    s->dynamic = 1;
    s->np_cap = -1;
    s->nb_cap = -1;
    s->nct_cap = -1;
    s->nplink = 0;
    return MSPH_OK;
}

static void free_particles(struct sph_state *s)
{
    float **list[64];
    int n = particle_floats(s, list);
    for (int k = 0; k < n; k++) {
        free(*list[k]);
        *list[k] = NULL;
    }
    free(s->xp);
    free(s->zp);
    free(s->xo);
    free(s->zo);
    free(s->A_MLS);
    free(s->iflag);
    free(s->iphase);
    free(s->i_interface);
    s->iphase = s->i_interface = NULL;
    s->xp = s->zp = s->xo = s->zo = NULL;
    s->A_MLS = NULL;
    s->iflag = NULL;
}

static void free_boundary(struct sph_state *s)
{
    float **b[] = {&s->xnb, &s->znb,         &s->tnx,
                   &s->tnz, &s->deltap_back, &s->deltap_fwd};
    for (size_t k = 0; k < sizeof b / sizeof b[0]; k++) {
        free(*b[k]);
        *b[k] = NULL;
    }
    free(s->iBP_prev);
    free(s->iBP_next);
    s->iBP_prev = s->iBP_next = NULL;
}

void sph_state_free(struct sph_state *s)
{
    if (!s->dynamic)
        return;
    free_particles(s);
    free_boundary(s);
    free(s->nc);
    free(s->nc_keep);
    free(s->ibox);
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
    free_particles(s);
    free_boundary(s);
    size_t n1 = (size_t)np + 1, b1 = (size_t)nb + 1;
    float **list[64];
    int n = particle_floats(s, list);
    int fail = 0;
    for (int k = 0; k < n; k++)
        fail |= (*list[k] = calloc(n1, sizeof(float))) == NULL;
    fail |= (s->xp = calloc(n1, sizeof(xz_t))) == NULL;
    fail |= (s->zp = calloc(n1, sizeof(xz_t))) == NULL;
    fail |= (s->xo = calloc(n1, sizeof(xz_t))) == NULL;
    fail |= (s->zo = calloc(n1, sizeof(xz_t))) == NULL;
    fail |= (s->A_MLS = calloc(6 * n1, sizeof(float))) == NULL;
    fail |= (s->iflag = calloc(n1, sizeof(int))) == NULL;
    fail |= (s->iphase = calloc(n1, sizeof(int))) == NULL;
    fail |= (s->i_interface = calloc(n1, sizeof(int))) == NULL;
    float **b[] = {&s->xnb, &s->znb,         &s->tnx,
                   &s->tnz, &s->deltap_back, &s->deltap_fwd};
    for (size_t k = 0; k < sizeof b / sizeof b[0]; k++)
        fail |= (*b[k] = calloc(b1, sizeof(float))) == NULL;
    fail |= (s->iBP_prev = calloc(b1, sizeof(int))) == NULL;
    fail |= (s->iBP_next = calloc(b1, sizeof(int))) == NULL;
    if (fail) {
        free_particles(s);
        free_boundary(s);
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
