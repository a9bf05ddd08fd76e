/* gen_state.h -- the shared state of the C generator.  struct gen_state
 * mirrors the COMMON blocks of legacy_f/gen/common_gen.2D, block by block
 * and with the same names and floating-point types (spec
 * particle-generation.md 1: positions, dx, dz and the fill-box limits
 * double, almost everything else single).  It is passed explicitly to
 * every module.
 *
 * Differences from the COMMON blocks:
 *   - the particle arrays grow as particles are added (add_particle):
 *     there is no npar_max / nb_lim limit; they are indexed 1..np like
 *     the Fortran arrays (element 0 is allocated and unused), so that
 *     particle numbers, the neighbour links iprev/inext and the sort of
 *     check_position_2d keep their Fortran values;
 *   - the deck reader state (/deck_c/, /deck_d/, ...) is an ld_reader
 *     (compat/io/list_directed.h); its results are 0-based (rd.vi[0] is the
 *     Fortran dk_vi(1)); the Fortran's replay of the lines read while
 *     looking for the Micro-SPH block (/deck_s/, /deck_p/) is a copy of
 *     the reader taken before (msph_block.c);
 *   - the run context: the deck path (messages), the log and the error
 *     record. */
#ifndef MSPH_GEN_STATE_H
#define MSPH_GEN_STATE_H

#include <stdint.h>
#include <stdio.h>

#include "list_directed.h"
#include "msph_error.h"

/* limits of the Micro-SPH block (common_gen.2D): keywords, phases, regions,
 * cylinders */
#define MS_NKEY 19
#define MS_NPHMAX 8
#define MS_NREGMAX 32
#define MS_NCYLMAX 8

/* the objects of spec moving-boundaries.md 8 (issue 12), kept for the
 * files gate, obstacle, wavemaker and fort.66 and the fill exclusions */
struct gen_gate {   /* one gate: particles i1..i2, velocity, start time */
    int i1, i2;
    float vx, vz, tgate;
};
struct gen_obst {   /* one rectangular obstacle (obstacle file record) */
    double x1, x2, z2;
    float zinf, s;
};
struct gen_wm {     /* one wavemaker (wavemaker / fort.66 block) */
    int type, i1, i2, nfreq;
    float xc, xstart, swl, flap, stroke, twm;
    char name[41];
    float *A, *T, *ph, *tw; /* [0..nfreq-1] */
};
#define GEN_NTRAP 2 /* trapezoids (the legacy corner table) */

/* one floating body (deck-format.md 4.6, 5; Floating_Bodies.txt,
 * file-formats.md 2.7): mass, inertia, the typed X_dim, Z_dim, density,
 * specific weight, friction, centre, velocity and angular rate
 * (anticlockwise, the deck's value) and the index of its last particle */
struct gen_body {
    float M, I, xdim, zdim, rho, sw, fric, xc, zc, u, w, om;
    int ilast;
    /* the fill exclusion (particle-generation.md 5): type (1 square,
     * 2 Antifer), cos and sin of the angle, the rotation centre, the
     * sizes (square: X, Z; Antifer: snapped bottom, top, height, and the
     * typed r = (1 - top/bottom)/2) */
    int type;
    float cs, sn, xr, zr, sx, sz, st, r;
};
#define GEN_NBODY_MAX 40 /* bodies the legacy generator accepts (4.6) */

struct gen_state {
    /* /part_d/, /part_r/: particles in IPART order (boundary 1..nb, then
     * fluid), index 1..np */
    double *xp, *zp;
    float *up, *wp, *rhop, *pp, *pm;
    /* /part_mon/: Monaghan neighbour links (1..np) and normals (1..nb) */
    float *xnb, *znb;
    int *iprev, *inext;
    /* /work_pc/: work arrays of the position check (1..np) */
    int64_t *ckey;
    int *cidx;
    int cap; /* allocated length of the particle arrays, minus 1 */

    /* /counts/ */
    int np, nb, nbf, nbfm;

    /* /geom_d/ */
    double dx, dy, dz, fX1, fX2, fZ1, fZ2;

    /* /answers_i/ */
    int i_restartRun, i_kernel, i_algorithm, ndt_VerletPerform;
    int i_densityFilter, ndt_FilterPerform, i_kernelcorrection;
    int i_viscos, i_vort, i_EoS, IBC, ndt_DBCPerform;
    int i_geometry, lattice, i_periodicOBs[3]; /* [0..2] = (1..3) */
    int iopt_wall, iopt_obst, iopt_wavemaker, iopt_gate;
    int iopt_FB, iopt_RaichlenWedge, i_initcond, i_correct;
    int ivar_dt, iRiemannSolver, iTVD, i_compile_opt;
    int i_Precision, nfill, ncx, ncz, k0r;

    /* /answers_r/ */
    float viscos_val, h_SWL, coef, TE0, visc_wall;
    float vlx, vly, vlz, beta_deg, beta, tan_beta;
    float tmax, out, trec_ini, dtrec_det, t_sta_det, t_end_det;
    float dt, CFL_number, coefficient, beta_lim, h;
    float B, gamma, expont, rho0, g, pi, eps, vnorm_mass;

    /* /deck_lines/ */
    int ln_alg, ln_dbc, ln_box, ln_dxdz, ln_per, ln_cfg;
    int ln_fluid, ln_coefh, gen_line;

    /* /msph_i/, /msph_r/: the Micro-SPH block of the deck (docs/microsph.md,
     * "Deck extension"; legacy_f/gen/common_gen.2D).  ms_ln[k-1] is the
     * line of keyword k (0 = not given): 1 phases, 2 coloured_phase,
     * 3 sigma, 4 eps_n, 5 adhesion_model, 6 beta, 7 gamma, 8 viscosity,
     * 9 rho0, 10 c0, 11 gravity, 12 body_force, 13 interface_label,
     * 14 region (the first one); ms_nvis, ms_nbeta, ms_nrho = number of
     * values given; region k (0-based): phase, kind (1 rect, 2 circle),
     * values (xmin xmax zmin zmax, or xc zc r 0), line.  g_hyd is the
     * gravity of the hydrostatic initialisation (9.81 or -gz).
     * Geometry keywords 15 ceiling, 16 cylinder (the first one),
     * 17 fluid_offset: lid velocity ms_uceil and the ceiling particles
     * ms_ic1..ms_ic2 (0..-1: none); cylinder k (0-based): centre and
     * radius ms_cyl[k] (double), line ms_cln[k]; the fluid offset ms_off
     * (double, used when ms_ln[16] > 0); ms_nexcl counts the fluid
     * candidates left out inside cylinders (/msph_d/ for the doubles). */
    int i_msph, ms_ln_open, ms_nph, ms_icol, ms_iadh, ms_nvis;
    int ms_nbeta, ms_nrho, ms_nreg, ms_ln[MS_NKEY];
    int ms_rph[MS_NREGMAX], ms_rkind[MS_NREGMAX], ms_rln[MS_NREGMAX];
    int ms_ncyl, ms_cln[MS_NCYLMAX], ms_ic1, ms_ic2, ms_nexcl;
    float ms_sigma, ms_epsn, ms_gamma, ms_c0, ms_grav[2], ms_body[2];
    float ms_label[2], ms_vis[MS_NPHMAX], ms_beta[MS_NPHMAX];
    float ms_rho[MS_NPHMAX], ms_rval[MS_NREGMAX][4], g_hyd;
    float ms_uceil;
    /* keyword 18 wall_treatment: 0 legacy, 1 adami (docs/microsph.md
     * "Wall treatment"); the extra wall layers are ms_iw1..ms_iw2 */
    int ms_iwall, ms_iw1, ms_iw2;
    /* keyword 19 viscous_eta: eta/h of the laminar viscosity */
    float ms_eta;
    double ms_cyl[MS_NCYLMAX][3], ms_off[2];

    /* objects (moving-boundaries.md 8): BEACH flat length vlx1 (0 in a
     * BOX), gates, rectangular obstacles, wavemakers, trapezoid corners
     * trap[t] = x1 z1 x2 z2 x3 z3 x4 z4 (single) and slopes; last_trap = 1
     * when the last obstacle entered was a trapezoid; wm_x = the paddle x
     * last computed (the stale value of 8.3) */
    float vlx1;
    int ngate, nobst, nwm, ntrap, last_trap;
    struct gen_gate *gates;
    struct gen_obst *obsts;
    struct gen_wm *wms;
    float trap[GEN_NTRAP][8], trap_s1[GEN_NTRAP], trap_s3[GEN_NTRAP];
    double wm_x;

    /* floating bodies (deck-format.md 4.6) and the sliding wedge (4.5):
     * the wedge particles are iw1..iw2 (0..-1: none), tan_wedge = the
     * tan(beta) of Tsunami_Landslide.txt; wx1, wx2, wztop the wedge's x
 * range and top (single) for the fill exclusion */
    int nbody;
    struct gen_body *bodies;
    int iw1, iw2;
    float tan_wedge, wx1, wx2, wztop;

    /* /deck_c/ (gen_item) and the deck reader */
    char gen_item[64];
    ld_reader rd;

    /* run context */
    const char *deck;   /* the deck path as given (messages) */
    const char *outdir; /* folder of the output files */
    FILE *log;          /* prompts and diagnostics, may be NULL */
    msph_error *err;    /* the error record of the run */
};

/* returns the status of expr from the calling function unless MSPH_OK */
#define GEN_TRY(expr)                                                          \
    do {                                                                       \
        int gen_rc_ = (expr);                                                  \
        if (gen_rc_ != MSPH_OK)                                                \
            return gen_rc_;                                                    \
    } while (0)

/* gen_init.c: constants of the generator and a defined start state (no
 * particles); the deck text is not copied */
void gen_init(struct gen_state *g, const char *deck, const char *text,
              long size, FILE *log, msph_error *err);

/* frees the particle and work arrays */
void gen_free(struct gen_state *g);

/* add_particle.c: appends particle np+1 at (x, z) with zero velocity,
 * rho0, p = m = 0 and self links; MSPH_ENOMEM when memory runs out */
int add_particle(struct gen_state *g, double x, double z);

/* add_fluid.c: a fluid particle of the initial fill at (x, z), displaced
 * by the Micro-SPH fluid_offset and left out (*kept = 0) when it falls
 * inside a cylinder; otherwise add_particle */
int add_fluid(struct gen_state *g, double x, double z, int *kept);

#endif /* MSPH_GEN_STATE_H */
