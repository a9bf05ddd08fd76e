/* common_2d.h -- legacy_f's COMMON blocks (legacy_f/common.2D) as C sees
 * them, for hybrid builds.  The scalar blocks are the structs of
 * sph_blocks.h; the array blocks follow, member for member, with the same
 * index ranges (from 0) and Fortran's column-major layout written as C
 * arrays with the indices reversed:
 *   nc(0:nct_max, 2)                    -> nc[kind-1][c]
 *   ibox(0:nplink_max, 0:nct_max, 2)    -> ibox[kind-1][c][k]
 *   A_MLS(6, 0:npar)                    -> A_MLS[i][k-1]
 * tests/test_c_common_layout.sh checks the correspondence by writing
 * values from Fortran and reading them back through this description.
 * Kind-dependent (positions are xz_t). */
#ifndef MSPH_COMMON_2D_H
#define MSPH_COMMON_2D_H

#include "fortran_names.h"
#include "sph_blocks.h"
#include "xz_kind.h"

struct common_part_xz {
    xz_t xp[NPAR + 1], zp[NPAR + 1], xo[NPAR + 1], zo[NPAR + 1];
};

struct common_part_r {
    float up[NPAR + 1], wp[NPAR + 1], rhop[NPAR + 1], p[NPAR + 1];
    float pm[NPAR + 1], cs[NPAR + 1], pVol[NPAR + 1], TEp[NPAR + 1];
    float pr[NPAR + 1], ax[NPAR + 1], az[NPAR + 1], ar[NPAR + 1];
    float aTE[NPAR + 1], xcor[NPAR + 1], zcor[NPAR + 1], udot[NPAR + 1];
    float wdot[NPAR + 1], rdot[NPAR + 1], TEdot[NPAR + 1], ux[NPAR + 1];
    float wx[NPAR + 1], xdot[NPAR + 1], zdot[NPAR + 1], uo[NPAR + 1];
    float wo[NPAR + 1], rhoo[NPAR + 1], po[NPAR + 1], TEo[NPAR + 1];
    float um1[NPAR + 1], wm1[NPAR + 1], rhom1[NPAR + 1], TEm1[NPAR + 1];
};

struct common_part_sps {
    float dudx[NPAR + 1], dudz[NPAR + 1], dwdx[NPAR + 1], dwdz[NPAR + 1];
    float tau_xx[NPAR + 1], tau_xz[NPAR + 1], tau_zz[NPAR + 1];
    float vort_a[NPAR + 1], vort_b[NPAR + 1];
};

struct common_part_filter {
    float sum_wab[NPAR + 1], rhop_sum[NPAR + 1];
    float A_MLS[NPAR + 1][6];
    float beta0_MLS[NPAR + 1], beta1x_MLS[NPAR + 1], beta1z_MLS[NPAR + 1];
};

struct common_part_dump {
    float ax_dump[NPAR + 1], az_dump[NPAR + 1], ar_dump[NPAR + 1];
};

struct common_part_bc {
    float xnb[NB_MAX + 1], znb[NB_MAX + 1], tnx[NB_MAX + 1], tnz[NB_MAX + 1];
    float deltap_back[NB_MAX + 1], deltap_fwd[NB_MAX + 1];
};

struct common_part_i {
    int iflag[NPAR + 1], iBP_prev[NB_MAX + 1], iBP_next[NB_MAX + 1];
};

struct common_msph_pi {
    int iphase[NPAR + 1], i_interface[NPAR + 1];
};

struct common_msph_pr {
    float colour[NPAR + 1], anx[NPAR + 1], anz[NPAR + 1], anorm[NPAR + 1];
    float unx[NPAR + 1], unz[NPAR + 1], curv_num[NPAR + 1];
    float curv_den[NPAR + 1], curv[NPAR + 1], fst_x[NPAR + 1];
    float fst_z[NPAR + 1];
};

struct common_cells {
    int nc[2][NCT_MAX + 1];
    int nc_keep[NCT_MAX + 1];
    int ibox[2][NCT_MAX + 1][NPLINK_MAX + 1];
};

extern struct sph_indat_i FORTRAN_NAME(indat_i);
extern struct sph_indat_r FORTRAN_NAME(indat_r);
extern struct sph_const_i FORTRAN_NAME(const_i);
extern struct sph_const_r FORTRAN_NAME(const_r);
extern struct sph_grid_i FORTRAN_NAME(grid_i);
extern struct sph_grid_r FORTRAN_NAME(grid_r);
extern struct sph_grid_d FORTRAN_NAME(grid_d);
extern struct sph_step_i FORTRAN_NAME(step_i);
extern struct sph_step_r FORTRAN_NAME(step_r);
extern struct common_part_xz FORTRAN_NAME(part_xz);
extern struct common_part_r FORTRAN_NAME(part_r);
extern struct common_part_sps FORTRAN_NAME(part_sps);
extern struct common_part_filter FORTRAN_NAME(part_filter);
extern struct common_part_dump FORTRAN_NAME(part_dump);
extern struct common_part_bc FORTRAN_NAME(part_bc);
extern struct common_part_i FORTRAN_NAME(part_i);
extern struct common_cells FORTRAN_NAME(cells);
extern struct sph_dumps FORTRAN_NAME(dumps);
extern struct sph_msph_i FORTRAN_NAME(msph_i);
extern struct sph_msph_r FORTRAN_NAME(msph_r);
extern struct common_msph_pi FORTRAN_NAME(msph_pi);
extern struct common_msph_pr FORTRAN_NAME(msph_pr);

#endif
