/* viscosity_args.h -- the argument list of the viscosity routines
 * (legacy_f/viscosity_*_2D.f: i, j, drx, drz, rr2, dux, dwz, frx, frz,
 * frxj, frzj, dot, rhobar, robar, cbar, termi, termj, by reference) and the C
 * twins' struct sph_pair, converted both ways for the interop files
 * viscosity_2d.c, viscosity_artificial_2d.c, viscosity_laminar_2d.c and
 * viscosity_laminar_sps_2d.c.  The pair's viscosity, which the C twins
 * find in the pair (q->visc), is COMMON visc_pair for the Fortran ones:
 * it is taken from there for a Fortran caller and put there before a
 * Fortran routine is called (the bindings' job, as LAPACKE's work layer
 * fills in what the legacy interface expects). */
#ifndef MSPH_VISCOSITY_ARGS_H
#define MSPH_VISCOSITY_ARGS_H

#include "common_state.h"
#include "sph_pair.h"

/* a viscosity routine as Fortran sees it */
typedef void (*fortran_viscosity_fn)(int *i, int *j, xz_t *drx, xz_t *drz,
                                     float *rr2, float *dux, float *dwz,
                                     float *frx, float *frz, float *frxj,
                                     float *frzj, float *dot, float *rhobar,
                                     float *robar, float *cbar, float *termi,
                                     float *termj);

/* the pair of a Fortran call */
static inline struct sph_pair
viscosity_pair(const int *i, const int *j, const xz_t *drx, const xz_t *drz,
               const float *rr2, const float *dux, const float *dwz,
               const float *frx, const float *frz, const float *frxj,
               const float *frzj, const float *dot, const float *rhobar,
               const float *robar, const float *cbar)
{
    struct sph_pair q = {.i = *i,
                         .j = *j,
                         .drx = *drx,
                         .drz = *drz,
                         .rr2 = *rr2,
                         .dux = *dux,
                         .dwz = *dwz,
                         .frx = *frx,
                         .frz = *frz,
                         .frxj = *frxj,
                         .frzj = *frzj,
                         .rhobar = *rhobar,
                         .robar = *robar,
                         .cbar = *cbar,
                         .dot = *dot,
                         .visc = msph_common_state()->mr->visc_pair};
    return q;
}

/* calls the Fortran routine f on the pair q */
static inline void viscosity_call_fortran(fortran_viscosity_fn f,
                                          const struct sph_pair *q,
                                          float *termi, float *termj)
{
    int i = q->i, j = q->j;
    xz_t drx = q->drx, drz = q->drz;
    float rr2 = q->rr2, dux = q->dux, dwz = q->dwz, frx = q->frx;
    /* j's gradient is set in the pair only under KGC (pair_prepare.h) */
    int kgc = msph_common_state()->ii->i_kernelcorrection == 2;
    float frxj = kgc ? q->frxj : q->frx, frzj = kgc ? q->frzj : q->frz;
    float frz = q->frz, dot = q->dot,
          rhobar = q->rhobar, robar = q->robar;
    float cbar = q->cbar;
    msph_common_state()->mr->visc_pair = q->visc;
    f(&i, &j, &drx, &drz, &rr2, &dux, &dwz, &frx, &frz, &frxj, &frzj, &dot,
      &rhobar, &robar, &cbar, termi, termj);
}

#endif /* MSPH_VISCOSITY_ARGS_H */
