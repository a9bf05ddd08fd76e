/* rect_obstacle_2d.c -- obstacle n, a rectangular block
 * (legacy_f/gen/rect_obstacle_2D.f; spec deck-format.md 4.2;
 * moving-boundaries.md 8.4, particle-generation.md 4; the shape was
 * asked by obstacle_2d, iline its line): the kind (1 solid, 2 with solid
 * walls; 1 with Monaghan BC is a legacy stop), ndens, [X1, X2], [Z1, Z2]
 * (double) and the face angle s.
 *   dx1 = dx/ndens, dz1 = dz/ndens rounded to single; s in radians (single);
 *   cot = 0 for s = pi/2, else 1/tan(s) (single);
 *   i0 = nint(vlx1/dx1) (BEACH flat length; 0 in a BOX);
 *   column i = N1 .. N2: h_i = ((i - i0) dx1) tan(beta) (single),
 *   Z_inf = max(Z1, h_i) rounded to single, rows L1 = nint(Z_inf/dz1) ..
 *   L2 = nint(Z2/dz1);
 *   Dalrymple: point P and its companion C half a spacing below and to
 *   the left (x: single products added to the double X1; z: Z_inf plus a
 *   single product, a single sum -- the double sum the spec suggests
 *   misses 49 rows of W2);
 *   kind 1: every node, C only inside X_top and 1.01 Z2; kind 2:
 *   outline nodes only, no test;
 *   Monaghan (kind 2): left, right, bottom and top faces with links.
 * The obstacle file record: X1, X2, the last column's Z_inf, Z2, s. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fortran_intrinsics.h"
#include "fortran_math.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

/* the column values of column i */
static void column(const struct gen_state *g, int i, int i0, float dx1,
                   float dz1, double Z1, float *zinf, int *L1)
{
    float h = (float)(i - i0) * dx1 * g->tan_beta;
    *zinf = (float)(Z1 > h ? Z1 : (double)h);
    *L1 = fort_nint(*zinf / dz1);
}

int rect_obstacle_2d(struct gen_state *g, int n, int iline)
{
    ld_reader *rd = &g->rd;
    char it[128], pre[48];
    double X1, X2, Z1, Z2, Xtop, x, z;
    float sdeg, s, dx1, dz1, cot, zinf = 0.f;
    int kind, ndens, i0, N1, N2, L1, L2, i, k, ia, ln_k;
    struct gen_obst *o;

    snprintf(pre, sizeof pre, "obstacle %s", fmt_int(n).s);
    snprintf(it, sizeof it, "%s kind", pre);
    gen_log_a(g, " Kind: 1 = solid, 2 = with solid walls");
    GEN_TRY(ld_read(rd, "I", it, g->err));
    kind = rd->vi[0];
    ln_k = rd->ln[0];
    gen_log_list(g, "i", kind);
    if (kind != 1 && kind != 2)
        return gen_fail(g, MSPH_EINPUT, ln_k, it,
                        "answer %s is not 1 (solid) or 2 (with solid walls)",
                        fmt_int(kind).s);
    if (kind == 1 && g->IBC == 1)
        return gen_fail(g, MSPH_EINPUT, ln_k, it,
                        "answer 1 (solid) is an invalid option with "
                        "Monaghan BC (legacy stop); answer 2");
    snprintf(it, sizeof it, "%s ndens", pre);
    gen_log_a(g, " Density of points ndens ?");
    GEN_TRY(ld_read(rd, "I", it, g->err));
    ndens = rd->vi[0];
    gen_log_list(g, "i", ndens);
    if (ndens < 1 || ndens > 100)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s is not between 1 and 100",
                        fmt_int(ndens).s);
    snprintf(it, sizeof it, "%s XMin, XMax", pre);
    gen_log_a(g, " Obstacle XMin, XMax ?");
    GEN_TRY(ld_read(rd, "DD", it, g->err));
    X1 = rd->vd[0];
    X2 = rd->vd[1];
    gen_log_list(g, "dd", X1, X2);
    if (X2 < X1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it,
                        "XMax is smaller than XMin");
    if (fabs(X1 / g->dx) > 1.e5 || fabs(X2 / g->dx) > 1.e5)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the obstacle is more than 1e5 spacings away from "
                        "the origin");
    snprintf(it, sizeof it, "%s ZMin, ZMax", pre);
    gen_log_a(g, " Obstacle ZMin, ZMax ?");
    GEN_TRY(ld_read(rd, "DD", it, g->err));
    Z1 = rd->vd[0];
    Z2 = rd->vd[1];
    gen_log_list(g, "dd", Z1, Z2);
    if (Z2 < Z1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it,
                        "ZMax is smaller than ZMin");
    if (fabs(Z1 / g->dz) > 1.e5 || fabs(Z2 / g->dz) > 1.e5)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the obstacle is more than 1e5 spacings high");
    snprintf(it, sizeof it, "%s face inclination", pre);
    gen_log_a(g, " Inclination of the faces (degrees) ?");
    GEN_TRY(ld_read(rd, "R", it, g->err));
    sdeg = rd->vr[0];
    gen_log_list(g, "r", (double)sdeg);
    if (!(sdeg > 0.f && sdeg < 180.f))
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "answer %s must lie strictly between 0 and 180 "
                        "degrees",
                        fmt_real(sdeg).s);

    /* the particles */
    snprintf(g->gen_item, sizeof g->gen_item, "%s", pre);
    g->gen_line = iline;
    s = sdeg * g->pi / 180.f;
    dx1 = (float)(g->dx / ndens);
    dz1 = (float)(g->dz / ndens);
    if (s == g->pi / 2.f) {
        cot = 0.f;
        Xtop = 1.01f * X2;
    } else {
        cot = 1.f / tanf(s);
        Xtop = 1.01f * (X2 + ((float)fort_nint_r8(Z2 / dz1) * dx1) * cot);
    }
    i0 = fort_nint(g->vlx1 / dx1);
    N1 = fort_nint_r8(X1 / dx1);
    N2 = fort_nint_r8(X2 / dx1);
    L2 = fort_nint_r8(Z2 / dz1);
    ia = g->np + 1;
    if (g->IBC != 1) {
        for (i = N1; i <= N2; i++) {
            column(g, i, i0, dx1, dz1, Z1, &zinf, &L1);
            for (k = L1; k <= L2; k++) {
                double xc, zc;
                if (kind == 2 && !(i == N1 || i == N2 || k == L1 || k == L2))
                    continue;
                x = X1 + (double)((float)(i - N1) * dx1) +
                    (double)(((float)(k - L1) * cot) * dx1);
                z = (float)(zinf + (float)(k - L1) * dz1);
                xc = X1 + (double)(((float)(i - N1) - 0.5f) * dx1) +
                     (double)(((float)(k - L1) * cot) * dx1);
                zc = (float)(zinf + ((float)(k - L1) - 0.5f) * dz1);
                GEN_TRY(add_particle(g, x, z));
                if (kind == 2 || (xc <= Xtop && zc <= 1.01f * Z2))
                    GEN_TRY(add_particle(g, xc, zc));
            }
        }
    } else {
        int ib;
        /* left face */
        column(g, N1, i0, dx1, dz1, Z1, &zinf, &L1);
        ib = g->np + 1;
        for (k = L1; k <= L2; k++)
            GEN_TRY(add_particle(
                g, X1 + (double)(((float)(k - L1) * cot) * dx1),
                (double)((float)k * dz1)));
        link_chain_2d(g, ib, g->np, 1);
        /* right face */
        column(g, N2, i0, dx1, dz1, Z1, &zinf, &L1);
        ib = g->np + 1;
        for (k = L1; k <= L2; k++)
            GEN_TRY(add_particle(
                g,
                X1 + (double)((float)(N2 - N1) * dx1) +
                    (double)(((float)(k - L1) * cot) * dx1),
                (double)((float)k * dz1)));
        link_chain_2d(g, ib, g->np, -1);
        /* bottom face, top face */
        for (int face = 0; face < 2; face++) {
            k = face == 0 ? fort_nint_r8(Z1 / dz1) : L2;
            ib = g->np + 1;
            for (i = N1; i <= N2; i++)
                GEN_TRY(add_particle(
                    g,
                    X1 + (double)((float)(i - N1) * dx1) +
                        (double)(((float)(k - L1) * cot) * dx1),
                    (double)((float)k * dz1)));
            link_chain_2d(g, ib, g->np, face == 1 ? 1 : -1);
        }
    }
    gen_log_list(g, "cicici", " obstacle ", n, ": particles ", ia, " to ",
                 g->np);

    o = realloc(g->obsts, (size_t)(g->nobst + 1) * sizeof *o);
    if (o == NULL)
        return gen_fail(g, MSPH_ENOMEM, iline, it, "out of memory");
    g->obsts = o;
    o = &g->obsts[g->nobst++];
    o->x1 = X1;
    o->x2 = X2;
    o->z2 = Z2;
    o->zinf = zinf;
    o->s = s;
    return MSPH_OK;
}
