/* ac_kgc_2d.c -- KGC matrix pass: M and L zeroed for nstart..np, M summed
 * over the pairs (cell_pairs_2d, SPH_PASS_KGC), then for the fluid
 * particles in the domain M symmetrised and inverted (identity when
 * ill-conditioned; every other particle the identity) (spec
 * riemann-and-corrections.md 3.1 steps 1-3; twin of
 * legacy_f/ac_KGC_2D.f). */
#include "ac_kgc_2d.h"

#include <math.h>

#include "cell_pairs_2d.h"
#include "kgc_identity_2d.h"
#include "sph_pass.h"

/* the conditioning limits of the inversion (3.1 step 3) */
#define KGC_DET_MIN 0.01f
#define KGC_DIAG_MIN 0.25f

/* L := M^-1 of particle i if M is well conditioned, else the identity */
static void kgc_invert(struct sph_state *s, int i)
{
    s->kgc_M12[i] = 0.5f * (s->kgc_M12[i] + s->kgc_M21[i]);
    s->kgc_M21[i] = s->kgc_M12[i];
    float m11 = s->kgc_M11[i], m12 = s->kgc_M12[i];
    float m21 = s->kgc_M21[i], m22 = s->kgc_M22[i];
    float det = m11 * m22 - m12 * m21;
    if (fabsf(det) > KGC_DET_MIN && fabsf(m11) > KGC_DIAG_MIN &&
        fabsf(m22) > KGC_DIAG_MIN) {
        float rdet = 1.0f / det;
        s->kgc_L11[i] = m22 * rdet;
        s->kgc_L22[i] = m11 * rdet;
        s->kgc_L12[i] = -(m12 * rdet);
        s->kgc_L21[i] = -(m21 * rdet);
    } else {
        kgc_identity_2d(s, i);
    }
}

void ac_kgc_2d(struct sph_state *s)
{
    int nstart = s->ci->nstart, np = s->ii->np, nb = s->ii->nb;
    for (int i = nstart; i <= np; i++) {
        s->kgc_M11[i] = 0.0f;
        s->kgc_M12[i] = 0.0f;
        s->kgc_M21[i] = 0.0f;
        s->kgc_M22[i] = 0.0f;
        s->kgc_L11[i] = 0.0f;
        s->kgc_L12[i] = 0.0f;
        s->kgc_L21[i] = 0.0f;
        s->kgc_L22[i] = 0.0f;
    }

    cell_pairs_2d(s, SPH_PASS_KGC);

    for (int i = nstart; i <= np; i++) {
        if (i > nb && s->iflag[i] == 1)
            kgc_invert(s, i);
        else
            kgc_identity_2d(s, i);
    }
}
