/* adhesion_kernel.c -- s = r/H; model 1: (0.007/H^2) (2 (2s-1)(1-s))^(1/4)
 * for 1/2 < s <= 1; model 2: ((32/pi)/H^3) (1-s)^3 s^3 for 1/2 < s <= 1
 * and ((32/pi)/H^3) (2 (1-s)^3 s^3 - 1/64) for 0 < s <= 1/2; 0 elsewhere
 * (spec microsph.md 3; twin of legacy_f/adhesion_kernel.f). */
#include "adhesion_kernel.h"

#include <math.h>

void adhesion_kernel(const struct sph_state *s, float rad, float *akern)
{
    const struct sph_msph_r *mr = s->mr;
    *akern = 0.0f;
    float q = rad / mr->h_adh;
    if (s->mi->i_adhesion_model == 1) {
        if (q > 0.5f && q <= 1.0f)
            *akern =
                mr->adh_c1 * powf(2.0f * (2.0f * q - 1.0f) * (1.0f - q), 0.25f);
    } else {
        float t = 1.0f - q;
        float t3 = t * t * t, q3 = q * q * q;
        if (q > 0.5f && q <= 1.0f)
            *akern = mr->adh_c2 * (t3 * q3);
        else if (q > 0.0f && q <= 0.5f)
            *akern = mr->adh_c2 * (2.0f * t3 * q3 - 1.0f / 64.0f);
    }
}
