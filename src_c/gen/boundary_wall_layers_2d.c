/* boundary_wall_layers_2d.c -- wall_treatment adami or morris
 * (legacy_f/gen/boundary_wall_layers_2D.f; docs/microsph.md "Wall
 * treatment"): the walls of the box, in place of the Dalrymple two-layer
 * walls (boundary_dalrymple_2d and boundary_ceiling_2d place nothing with
 * the keyword).  The wall particles tile the solid outside the box, to a
 * depth of WALL_DEPTH spacings, with cells of sx = dx/m by sz = dz/m
 * (m = 1 for the SC lattice, 2 for BCC): one particle at the centre of
 * every cell ((i+1/2) sx, (k+1/2) sz) that lies outside the box 0 .. N dx,
 * 0 .. L dz (x-periodic: below the floor and above the ceiling only; no
 * ceiling: nothing above L dz), so the wall surfaces are exactly the box
 * sides, the corners are closed, and with the SC lattice a cell-centred
 * fluid has its mirror image in the wall.  The x range of the wall
 * particles is N dx - sx, so the legacy period (that range plus m_f dx,
 * spec algorithm.md 12) is N dx for both lattices.  Row by row from the
 * bottom, in x order, positions in double; boundary_pressure_2d gives them
 * the mass rho dx dz/m^2 and u = U to those above the ceiling line within
 * 0 .. N dx (the lid).  Nothing without the keyword. */
#include <stdio.h>

#include "gen_msg.h"
#include "gen_particles.h"

/* the wall thickness in spacings: fills the support 2h of a fluid row
 * half a spacing from the wall for h <= 2.25 dz */
enum { WALL_DEPTH = 4 };

int boundary_wall_layers_2d(struct gen_state *g)
{
    if (g->ms_iwall < 1)
        return MSPH_OK;
    const int N = g->ncx, L = g->ncz, per = g->i_periodicOBs[0] == 1;
    const int top = g->ms_ln[14] > 0, m = g->lattice == 2 ? 2 : 1;
    const int D = WALL_DEPTH * m;
    const double sx = g->dx / m, sz = g->dz / m;
    /* cells k = -D .. L m + D - 1 (no ceiling: .. L m - 1), i = -D ..
     * N m + D - 1 (x-periodic: 0 .. N m - 1) */
    const int k1 = top ? L * m + D - 1 : L * m - 1;
    const int i0 = per ? 0 : -D, i1 = per ? N * m - 1 : N * m + D - 1;
    snprintf(g->gen_item, sizeof g->gen_item, "wall_treatment");
    g->gen_line = g->ms_ln[17];
    gen_log_list(g, "ci", " walls start at ", g->np + 1);
    g->ms_iw1 = g->np + 1;
    for (int k = -D; k <= k1; k++)
        for (int i = i0; i <= i1; i++) {
            int inx = i >= 0 && i <= N * m - 1, inz = k >= 0 && k <= L * m - 1;
            if (inz && inx)
                continue; /* inside the box */
            GEN_TRY(add_particle(g, (i + 0.5) * sx, (k + 0.5) * sz));
        }
    g->ms_iw2 = g->np;
    g->nbf = g->np;
    return MSPH_OK;
}
