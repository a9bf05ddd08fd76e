/* sph_blocks.h -- the scalar parts of the solver's shared state, one C
 * struct per COMMON block of legacy_f/common.2D, member for member in the
 * same order and with the same types and names, so that a struct can be
 * laid over its COMMON block (compat/bind/common_2d.h) and the C modules read
 * like their Fortran twins.  See legacy_f/common.2D for the meaning of
 * every member.  Kind-independent (no positions here). */
#ifndef MSPH_SPH_BLOCKS_H
#define MSPH_SPH_BLOCKS_H

/* legacy capacities of the COMMON arrays (common.2D parameters) */
enum {
    NPAR = 100000,    /* particles: np < NPAR */
    NB_MAX = 12000,   /* boundary particles: nb < NB_MAX */
    NCT_MAX = 30000,  /* cells */
    NPLINK_MAX = 120, /* particles of one kind in one cell */
    NDUMP_MAX = 64,
    NREGION_MAX = 32, /* Micro-SPH phase regions */
    NPHASE_MAX = 8    /* Micro-SPH phases */
};

struct sph_indat_i { /* COMMON /indat_i/ */
    int i_kernel, i_algorithm, i_densityFilter, i_viscos, IBC;
    int i_periodicOBs[3];
    int lattice, i_EoS, np, nb, nbf, nbfm, ivar_dt, i_restartRun;
    int i_kernelcorrection, iRiemannSolver, iTVD, i_vort;
    int ndt_VerletPerform, ndt_FilterPerform, ndt_DBCPerform;
};

struct sph_indat_r { /* COMMON /indat_r/ */
    float h_SWL, B, gamma, coef, eps, rho0, viscos_val, visc_wall;
    float vlx, vly, vlz, dx, dy, dz, h, dt, tmax, out, trec_ini;
    float dtrec_det, t_sta_det, t_end_det, CFL_number, TE0, beta_lim;
};

struct sph_const_i { /* COMMON /const_i/ */
    int i_gamma, i_tensile, nstart;
};

struct sph_const_r { /* COMMON /const_r/ */
    float cs0, vnorm_mass, ovbeta, ovbeta2, deltap, Smag, Blin;
    float pi, twopi, two_h, four_h, six_h, h_100, h_1000, hh, fourh2;
    float a1, a2, aa, a24, c1, d1, c2, e1, b1, f1, Awen, Bwen, adh;
    float Wdeltap, od_Wdeltap, eta, eta2, one_over_h, one_over_2h;
    float grx, grz;
};

struct sph_grid_i { /* COMMON /grid_i/ */
    int ncx, ncz, nct, ncz_ini, nct_ini;
};

struct sph_grid_r { /* COMMON /grid_r/ */
    float xmin, xmax, zmin, zmax, zcontrol, zmax_ini, xtrash, ztrash;
    float xmax_container, xmin_container, zmin_container;
};

struct sph_grid_d { /* COMMON /grid_d/ */
    double xmax_container_double, xmin_container_double;
};

struct sph_step_i { /* COMMON /step_i/ */
    int itime, ngrab, ngrabdet, icount_DBC, icount_Verlet;
    int i_DBCstep, iSnapshot, nlost;
};

struct sph_step_r { /* COMMON /step_r/ */
    float time, visc_dt, dt1, dt2, dtnew, E_acc, D_acc;
};

struct sph_msph_i { /* COMMON /msph_i/ (Micro-SPH) */
    int i_microsph, nphase, icolour_phase, i_adhesion_model, nregion;
    int i_visc_phases;
    int iregion_phase[NREGION_MAX], iregion_kind[NREGION_MAX];
    int iregion_line[NREGION_MAX];
};

struct sph_msph_r { /* COMMON /msph_r/ (Micro-SPH) */
    float sigma_st, eps_n, gamma_coh, body_fx, body_fz;
    float clabel_min, clabel_max;
    float visc_phase[NPHASE_MAX], beta_phase[NPHASE_MAX];
    float region_val[NREGION_MAX][4]; /* region_val(1:4, k) */
    float dt_capillary, dt_viscous, visc_pair, h_adh, adh_c1, adh_c2;
};

struct sph_dumps { /* COMMON /dumps/ */
    int ndump;
    int idump_steps[NDUMP_MAX];
};

#endif
