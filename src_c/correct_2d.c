/* correct_2d.c -- gravity for fluid particles in the domain, the
 * XSPH-corrected advection velocity, and with the SPS model the stress
 * divided by rho for the next evaluation (spec algorithm.md 6, 17.10;
 * twin of legacy_f/correct_2D.f). */
#include "correct_2d.h"

#include <math.h>

void correct_2d(struct sph_state *s)
{
    int nb = s->ii->nb, np = s->ii->np;
    const struct sph_const_r *cr = s->cr;
    int ntf = sph_loop_threads(s, np - nb);
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        float fl = (float)s->iflag[i];
        s->udot[i] = s->udot[i] + cr->grx * fl;
        s->wdot[i] = s->wdot[i] + cr->grz * fl;
        s->xdot[i] = s->up[i] + s->ux[i];
        s->zdot[i] = s->wp[i] + s->wx[i];
    }
    if (s->mi->i_microsph == 1) {
        /* the Micro-SPH body force per unit mass (microsph.md 4) */
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
        for (int i = nb + 1; i <= np; i++) {
            float fl = (float)s->iflag[i];
            s->udot[i] = s->udot[i] + s->mr->body_fx * fl;
            s->wdot[i] = s->wdot[i] + s->mr->body_fz * fl;
        }
    }
    if (s->ii->i_viscos != 3)
        return;
#pragma omp parallel for num_threads(ntf) if (ntf > 1) schedule(static)
    for (int i = nb + 1; i <= np; i++) {
        float ux = s->dudx[i], uz = s->dudz[i];
        float wx = s->dwdx[i], wz = s->dwdz[i];
        float prod = 2.0f * (ux * ux + wz * wz) + (uz + wx) * (uz + wx);
        float visc_t = cr->Smag * sqrtf(prod);
        float div = ux + wz;
        float sps_k = (2.0f / 3.0f) * visc_t * div;
        float sps_b = cr->Blin * prod;
        float ovrho = 1.0f / s->rhop[i];
        s->tau_xx[i] = (2.0f * visc_t * ux - sps_k - sps_b) * ovrho;
        s->tau_xz[i] = visc_t * (uz + wx) * ovrho;
        s->tau_zz[i] = (2.0f * visc_t * wz - sps_k - sps_b) * ovrho;
    }
}
