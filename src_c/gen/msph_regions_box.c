/* msph_regions_box.c -- Micro-SPH block: every region must lie inside the
 * box [0, LX] x [0, LZ] of the box-size answer, in single precision
 * (legacy_f/gen/msph_regions_box.f): a rectangle with 0 <= XMIN,
 * XMAX <= LX, 0 <= ZMIN, ZMAX <= LZ, a disc with XC - R >= 0,
 * XC + R <= LX, ZC - R >= 0, ZC + R <= LZ.  Called by box_2d once the box
 * size is read; the error names the region's line. */
#include "gen_msg.h"
#include "gen_msph.h"

int msph_regions_box(struct gen_state *g)
{
    for (int k = 0; k < g->ms_nreg; k++) {
        const float *v = g->ms_rval[k];
        float x1, x2, z1, z2;
        const char *what;
        if (g->ms_rkind[k] == 1) {
            x1 = v[0];
            x2 = v[1];
            z1 = v[2];
            z2 = v[3];
            what = "the rectangle";
        } else {
            x1 = v[0] - v[2];
            x2 = v[0] + v[2];
            z1 = v[1] - v[2];
            z2 = v[1] + v[2];
            what = "the disc";
        }
        int inside = x1 >= 0.f && x2 <= g->vlx && z1 >= 0.f && z2 <= g->vlz;
        if (!inside)
            return gen_fail(g, MSPH_EINPUT, g->ms_rln[k], "region",
                            "%s x = %s .. %s, z = %s .. %s is not inside the "
                            "box 0 .. LX = %s, 0 .. LZ = %s (box size on line "
                            "%s)",
                            what, fmt_real(x1).s, fmt_real(x2).s,
                            fmt_real(z1).s, fmt_real(z2).s, fmt_real(g->vlx).s,
                            fmt_real(g->vlz).s, fmt_int(g->ln_box).s);
    }
    return MSPH_OK;
}
