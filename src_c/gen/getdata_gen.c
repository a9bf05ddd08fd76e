/* getdata_gen.c -- reads the deck question by question and validates
 * every answer (legacy_f/gen/getdata_gen.f; spec deck-format.md 2 for the
 * sequence, 5 for B and h, 8 for the stops; the refusals of docs/decks.md
 * 3).  box_2d reads the BOX block and generates the particles. */
#include <math.h>

#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_msph.h"
#include "gen_particles.h"

int getdata_gen(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    msph_error *e = g->err;
    const char *it;

    /* the optional Micro-SPH block before the legacy answers */
    GEN_TRY(msph_block(g));

    /* Q1 start option */
    it = "start option";
    gen_log_a(g, " Start option: 0 = new run, 1 = restart, 2 = new run "
                 "with check-pointing, 3 = restart with check-pointing");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_restartRun = rd->vi[0];
    gen_log_list(g, "i", g->i_restartRun);
    if (g->i_restartRun < 0 || g->i_restartRun > 3)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 0, 1, 2, 3",
                        fmt_int(g->i_restartRun).s);

    /* Q2 kernel */
    it = "kernel";
    gen_log_a(g, " Kernel: 1 = Gaussian, 2 = quadratic, 3 = cubic spline, "
                 "5 = Wendland quintic");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_kernel = rd->vi[0];
    gen_log_list(g, "i", g->i_kernel);
    if (g->i_kernel < 1 || g->i_kernel > 5 || g->i_kernel == 4)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 1, 2, 3, 5 (the legacy "
                        "has no such kernel)",
                        fmt_int(g->i_kernel).s);

    /* Q3 time stepping, Q3a Verlet period */
    it = "time-stepping scheme";
    gen_log_a(g, " Time stepping: 1 = predictor-corrector, 2 = Verlet, "
                 "3 = symplectic, 4 = Beeman");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_algorithm = rd->vi[0];
    g->ln_alg = rd->ln[0];
    gen_log_list(g, "i", g->i_algorithm);
    if (g->i_algorithm == 4)
        return gen_fail(g, MSPH_ESCOPE, rd->ln[0], it,
                        "answer 4 (Beeman) is not supported: the legacy "
                        "Beeman integrator is broken (dt = 0, spec README "
                        "item 10); use 1, 2 or 3");
    if (g->i_algorithm < 1 || g->i_algorithm > 3)
        return gen_fail(g, MSPH_ESCOPE, rd->ln[0], it,
                        "answer %s is not one of 1, 2, 3 (the legacy would "
                        "silently build Beeman)",
                        fmt_int(g->i_algorithm).s);
    if (g->i_algorithm == 2) {
        it = "Verlet period ndt_VerletPerform";
        gen_log_a(g, " Verlet: full step every N steps, N ?");
        GEN_TRY(ld_read(rd, "I", it, e));
        g->ndt_VerletPerform = rd->vi[0];
        gen_log_list(g, "i", g->ndt_VerletPerform);
        if (g->ndt_VerletPerform < 1)
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "answer %s must be >= 1 (0 divides by zero in "
                            "the solver)",
                            fmt_int(g->ndt_VerletPerform).s);
    } else {
        g->ndt_VerletPerform = 0;
    }

    /* Q4 density filter, Q4a period */
    it = "density filter";
    gen_log_a(g, " Density filter: 0 = none, 1 = Shepard, 2 = MLS");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_densityFilter = rd->vi[0];
    gen_log_list(g, "i", g->i_densityFilter);
    if (g->i_densityFilter < 0 || g->i_densityFilter > 2)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 0, 1, 2",
                        fmt_int(g->i_densityFilter).s);
    if (g->i_densityFilter > 0) {
        it = "filter period ndt_FilterPerform";
        gen_log_a(g, " Filter applied every N steps, N ?");
        GEN_TRY(ld_read(rd, "I", it, e));
        g->ndt_FilterPerform = rd->vi[0];
        gen_log_list(g, "i", g->ndt_FilterPerform);
        if (g->ndt_FilterPerform < 1)
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "answer %s must be >= 1",
                            fmt_int(g->ndt_FilterPerform).s);
    } else {
        g->ndt_FilterPerform = 0;
    }

    /* Q5 kernel correction */
    it = "kernel correction";
    gen_log_a(g, " Kernel correction: 0 = none, 1 = kernel correction, "
                 "2 = kernel gradient correction");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_kernelcorrection = rd->vi[0];
    gen_log_list(g, "i", g->i_kernelcorrection);
    if (g->i_kernelcorrection < 0 || g->i_kernelcorrection > 2)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 0, 1, 2",
                        fmt_int(g->i_kernelcorrection).s);

    /* Q6 viscosity model, Q7 value */
    it = "viscosity model";
    gen_log_a(g, " Viscosity: 1 = artificial, 2 = laminar, 3 = laminar + "
                 "SPS");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_viscos = rd->vi[0];
    gen_log_list(g, "i", g->i_viscos);
    if (g->i_viscos < 1 || g->i_viscos > 3)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 1, 2, 3",
                        fmt_int(g->i_viscos).s);
    it = "viscosity value";
    gen_log_a(g, " Viscosity value (alpha if artificial, kinematic "
                 "viscosity otherwise)");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->viscos_val = rd->vr[0];
    gen_log_list(g, "r", (double)g->viscos_val);
    if (g->viscos_val < 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "answer %s is negative",
                        fmt_real(g->viscos_val).s);

    /* Q8 vorticity output */
    it = "vorticity output flag";
    gen_log_a(g, " Write vorticity files (1 = yes, 0 = no) ?");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_vort = rd->vi[0];
    gen_log_list(g, "i", g->i_vort);
    check_flag(g, g->i_vort, rd->ln[0], it);

    /* Q9 equation of state, Q10 depth, Q11 sound-speed coefficient */
    it = "equation of state";
    gen_log_a(g, " Equation of state: 1 = Tait, 2 = ideal gas, 3 = Morris");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_EoS = rd->vi[0];
    gen_log_list(g, "i", g->i_EoS);
    if (g->i_EoS == 2)
        return gen_fail(g, MSPH_ESCOPE, rd->ln[0], it,
                        "answer 2 (ideal gas) is not supported: the legacy "
                        "generator never sets B (non-finite densities, spec "
                        "README item 10); use 1 (Tait)");
    if (g->i_EoS == 3)
        return gen_fail(g, MSPH_ESCOPE, rd->ln[0], it,
                        "answer 3 (Morris) is not supported: the legacy "
                        "solver never sets c0 (p = 0, spec README item 10); "
                        "use 1 (Tait)");
    if (g->i_EoS >= 4)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not available (legacy stop); use 1 "
                        "(Tait)",
                        fmt_int(g->i_EoS).s);
    if (g->i_EoS != 1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 1, 2, 3", fmt_int(g->i_EoS).s);
    it = "maximum depth h_SWL";
    gen_log_a(g, " Maximum depth h_SWL (for B) ?");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->h_SWL = rd->vr[0];
    gen_log_list(g, "r", (double)g->h_SWL);
    if (g->h_SWL <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "answer %s must be > 0",
                        fmt_real(g->h_SWL).s);
    it = "speed-of-sound coefficient";
    gen_log_a(g, " Coefficient of the speed of sound (10 - 40) ?");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->coef = rd->vr[0];
    gen_log_list(g, "r", (double)g->coef);
    if (g->coef <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "answer %s must be > 0",
                        fmt_real(g->coef).s);
    /* B = coef^2 rho0 g h_SWL / gamma, left to right in single (g = 9.81
     * even with the gravity of a Micro-SPH block), or from the block's c0:
     * B = c0^2 rho0 / gamma */
    if (g->i_msph == 1 && g->ms_ln[9] > 0)
        g->B = g->ms_c0 * g->ms_c0 * g->rho0 / g->gamma;
    else
        g->B = g->coef * g->coef * g->rho0 * g->g * g->h_SWL / g->gamma;
    g->TE0 = 0.f;
    gen_log_list(g, "crcr", " B = ", (double)g->B,
                 "  c0 = ", (double)sqrtf(g->gamma * g->B / g->rho0));

    /* Q12 boundary condition, Q12a / Q12b */
    it = "boundary condition";
    gen_log_a(g, " Boundary condition: 1 = repulsive force (Monaghan), "
                 "2 = dynamic particles (Dalrymple)");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->IBC = rd->vi[0];
    gen_log_list(g, "i", g->IBC);
    if (g->IBC != 1 && g->IBC != 2)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 1, 2", fmt_int(g->IBC).s);
    if (g->IBC == 1) {
        it = "wall viscosity";
        gen_log_a(g, " Wall viscosity for the repulsive force ?");
        GEN_TRY(ld_read(rd, "R", it, e));
        g->visc_wall = rd->vr[0];
        gen_log_list(g, "r", (double)g->visc_wall);
        if (g->visc_wall < 0.f)
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "answer %s is negative", fmt_real(g->visc_wall).s);
        g->ndt_DBCPerform = 0;
    } else {
        it = "DBC update period ndt_DBCPerform";
        gen_log_a(g, " Boundary density update every N steps, N ? "
                     "(1 = every step)");
        GEN_TRY(ld_read(rd, "I", it, e));
        g->ndt_DBCPerform = rd->vi[0];
        g->ln_dbc = rd->ln[0];
        gen_log_list(g, "i", g->ndt_DBCPerform);
        if (g->ndt_DBCPerform < 0)
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "answer %s is negative",
                            fmt_int(g->ndt_DBCPerform).s);
        g->visc_wall = 0.f;
        /* legacy: 0 becomes 1, then Verlet needs 1 */
        if (g->ndt_DBCPerform == 0)
            g->ndt_DBCPerform = 1;
        if (g->i_algorithm == 2) {
            if (g->ndt_DBCPerform != 1)
                return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                                "answer %s is not allowed with the Verlet "
                                "scheme (legacy stop: Verlet needs 0 or 1, "
                                "deck line %s)",
                                fmt_int(g->ndt_DBCPerform).s,
                                fmt_int(g->ln_alg).s);
            gen_log_a(g, " Verlet: boundary densities are updated every "
                         "step (ndt_DBCPerform = 1)");
        }
    }

    /* Q13 geometry, Q14 lattice */
    it = "geometry";
    gen_log_a(g, " Geometry: 1 = BOX, 2 = BEACH, 3 = external geometry");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_geometry = rd->vi[0];
    gen_log_list(g, "i", g->i_geometry);
    if (g->i_geometry == 3)
        return gen_fail(g, MSPH_ESCOPE, rd->ln[0], it,
                        "answer %s is not supported by legacy_f (only 1 = "
                        "BOX)",
                        fmt_int(g->i_geometry).s);
    if (g->i_geometry == 2 && g->i_msph == 1)
        return gen_fail(g, MSPH_ESCOPE, rd->ln[0], it,
                        "answer 2 (BEACH) cannot be combined with the "
                        "Micro-SPH block (its regions and geometry are "
                        "defined for the BOX); use 1");
    if (g->i_geometry != 1 && g->i_geometry != 2)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 1, 2, 3 (legacy stop)",
                        fmt_int(g->i_geometry).s);
    it = "fluid lattice";
    gen_log_a(g, " Fluid lattice: 1 = simple cubic (SC), 2 = body-centred "
                 "(BCC)");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->lattice = rd->vi[0];
    gen_log_list(g, "i", g->lattice);
    /* legacy rule: only 2 adds the BCC points, but every answer other
     * than 1 halves the fluid masses */
    if (g->lattice != 1 && g->lattice != 2)
        gen_log_printf(g,
                       " note: lattice %s gives SC points with the BCC "
                       "mass factor 0.5 (legacy rule)",
                       fmt_int(g->lattice).s);
    if (g->lattice == 1)
        g->vnorm_mass = 1.f;
    else
        g->vnorm_mass = 0.5f;

    /* BOX or BEACH block: geometry, container, objects, fluid */
    if (g->i_geometry == 2)
        GEN_TRY(beach_2d(g));
    else
        GEN_TRY(box_2d(g));

    /* Q16 .. Q21 run control */
    it = "tmax, out";
    gen_log_a(g, " Run length tmax and output interval out ?");
    GEN_TRY(ld_read(rd, "RR", it, e));
    g->tmax = rd->vr[0];
    g->out = rd->vr[1];
    gen_log_list(g, "rr", (double)g->tmax, (double)g->out);
    if (g->tmax <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "tmax = %s must be > 0",
                        fmt_real(g->tmax).s);
    if (g->out <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it, "out = %s must be > 0",
                        fmt_real(g->out).s);
    it = "first output time trec_ini";
    gen_log_a(g, " Time of the first output ?");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->trec_ini = rd->vr[0];
    gen_log_list(g, "r", (double)g->trec_ini);
    it = "detailed output dtrec_det, t_sta_det, t_end_det";
    gen_log_a(g, " Detailed output: interval, start, end ?");
    GEN_TRY(ld_read(rd, "RRR", it, e));
    g->dtrec_det = rd->vr[0];
    g->t_sta_det = rd->vr[1];
    g->t_end_det = rd->vr[2];
    gen_log_list(g, "rrr", (double)g->dtrec_det, (double)g->t_sta_det,
                 (double)g->t_end_det);
    if (g->t_end_det >= g->t_sta_det && g->dtrec_det <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "interval %s must be > 0 when the detailed output "
                        "is enabled (end >= start)",
                        fmt_real(g->dtrec_det).s);
    it = "initial dt, variable-dt flag";
    gen_log_a(g, " Initial time step dt and variable-dt flag (1 = yes) ?");
    GEN_TRY(ld_read(rd, "RI", it, e));
    g->dt = rd->vr[0];
    g->ivar_dt = rd->vi[1];
    gen_log_list(g, "ri", (double)g->dt, g->ivar_dt);
    if (g->dt <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "dt = %s must be > 0",
                        fmt_real(g->dt).s);
    check_flag(g, g->ivar_dt, rd->ln[1], it);
    it = "CFL number";
    gen_log_a(g, " CFL number (0.1 - 0.5) ?");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->CFL_number = rd->vr[0];
    gen_log_list(g, "r", (double)g->CFL_number);
    if (g->CFL_number <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "answer %s must be > 0",
                        fmt_real(g->CFL_number).s);
    it = "smoothing-length coefficient";
    gen_log_a(g, " h = coefficient*sqrt(dx*dx+dz*dz): coefficient ?");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->coefficient = rd->vr[0];
    g->ln_coefh = rd->ln[0];
    gen_log_list(g, "r", (double)g->coefficient);
    if (g->coefficient <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "answer %s must be > 0",
                        fmt_real(g->coefficient).s);
    /* sum and root in double, times the widened coefficient, one
     * rounding to single */
    g->h = (float)(g->coefficient * sqrt(g->dx * g->dx + g->dz * g->dz));
    gen_log_list(g, "cr", " h = ", (double)g->h);

    /* Q22 Riemann solver */
    it = "Riemann solver";
    gen_log_a(g, " Riemann solver: 0 = none, 1 = conservative (Vila), "
                 "2 = non-conservative (Parshikov)");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->iRiemannSolver = rd->vi[0];
    gen_log_list(g, "i", g->iRiemannSolver);
    if (g->iRiemannSolver < 0 || g->iRiemannSolver > 2)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 0, 1, 2",
                        fmt_int(g->iRiemannSolver).s);
    g->iTVD = 0;
    g->beta_lim = 0.f;
    if (g->iRiemannSolver > 0) {
        /* the checks after Q22 (deck-format.md 2, riemann-and-
         * corrections.md 1-2), made before Q22a here: artificial
         * viscosity stops; the conservative formulation with SPS, Verlet
         * or Beeman stops the legacy makefile writer after INDAT and
         * IPART: refused before any file.  Then Q22a; a density filter
         * is switched off (its period stays in INDAT) */
        int ln = rd->ln[0];
        if (g->i_viscos == 1)
            return gen_fail(g, MSPH_EINPUT, ln, "Riemann solver",
                            "a Riemann solver with artificial viscosity "
                            "(answer 1 of the viscosity question): legacy "
                            "stop");
        if (g->iRiemannSolver == 1 && g->i_viscos == 3)
            return gen_fail(g, MSPH_EINPUT, ln, "Riemann solver",
                            "the conservative formulation with laminar + "
                            "SPS viscosity: the legacy makefile writer "
                            "stops (after INDAT and IPART)");
        if (g->iRiemannSolver == 1 && g->i_algorithm != 1 &&
            g->i_algorithm != 3)
            return gen_fail(g, MSPH_EINPUT, ln, "Riemann solver",
                            "the conservative formulation with Verlet or "
                            "Beeman: the legacy makefile writer stops "
                            "(after INDAT and IPART)");
        it = "TVD flag, limiter beta_lim";
        gen_log_a(g, " TVD (1 = yes), slope limiter beta_lim ?");
        GEN_TRY(ld_read(rd, "IR", it, e));
        g->iTVD = rd->vi[0];
        g->beta_lim = rd->vr[1];
        gen_log_list(g, "ir", g->iTVD, (double)g->beta_lim);
        if (g->i_densityFilter > 0) {
            gen_log_a(g, " WARNING: the density filter is switched off "
                         "with a Riemann solver");
            g->i_densityFilter = 0;
        }
    }

    /* Q23 compiler (only validated), Q24 position precision */
    it = "compiler";
    gen_log_a(g, " Compiler: 1 = gfortran, 2 = ifort, 3 = win_ifort, "
                 "4 = Silverfrost (ignored by Micro-SPH)");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_compile_opt = rd->vi[0];
    gen_log_list(g, "i", g->i_compile_opt);
    it = "position precision";
    gen_log_a(g, " Precision of the positions: 1 = single, 2 = double");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_Precision = rd->vi[0];
    gen_log_list(g, "i", g->i_Precision);
    if (g->i_Precision != 1 && g->i_Precision != 2)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not 1 (single) or 2 (double) (legacy "
                        "stop)",
                        fmt_int(g->i_Precision).s);
    return MSPH_OK;
}
