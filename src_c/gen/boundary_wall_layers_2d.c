/* boundary_wall_layers_2d.c -- wall_treatment adami (docs/microsph.md,
 * "Wall treatment"): the wall particles that fill the kernel support
 * outside the BOX walls and the ceiling, so that the wall's extrapolated
 * velocity and pressure (Adami, Hu & Adams 2012) act over the whole
 * support.  The Dalrymple walls (particle-generation.md 3.1) are points of
 * one staggered lattice, A = (i dx, k dz) and B = ((i+1/2) dx, (k+1/2) dz);
 * this routine adds every lattice point within WALL_DEPTH spacings outside
 * the box (x-periodic: below the floor and above the ceiling only) that
 * is neither inside the box nor one of the legacy wall points: rows below
 * the floor, above the ceiling (with one), columns beside the side walls,
 * and the corners (the two top corner points (-dx/2, (L+1/2) dz) and
 * ((N+1/2) dx, (L+1/2) dz) that the legacy walls leave open included).
 * Row by row from the bottom, in x order; positions in double.  Their
 * mass, density and pressure are those of every Dalrymple wall particle
 * (boundary_pressure_2d); the points above the ceiling line move with
 * the lid.  Nothing without wall_treatment adami or morris. */
#include <stdio.h>

#include "gen_msg.h"
#include "gen_particles.h"

/* the wall thickness in spacings: fills the support 2h of a fluid row
 * half a spacing from the wall line for h <= 2.25 dz */
enum { WALL_DEPTH = 4 };

/* 1 when the lattice point (i, k) of kind b (0 A, 1 B) is a legacy wall
 * point or lies inside the box */
static int skip_point(const struct gen_state *g, int b, int i, int k)
{
    const int N = g->ncx, L = g->ncz, per = g->i_periodicOBs[0] == 1;
    const int ceil = g->ms_ln[14] > 0;
    if (b == 0) {
        if (k > 0 && k < L && (per || (i > 0 && i < N)))
            return 1; /* inside */
        if (k >= 0 && k <= L && !per && (i == 0 || i == N))
            return 1; /* side walls */
        if (k == 0 || (ceil && k == L))
            return per || (i > 0 && i < N); /* floor, ceiling */
        return 0;
    }
    if (k >= 0 && k <= L - 1 && (per || (i >= 0 && i <= N - 1)))
        return 1; /* inside */
    if (k >= -1 && k <= L - 1 && !per && (i == -1 || i == N))
        return 1; /* side walls */
    if (k == -1 || (ceil && k == L))
        return per || (i >= 0 && i <= N - 1); /* floor, ceiling */
    return 0;
}

int boundary_wall_layers_2d(struct gen_state *g)
{
    if (g->ms_iwall < 1)
        return MSPH_OK;
    const int N = g->ncx, L = g->ncz, per = g->i_periodicOBs[0] == 1;
    const int D = WALL_DEPTH;
    const double dx = g->dx, dz = g->dz;
    /* the top: D spacings above the ceiling, else the side walls' top */
    const int ktop = g->ms_ln[14] > 0 ? L + D : L;
    snprintf(g->gen_item, sizeof g->gen_item, "wall_treatment");
    g->gen_line = g->ms_ln[17];
    gen_log_list(g, "ci", " wall layers start at ", g->np + 1);
    g->ms_iw1 = g->np + 1;
    /* half-spacing rows 2k (A) and 2k+1 (B), from z = -D dz up */
    for (int r = -2 * D; r <= 2 * ktop; r++) {
        const int b = r & 1, k = b ? (r - 1) / 2 : r / 2;
        if (b && k >= ktop)
            break;
        const int i0 = per ? (b ? 0 : 1) : -D;
        const int i1 = per ? (b ? N - 1 : N) : (b ? N + D - 1 : N + D);
        for (int i = i0; i <= i1; i++) {
            if (skip_point(g, b, i, k))
                continue;
            const double x = b ? (i + 0.5) * dx : i * dx;
            const double z = b ? (k + 0.5) * dz : k * dz;
            GEN_TRY(add_particle(g, x, z));
        }
    }
    g->ms_iw2 = g->np;
    g->nbf = g->np;
    return MSPH_OK;
}
