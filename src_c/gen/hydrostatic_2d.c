/* hydrostatic_2d.c -- hydrostatic state of a fluid particle at height z
 * below the free surface Zs (legacy_f/gen/hydrostatic_2D.f; spec
 * particle-generation.md 6.1), with the legacy rounding:
 *   rho0*g in single, times (Zs - z) in double, / B, + 1, double power
 *   to the widened single 1/7, times rho0, one rounding;
 *   p = B*((rho/rho0)**gamma - 1) in single (real power: powf);
 *   m = ((m_f*rho)*dx)*dz in double, rounded once.
 * g is g_hyd: 9.81, or -gz of the Micro-SPH block (with gz = 0 every
 * particle gets rho0 and p = 0). */
#include <math.h>

#include "gen_particles.h"

void hydrostatic_2d(const struct gen_state *g, double z, double Zs, float *rho,
                    float *p, float *pmass)
{
    *rho = (float)(g->rho0 *
                   pow(1.f + g->rho0 * g->g_hyd * (Zs - z) / g->B, g->expont));
    *p = g->B * (powf(*rho / g->rho0, g->gamma) - 1.f);
    *pmass = (float)(g->vnorm_mass * *rho * g->dx * g->dz);
}
