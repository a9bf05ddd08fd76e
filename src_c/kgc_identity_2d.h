/* kgc_identity_2d.h -- L := identity for particle i (boundary and lost
 * particles, ill-conditioned matrices; spec riemann-and-corrections.md
 * 3.1 step 3; twin of legacy_f/kgc_identity_2D.f). */
#ifndef MSPH_KGC_IDENTITY_2D_H
#define MSPH_KGC_IDENTITY_2D_H

#include "sph_state.h"

static inline void kgc_identity_2d(struct sph_state *s, int i)
{
    s->kgc_L11[i] = 1.0f;
    s->kgc_L12[i] = 0.0f;
    s->kgc_L21[i] = 0.0f;
    s->kgc_L22[i] = 1.0f;
}

#endif /* MSPH_KGC_IDENTITY_2D_H */
