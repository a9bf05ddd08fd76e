/* wall_2d.c -- interior wall n of a BOX (spec deck-format.md 4.1;
 * moving-boundaries.md 8.1): X_w and Z_w (double); for
 * k = nint(round32(X_w tan(beta))/dz) .. nint(Z_w/dz) the point (X_w, k dz),
 * then the companion (X_w + dx/2, (k + 1/2) dz) if (k + 1/2) dz <= Z_w.
 * Same layout for both boundary conditions; with Monaghan BC the points
 * keep the default sequential links (previous i-1, next i+1; 8.1, 9 item
 * 12). */
#include <math.h>
#include <stdio.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int wall_2d(struct gen_state *g, int n)
{
    ld_reader *rd = &g->rd;
    char it[64];
    double Xw, Zw, dx = g->dx, dz = g->dz;
    float s;
    int k, k1, k2, ia, j, line;

    snprintf(it, sizeof it, "wall %s X position", fmt_int(n).s);
    gen_log_a(g, " Interior wall: X position ?");
    GEN_TRY(ld_read(rd, "D", it, g->err));
    Xw = rd->vd[0];
    line = rd->ln[0];
    gen_log_list(g, "d", Xw);
    if (fabs(Xw / dx) > 1.e6)
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "the wall is more than 1e6 spacings away from the "
                        "origin");
    snprintf(it, sizeof it, "wall %s height", fmt_int(n).s);
    gen_log_a(g, " Interior wall: height ?");
    GEN_TRY(ld_read(rd, "D", it, g->err));
    Zw = rd->vd[0];
    gen_log_list(g, "d", Zw);
    if (fabs(Zw / dz) > 1.e6)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the wall is more than 1e6 spacings high");

    snprintf(g->gen_item, sizeof g->gen_item, "wall %s", fmt_int(n).s);
    g->gen_line = line;
    s = (float)(Xw * g->tan_beta);
    k1 = fort_nint_r8(s / dz);
    k2 = fort_nint_r8(Zw / dz);
    ia = g->np + 1;
    gen_log_list(g, "cici", " wall ", n, " starts at ", ia);
    for (k = k1; k <= k2; k++) {
        GEN_TRY(add_particle(g, Xw, k * dz));
        if ((k + 0.5f) * dz <= Zw)
            GEN_TRY(add_particle(g, Xw + dx / 2.f, (k + 0.5f) * dz));
    }
    for (j = ia; j <= g->np; j++) {
        g->iprev[j] = j - 1;
        g->inext[j] = j + 1;
    }
    gen_log_list(g, "cici", " wall ", n, " ends at ", g->np);
    return MSPH_OK;
}
