/* sph_pair.h -- what the pair routines know about one visited pair
 * (i, j) once the kernel has been evaluated (spec algorithm.md 17.5 steps
 * 1-7): the quantities legacy_f passes one by one between pair_*_2D,
 * kernel_2D and viscosity_2D, and the two that legacy_f keeps in COMMON
 * (visc_pair in /msph_r/, the running visc_dt in /step_r/): here they
 * belong to the pair, so that nothing a pair computes lives in the shared
 * state.  The Fortran bindings (compat/bind) copy them to and from COMMON
 * for legacy callers. */
#ifndef MSPH_SPH_PAIR_H
#define MSPH_SPH_PAIR_H

#include "xz_kind.h"

struct sph_pair {
    int i, j;
    xz_t drx, drz;    /* x_i - x_j (XZ kind) */
    float rr2;        /* squared distance */
    float dux, dwz;   /* u_i - u_j, w_i - w_j */
    float frx, frz;   /* grad_i W: the kernel's, under KGC G_i */
    float frxj, frzj; /* under KGC the gradient G_j for j (set and read
                         only then: otherwise j's is (frx, frz);
                         riemann-and-corrections.md 3.2) */
    float wab;        /* W */
    float rhobar;     /* (rho_i + rho_j)/2 */
    float robar;      /* 2/(rho_i + rho_j) */
    float cbar;       /* (c_i + c_j)/2 */
    float dot;        /* (x_i - x_j).(v_i - v_j) */
    float visc;       /* the pair's viscosity coefficient (alpha or nu):
                         the run's, or pair_viscosity_2d's when the Micro-SPH
                         phases' differ (legacy_f: visc_pair) */
    float visc_dt;    /* dot/(rr2 + eta2): this pair's term of the viscous
                         time-step monitor (algorithm.md 5.4; legacy_f
                         takes the running maximum in visc_dt) */
};

#endif /* MSPH_SPH_PAIR_H */
