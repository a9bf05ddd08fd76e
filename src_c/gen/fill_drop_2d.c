/* fill_drop_2d.c -- initial fluid 3: a circular drop
 * (legacy_f/gen/fill_drop_2D.f; spec particle-generation.md 5.1, 6.1).
 * Over i = nint((Xc-R)/dx)..nint((Xc+R)/dx) (outer loop) and
 * k = nint((Zc-R)/dz)..nint((Zc+R)/dz): the point ((i+1/2)dx, (k+1/2)dz)
 * if it is within R of the centre; with BCC also the point ((i+1)dx,
 * (k+1)dz) without distance test.  All get the typed velocity and the
 * hydrostatic state below nint((Zc+R)/dz)*dz.  The Micro-SPH fluid_offset
 * and cylinders apply (add_fluid). */
#include <math.h>

#include "fortran_intrinsics.h"
#include "gen_checks.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int fill_drop_2d(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    const char *it;
    double Xc, Zc, R, x, z, Zs;
    float ud, wd;
    int i, k, ia, ie, ka, ke, nstart, lnr, kept;
    double dx = g->dx, dz = g->dz;

    it = "drop centre Xc, Zc";
    gen_log_a(g, " Centre of the drop Xc, Zc ?");
    GEN_TRY(ld_read(rd, "DD", it, g->err));
    Xc = rd->vd[0];
    Zc = rd->vd[1];
    gen_log_list(g, "dd", Xc, Zc);
    it = "drop radius";
    gen_log_a(g, " Radius of the drop ?");
    GEN_TRY(ld_read(rd, "D", it, g->err));
    R = rd->vd[0];
    lnr = rd->ln[0];
    gen_log_list(g, "d", R);
    if (R <= 0.0)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the radius must be > 0");
    if (fabs(Xc / dx) + R / dx > 1.e6 || fabs(Zc / dz) + R / dz > 1.e6)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the drop is more than 1e6 spacings wide or away "
                        "from the origin");
    it = "drop velocity u, w";
    gen_log_a(g, " Velocity of the drop u, w ?");
    GEN_TRY(ld_read(rd, "RR", it, g->err));
    ud = rd->vr[0];
    wd = rd->vr[1];
    gen_log_list(g, "rr", (double)ud, (double)wd);

    snprintf(g->gen_item, sizeof g->gen_item, "drop radius");
    g->gen_line = lnr;
    ia = fort_nint_r8((Xc - R) / dx);
    ie = fort_nint_r8((Xc + R) / dx);
    ka = fort_nint_r8((Zc - R) / dz);
    ke = fort_nint_r8((Zc + R) / dz);
    Zs = ke * dz;
    /* at most the square around the drop, twice with BCC (gen_size.c) */
    GEN_TRY(gen_size_check(g,
                           (double)(ie - ia + 1) * (double)(ke - ka + 1) *
                               (g->lattice == 2 ? 2.0 : 1.0),
                           lnr, g->gen_item));
    nstart = g->np;
    for (i = ia; i <= ie; i++) {
        for (k = ka; k <= ke; k++) {
            x = (i + 0.5f) * dx;
            z = (k + 0.5f) * dz;
            if (sqrt((x - Xc) * (x - Xc) + (z - Zc) * (z - Zc)) <= R) {
                GEN_TRY(add_fluid(g, x, z, &kept));
                if (kept) {
                    g->up[g->np] = ud;
                    g->wp[g->np] = wd;
                    hydrostatic_2d(g, z, Zs, &g->rhop[g->np], &g->pp[g->np],
                                   &g->pm[g->np]);
                }
            }
            if (g->lattice == 2) {
                x = (i + 1) * dx;
                z = (k + 1) * dz;
                GEN_TRY(add_fluid(g, x, z, &kept));
                if (kept) {
                    g->up[g->np] = ud;
                    g->wp[g->np] = wd;
                    hydrostatic_2d(g, z, Zs, &g->rhop[g->np], &g->pp[g->np],
                                   &g->pm[g->np]);
                }
            }
        }
    }
    gen_log_list(g, "cic", " drop: ", g->np - nstart, " fluid particles");
    return MSPH_OK;
}
