/* box_2d.c -- the BOX geometry block (legacy_f/gen/box_2D.f; spec
 * deck-format.md 3.1 for the questions B1-B10, 4.7 for the initial fluid,
 * particle-generation.md 1 for beta and tan(beta), 3 for k0r): box size,
 * spacing, floor inclination, periodicity, the container boundaries (with
 * the Micro-SPH ceiling and cylinders, docs/microsph.md), the interior
 * walls, obstacles, wavemakers and gates (moving-boundaries.md 8), the
 * floating bodies (ask_object, 4.6) and the initial fluid. */
#include <math.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_msph.h"
#include "gen_particles.h"

int box_2d(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    msph_error *e = g->err;
    const char *it;
    int j = 0, n, L;
    float s;

    /* B1 box size, B2 spacing */
    it = "box size LX, LZ";
    gen_log_a(g, " Box dimensions LX, LZ ?");
    GEN_TRY(ld_read(rd, "RR", it, e));
    g->vlx = rd->vr[0];
    g->vlz = rd->vr[1];
    g->ln_box = rd->ln[0];
    gen_log_list(g, "rr", (double)g->vlx, (double)g->vlz);
    if (g->vlx <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "LX = %s must be > 0",
                        fmt_real(g->vlx).s);
    if (g->vlz <= 0.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it, "LZ = %s must be > 0",
                        fmt_real(g->vlz).s);
    g->vly = 0.f;
    if (g->i_msph == 1)
        GEN_TRY(msph_regions_box(g));
    it = "particle spacing dx, dz";
    gen_log_a(g, " Particle spacing dx, dz ?");
    GEN_TRY(ld_read(rd, "DD", it, e));
    g->dx = rd->vd[0];
    g->dz = rd->vd[1];
    g->ln_dxdz = rd->ln[0];
    gen_log_list(g, "dd", g->dx, g->dz);
    if (g->dx <= 0.0)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "dx must be > 0");
    if (g->dz <= 0.0)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it, "dz must be > 0");
    g->dy = 0.0;
    if (g->vlx / g->dx > 1.e6 || g->vlz / g->dz > 1.e6)
        return gen_fail(g, MSPH_EINPUT, g->ln_dxdz, it,
                        "the spacing is far too small for the box (more "
                        "than 1e6 points per side)");
    g->ncx = fort_nint_r8(g->vlx / g->dx);
    g->ncz = fort_nint_r8(g->vlz / g->dz);
    gen_log_list(g, "ciii", " Dimension (pixels) ", g->ncx, 0, g->ncz);
    if (g->ncx < 1 || g->ncz < 1)
        return gen_fail(g, MSPH_EINPUT, g->ln_dxdz, it,
                        "the box holds less than one spacing (nint(LX/dx) "
                        "and nint(LZ/dz) must be >= 1)");

    /* B3 floor inclination */
    it = "floor inclination beta";
    gen_log_a(g, " Inclination of the floor in x (degrees) ?");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->beta_deg = rd->vr[0];
    gen_log_list(g, "r", (double)g->beta_deg);
    if (fabsf(g->beta_deg) >= 90.f)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s must lie strictly between -90 and 90 "
                        "degrees",
                        fmt_real(g->beta_deg).s);
    g->beta = g->beta_deg * g->pi / 180.f;
    g->tan_beta = tanf(g->beta);
    /* first row of the right wall (particle-generation.md 3) */
    s = (float)(g->ncx * g->dx * g->tan_beta);
    g->k0r = fort_nint_r8(s / g->dz);
    L = g->ncz;
    if (g->k0r >= L)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the inclined floor reaches the top of the box at "
                        "the right wall (right wall would have fewer than 2 "
                        "points)");

    /* B4 periodicity */
    it = "periodicity flags x, y, z";
    gen_log_a(g, " Periodic boundaries in x, y, z (1 = yes) ?");
    GEN_TRY(ld_read(rd, "III", it, e));
    g->ln_per = rd->ln[0];
    for (j = 0; j < 3; j++)
        g->i_periodicOBs[j] = rd->vi[j];
    gen_log_list(g, "iii", g->i_periodicOBs[0], g->i_periodicOBs[1],
                 g->i_periodicOBs[2]);
    for (j = 0; j < 3; j++)
        if (g->i_periodicOBs[j] != 0 && g->i_periodicOBs[j] != 1)
            return gen_fail(g, MSPH_EINPUT, rd->ln[j], it,
                            "flag %s = %s is not 0 or 1 (legacy stop)",
                            fmt_int(j + 1).s, fmt_int(g->i_periodicOBs[j]).s);
    if (g->i_msph == 1)
        GEN_TRY(msph_geom_box(g));

    /* container boundaries, then the Micro-SPH ceiling and cylinders */
    snprintf(g->gen_item, sizeof g->gen_item, "box size and particle spacing");
    g->gen_line = g->ln_dxdz;
    if (g->IBC == 1)
        GEN_TRY(boundary_monaghan_2d(g));
    else
        GEN_TRY(boundary_dalrymple_2d(g));
    GEN_TRY(boundary_ceiling_2d(g));
    GEN_TRY(boundary_cylinder_2d(g));
    GEN_TRY(boundary_wall_layers_2d(g));

    /* B5 .. B9 objects */
    GEN_TRY(ask_flag(g, "add interior wall",
                     " Add an interior wall (1 = yes) ?", &g->iopt_wall));
    for (n = 1; n == 1 || j == 1; n++) {
        if (n == 1 && g->iopt_wall != 1)
            break;
        GEN_TRY(wall_2d(g, n));
        GEN_TRY(ask_flag(g, "add another wall",
                         " Add another wall (1 = yes) ?", &j));
    }
    g->nbf = g->np;
    GEN_TRY(ask_flag(g, "add obstacle", " Add an obstacle (1 = yes) ?",
                     &g->iopt_obst));
    for (n = 1; n == 1 || j == 1; n++) {
        if (n == 1 && g->iopt_obst != 1)
            break;
        GEN_TRY(obstacle_2d(g, n));
        GEN_TRY(ask_flag(g, "add another obstacle",
                         " Add another obstacle (1 = yes) ?", &j));
    }
    g->nbf = g->np;
    GEN_TRY(ask_flag(g, "add wavemaker", " Add a wavemaker (1 = yes) ?",
                     &g->iopt_wavemaker));
    for (n = 1; n == 1 || j == 1; n++) {
        if (n == 1 && g->iopt_wavemaker != 1)
            break;
        GEN_TRY(wavemaker_2d(g, n));
        GEN_TRY(ask_flag(g, "add another wavemaker",
                         " Add another wavemaker (1 = yes) ?", &j));
    }
    GEN_TRY(ask_flag(g, "add gate", " Add a gate (1 = yes) ?",
                     &g->iopt_gate));
    for (n = 1; n == 1 || j == 1; n++) {
        if (n == 1 && g->iopt_gate != 1)
            break;
        GEN_TRY(gate_2d(g, n));
        GEN_TRY(ask_flag(g, "add another gate",
                         " Add another gate (1 = yes) ?", &j));
    }
    g->nbfm = g->np;
    GEN_TRY(ask_object(g, "add floating body",
                       " Add a floating body (1 = yes) ?", &g->iopt_FB));
    g->nb = g->np;
    g->iopt_RaichlenWedge = 0;
    gen_log_list(g, "cicici", " nbf = ", g->nbf, " nbfm = ", g->nbfm,
                 " nb = ", g->nb);
    /* (the legacy_f limit nb < 12000 is not applied) */

    /* B10 initial fluid configuration */
    it = "initial fluid configuration";
    gen_log_a(g, " Initial fluid: 1 = list of particles, 2 = rectangular "
                 "fill, 3 = drop");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->i_initcond = rd->vi[0];
    g->ln_cfg = rd->ln[0];
    gen_log_list(g, "i", g->i_initcond);
    if (g->i_initcond == 1) {
        GEN_TRY(fill_list_2d(g));
    } else if (g->i_initcond == 2) {
        it = "correct boundary pressure";
        gen_log_a(g, " Correct the pressure at the boundaries (1 = yes) ?");
        GEN_TRY(ld_read(rd, "I", it, e));
        g->i_correct = rd->vi[0];
        gen_log_list(g, "i", g->i_correct);
        check_flag(g, g->i_correct, rd->ln[0], it);
        do {
            g->nfill = g->nfill + 1;
            GEN_TRY(fill_part_2d(g));
            it = "fill another region";
            gen_log_a(g, " Fill another region (1 = yes) ?");
            GEN_TRY(ld_read(rd, "I", it, e));
            j = rd->vi[0];
            gen_log_list(g, "i", j);
            check_flag(g, j, rd->ln[0], it);
        } while (j == 1);
    } else if (g->i_initcond == 3) {
        GEN_TRY(fill_drop_2d(g));
    } else {
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not one of 1, 2, 3 (legacy stop)",
                        fmt_int(g->i_initcond).s);
    }
    if (g->ms_ncyl > 0)
        gen_log_list(g, "ci", " fluid particles left out inside the cylinders: ",
                     g->ms_nexcl);
    gen_log_list(g, "cicic", " np = ", g->np, " (fluid ", g->np - g->nb, ")");
    if (g->np == g->nb)
        gen_log_a(g, " WARNING: no fluid particle was created");
    return MSPH_OK;
}
