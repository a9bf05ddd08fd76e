/* eos_tait_2d.c -- Tait EoS (spec algorithm.md 4, 17.3).  The power
 * (rho/rho0)^i_gamma is the integer power of Fortran's ** (fort_powi); twin of
 * legacy_f/EoS_Tait_2D.f. */
#include "eos_tait_2d.h"

#include "fortran_math.h"

void eos_tait_2d(const struct sph_state *s, float rho, float *pres, float *cson)
{
    float ratio = rho / s->ir->rho0;
    *pres = s->ir->B * (fort_powi(ratio, s->ci->i_gamma) - 1.0f);
    *cson = s->cr->cs0 * (ratio * ratio * ratio);
}
