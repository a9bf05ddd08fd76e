/* pair_viscosity_2d.c -- per-pair viscosity of Micro-SPH phases (spec
 * microsph.md 1; twin of legacy_f/pair_viscosity_2D.f). */
#include "pair_viscosity_2d.h"

float pair_viscosity_2d(const struct sph_state *s, int i, int j)
{
    int nb = s->ii->nb;
    const float *v = s->mr->visc_phase;
    if (i > nb && j > nb)
        return 0.5f * (v[s->iphase[i] - 1] + v[s->iphase[j] - 1]);
    else if (i > nb)
        return v[s->iphase[i] - 1];
    else
        return v[s->iphase[j] - 1];
}
