/* timestep_checks_2d.c -- the time-step checks printed by the generator
 * (legacy_f/gen/timestep_checks_2D.f; spec deck-format.md 5): the Courant
 * and the viscous limit, a warning when dt exceeds one; nothing is
 * changed. */
#include <math.h>

#include "fortran_intrinsics.h"
#include "gen_checks.h"
#include "gen_msg.h"

void timestep_checks_2d(struct gen_state *g)
{
    float Cmax, Vmax, dtmax, dmin;

    dmin = (float)fort_min_r8(g->dx, g->dz);
    Cmax = sqrtf(g->B * g->gamma / g->rho0);
    Vmax = fort_max_r4(1.1f * Cmax, Cmax);
    dtmax = g->CFL_number * dmin / Vmax;
    gen_log_list(g, "cr", " Courant condition: dt_max = ", (double)dtmax);
    if (dtmax < g->dt)
        gen_log_list(g, "cr", " WARNING: dt is too big; suggested dt <= ",
                     (double)dtmax);
    dtmax = g->CFL_number * dmin * dmin / (101.f * 1.e-6f);
    gen_log_list(g, "cr", " viscous condition: dt_max = ", (double)dtmax);
    if (dtmax < g->dt)
        gen_log_list(g, "cr", " WARNING: dt is too big; suggested dt <= ",
                     (double)dtmax);
}
