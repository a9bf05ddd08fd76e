/* sph_pair.h -- what the pair routines know about one visited pair
 * (i, j) once the kernel has been evaluated (spec algorithm.md 17.5 steps
 * 1-7): the quantities legacy_f passes one by one between pair_*_2D,
 * kernel_2D and viscosity_2D. */
#ifndef SPH_PAIR_H
#define SPH_PAIR_H

#include "xz_kind.h"

struct sph_pair {
    int i, j;
    xz_t drx, drz;  /* x_i - x_j (XZ kind) */
    float rr2;      /* squared distance */
    float dux, dwz; /* u_i - u_j, w_i - w_j */
    float frx, frz; /* grad_i W */
    float wab;      /* W */
    float rhobar;   /* (rho_i + rho_j)/2 */
    float robar;    /* 2/(rho_i + rho_j) */
    float cbar;     /* (c_i + c_j)/2 */
    float dot;      /* (x_i - x_j).(v_i - v_j) */
};

#endif
