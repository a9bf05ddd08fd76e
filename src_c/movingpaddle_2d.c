/* movingpaddle_2d.c -- the paddle particles at their prescribed position
 * and velocity for the start-of-step time: piston with one or several
 * frequencies (with the frequency-index advance), piston-flap, or the
 * linear interpolation of the prescribed-motion table; all single, the
 * positions stored in the XZ kind (spec moving-boundaries.md 6.2-6.5; twin
 * of legacy_f/movingPaddle_2D.f). */
#include "movingpaddle_2d.h"

#include <math.h>

void movingpaddle_2d(struct sph_state *s)
{
    struct sph_objects_i *bi = s->bi;
    const struct sph_objects_r *br = s->br;
    float t = s->sr->time, pi = s->cr->pi;
    int i1 = bi->nwavemaker_ini, i2 = bi->nwavemaker_end;
    if (bi->i_paddleType == 1) {
        if (t > (br->tw_wavem[bi->kw] + br->tw_wavem[bi->kw + 1]) * 0.5f) {
            bi->kw = bi->kw + 1;
            bi->kw1 = bi->kw + 1;
        }
        if (bi->Nfreq == 1) {
            float omega = (2.0f * pi) / br->T_wavem[1];
            float a = br->A_wavem[1];
            for (int i = i1; i <= i2; i++) {
                s->xp[i] = s->x_ini[i] + a * sinf(omega * t);
                s->up[i] = (omega * a) * cosf(omega * t);
            }
        } else {
            int k = bi->kw, k1 = bi->kw1;
            const float *A = br->A_wavem, *T = br->T_wavem;
            float tau = t - br->tw_wavem[k];
            float tau1 = t - br->tw_wavem[k1];
            float theta = tanhf(tau);
            for (int i = i1; i <= i2; i++) {
                s->xp[i] =
                    s->x_ini[i] +
                    0.5f * (((A[k] * (1.0f - theta)) *
                             sinf(((2.0f * pi) * tau) / T[k])) +
                            ((A[k1] * (1.0f + theta)) *
                             sinf(((2.0f * pi) * tau1) / T[k1])));
                s->up[i] = ((0.5f * 2.0f) * pi) *
                           ((((A[k] / T[k]) * (1.0f - theta)) *
                             cosf(((2.0f * pi) * tau) / T[k])) +
                            (((A[k1] / T[k1]) * (1.0f + theta)) *
                             cosf(((2.0f * pi) * tau1) / T[k1])));
            }
        }
    } else if (bi->i_paddleType == 2) {
        float omega = (2.0f * pi) / br->T_wavem[1];
        for (int i = i1; i <= i2; i++) {
            float zf = (float)(1.0f + (s->zp[i] - br->paddle_SWL) /
                                          (br->paddle_SWL + br->flap_length));
            s->xp[i] = br->X_PaddleCentre +
                       (((zf * 1.0f) * 0.5f) * br->stroke) * cosf(omega * t);
            s->up[i] =
                -((((omega * zf) * 1.0f) * 0.5f) * br->stroke) * sinf(omega * t);
        }
    } else {
        const float *tp = br->t_prescr, *xp = br->x_prescr, *up = br->u_prescr;
        for (int j = 2; j <= bi->nprescr; j++) {
            if (t > tp[j - 1] && t <= tp[j]) {
                float phi = (t - tp[j - 1]) / (tp[j] - tp[j - 1]);
                for (int i = i1; i <= i2; i++) {
                    s->xp[i] = xp[j - 1] + phi * (xp[j] - xp[j - 1]);
                    s->up[i] = up[j - 1] + phi * (up[j] - up[j - 1]);
                }
            }
        }
    }
}
