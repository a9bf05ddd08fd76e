/* gate_2d.c -- gate n (spec deck-format.md 4.4; moving-boundaries.md
 * 8.2): X_g, [Z1, Z2] (double), the velocity VX, VZ and the start time
 * (single); for k = nint(Z1/dz) .. nint(Z2/dz) the point (X_g, k dz), then
 * (X_g + dx/2, (k + 1/2) dz) if (k + 1/2) dz <= Z2.  Same layout for both
 * boundary conditions (Monaghan: default sequential links, 8.1).  The
 * index range and the motion are kept for the gate file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fortran_intrinsics.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"

int gate_2d(struct gen_state *g, int n)
{
    ld_reader *rd = &g->rd;
    char it[64];
    double Xg, Z1, Z2, dx = g->dx, dz = g->dz;
    float vx, vz, tg;
    int k, ia, j, line;
    struct gen_gate *q;

    snprintf(it, sizeof it, "gate %s X position", fmt_int(n).s);
    gen_log_a(g, " Gate: X position ?");
    GEN_TRY(ld_read(rd, "D", it, g->err));
    Xg = rd->vd[0];
    line = rd->ln[0];
    gen_log_list(g, "d", Xg);
    if (fabs(Xg / dx) > 1.e6)
        return gen_fail(g, MSPH_EINPUT, line, it,
                        "the gate is more than 1e6 spacings away from the "
                        "origin");
    snprintf(it, sizeof it, "gate %s ZZmin, ZZmax", fmt_int(n).s);
    gen_log_a(g, " Gate: ZZmin, ZZmax ?");
    GEN_TRY(ld_read(rd, "DD", it, g->err));
    Z1 = rd->vd[0];
    Z2 = rd->vd[1];
    gen_log_list(g, "dd", Z1, Z2);
    if (fabs(Z1 / dz) > 1.e6 || fabs(Z2 / dz) > 1.e6)
        return gen_fail(g, MSPH_EINPUT, rd->ln[0], it,
                        "the gate is more than 1e6 spacings long");
    if (Z2 < Z1)
        return gen_fail(g, MSPH_EINPUT, rd->ln[1], it,
                        "ZZmax is smaller than ZZmin");
    snprintf(it, sizeof it, "gate %s velocity VX, VZ", fmt_int(n).s);
    gen_log_a(g, " Gate: velocity VXgate, VZgate ?");
    GEN_TRY(ld_read(rd, "RR", it, g->err));
    vx = rd->vr[0];
    vz = rd->vr[1];
    gen_log_list(g, "rr", (double)vx, (double)vz);
    snprintf(it, sizeof it, "gate %s start time tgate", fmt_int(n).s);
    gen_log_a(g, " Gate: start time tgate ?");
    GEN_TRY(ld_read(rd, "R", it, g->err));
    tg = rd->vr[0];
    gen_log_list(g, "r", (double)tg);

    snprintf(g->gen_item, sizeof g->gen_item, "gate %s", fmt_int(n).s);
    g->gen_line = line;
    ia = g->np + 1;
    for (k = fort_nint_r8(Z1 / dz); k <= fort_nint_r8(Z2 / dz); k++) {
        GEN_TRY(add_particle(g, Xg, k * dz));
        if ((k + 0.5f) * dz <= Z2)
            GEN_TRY(add_particle(g, Xg + dx / 2.f, (k + 0.5f) * dz));
    }
    for (j = ia; j <= g->np; j++) {
        g->iprev[j] = j - 1;
        g->inext[j] = j + 1;
    }
    gen_log_list(g, "cicici", " gate ", n, ": particles ", ia, " to ", g->np);
    q = realloc(g->gates, (size_t)(g->ngate + 1) * sizeof *q);
    if (q == NULL)
        return gen_fail(g, MSPH_ENOMEM, line, it, "out of memory");
    g->gates = q;
    q = &g->gates[g->ngate++];
    q->i1 = ia;
    q->i2 = g->np;
    q->vx = vx;
    q->vz = vz;
    q->tgate = tg;
    return MSPH_OK;
}
