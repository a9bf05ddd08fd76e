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

/* one particle's mass and the force sums a force pair adds to (spec
 * algorithm.md 17.5 steps 9-14: ax, az, aTE, ar, xcor, zcor), as the pair
 * functions of pair_prepare.h and the viscosities read and update them:
 * copies of the state's values, loaded before and stored after the
 * updates, which are the legacy ones in the legacy order */
struct sph_sums {
    float pm; /* the mass (read only) */
    float ax, az, aTE, ar, xcor, zcor;
};

/* the values of one particle that a force pair reads (pair_prepare.h) */
struct sph_pair_vals {
    float up, wp, rhop, cs, pr, p;
};

/* particle i of a run of force pairs (i, j1), (i, j2), ... of one visit
 * (cell_visit.h, the force visits): its values, read once for the run, and
 * its sums, kept here across the run and stored after it.  i is none of
 * its partners and the pairs of a run touch i's sums only here, so every
 * sum gets the pair-by-pair updates in the legacy order. */
struct sph_pair_i {
    struct sph_pair_vals v;
    struct sph_sums sum;
};

#endif /* MSPH_SPH_PAIR_H */
