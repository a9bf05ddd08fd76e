/* boundary_pressure_2d.c -- density, pressure and mass of the boundary
 * particles 1..nb (legacy_f/gen/boundary_pressure_2D.f; spec
 * particle-generation.md 6.2).  Without correction rho = rho0.  With the
 * correction (rectangular fill, answer 1) a boundary particle inside the
 * recalculated box of the LAST fill region (inclusive double
 * comparisons) gets the hydrostatic density below that region's Z2.  Then
 * p = B*((rho/rho0)**gamma - 1) and, with dr = dx*dz rounded to single,
 * m = 0.5*rho*dr (Dalrymple, up to nbfm) or rho*dr (Monaghan, and the
 * Dalrymple floating-body particles), all single.  Velocities are 0
 * (floating-body particles keep theirs), but u = U on the Micro-SPH ceiling (ms_ic1..ms_ic2,
 * docs/microsph.md). */
#include <math.h>

#include "gen_msg.h"
#include "gen_particles.h"

void boundary_pressure_2d(struct gen_state *g)
{
    int i, ncorr;
    float dr, pdum, mdum;
    double x, z;

    dr = (float)(g->dx * g->dz);
    ncorr = 0;
    for (i = 1; i <= g->nb; i++) {
        /* floating-body particles keep their rigid-body velocity (6.2) */
        if (i <= g->nbfm) {
            g->up[i] = 0.f;
            g->wp[i] = 0.f;
        }
        if (i >= g->ms_ic1 && i <= g->ms_ic2)
            g->up[i] = g->ms_uceil;
        /* wall_treatment walls: those above the ceiling line, over the
         * box, are the lid */
        int wl = i >= g->ms_iw1 && i <= g->ms_iw2;
        if (wl && g->ms_ln[14] > 0 && g->zp[i] > g->ncz * g->dz &&
            g->xp[i] >= 0.0 && g->xp[i] <= g->ncx * g->dx)
            g->up[i] = g->ms_uceil;
        g->rhop[i] = g->rho0;
        x = g->xp[i];
        z = g->zp[i];
        if (g->i_initcond == 2 && g->i_correct == 1) {
            if (x >= g->fX1 && x <= g->fX2 && z >= g->fZ1 && z <= g->fZ2) {
                hydrostatic_2d(g, z, g->fZ2, &g->rhop[i], &pdum, &mdum);
                ncorr = ncorr + 1;
            }
        }
        g->pp[i] = g->B * (powf(g->rhop[i] / g->rho0, g->gamma) - 1.f);
        if (wl) /* a cell dx dz / m^2 (boundary_wall_layers_2d) */
            g->pm[i] = g->lattice == 2 ? 0.25f * g->rhop[i] * dr
                                       : g->rhop[i] * dr;
        else if (g->IBC == 1)
            g->pm[i] = g->rhop[i] * dr;
        else if (i <= g->nbfm)
            g->pm[i] = 0.5f * g->rhop[i] * dr;
        else
            g->pm[i] = g->rhop[i] * dr;
    }
    if (g->i_initcond == 2 && g->i_correct == 1)
        gen_log_list(g, "cic", " boundary pressure corrected for ", ncorr,
                     " particles");
}
