/* fill_list_2d.c -- initial fluid 1: fluid particles typed one by one
 * (legacy_f/gen/fill_list_2D.f; spec particle-generation.md 5.1, 6.1):
 * the count, then for each particle a line x, z and a line u, w.
 * Hydrostatic state with the particle's own z as free surface, i.e.
 * rho = rho0, p = 0.  The Micro-SPH fluid_offset and cylinders apply
 * (add_fluid).  (The legacy_f limit count < 100000 is not applied.) */
#include <stdio.h>

#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int fill_list_2d(struct gen_state *g)
{
    ld_reader *rd = &g->rd;
    char it[64];
    int nlist, n, kept;
    double x, z;

    snprintf(it, sizeof it, "number of listed particles");
    gen_log_a(g, " Number of fluid particles ?");
    GEN_TRY(ld_read(rd, "I", it, g->err));
    nlist = rd->vi[0];
    gen_log_list(g, "i", nlist);
    if (nlist < 0)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it, "answer %s is negative",
                        fmt_int(nlist).s);
    for (n = 1; n <= nlist; n++) {
        snprintf(it, sizeof it, "particle %s position x, z", fmt_int(n).s);
        gen_log_a(g, " Position x, z ?");
        GEN_TRY(ld_read(rd, "DD", it, g->err));
        x = rd->vd[0];
        z = rd->vd[1];
        gen_log_list(g, "dd", x, z);
        snprintf(g->gen_item, sizeof g->gen_item, "%s", it);
        g->gen_line = rd->ln[0];
        GEN_TRY(add_fluid(g, x, z, &kept));
        snprintf(it, sizeof it, "particle %s velocity u, w", fmt_int(n).s);
        gen_log_a(g, " Velocity u, w ?");
        GEN_TRY(ld_read(rd, "RR", it, g->err));
        gen_log_list(g, "rr", (double)rd->vr[0], (double)rd->vr[1]);
        if (kept) {
            g->up[g->np] = rd->vr[0];
            g->wp[g->np] = rd->vr[1];
            hydrostatic_2d(g, z, z, &g->rhop[g->np], &g->pp[g->np],
                           &g->pm[g->np]);
        }
    }
    return MSPH_OK;
}
