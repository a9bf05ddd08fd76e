/* trapezoid_2d.c -- a trapezoid obstacle (spec deck-format.md 4.2;
 * moving-boundaries.md 8.5): four corners (x, z) read as single pairs;
 * three faces sampled at x = i dx:
 *   up-slope   i = nint(x1/dx) .. nint(x2/dx), z = z1 + (x - x1) s1,
 *              s1 = (z2 - z1)/(x2 - x1) (single);
 *   top        i = nint(x2/dx) .. nint(x3/dx), z = the last up-slope z
 *              rounded to single;
 *   down-slope i = nint(x3/dx) .. nint(x4/dx), z = z_top + (x - x_e) s3,
 *              x_e = the last top x rounded to single.
 * Dalrymple: each point followed by (x + dx/2, z + dz/2) (trap_point_2d);
 * Monaghan: each face an open polyline (link_chain_2d).  At most two trapezoids: the legacy corner table
 * has two entries and its guard is ineffective (9 item 10), so a third is
 * refused.  Nothing goes to the obstacle file; the corners serve the fill
 * exclusion (fill_exclude_2d). */
#include <math.h>
#include <stdio.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

static const char *corner[4] = {"start", "start of the top", "end of the top",
                                "end"};

int trapezoid_2d(struct gen_state *g, int n, int iline)
{
    ld_reader *rd = &g->rd;
    char it[80];
    float c[8], s1, s3, ztop, xe;
    double x, z, dx = g->dx, dz = g->dz;
    int j, i, face, ia, ib, t;

    snprintf(it, sizeof it, "obstacle %s shape", fmt_int(n).s);
    if (g->ntrap >= GEN_NTRAP)
        return gen_fail(g, MSPH_ESCOPE, iline, it,
                        "a third trapezoid is not supported: the legacy "
                        "generator keeps the corners of two only and "
                        "overflows its table (spec moving-boundaries.md 9 "
                        "item 10)");
    for (j = 0; j < 4; j++) {
        snprintf(it, sizeof it, "obstacle %s trapezoid %s (x, z)",
                 fmt_int(n).s, corner[j]);
        gen_log_printf(g, " Trapezoid: (x, z) of the %s ?", corner[j]);
        GEN_TRY(ld_read(rd, "RR", it, g->err));
        c[2 * j] = rd->vr[0];
        c[2 * j + 1] = rd->vr[1];
        gen_log_list(g, "rr", (double)c[2 * j], (double)c[2 * j + 1]);
        if (fabs(c[2 * j] / dx) > 1.e5 || fabs(c[2 * j + 1] / dz) > 1.e5)
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "the corner is more than 1e5 spacings away from "
                            "the origin");
        if (j > 0 && !(c[2 * j] >= c[2 * j - 2]))
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "x must not decrease from corner to corner");
    }
    snprintf(it, sizeof it, "obstacle %s shape", fmt_int(n).s);
    if (c[2] == c[0] || c[6] == c[4])
        return gen_fail(g, MSPH_EINPUT, iline, it,
                        "a sloping face of the trapezoid is vertical (its "
                        "slope divides by zero)");
    s1 = (c[3] - c[1]) / (c[2] - c[0]);
    s3 = (c[7] - c[5]) / (c[6] - c[4]);

    snprintf(g->gen_item, sizeof g->gen_item, "obstacle %s", fmt_int(n).s);
    g->gen_line = iline;
    ia = g->np + 1;
    ztop = 0.f;
    xe = 0.f;
    for (face = 0; face < 3; face++) {
        int i1 = fort_nint_r8(c[2 * face] / dx);
        int i2 = fort_nint_r8(c[2 * face + 2] / dx);
        ib = g->np + 1;
        for (i = i1; i <= i2; i++) {
            x = i * dx;
            if (face == 0)
                z = c[1] + (x - c[0]) * s1;
            else if (face == 1)
                z = ztop;
            else
                z = ztop + (x - xe) * s3;
            GEN_TRY(trap_point_2d(g, x, z));
            if (face == 0)
                ztop = (float)z;
            else if (face == 1)
                xe = (float)x;
        }
        if (g->IBC == 1)
            link_chain_2d(g, ib, g->np, 1);
    }
    gen_log_list(g, "cicici", " obstacle ", n, " (trapezoid): particles ", ia,
                 " to ", g->np);
    t = g->ntrap++;
    for (j = 0; j < 8; j++)
        g->trap[t][j] = c[j];
    g->trap_s1[t] = s1;
    g->trap_s3[t] = s3;
    return MSPH_OK;
}
