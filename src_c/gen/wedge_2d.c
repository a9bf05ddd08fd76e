/* wedge_2d.c -- the sliding-wedge sub-block of the BEACH and its
 * particles (legacy_f/gen/wedge_2D.f; spec deck-format.md 4.5 for the
 * answers, particle-generation.md 4 "Sliding wedge" for the layout):
 * block-top elevation above the still-water level, specific weight
 * (unused), length, height, width (width unused), with Monaghan BC the
 * wedge spacing dxW, dzW (double; Dalrymple: dx, dz).  The vertical face,
 * then the top face (its first point repeats the last face point);
 * Dalrymple: each point followed by its companion (+dxW/2, +dzW/2).
 * Monaghan links: the face a chain with self-linked ends, every top point
 * (n - 1, n + 1) (the legacy tests a stale index for the top's ends). */
#include <math.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

/* a wedge point and, with Dalrymple BC, its companion */
static int wedge_point(struct gen_state *g, double x, double z, double dxW,
                       double dzW)
{
    GEN_TRY(add_particle(g, x, z));
    if (g->IBC != 1)
        GEN_TRY(add_particle(g, x + dxW / 2.f, z + dzW / 2.f));
    return MSPH_OK;
}

int wedge_2d(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    const char *it;
    float dtop, sw, wl, wh, ww, sb, xb, xs, ztop, x1, x2, z1;
    double dxW = g->dx, dzW = g->dz, X, Z;
    int k, i, ka, ke, ia, ie, line, j;

    it = "wedge block-top elevation above SWL";
    gen_log_a(g, " Wedge: elevation of the block top above the SWL ?");
    GEN_TRY(ld_read(rd, "R", it, g->err));
    dtop = rd->vr[0];
    line = rd->ln[0];
    gen_log_list(g, "r", (double)dtop);
    it = "wedge specific weight";
    gen_log_a(g, " Wedge: specific weight ?");
    GEN_TRY(ld_read(rd, "R", it, g->err));
    sw = rd->vr[0];
    gen_log_list(g, "r", (double)sw);
    it = "wedge block length, height, width";
    gen_log_a(g, " Wedge: length, height, width ?");
    GEN_TRY(ld_read(rd, "RRR", it, g->err));
    wl = rd->vr[0];
    wh = rd->vr[1];
    ww = rd->vr[2];
    gen_log_list(g, "rrr", (double)wl, (double)wh, (double)ww);
    if (!(wl > 0.f && wh > 0.f))
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the block length and height must be > 0");
    if (g->IBC == 1) {
        it = "wedge spacing dxW, dzW";
        gen_log_a(g, " Wedge: particle spacing dxW, dzW ?");
        GEN_TRY(ld_read(rd, "DD", it, g->err));
        dxW = rd->vd[0];
        dzW = rd->vd[1];
        gen_log_list(g, "dd", dxW, dzW);
        if (!(dxW > 0.0 && dzW > 0.0))
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "dxW and dzW must be > 0");
        if (g->vlx / dxW > 1.e6 || g->vlz / dzW > 1.e6)
            return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                            "the wedge spacing is far too small (more than "
                            "1e6 points per side)");
    }
    /* the geometry, in single (particle-generation.md 4) */
    sb = g->tan_beta;
    xb = (float)((fort_int_r8(g->vlx1 / g->dx) + 1) * g->dx);
    xs = xb + g->h_SWL / sb;
    ztop = g->h_SWL + dtop;
    x1 = xs - (wh - dtop) / sb;
    x2 = x1 + wl;
    z1 = (x1 - xb) * sb;
    if (x1 < 0.f || x2 > g->vlx || z1 < 0.f || ztop > g->vlz)
        return gen_fail(g, MSPH_EINPUT, line,
                        "wedge block-top elevation above SWL",
                        "the wedge x1 = %s .. x2 = %s, z1 = %s .. ztop = %s "
                        "does not lie on the slope inside the domain",
                        fmt_real(x1).s, fmt_real(x2).s, fmt_real(z1).s,
                        fmt_real(ztop).s);

    snprintf(g->gen_item, sizeof g->gen_item, "sliding wedge");
    g->gen_line = line;
    g->iw1 = g->np + 1;
    /* the vertical face */
    X = (float)(fort_int_r8(x1 / dxW) + 1) * dxW;
    ka = fort_int_r8(z1 / dzW) + 1;
    ke = fort_int_r8(ztop / dzW) + 1;
    ia = g->np + 1;
    for (k = ka; k <= ke; k++)
        GEN_TRY(wedge_point(g, X, k * dzW, dxW, dzW));
    if (g->IBC == 1)
        link_chain_2d(g, ia, g->np, 1);
    /* the top face */
    Z = (fort_int_r8(ztop / dzW) + 1) * dzW;
    ia = g->np + 1;
    for (i = fort_int_r8(x1 / dxW) + 1; i <= fort_int_r8(x2 / dxW) + 1; i++)
        GEN_TRY(wedge_point(g, i * dxW, Z, dxW, dzW));
    ie = g->np;
    if (g->IBC == 1)
        for (j = ia; j <= ie; j++) {
            g->iprev[j] = j - 1;
            g->inext[j] = j + 1;
        }
    g->iw2 = g->np;
    g->tan_wedge = sb;
    g->wx1 = x1;
    g->wx2 = x2;
    g->wztop = ztop;
    gen_log_list(g, "cici", " wedge: particles ", g->iw1, " to ", g->iw2);
    return MSPH_OK;
}
