/* sph_fields.h -- the one description of the solver's shared state: every
 * COMMON block of legacy_f/common.2D with its members, in the same order,
 * each with its C type, its index range, its meaning and its unit.  The C
 * declarations are made from these lists (plain X-macros):
 *   src_c/state/sph_blocks.h   the structs of the scalar blocks
 *   src_c/state/sph_state.h    the pointers of struct sph_state
 *   src_c/state/sph_state.c    what msph allocates and frees
 *   compat/bind/common_2d.h    the structs laid over the array blocks
 *   compat/bind/common_state.c the pointers set into the COMMON blocks
 * and tests/test_state_table.sh checks the lists against common.2D (blocks,
 * members, order, types, ranges, layout) and that every field has its
 * meaning and unit.  A change of common.2D is made here, once.
 *
 * A block list SPH_<BLOCK>(X) calls X(type, name, range, meaning, unit)
 * per member:
 *   type     int (Fortran integer), float (real), double (real*8), xz_t
 *            (real(kind_p), the XZ kind of xz_kind.h)
 *   name     the member's name, spelt as in common.2D's COMMON statement
 *   range    one of the ranges below (SCALAR, PAR, NB, ...)
 *   meaning  what the field holds (spec algorithm.md, deck-format.md,
 *            microsph.md; "INDAT n" = line n of INDAT)
 *   unit     SI; "-" for dimensionless numbers, counters, flags, choices
 *            and indices.  2-D: masses are per unit depth (kg/m), volumes
 *            are areas (m^2), W has 1/m^2.
 * Arrays indexed by particle (1..np), boundary particle (1..nb) or cell
 * start at 0 (element 0 unused), so that C indexes them with the Fortran
 * index.  Kind-independent: xz_t appears only as a token here. */
#ifndef MSPH_SPH_FIELDS_H
#define MSPH_SPH_FIELDS_H

/* the legacy capacities: P(fortran name, C name, value, meaning) */
/* clang-format off */
#define SPH_PARAMS(P)                                                        \
    P(npar,        NPAR,        100000, "particles: np < NPAR")              \
    P(nb_max,      NB_MAX,      12000,  "boundary particles: nb < NB_MAX")   \
    P(nct_max,     NCT_MAX,     30000,  "cells")                             \
    P(nplink_max,  NPLINK_MAX,  120,    "particles of one kind in one cell") \
    P(nregion_max, NREGION_MAX, 32,     "Micro-SPH phase regions")           \
    P(nphase_max,  NPHASE_MAX,  8,      "Micro-SPH phases")               \
    P(nfreq_max,   NFREQ_MAX,   21,     "paddle frequencies: Nfreq < NFREQ_MAX") \
    P(nprescr_max, NPRESCR_MAX, 20001,  "records of a prescribed paddle motion") \
    P(nfb_max,     NFB_MAX,     21,     "floating bodies") \
    P(nwedge_max,  NWEDGE_MAX,  1000,   "samples of the wedge motion file")
/* clang-format on */
#define SPH_PARAM_ENUM(f, c, v, meaning) c = v,
enum { SPH_PARAMS(SPH_PARAM_ENUM) NDUMP_MAX = 64 /* idump_steps(64) */ };

/* The index ranges.  For range R:
 *   SPH_RANGE_R  the dimensions as common.2D declares them ("" for a scalar)
 *   SPH_DIM_R    the C declarator of a block struct's member: Fortran's
 *                column-major layout written as C arrays with the indices
 *                reversed, so nc(c, kind) is nc[kind-1][c] and A_MLS(k, i)
 *                is A_MLS[i][k-1]
 *   SPH_FIRST_R  the subscripts of the first element (s->x = &b->x[0]...),
 *                for the ranges of the array blocks */
/* clang-format off */
/* SCALAR: a single value */
#define SPH_RANGE_SCALAR   ""
#define SPH_DIM_SCALAR
/* N3: 3 values, 1..3 */
#define SPH_RANGE_N3       "3"
#define SPH_DIM_N3         [3]
/* DUMP: the dump steps, 1..64 */
#define SPH_RANGE_DUMP     "64"
#define SPH_DIM_DUMP       [NDUMP_MAX]
/* REGION: per phase region, 1..nregion_max */
#define SPH_RANGE_REGION   "nregion_max"
#define SPH_DIM_REGION     [NREGION_MAX]
/* REGION4: 4 values per phase region */
#define SPH_RANGE_REGION4  "4,nregion_max"
#define SPH_DIM_REGION4    [NREGION_MAX][4]
/* PHASE: per phase, 1..nphase_max */
#define SPH_RANGE_PHASE    "nphase_max"
#define SPH_DIM_PHASE      [NPHASE_MAX]
/* FREQ: per paddle frequency, 0..nfreq_max */
#define SPH_RANGE_FREQ     "0:nfreq_max"
#define SPH_DIM_FREQ       [NFREQ_MAX + 1]
/* PRESCR: per record of the prescribed paddle motion, 0..nprescr_max */
#define SPH_RANGE_PRESCR   "0:nprescr_max"
#define SPH_DIM_PRESCR     [NPRESCR_MAX + 1]
/* FB: per floating body, 0..nfb_max (0 unused, except nb_FB(0) = nbfm) */
#define SPH_RANGE_FB       "0:nfb_max"
#define SPH_DIM_FB         [NFB_MAX + 1]
#define SPH_FIRST_FB       [0]
/* WEDGE: per sample of the wedge motion, 0..nwedge_max */
#define SPH_RANGE_WEDGE    "0:nwedge_max"
#define SPH_DIM_WEDGE      [NWEDGE_MAX + 1]
/* PAR: per particle */
#define SPH_RANGE_PAR      "0:npar"
#define SPH_DIM_PAR        [NPAR + 1]
#define SPH_FIRST_PAR      [0]
/* PAR6: 6 values per particle */
#define SPH_RANGE_PAR6     "6,0:npar"
#define SPH_DIM_PAR6       [NPAR + 1][6]
#define SPH_FIRST_PAR6     [0][0]
/* NB: per boundary particle */
#define SPH_RANGE_NB       "0:nb_max"
#define SPH_DIM_NB         [NB_MAX + 1]
#define SPH_FIRST_NB       [0]
/* CELL: per cell */
#define SPH_RANGE_CELL     "0:nct_max"
#define SPH_DIM_CELL       [NCT_MAX + 1]
#define SPH_FIRST_CELL     [0]
/* CELL2: per cell and kind */
#define SPH_RANGE_CELL2    "0:nct_max,2"
#define SPH_DIM_CELL2      [2][NCT_MAX + 1]
#define SPH_FIRST_CELL2    [0][0]
/* LINK: per slot of a cell list, cell and kind */
#define SPH_RANGE_LINK     "0:nplink_max,0:nct_max,2"
#define SPH_DIM_LINK       [2][NCT_MAX + 1][NPLINK_MAX + 1]
#define SPH_FIRST_LINK     [0][0][0]
/* clang-format on */

/* ------------------------------------------------------------------------
 * The blocks, in the order of common.2D.  S(block, member, LIST) for a
 * block of scalars (and small fixed arrays): struct sph_<block>, reached
 * as s-><member>; A(block, LIST) for a block of particle, boundary or cell
 * arrays, each reached as s-><name> (struct common_<block> in hybrids). */
/* clang-format off */
#define SPH_BLOCKS(S, A)                     \
    S(indat_i, ii, SPH_INDAT_I)              \
    S(indat_r, ir, SPH_INDAT_R)              \
    S(const_i, ci, SPH_CONST_I)              \
    S(const_r, cr, SPH_CONST_R)              \
    S(grid_i,  gi, SPH_GRID_I)               \
    S(grid_r,  gr, SPH_GRID_R)               \
    S(grid_d,  gd, SPH_GRID_D)               \
    S(step_i,  si, SPH_STEP_I)               \
    S(step_r,  sr, SPH_STEP_R)               \
    A(part_xz,     SPH_PART_XZ)              \
    A(part_r,      SPH_PART_R)               \
    A(part_sps,    SPH_PART_SPS)             \
    A(part_filter, SPH_PART_FILTER)          \
    A(part_dump,   SPH_PART_DUMP)            \
    A(part_bc,     SPH_PART_BC)              \
    A(part_i,      SPH_PART_I)               \
    A(cells,       SPH_CELLS)                \
    S(msph_i,  mi, SPH_MSPH_I)               \
    S(msph_r,  mr, SPH_MSPH_R)               \
    A(msph_pi,     SPH_MSPH_PI)              \
    A(msph_pr,     SPH_MSPH_PR)              \
    S(dumps,   du, SPH_DUMPS)                \
    S(objects_i, bi, SPH_OBJECTS_I)          \
    S(objects_r, br, SPH_OBJECTS_R)          \
    A(objects_nb,  SPH_OBJECTS_NB)           \
    S(bodies_i,  fi, SPH_BODIES_I)           \
    S(bodies_r,  fr, SPH_BODIES_R)           \
    A(bodies_xz,   SPH_BODIES_XZ)            \
    A(bodies_nb,   SPH_BODIES_NB)            \
    A(riemann_r,   SPH_RIEMANN_R)            \
    A(kercor_r,    SPH_KERCOR_R)

/* ---- run parameters read from INDAT (spec deck-format.md 6) ---- */
#define SPH_INDAT_I(X) \
    X(int, i_kernel,           SCALAR, "kernel: 1 Gaussian, 2 quadratic, 3 cubic spline, 5 Wendland quintic (INDAT 1)", "-") \
    X(int, i_algorithm,        SCALAR, "time stepping: 1 predictor-corrector, 2 Verlet, 3 symplectic, 4 Beeman (INDAT 2)", "-") \
    X(int, i_densityFilter,    SCALAR, "density filter: 0 none, 1 Shepard, 2 MLS (INDAT 3)", "-") \
    X(int, i_viscos,           SCALAR, "viscosity: 1 artificial, 2 laminar, 3 laminar + SPS (INDAT 4)", "-") \
    X(int, IBC,                SCALAR, "boundary condition: 1 Monaghan repulsive force, 2 Dalrymple dynamic particles (INDAT 5)", "-") \
    X(int, i_periodicOBs,      N3,     "1: periodic in x, y, z (INDAT 6-8; only x is implemented)", "-") \
    X(int, lattice,            SCALAR, "fluid lattice: 1 simple cubic, 2 body-centred (INDAT 9)", "-") \
    X(int, i_EoS,              SCALAR, "equation of state: 1 Tait, 2 ideal gas, 3 Morris (INDAT 10)", "-") \
    X(int, np,                 SCALAR, "number of particles, boundary ones first (INDAT 26)", "-") \
    X(int, nb,                 SCALAR, "number of boundary particles, 1..nb (INDAT 27)", "-") \
    X(int, nbf,                SCALAR, "number of fixed boundary particles, 1..nbf (INDAT 28)", "-") \
    X(int, nbfm,               SCALAR, "last boundary particle with prescribed motion (Floating_Bodies.txt; 0 without floating bodies)", "-") \
    X(int, ivar_dt,            SCALAR, "1: variable (CFL) time step (INDAT 29)", "-") \
    X(int, i_restartRun,       SCALAR, "start: 0 new run, 1 restart, 2 new run with check-pointing, 3 restart with check-pointing (INDAT 37)", "-") \
    X(int, i_kernelcorrection, SCALAR, "0 none, 1 kernel correction, 2 kernel-gradient correction (INDAT 40)", "-") \
    X(int, iRiemannSolver,     SCALAR, "Riemann solver: 0 none, 1 conservative, 2 non-conservative (INDAT 41)", "-") \
    X(int, iTVD,               SCALAR, "1: MUSCL reconstruction (INDAT 42)", "-") \
    X(int, i_vort,             SCALAR, "1: write VORT_ files (INDAT 44)", "-") \
    X(int, ndt_VerletPerform,  SCALAR, "Verlet: a mixing (Euler) step every N steps (INDAT 45)", "-") \
    X(int, ndt_FilterPerform,  SCALAR, "density filter every N steps (INDAT 46)", "-") \
    X(int, ndt_DBCPerform,     SCALAR, "Dalrymple boundary densities updated every N steps (INDAT 47)", "-")

#define SPH_INDAT_R(X) \
    X(float, h_SWL,      SCALAR, "still-water depth (INDAT 11)", "m") \
    X(float, B,          SCALAR, "Tait pressure constant (INDAT 12)", "Pa") \
    X(float, gamma,      SCALAR, "EoS exponent, 7 for Tait (INDAT 13)", "-") \
    X(float, coef,       SCALAR, "sound-speed coefficient (INDAT 14)", "-") \
    X(float, eps,        SCALAR, "XSPH coefficient, 0.5 (INDAT 15)", "-") \
    X(float, rho0,       SCALAR, "reference density (INDAT 16)", "kg/m^3") \
    X(float, viscos_val, SCALAR, "artificial viscosity alpha (i_viscos 1, -) or kinematic viscosity nu (m^2/s) (INDAT 17)", "- or m^2/s") \
    X(float, visc_wall,  SCALAR, "Monaghan wall-friction viscosity (INDAT 18)", "m^2/s") \
    X(float, vlx,        SCALAR, "box length in x (INDAT 19)", "m") \
    X(float, vly,        SCALAR, "box length in y, 0 (INDAT 20)", "m") \
    X(float, vlz,        SCALAR, "box length in z (INDAT 21)", "m") \
    X(float, dx,         SCALAR, "particle spacing in x (INDAT 22)", "m") \
    X(float, dy,         SCALAR, "particle spacing in y, 0 (INDAT 23)", "m") \
    X(float, dz,         SCALAR, "particle spacing in z (INDAT 24)", "m") \
    X(float, h,          SCALAR, "smoothing length (INDAT 25)", "m") \
    X(float, dt,         SCALAR, "time step (INDAT 30; the current one with ivar_dt = 1)", "s") \
    X(float, tmax,       SCALAR, "end time (INDAT 31)", "s") \
    X(float, out,        SCALAR, "PART output interval (INDAT 32)", "s") \
    X(float, trec_ini,   SCALAR, "first output time (INDAT 33)", "s") \
    X(float, dtrec_det,  SCALAR, "DETPART interval (INDAT 34)", "s") \
    X(float, t_sta_det,  SCALAR, "DETPART start time (INDAT 35)", "s") \
    X(float, t_end_det,  SCALAR, "DETPART end time (INDAT 36)", "s") \
    X(float, CFL_number, SCALAR, "CFL number (INDAT 38)", "-") \
    X(float, TE0,        SCALAR, "initial thermal energy, ideal gas; not used (INDAT 39)", "J/kg") \
    X(float, beta_lim,   SCALAR, "MUSCL limiter parameter (INDAT 43)", "-")

/* ---- constants derived at start-up (algorithm.md 2, 3, 17.1) ---- */
#define SPH_CONST_I(X) \
    X(int, i_gamma,   SCALAR, "Tait exponent nint(gamma)", "-") \
    X(int, i_tensile, SCALAR, "1: tensile correction (Gaussian and cubic kernels)", "-") \
    X(int, nstart,    SCALAR, "first particle integrated: 1 (Dalrymple) or nb + 1 (Monaghan)", "-")

#define SPH_CONST_R(X) \
    X(float, cs0,         SCALAR, "reference sound speed c0 = sqrt(gamma B/rho0) (Tait only)", "m/s") \
    X(float, vnorm_mass,  SCALAR, "mass factor m_f: 1 simple cubic, 0.5 body-centred", "-") \
    X(float, ovbeta,      SCALAR, "1/beta_c, beta_c = coef/10 (Monaghan; else 0)", "-") \
    X(float, ovbeta2,     SCALAR, "1/beta_c**2 (Monaghan; else 0)", "-") \
    X(float, deltap,      SCALAR, "SPS spacing sqrt(dx**2 + dz**2)/2", "m") \
    X(float, Smag,        SCALAR, "SPS Smagorinsky term (0.12 deltap)**2", "m^2") \
    X(float, Blin,        SCALAR, "SPS constant (2/3) 0.0066 deltap**2", "m^2") \
    X(float, pi,          SCALAR, "pi in single precision", "-") \
    X(float, twopi,       SCALAR, "2 pi", "-") \
    X(float, two_h,       SCALAR, "2h, the cell size", "m") \
    X(float, four_h,      SCALAR, "4h", "m") \
    X(float, six_h,       SCALAR, "6h", "m") \
    X(float, h_100,       SCALAR, "h/100", "m") \
    X(float, h_1000,      SCALAR, "h/1000", "m") \
    X(float, hh,          SCALAR, "h**2", "m^2") \
    X(float, fourh2,      SCALAR, "4h**2, the squared kernel support", "m^2") \
    X(float, a1,          SCALAR, "kernel constant 1/pi (Gaussian) or 10/(7 pi) (quadratic, cubic)", "-") \
    X(float, a2,          SCALAR, "kernel constant a1/h**2", "1/m^2") \
    X(float, aa,          SCALAR, "kernel constant a1/h**3", "1/m^3") \
    X(float, a24,         SCALAR, "cubic kernel a2/4", "1/m^2") \
    X(float, c1,          SCALAR, "cubic kernel gradient -3 aa", "1/m^3") \
    X(float, d1,          SCALAR, "cubic kernel gradient 9 aa/4", "1/m^3") \
    X(float, c2,          SCALAR, "cubic kernel gradient -3 aa/4", "1/m^3") \
    X(float, e1,          SCALAR, "quadratic kernel gradient 21 aa/20", "1/m^3") \
    X(float, b1,          SCALAR, "quadratic kernel 21 a2/20", "1/m^2") \
    X(float, f1,          SCALAR, "Gaussian kernel gradient -2 aa", "1/m^3") \
    X(float, Awen,        SCALAR, "Wendland kernel 0.557/h**2", "1/m^2") \
    X(float, Bwen,        SCALAR, "Wendland kernel gradient -2.7852/h**3", "1/m^3") \
    X(float, adh,         SCALAR, "W(0) of the kernel", "1/m^2") \
    X(float, Wdeltap,     SCALAR, "W(delta p) of the tensile correction", "1/m^2") \
    X(float, od_Wdeltap,  SCALAR, "1/W(delta p)", "m^2") \
    X(float, eta,         SCALAR, "0.1 h", "m") \
    X(float, eta2,        SCALAR, "(0.1 h)**2, the singularity guard of r**2", "m^2") \
    X(float, one_over_h,  SCALAR, "1/h", "1/m") \
    X(float, one_over_2h, SCALAR, "1/(2h)", "1/m") \
    X(float, grx,         SCALAR, "gravity x", "m/s^2") \
    X(float, grz,         SCALAR, "gravity z, -9.81 (MICROSPH may change it)", "m/s^2")

/* ---- cell grid and domain (algorithm.md 2 item 11, 11, 17.15) ---- */
#define SPH_GRID_I(X) \
    X(int, ncx,     SCALAR, "cells in x", "-") \
    X(int, ncz,     SCALAR, "cells in z (grows with the fluid)", "-") \
    X(int, nct,     SCALAR, "cells ncx ncz", "-") \
    X(int, ncz_ini, SCALAR, "ncz at start-up", "-") \
    X(int, nct_ini, SCALAR, "nct at start-up", "-")

#define SPH_GRID_R(X) \
    X(float, xmin,           SCALAR, "cell-grid origin x", "m") \
    X(float, xmax,           SCALAR, "cell-grid limit x", "m") \
    X(float, zmin,           SCALAR, "cell-grid origin z", "m") \
    X(float, zmax,           SCALAR, "cell-grid limit z (grows above zcontrol)", "m") \
    X(float, zcontrol,       SCALAR, "grid top at start-up, zmin + 2 ncz h", "m") \
    X(float, zmax_ini,       SCALAR, "zmax at start-up, with its 0.1h margin (gate)", "m") \
    X(float, xtrash,         SCALAR, "x of the parking place of lost particles, 2 xmax", "m") \
    X(float, ztrash,         SCALAR, "z of the parking place of lost particles, 0", "m") \
    X(float, xmax_container, SCALAR, "container x limit from the boundary particles (periodic: + m_f dx)", "m") \
    X(float, xmin_container, SCALAR, "container x origin from the boundary particles", "m") \
    X(float, zmin_container, SCALAR, "container z origin from the boundary particles", "m")

#define SPH_GRID_D(X) \
    X(double, xmax_container_double, SCALAR, "xmax_container in double, for periodic wrapping", "m") \
    X(double, xmin_container_double, SCALAR, "xmin_container in double, for periodic wrapping", "m")

/* ---- time stepping state ---- */
#define SPH_STEP_I(X) \
    X(int, itime,         SCALAR, "time-step counter n", "-") \
    X(int, ngrab,         SCALAR, "PART file counter", "-") \
    X(int, ngrabdet,      SCALAR, "DETPART file counter", "-") \
    X(int, icount_DBC,    SCALAR, "Dalrymple boundary-density step counter", "-") \
    X(int, icount_Verlet, SCALAR, "Verlet step counter", "-") \
    X(int, i_DBCstep,     SCALAR, "1 on a step that updates the boundary densities", "-") \
    X(int, iSnapshot,     SCALAR, "1 while the current step will write a PART file (vorticity sums)", "-") \
    X(int, nlost,         SCALAR, "particles lost so far", "-")

#define SPH_STEP_R(X) \
    X(float, time,    SCALAR, "simulated time", "s") \
    X(float, visc_dt, SCALAR, "viscous monitor: max over the pairs of (v.r)/(r**2 + eta2), reset every step (C: combined once per visit, pair_visit_end)", "1/s") \
    X(float, dt1,     SCALAR, "last time-step limit from the accelerations", "s") \
    X(float, dt2,     SCALAR, "last time-step limit from the sound speed and visc_dt", "s") \
    X(float, dtnew,   SCALAR, "last time-step evaluation, CFL min(dt1, dt2)", "s") \
    X(float, E_acc,   SCALAR, "time since the last ENERGY record", "s") \
    X(float, D_acc,   SCALAR, "time since the last DETPART file", "s") \
    X(float, dt_floor, SCALAR, "the smallest time step the watchdog allows (check_state_2d)", "s")

/* ---- particle arrays, XZ kind ---- */
#define SPH_PART_XZ(X) \
    X(xz_t, xp, PAR, "position x", "m") \
    X(xz_t, zp, PAR, "position z", "m") \
    X(xz_t, xo, PAR, "position x at the start of the step", "m") \
    X(xz_t, zo, PAR, "position z at the start of the step", "m")

/* ---- particle arrays, REAL*4 ---- */
#define SPH_PART_R(X) \
    X(float, up,    PAR, "velocity x", "m/s") \
    X(float, wp,    PAR, "velocity z", "m/s") \
    X(float, rhop,  PAR, "density", "kg/m^3") \
    X(float, p,     PAR, "pressure", "Pa") \
    X(float, pm,    PAR, "mass", "kg/m") \
    X(float, cs,    PAR, "sound speed", "m/s") \
    X(float, pVol,  PAR, "volume m/rho", "m^2") \
    X(float, TEp,   PAR, "thermal energy per unit mass", "J/kg") \
    X(float, pr,    PAR, "p/rho**2", "Pa m^6/kg^2") \
    X(float, ax,    PAR, "pair-loop sum: acceleration x, no gravity", "m/s^2") \
    X(float, az,    PAR, "pair-loop sum: acceleration z, no gravity", "m/s^2") \
    X(float, ar,    PAR, "pair-loop sum: density rate", "kg/(m^3 s)") \
    X(float, aTE,   PAR, "pair-loop sum: thermal-energy rate", "W/kg") \
    X(float, xcor,  PAR, "pair-loop sum: XSPH x", "m/s") \
    X(float, zcor,  PAR, "pair-loop sum: XSPH z", "m/s") \
    X(float, udot,  PAR, "acceleration x after the loop, with gravity and body force", "m/s^2") \
    X(float, wdot,  PAR, "acceleration z after the loop, with gravity and body force", "m/s^2") \
    X(float, rdot,  PAR, "density rate after the loop", "kg/(m^3 s)") \
    X(float, TEdot, PAR, "thermal-energy rate after the loop", "W/kg") \
    X(float, ux,    PAR, "XSPH velocity correction x, eps xcor", "m/s") \
    X(float, wx,    PAR, "XSPH velocity correction z, eps zcor", "m/s") \
    X(float, xdot,  PAR, "advection velocity x, up + ux", "m/s") \
    X(float, zdot,  PAR, "advection velocity z, wp + wx", "m/s") \
    X(float, uo,    PAR, "velocity x at the start of the step", "m/s") \
    X(float, wo,    PAR, "velocity z at the start of the step", "m/s") \
    X(float, rhoo,  PAR, "density at the start of the step", "kg/m^3") \
    X(float, po,    PAR, "pressure at the start of the step", "Pa") \
    X(float, TEo,   PAR, "thermal energy at the start of the step", "J/kg") \
    X(float, um1,   PAR, "Verlet: velocity x of the previous step", "m/s") \
    X(float, wm1,   PAR, "Verlet: velocity z of the previous step", "m/s") \
    X(float, rhom1, PAR, "Verlet: density of the previous step", "kg/m^3") \
    X(float, TEm1,  PAR, "Verlet: thermal energy of the previous step", "J/kg")

/* velocity-gradient sums (algorithm.md 5.8, used by SPS), SPS stress
 * divided by rho (6, 17.10), vorticity sums (5.9) */
#define SPH_PART_SPS(X) \
    X(float, dudx,   PAR, "velocity-gradient sum du/dx", "1/s") \
    X(float, dudz,   PAR, "velocity-gradient sum du/dz", "1/s") \
    X(float, dwdx,   PAR, "velocity-gradient sum dw/dx", "1/s") \
    X(float, dwdz,   PAR, "velocity-gradient sum dw/dz", "1/s") \
    X(float, tau_xx, PAR, "SPS stress xx (2 nu_t du/dx - k - b) divided by rho", "m^5/(kg s^2)") \
    X(float, tau_xz, PAR, "SPS stress xz nu_t (du/dz + dw/dx) divided by rho", "m^5/(kg s^2)") \
    X(float, tau_zz, PAR, "SPS stress zz (2 nu_t dw/dz - k - b) divided by rho", "m^5/(kg s^2)") \
    X(float, vort_a, PAR, "vorticity sum of dw/dx; the vorticity is vort_a - vort_b", "1/s") \
    X(float, vort_b, PAR, "vorticity sum of du/dz", "1/s")

/* density-filter work arrays (algorithm.md 8, 17.14) */
#define SPH_PART_FILTER(X) \
    X(float, sum_wab,    PAR,  "Shepard sum of W V", "-") \
    X(float, rhop_sum,   PAR,  "Shepard or MLS sum of m W: the filtered density", "kg/m^3") \
    X(float, A_MLS,      PAR6, "MLS moment matrix, upper triangle a11 a12 a13 a22 a23 a33 in A_MLS(1..6, i) (C: A_MLS[6*i + k - 1])", "-, m, m, m^2, m^2, m^2") \
    X(float, beta0_MLS,  PAR,  "MLS correction: constant term", "-") \
    X(float, beta1x_MLS, PAR,  "MLS correction: x term", "1/m") \
    X(float, beta1z_MLS, PAR,  "MLS correction: z term", "1/m")

/* first-stage rates kept for the debugging dumps (dump_state_2D) */
#define SPH_PART_DUMP(X) \
    X(float, ax_dump, PAR, "first-stage ax", "m/s^2") \
    X(float, az_dump, PAR, "first-stage az", "m/s^2") \
    X(float, ar_dump, PAR, "first-stage ar", "kg/(m^3 s)")

/* Monaghan boundary particles (algorithm.md 7.2) */
#define SPH_PART_BC(X) \
    X(float, xnb,         NB, "unit normal x", "-") \
    X(float, znb,         NB, "unit normal z", "-") \
    X(float, tnx,         NB, "unit tangent x", "-") \
    X(float, tnz,         NB, "unit tangent z", "-") \
    X(float, deltap_back, NB, "spacing to the previous boundary particle", "m") \
    X(float, deltap_fwd,  NB, "spacing to the next boundary particle", "m")

#define SPH_PART_I(X) \
    X(int, iflag,    PAR, "1 inside the domain, 0 once lost", "-") \
    X(int, iBP_prev, NB,  "Monaghan: the linked previous boundary particle (itself: none)", "-") \
    X(int, iBP_next, NB,  "Monaghan: the linked next boundary particle (itself: none)", "-")

/* ---- cell lists (algorithm.md 5.1): use sph_nc and sph_cell_list ---- */
#define SPH_CELLS(X) \
    X(int, nc,      CELL2, "nc(c, kind): particles of kind (1 boundary, 2 fluid) in cell c", "-") \
    X(int, nc_keep, CELL,  "saved nc(c, 1) of the fixed boundary particles (keep_list_2D)", "-") \
    X(int, ibox,    LINK,  "ibox(k, c, kind): their indices, ascending, k = 1..nc(c, kind)", "-")

/* ---- Micro-SPH: surface tension and wettability (docs/microsph.md,
 * spec microsph.md), from the run folder's MICROSPH file ---- */
#define SPH_MSPH_I(X) \
    X(int, i_microsph,       SCALAR, "1 when the run folder has a MICROSPH file", "-") \
    X(int, nphase,           SCALAR, "number of phases", "-") \
    X(int, icolour_phase,    SCALAR, "the coloured phase P", "-") \
    X(int, i_adhesion_model, SCALAR, "adhesion kernel: 1 or 2 (thesis Eq. 21, 23)", "-") \
    X(int, nregion,          SCALAR, "number of phase regions", "-") \
    X(int, i_visc_phases,    SCALAR, "1 when the phases' viscosities differ", "-") \
    X(int, iregion_phase,    REGION, "phase of region k", "-") \
    X(int, iregion_kind,     REGION, "kind of region k: 1 rectangle, 2 circle", "-") \
    X(int, iregion_line,     REGION, "MICROSPH line of region k", "-") \
    X(int, i_wall,           SCALAR, "wall treatment: 0 legacy (Dalrymple), 1 adami, 2 morris (docs/microsph.md \"Wall treatment\")", "-") \
    X(int, i_wall_top,       SCALAR, "1 when the box has a ceiling (wall surface at z = wall_zw)", "-") \
    X(int, n_wall_cyl,       SCALAR, "number of cylinders whose surfaces bound the fluid", "-") \
    X(int, i_wall_stage,     SCALAR, "what the wall pass does: 1 the Shepard sums (wall_function), 2 the continuity and XSPH terms back to the prescribed wall velocity (wall_restore)", "-")

#define SPH_MSPH_R(X) \
    X(float, sigma_st,     SCALAR, "surface tension coefficient sigma", "N/m") \
    X(float, eps_n,        SCALAR, "interface threshold: |n| > eps_n/h", "-") \
    X(float, gamma_coh,    SCALAR, "fluid-fluid cohesion gamma", "m^4/(kg s^2) (model 1), m^5/(kg s^2) (model 2)") \
    X(float, body_fx,      SCALAR, "body force per unit mass x", "m/s^2") \
    X(float, body_fz,      SCALAR, "body force per unit mass z", "m/s^2") \
    X(float, clabel_min,   SCALAR, "interface label interval of the colour, lower end (side files only)", "-") \
    X(float, clabel_max,   SCALAR, "interface label interval of the colour, upper end", "-") \
    X(float, visc_phase,   PHASE,  "kinematic viscosity of each phase", "m^2/s") \
    X(float, beta_phase,   PHASE,  "wall adhesion beta of each phase", "m^4/(kg s^2) (model 1), m^5/(kg s^2) (model 2)") \
    X(float, region_val,   REGION4, "region_val(1:4, k): xmin xmax zmin zmax (rectangle) or xc zc r 0 (circle)", "m") \
    X(float, dt_capillary, SCALAR, "capillary time-step limit 0.25 sqrt(rho0 h**3/(2 pi sigma)) (0: none)", "s") \
    X(float, dt_viscous,   SCALAR, "viscous time-step limit 0.125 h**2/nu_max (0: none)", "s") \
    X(float, visc_pair,    SCALAR, "the run's pair viscosity (viscos_val, or the phases' common value); legacy_f also keeps the current pair's here, C keeps it in struct sph_pair", "- or m^2/s") \
    X(float, h_adh,        SCALAR, "adhesion support H = 2h", "m") \
    X(float, adh_c1,       SCALAR, "adhesion kernel 1 constant 0.007/H**2", "1/m^2") \
    X(float, adh_c2,       SCALAR, "adhesion kernel 2 constant (32/pi)/H**3", "1/m^3") \
    X(float, visc_eta,     SCALAR, "MICROSPH viscous_eta: eta/h of the laminar viscosity's r**2 + eta**2 (0: not given, the legacy 0.1)", "-") \
    X(float, wall_xw,      SCALAR, "wall surfaces: the box 0 .. wall_xw (N dx)", "m") \
    X(float, wall_zw,      SCALAR, "wall surfaces: the box 0 .. wall_zw (L dz)", "m") \
    X(float, wall_cx,      PHASE,  "wall surfaces: cylinder k centre x (at most 8 = nphase_max cylinders)", "m") \
    X(float, wall_cz,      PHASE,  "wall surfaces: cylinder k centre z", "m") \
    X(float, wall_cr,      PHASE,  "wall surfaces: cylinder k radius", "m")

/* per particle */
#define SPH_MSPH_PI(X) \
    X(int, iphase,      PAR, "phase (0 boundary)", "-") \
    X(int, i_interface, PAR, "1 on the interface: |n| > eps_n/h", "-")

#define SPH_MSPH_PR(X) \
    X(float, colour,   PAR, "colour function", "-") \
    X(float, anx,      PAR, "colour gradient n, x", "1/m") \
    X(float, anz,      PAR, "colour gradient n, z", "1/m") \
    X(float, anorm,    PAR, "|n|", "1/m") \
    X(float, unx,      PAR, "unit normal x (0 off the interface)", "-") \
    X(float, unz,      PAR, "unit normal z (0 off the interface)", "-") \
    X(float, curv_num, PAR, "curvature numerator", "1/m") \
    X(float, curv_den, PAR, "curvature denominator", "-") \
    X(float, curv,     PAR, "curvature k", "1/m") \
    X(float, fst_x,    PAR, "surface-tension force per unit volume x, sigma k n", "N/m^3") \
    X(float, fst_z,    PAR, "surface-tension force per unit volume z", "N/m^3") \
    X(float, wall_sw,  PAR, "Adami wall: sum over the fluid neighbours of W", "1/m^2") \
    X(float, wall_su,  PAR, "Adami wall: sum of u_f W", "1/(m s)") \
    X(float, wall_sv,  PAR, "Adami wall: sum of w_f W", "1/(m s)") \
    X(float, wall_sp,  PAR, "Adami wall: sum of p_f W", "Pa/m^2") \
    X(float, wall_sx,  PAR, "Adami wall: sum of rho_f (x_w - x_f) W", "kg/m^4") \
    X(float, wall_sz,  PAR, "Adami wall: sum of rho_f (z_w - z_f) W", "kg/m^4") \
    X(float, wall_sd,  PAR, "Adami wall: sum of d_f W", "1/m") \
    X(float, wall_d,   PAR, "distance to the wall surfaces: fluid, the nearest (inside); boundary, into the wall (outside)", "m") \
    X(float, wall_u0,  PAR, "Adami wall: the prescribed velocity x, kept while the pair loop sees the extrapolated one", "m/s") \
    X(float, wall_w0,  PAR, "Adami wall: the prescribed velocity z", "m/s")

/* ---- debugging dumps: steps at which dump_state_2D writes ---- */
#define SPH_DUMPS(X) \
    X(int, ndump,       SCALAR, "number of dump steps", "-") \
    X(int, idump_steps, DUMP,   "the steps at which dump_state_2D writes", "-")

/* ---- moving boundaries: the first gate and the first wavemaker (spec
 * moving-boundaries.md 2, 3), read by read_objects_2D ---- */
#define SPH_OBJECTS_I(X) \
    X(int, iopt_gate,      SCALAR, "1: a gate moves (gate line 1)", "-") \
    X(int, ngate_ini,      SCALAR, "first gate particle (gate line 2; 1 without a gate)", "-") \
    X(int, ngate_end,      SCALAR, "last gate particle (gate line 3; 0 without a gate)", "-") \
    X(int, iopt_wavemaker, SCALAR, "1: a paddle moves (wavemaker line 1)", "-") \
    X(int, i_paddleType,   SCALAR, "paddle: 1 piston, 2 piston-flap, 3 prescribed motion (wavemaker line 2)", "-") \
    X(int, nwavemaker_ini, SCALAR, "first paddle particle (wavemaker line 3; 1 without a paddle)", "-") \
    X(int, nwavemaker_end, SCALAR, "last paddle particle (wavemaker line 4; 0 without a paddle)", "-") \
    X(int, Nfreq,          SCALAR, "number of paddle frequencies (wavemaker line 12)", "-") \
    X(int, kw,             SCALAR, "current frequency index k_w (moving-boundaries.md 6.2)", "-") \
    X(int, kw1,            SCALAR, "next frequency index k_w1 = k_w + 1", "-") \
    X(int, nprescr,        SCALAR, "records of the prescribed-motion file n_P", "-")

#define SPH_OBJECTS_R(X) \
    X(float, VXgate,         SCALAR, "gate velocity x (gate line 4)", "m/s") \
    X(float, VZgate,         SCALAR, "gate velocity z (gate line 4)", "m/s") \
    X(float, tgate,          SCALAR, "time the gate starts moving (gate line 5)", "s") \
    X(float, X_PaddleCentre, SCALAR, "paddle centre X_c (wavemaker line 5)", "m") \
    X(float, paddle_SWL,     SCALAR, "paddle still-water level SWL_p (wavemaker line 7)", "m") \
    X(float, flap_length,    SCALAR, "flap length L_f below the bed (wavemaker line 8)", "m") \
    X(float, stroke,         SCALAR, "paddle stroke (wavemaker line 9)", "m") \
    X(float, A_wavem,        FREQ,   "amplitude A(k); A(0) = 0, A(Nfreq+1) = A(Nfreq)", "m") \
    X(float, T_wavem,        FREQ,   "period T(k); T(0) = 0, T(Nfreq+1) = T(Nfreq)", "s") \
    X(float, tw_wavem,       FREQ,   "start time t_w(k); t_w(0) = 0, t_w(Nfreq+1) = 100 tmax", "s") \
    X(float, t_prescr,       PRESCR, "prescribed motion: time of record j (1..nprescr)", "s") \
    X(float, x_prescr,       PRESCR, "prescribed motion: paddle x of record j", "m") \
    X(float, u_prescr,       PRESCR, "prescribed motion: paddle velocity of record j", "m/s")

#define SPH_OBJECTS_NB(X) \
    X(float, x_ini, NB, "IPART x of boundary particle i, rounded to single (paddle offsets, wedge start)", "m") \
    X(float, z_ini, NB, "IPART z of boundary particle i, rounded to single (wedge start)", "m")

/* ---- floating bodies and the sliding wedge (floating-bodies.md 1, 4, 5, 9) ---- */
#define SPH_BODIES_I(X) \
    X(int, iopt_FloatingBodies, SCALAR, "1: floating bodies (Floating_Bodies.txt line 1)", "-") \
    X(int, num_FB,              SCALAR, "number of floating bodies read", "-") \
    X(int, nb_FB,               FB,     "last particle of body k; nb_FB(0) = nbfm", "-") \
    X(int, n_fric,              FB,     "friction contacts of body k in the current force evaluation (4.4)", "-") \
    X(int, iopt_RaichlenWedge,  SCALAR, "1: the sliding wedge moves (Tsunami_Landslide.txt line 1)", "-") \
    X(int, n_wedge,             SCALAR, "samples of Benchmark_4_run30.txt", "-")

#define SPH_BODIES_R(X) \
    X(float, FB_M,      FB,     "mass of body k (per unit depth)", "kg/m") \
    X(float, FB_I,      FB,     "moment of inertia of body k about its centre (per unit depth)", "kg m") \
    X(float, FB_Xdim,   FB,     "x size of body k (file item 4)", "m") \
    X(float, FB_Zdim,   FB,     "z size of body k (file item 4)", "m") \
    X(float, FB_rho,    FB,     "density of body k (file item 5)", "kg/m^3") \
    X(float, FB_sw,     FB,     "specific weight of body k (file item 6)", "-") \
    X(float, FB_mu,     FB,     "friction coefficient of body k (file item 7)", "-") \
    X(float, FB_U,      FB,     "centre velocity x of body k", "m/s") \
    X(float, FB_W,      FB,     "centre velocity z of body k", "m/s") \
    X(float, FB_Omega,  FB,     "angular rate of body k, clockwise (5)", "1/s") \
    X(float, FB_XnF,    FB,     "non-friction force per contact X_nF of body k (5 step 7)", "N/m") \
    X(float, FB_ZnF,    FB,     "non-friction force per contact Z_nF of body k (5 step 7)", "N/m") \
    X(float, FB_Fx,     FB,     "force sum x of body k in the current force evaluation", "N/m") \
    X(float, FB_Fz,     FB,     "force sum z of body k in the current force evaluation", "N/m") \
    X(float, FB_Xfric,  FB,     "friction sum x of body k in the current force evaluation", "N/m") \
    X(float, FB_Zfric,  FB,     "friction sum z of body k in the current force evaluation", "N/m") \
    X(float, upar_max,  SCALAR, "sliding-speed threshold u_par,max = c0 1e-4 (4.4)", "m/s") \
    X(float, oupar_max, SCALAR, "1/u_par,max", "s/m") \
    X(float, tan_slope, SCALAR, "wedge: tan of the slope (Tsunami_Landslide.txt line 2)", "-") \
    X(float, ht_FB,     SCALAR, "half step h_t of the rigid-body update: dt/2 at the entry of a PC or symplectic step, 0 under Verlet (never set; 5, 8)", "s") \
    X(float, t_wedge,   WEDGE,  "wedge motion: time of sample k", "s") \
    X(float, d_wedge,   WEDGE,  "wedge motion: displacement of sample k (file cm x 0.01)", "m")

#define SPH_BODIES_XZ(X) \
    X(xz_t, FB_Xc, FB, "centre x of body k", "m") \
    X(xz_t, FB_Zc, FB, "centre z of body k", "m") \
    X(xz_t, FB_xi, NB, "offset x of body particle i from its body's centre", "m") \
    X(xz_t, FB_zi, NB, "offset z of body particle i from its body's centre", "m")

#define SPH_BODIES_NB(X) \
    X(int, ibody, NB, "body number of boundary particle i (0: not a body particle)", "-")

/* ---- approximate Riemann solvers (riemann-and-corrections.md 4-7; the
 * rates of M, P_u, P_w, V E of the conservative formulation are rdot,
 * udot, wdot, TEdot) ---- */
#define SPH_RIEMANN_R(X) \
    X(float, drhodx,  PAR, "Riemann: gradient sum d(rho)/dx, fluid-fluid pairs (riemann-and-corrections.md 5.1, 6.1, 7.3)", "kg/m^4") \
    X(float, drhodz,  PAR, "Riemann: gradient sum d(rho)/dz", "kg/m^4") \
    X(float, dTEdx,   PAR, "Riemann non-conservative: gradient sum de/dx (thermal energy)", "J/(kg m)") \
    X(float, dTEdz,   PAR, "Riemann non-conservative: gradient sum de/dz", "J/(kg m)") \
    X(float, drudx,   PAR, "Riemann conservative: gradient sum d(rho u)/dx (7.3 step 6)", "kg/(m^3 s)") \
    X(float, drudz,   PAR, "Riemann conservative: gradient sum d(rho u)/dz", "kg/(m^3 s)") \
    X(float, drwdx,   PAR, "Riemann conservative: gradient sum d(rho w)/dx", "kg/(m^3 s)") \
    X(float, drwdz,   PAR, "Riemann conservative: gradient sum d(rho w)/dz", "kg/(m^3 s)") \
    X(float, dEdx,    PAR, "Riemann conservative: gradient sum dE/dx (E total energy density)", "J/m^4") \
    X(float, dEdz,    PAR, "Riemann conservative: gradient sum dE/dz", "J/m^4") \
    X(float, dudx_o,  PAR, "Riemann: du/dx of the previous force evaluation (MUSCL slopes, 5.1)", "1/s") \
    X(float, dudz_o,  PAR, "Riemann: du/dz of the previous force evaluation", "1/s") \
    X(float, dwdx_o,  PAR, "Riemann: dw/dx of the previous force evaluation", "1/s") \
    X(float, dwdz_o,  PAR, "Riemann: dw/dz of the previous force evaluation", "1/s") \
    X(float, drhodx_o, PAR, "Riemann: d(rho)/dx of the previous force evaluation", "kg/m^4") \
    X(float, drhodz_o, PAR, "Riemann: d(rho)/dz of the previous force evaluation", "kg/m^4") \
    X(float, dTEdx_o, PAR, "Riemann: de/dx of the previous force evaluation", "J/(kg m)") \
    X(float, dTEdz_o, PAR, "Riemann: de/dz of the previous force evaluation", "J/(kg m)") \
    X(float, drudx_o, PAR, "Riemann: d(rho u)/dx of the previous force evaluation", "kg/(m^3 s)") \
    X(float, drudz_o, PAR, "Riemann: d(rho u)/dz of the previous force evaluation", "kg/(m^3 s)") \
    X(float, drwdx_o, PAR, "Riemann: d(rho w)/dx of the previous force evaluation", "kg/(m^3 s)") \
    X(float, drwdz_o, PAR, "Riemann: d(rho w)/dz of the previous force evaluation", "kg/(m^3 s)") \
    X(float, dEdx_o,  PAR, "Riemann: dE/dx of the previous force evaluation", "J/m^4") \
    X(float, dEdz_o,  PAR, "Riemann: dE/dz of the previous force evaluation", "J/m^4") \
    X(float, pVolo,   PAR, "Riemann conservative: volume V at the start of the step (7.7)", "m^2") \
    X(float, rhoVol,  PAR, "Riemann conservative: integrated mass M = V rho (7.1)", "kg/m") \
    X(float, rhoVolo, PAR, "Riemann conservative: M at the start of the step", "kg/m") \
    X(float, pMomx,   PAR, "Riemann conservative: momentum P_u = V rho u", "kg/s") \
    X(float, pMomz,   PAR, "Riemann conservative: momentum P_w = V rho w", "kg/s") \
    X(float, pMomxo,  PAR, "Riemann conservative: P_u at the start of the step", "kg/s") \
    X(float, pMomzo,  PAR, "Riemann conservative: P_w at the start of the step", "kg/s") \
    X(float, Etot,    PAR, "Riemann conservative: total energy density E = rho (e + |v|^2/2)", "J/m^3") \
    X(float, EtotVol, PAR, "Riemann conservative: V E", "J/m") \
    X(float, EtotVolo, PAR, "Riemann conservative: V E at the start of the step", "J/m") \
    X(float, aVol,    PAR, "Riemann conservative: pair-loop sum of the volume rate (7.3 step 9)", "1/s") \
    X(float, Voldot,  PAR, "Riemann conservative: volume rate V aVol after the body force (7.5)", "m^2/s")
/* ---- kernel corrections (spec riemann-and-corrections.md 2, 3) ---- */
#define SPH_KERCOR_R(X) \
    X(float, kc_sum,  PAR, "KC: sum of W V over the fluid partners (2)", "-") \
    X(float, kgc_M11, PAR, "KGC matrix M11 (3.1 step 2)", "-") \
    X(float, kgc_M12, PAR, "KGC matrix M12", "-") \
    X(float, kgc_M21, PAR, "KGC matrix M21", "-") \
    X(float, kgc_M22, PAR, "KGC matrix M22", "-") \
    X(float, kgc_L11, PAR, "KGC inverse L11 (3.1 step 3)", "-") \
    X(float, kgc_L12, PAR, "KGC inverse L12", "-") \
    X(float, kgc_L21, PAR, "KGC inverse L21", "-") \
    X(float, kgc_L22, PAR, "KGC inverse L22", "-")
/* clang-format on */

/* The declarations the lists make (used by the headers named above):
 *   SPH_MEMBER   type name[dims];  a member of a block struct
 *   SPH_POINTER  type *name;       a pointer of struct sph_state
 *   SPH_SKIP     nothing: for the kind of block a use leaves out */
#define SPH_MEMBER(type, name, range, meaning, unit) type name SPH_DIM_##range;
#define SPH_POINTER(type, name, range, meaning, unit) type *name;
#define SPH_SKIP(...)

#endif /* MSPH_SPH_FIELDS_H */
