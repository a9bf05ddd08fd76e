/* boundary_monaghan_2d.c -- the BOX container for repulsive-force
 * boundaries, IBC = 1 (legacy_f/gen/boundary_Monaghan_2D.f; spec
 * particle-generation.md 3.2): one layer per wall with neighbour links
 *   left wall  (0, k dz), k = 0..L: previous = above, next = below
 *   right wall (N dx, k dz), k = k0r..L: previous = below, next = above
 *   floor      (i dx, i dx tan(beta)), i = 0..N: previous = left,
 *              next = right
 * an end point links to itself; x-periodic: no walls, the floor whole,
 * both ends self-linked (G15, G16, W14); z-periodic: no floor. */
#include "gen_msg.h"
#include "gen_particles.h"

static int imin(int a, int b)
{
    return a < b ? a : b;
}
static int imax(int a, int b)
{
    return a > b ? a : b;
}

int boundary_monaghan_2d(struct gen_state *g)
{
    int i, k, N, L, ia, ie, j;
    double dx = g->dx, dz = g->dz;

    N = g->ncx;
    L = g->ncz;
    if (g->i_periodicOBs[0] != 1) {
        gen_log_list(g, "ci", " left wall starts at ", g->np + 1);
        ia = g->np + 1;
        for (k = 0; k <= L; k++)
            GEN_TRY(add_particle(g, 0.0, k * dz));
        ie = g->np;
        for (j = ia; j <= ie; j++) {
            g->iprev[j] = imin(j + 1, ie);
            g->inext[j] = imax(j - 1, ia);
        }
        gen_log_list(g, "ci", " right wall starts at ", g->np + 1);
        ia = g->np + 1;
        for (k = g->k0r; k <= L; k++)
            GEN_TRY(add_particle(g, N * dx, k * dz));
        ie = g->np;
        for (j = ia; j <= ie; j++) {
            g->iprev[j] = imax(j - 1, ia);
            g->inext[j] = imin(j + 1, ie);
        }
    }
    if (g->i_periodicOBs[2] != 1) {
        gen_log_list(g, "ci", " bottom starts at ", g->np + 1);
        ia = g->np + 1;
        for (i = 0; i <= N; i++)
            GEN_TRY(add_particle(g, i * dx, (i * dx) * g->tan_beta));
        ie = g->np;
        for (j = ia; j <= ie; j++) {
            g->iprev[j] = imax(j - 1, ia);
            g->inext[j] = imin(j + 1, ie);
        }
    }
    g->nbf = g->np;
    return MSPH_OK;
}
