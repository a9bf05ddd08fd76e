/* beach_2d.c -- the BEACH geometry block, C1 .. C14 (spec deck-format.md
 * 3.2; moving-boundaries.md 8.6; particle-generation.md 5.2): domain size,
 * spacing, flat length vlx1, slope angle, periodicity (x or z refused by
 * the legacy), "will a wavemaker be added?" (1 = no left wall), the
 * container, the obstacles, the wavemakers (only when announced), the
 * gates, then the sliding wedge (wedge_2d) and the floating bodies
 * (ask_object),
 * the flat-region fill (beta = 0), the slope fill (beta = slope) and the
 * solitary wave (refused: the legacy places it under the bed, 4.9, 9 item
 * 9).  Boundary pressures are always corrected, with the last fill. */
#include <math.h>
#include <stdio.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

/* one fill region with the floor slope t (0 on the flat part) */
static int beach_fill(struct gen_state *g, float t)
{
    float keep = g->tan_beta;
    int rc;
    g->nfill = g->nfill + 1;
    g->tan_beta = t;
    rc = fill_part_2d(g);
    g->tan_beta = keep;
    return rc;
}

int beach_2d(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    msph_error *e = g->err;
    const char *it;
    int j = 0, n, N1;
    float s;

    /* C1 domain, C2 spacing, C3 flat length, C4 slope */
    it = "domain size LX, LZ";
    gen_log_a(g, " Domain dimensions LX, LZ ?");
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
                        "the spacing is far too small for the domain (more "
                        "than 1e6 points per side)");
    g->ncx = fort_nint_r8(g->vlx / g->dx);
    g->ncz = fort_nint_r8(g->vlz / g->dz);
    gen_log_list(g, "ciii", " Dimension (pixels) ", g->ncx, 0, g->ncz);
    if (g->ncx < 2 || g->ncz < 1)
        return gen_fail(g, MSPH_EINPUT, g->ln_dxdz, it,
                        "the domain holds less than two spacings in x or "
                        "one in z");
    it = "length of the flat part vlx1";
    gen_log_a(g, " Length of the flat part ?");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->vlx1 = rd->vr[0];
    gen_log_list(g, "r", (double)g->vlx1);
    N1 = fort_nint_r8(g->vlx1 / g->dx);
    if (g->vlx1 < 0.f || N1 >= g->ncx)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s must be >= 0 and shorter than the domain "
                        "(nint(vlx1/dx) < nint(LX/dx))",
                        fmt_real(g->vlx1).s);
    it = "slope angle beta";
    gen_log_a(g, " Slope of the inclined part (degrees) ?");
    GEN_TRY(ld_read(rd, "R", it, e));
    g->beta_deg = rd->vr[0];
    gen_log_list(g, "r", (double)g->beta_deg);
    if (!(g->beta_deg >= 0.f && g->beta_deg < 90.f))
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s must lie between 0 and 90 degrees",
                        fmt_real(g->beta_deg).s);
    g->beta = g->beta_deg * g->pi / 180.f;
    g->tan_beta = tanf(g->beta);
    s = (float)((g->ncx - N1) * g->dx * g->tan_beta);
    g->k0r = fort_nint_r8(s / g->dz);
    /* (a slope reaching above LZ at the right wall leaves the right wall
     * without particles, as in the legacy: G24) */

    /* C5 periodicity */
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
    if (g->i_periodicOBs[0] == 1 || g->i_periodicOBs[2] == 1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "periodicity in x or z is not activated for the "
                        "BEACH geometry (legacy stop)");

    /* C6 wavemaker announced, then the container */
    GEN_TRY(ask_flag(g, "wavemaker will be added",
                     " Will a wavemaker be added (1 = yes: no left wall) ?",
                     &g->iopt_wavemaker));
    snprintf(g->gen_item, sizeof g->gen_item, "domain size and particle spacing");
    g->gen_line = g->ln_dxdz;
    if (g->IBC == 1)
        GEN_TRY(beach_monaghan_2d(g));
    else
        GEN_TRY(beach_dalrymple_2d(g));

    /* C7 obstacles, C8 wavemakers, C9 gates */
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
    if (g->iopt_wavemaker == 1) {
        for (n = 1; n == 1 || j == 1; n++) {
            GEN_TRY(wavemaker_2d(g, n));
            GEN_TRY(ask_flag(g, "add another wavemaker",
                             " Add another wavemaker (1 = yes) ?", &j));
        }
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

    /* C10 wedge (4.5), C11 floating bodies (4.6) */
    it = "add sliding wedge";
    gen_log_a(g, " Add a sliding wedge (1 = yes) ?");
    GEN_TRY(ld_read(rd, "I", it, e));
    g->iopt_RaichlenWedge = rd->vi[0];
    gen_log_list(g, "i", g->iopt_RaichlenWedge);
    check_flag(g, g->iopt_RaichlenWedge, rd->ln[0], it);
    if (g->iopt_RaichlenWedge == 1 && g->iopt_wavemaker == 1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "a wedge together with a wavemaker: the legacy "
                        "generator stops (spec deck-format.md 3.2 C10, 8); "
                        "answer 0 or remove the wavemaker");
    if (g->iopt_RaichlenWedge == 1 && !(g->tan_beta > 0.f))
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "a wedge on a slope of 0 degrees: the legacy "
                        "divides by tan(beta) = 0");
    if (g->iopt_RaichlenWedge == 1)
        GEN_TRY(wedge_2d(g));
    else
        g->iopt_RaichlenWedge = 0;
    g->nbfm = g->np;
    GEN_TRY(ask_object(g, "add floating body",
                       " Add a floating body (1 = yes) ?", &g->iopt_FB));
    g->nb = g->np;
    gen_log_list(g, "cicici", " nbf = ", g->nbf, " nbfm = ", g->nbfm,
                 " nb = ", g->nb);

    /* C12 flat fill, C13 slope fill, C14 solitary wave; the boundary
     * pressures are always corrected with the last fill */
    g->i_initcond = 2;
    g->i_correct = 1;
    GEN_TRY(ask_flag(g, "water in the flat region",
                     " Add water in the flat region (1 = yes) ?", &j));
    if (j == 1)
        GEN_TRY(beach_fill(g, 0.f));
    GEN_TRY(ask_flag(g, "water in the inclined region",
                     " Add water in the inclined region (1 = yes) ?", &j));
    if (j == 1)
        GEN_TRY(beach_fill(g, g->tan_beta));
    it = "add solitary wave";
    gen_log_a(g, " Add a solitary wave (1 = yes) ?");
    GEN_TRY(ld_read(rd, "I", it, e));
    j = rd->vi[0];
    gen_log_list(g, "i", j);
    if (j == 1)
        return gen_fail(g, MSPH_ESCOPE, rd->ln[0], it,
                        "answer 1 is not supported: the legacy solitary "
                        "wave uses h before it is computed (one row under "
                        "the bed) and re-targets the boundary pressure "
                        "correction (spec deck-format.md 4.9); answer 0");
    check_flag(g, j, rd->ln[0], it);
    gen_log_list(g, "cicic", " np = ", g->np, " (fluid ", g->np - g->nb, ")");
    if (g->np == g->nb)
        gen_log_a(g, " WARNING: no fluid particle was created");
    return MSPH_OK;
}
