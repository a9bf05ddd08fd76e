/* fill_part_2d.c -- one rectangular fill region, initial fluid 2
 * (legacy_f/gen/fill_part_2D.f; spec deck-format.md 4.8 for the answers,
 * particle-generation.md 5 for the placement, 6.1 for the density).  As
 * the legacy does it:
 *   - columns i = i1..i2, i1 = nint(XMin/dx), i2 = nint(XMax/dx), at
 *     X1 + (i-i1)*dx, X1 = XMin unless i1*dx is inside a narrow window
 *     above XMin;
 *   - every column starts at z = min(0, floor of the column measured from
 *     the first column): the typed ZMin has no effect;
 *   - the top Z2 = nint(ZMax/dz)*dz is capped at h_SWL;
 *   - SC candidates pass the four tests a-d; BCC companions only the x/z
 *     limits (Dalrymple) or also a-d (Monaghan);
 *   - a candidate left out by a paddle or trapezoid (fill_exclude_2d)
 *     takes its BCC companion with it;
 *   - hydrostatic density from the region's own Z2;
 *   - the Micro-SPH fluid_offset and cylinders apply (add_fluid).
 * The recalculated limits of the last region are kept (fX1 .. fZ2) for
 * the boundary-pressure correction. */
#include <math.h>
#include <stdio.h>

#include "fortran_intrinsics.h"
#include "gen_checks.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int fill_part_2d(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    char it[64];
    double XX1, XX2, ZZ1, ZZ2, X1, X2, Z1, Z2;
    double x, z, xc, zc;
    float X2s, Z2s, bcol, Zb, Zinf, bx;
    int i1, i2, i, k, klo, khi, nstart, nsc, nbcc;
    int ok;
    double dx = g->dx, dz = g->dz;
    float tan_beta = g->tan_beta, vnorm_mass = g->vnorm_mass;

    /* the region */
    snprintf(it, sizeof it, "fill region %s XMin, XMax", fmt_int(g->nfill).s);
    gen_log_a(g, " Box containing particles: XMin, XMax ?");
    GEN_TRY(ld_read(rd, "DD", it, g->err));
    XX1 = rd->vd[0];
    XX2 = rd->vd[1];
    gen_log_list(g, "dd", XX1, XX2);
    if (XX2 < XX1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it,
                        "XMax is smaller than XMin");
    if (fabs(XX1 / dx) > 1.e6 || fabs(XX2 / dx) > 1.e6)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the region is more than 1e6 spacings away from the "
                        "origin");
    snprintf(it, sizeof it, "fill region %s ZMin, ZMax", fmt_int(g->nfill).s);
    gen_log_a(g, " Box containing particles: ZMin, ZMax ?");
    GEN_TRY(ld_read(rd, "DD", it, g->err));
    ZZ1 = rd->vd[0];
    ZZ2 = rd->vd[1];
    g->ln_fluid = rd->ln[0];
    gen_log_list(g, "dd", ZZ1, ZZ2);
    if (ZZ2 < ZZ1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it,
                        "ZMax is smaller than ZMin");
    if (fabs(ZZ1 / dz) > 1.e6 || fabs(ZZ2 / dz) > 1.e6)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the region is more than 1e6 spacings away from the "
                        "origin");

    /* recalculated limits */
    i1 = fort_nint_r8(XX1 / dx);
    i2 = fort_nint_r8(XX2 / dx);
    X2s = (float)XX2;
    Z2s = (float)ZZ2;
    X2 = i2 * dx;
    if (i1 * dx >= XX1 + 0.99f * vnorm_mass * 0.5f * dx &&
        i1 * dx <= XX1 + vnorm_mass * 0.5f * dx)
        X1 = i1 * dx;
    else
        X1 = XX1;
    Z2 = fort_nint_r8(ZZ2 / dz) * dz;
    if (Z2 > g->h_SWL)
        Z2 = g->h_SWL;
    if (g->IBC == 1)
        Z1 = (fort_nint_r8(ZZ1 / dz) - 0.5f) * dz;
    else
        Z1 = fort_nint_r8(ZZ1 / dz) * dz;
    gen_log_list(g, "cdd", " recalculated box: X ", X1, X2);
    gen_log_list(g, "cdd", "                   Z ", Z1, Z2);
    gen_log_list(g, "ci", " points in x: ", i2 - i1 + 1);
    g->fX1 = X1;
    g->fX2 = X2;
    g->fZ1 = Z1;
    g->fZ2 = Z2;

    /* columns and rows */
    snprintf(g->gen_item, sizeof g->gen_item, "fill region %s",
             fmt_int(g->nfill).s);
    g->gen_line = g->ln_fluid;
    /* at most: every column from the lowest floor (the inclined one at
     * its lowest, or z = 0) to the top, twice with BCC (gen_size.c) */
    {
        double lowest = fmin(0.0, (i2 - i1) * dx * tan_beta);
        double rows = floor(Z2 / dz) - floor(fmin(lowest, Z1) / dz) + 2.0;
        double n = (double)(i2 - i1 + 1) * (rows > 1.0 ? rows : 1.0) *
                   (g->lattice == 2 ? 2.0 : 1.0);
        GEN_TRY(gen_size_check(g, n, g->ln_fluid, g->gen_item));
    }
    nstart = g->np;
    nsc = 0;
    nbcc = 0;
    Zb = 0.f;
    for (i = i1; i <= i2; i++) {
        bcol = (float)((i - i1) * dx * tan_beta);
        if (i == i1 && 0.f < Z1)
            Zb = bcol;
        Zinf = fort_min_r4(Zb, bcol);
        klo = fort_int_r8(Zinf / dz);
        khi = fort_int_r8(Z2 / dz);
        if (khi * dz < Z2s)
            khi = khi + 1;
        for (k = klo; k <= khi; k++) {
            x = X1 + (i - i1) * dx;
            z = Zinf + (k - klo) * dz;
            if (fill_exclude_2d(g, x, z)) {
                if (k == khi)
                    break;
                continue;
            }
            bx = (float)((x - i1 * dx) * tan_beta);
            ok = z > 1.001f * bx + 0.25f * dz && z < 1.001f * Z2 &&
                 x > 0.999f * XX1 && x < 0.999f * X2s + 0.5f * dx;
            if (ok) {
                GEN_TRY(add_fluid(g, x, z, &ok));
                if (ok) {
                    hydrostatic_2d(g, z, Z2, &g->rhop[g->np], &g->pp[g->np],
                                   &g->pm[g->np]);
                    nsc = nsc + 1;
                }
            }
            if (g->lattice == 2) {
                xc = X1 + ((i - i1) + 0.5f) * dx;
                zc = Zinf + ((k - klo) + 0.5f) * dz;
                ok = xc <= 1.001f * X2 && zc <= 1.001f * Z2;
                if (ok && g->IBC == 1) {
                    bx = (float)((xc - i1 * dx) * tan_beta);
                    ok = zc > 1.001f * bx + 0.25f * dz && zc < 1.001f * Z2 &&
                         xc > 0.999f * XX1 && xc < 0.999f * X2s + 0.5f * dx;
                }
                if (ok) {
                    GEN_TRY(add_fluid(g, xc, zc, &ok));
                    if (ok) {
                        hydrostatic_2d(g, zc, Z2, &g->rhop[g->np],
                                       &g->pp[g->np], &g->pm[g->np]);
                        nbcc = nbcc + 1;
                    }
                }
            }
            if (k == khi)
                break; /* (khi may be INT_MAX in a pathological deck) */
        }
    }
    gen_log_list(g, "cicicicic", " region ", g->nfill, ": ", g->np - nstart,
                 " fluid particles (SC ", nsc, ", BCC ", nbcc, ")");
    return MSPH_OK;
}
