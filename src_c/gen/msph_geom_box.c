/* msph_geom_box.c -- Micro-SPH block: the checks of the geometry keywords
 * that need the spacing, the boundary type and the periodicity
 * (legacy_f/gen/msph_geom_box.f; docs/microsph.md, "Deck extension"; spec
 * microsph.md 5).  Called by box_2d once the periodicity flags are read,
 * before any particle is placed:
 *   - ceiling: only with dynamic (Dalrymple) boundaries, IBC = 2, and
 *     without z-periodicity;
 *   - cylinder: only with IBC = 2; R >= dx; the cylinder inside the box
 *     0 .. N dx, 0 .. L dz (double comparisons, touching allowed;
 *     x-periodic boxes too);
 *   - fluid_offset: |SX| <= dx and |SZ| <= dz.
 * Each error names the keyword's line. */
#include <math.h>

#include "gen_msg.h"
#include "gen_msph.h"

int msph_geom_box(struct gen_state *g)
{
    const int lc = g->ms_ln[14], lo = g->ms_ln[16];
    if (lc > 0) {
        if (g->IBC == 1)
            return gen_fail(g, MSPH_ESCOPE, lc, "ceiling",
                            "a ceiling needs dynamic boundaries (BC 2, "
                            "Dalrymple two-layer walls); repulsive (Monaghan) "
                            "boundaries, BC 1, are not supported with it");
        if (g->i_periodicOBs[2] == 1)
            return gen_fail(g, MSPH_ESCOPE, lc, "ceiling",
                            "a ceiling cannot be combined with z-periodicity "
                            "(periodicity flags on line %s)",
                            fmt_int(g->ln_per).s);
    }
    const int lw = g->ms_ln[17];
    if (lw > 0 && g->ms_iwall >= 1) {
        if (g->IBC == 1)
            return gen_fail(g, MSPH_ESCOPE, lw, "wall_treatment",
                            "adami needs dynamic boundaries (BC 2); "
                            "repulsive (Monaghan) boundaries, BC 1, are not "
                            "supported with it");
        if (g->i_periodicOBs[2] == 1)
            return gen_fail(g, MSPH_ESCOPE, lw, "wall_treatment",
                            "adami cannot be combined with z-periodicity "
                            "(periodicity flags on line %s)",
                            fmt_int(g->ln_per).s);
        if (g->tan_beta != 0.f)
            return gen_fail(g, MSPH_ESCOPE, lw, "wall_treatment",
                            "adami needs a flat floor (floor inclination 0)");
    }
    const double xt = g->ncx * g->dx, zt = g->ncz * g->dz;
    for (int k = 0; k < g->ms_ncyl; k++) {
        const double xc = g->ms_cyl[k][0], zc = g->ms_cyl[k][1];
        const double r = g->ms_cyl[k][2];
        const int ln = g->ms_cln[k];
        if (g->IBC == 1)
            return gen_fail(g, MSPH_ESCOPE, ln, "cylinder",
                            "a cylinder needs dynamic boundaries (BC 2, "
                            "Dalrymple two-layer walls); repulsive (Monaghan) "
                            "boundaries, BC 1, are not supported with it");
        if (!(r >= g->dx))
            return gen_fail(g, MSPH_EINPUT, ln, "cylinder",
                            "R = %s must be >= dx = %s (spacing on line %s)",
                            fmt_real((float)r).s, fmt_real((float)g->dx).s,
                            fmt_int(g->ln_dxdz).s);
        const double x1 = xc - r, x2 = xc + r, z1 = zc - r, z2 = zc + r;
        int inside = x1 >= 0.0 && x2 <= xt && z1 >= 0.0 && z2 <= zt;
        if (!inside)
            return gen_fail(g, MSPH_EINPUT, ln, "cylinder",
                            "the cylinder x = %s .. %s, z = %s .. %s is not "
                            "inside the box 0 .. N*dx = %s, 0 .. L*dz = %s "
                            "(spacing on line %s)",
                            fmt_real((float)x1).s, fmt_real((float)x2).s,
                            fmt_real((float)z1).s, fmt_real((float)z2).s,
                            fmt_real((float)xt).s, fmt_real((float)zt).s,
                            fmt_int(g->ln_dxdz).s);
    }
    if (lo > 0) {
        if (!(fabs(g->ms_off[0]) <= g->dx))
            return gen_fail(g, MSPH_EINPUT, lo, "fluid_offset",
                            "|SX| = %s must be <= dx = %s",
                            fmt_real((float)fabs(g->ms_off[0])).s,
                            fmt_real((float)g->dx).s);
        if (!(fabs(g->ms_off[1]) <= g->dz))
            return gen_fail(g, MSPH_EINPUT, lo, "fluid_offset",
                            "|SZ| = %s must be <= dz = %s",
                            fmt_real((float)fabs(g->ms_off[1])).s,
                            fmt_real((float)g->dz).s);
    }
    return MSPH_OK;
}
