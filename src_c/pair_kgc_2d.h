/* pair_kgc_2d.h -- one visited pair of the KGC matrix pass: subtracts
 * V_j F (x) dx from M_i and V_i F (x) dx from M_j, the same sign and
 * separation for both, the products and differences in the XZ kind (spec
 * riemann-and-corrections.md 3.1 step 2; twin of
 * legacy_f/pair_KGC_2D.f). */
#ifndef MSPH_PAIR_KGC_2D_H
#define MSPH_PAIR_KGC_2D_H

#include "cell_visit.h"
#include "kernel_2d.h"

/* m := m - g dx, formed in the XZ kind, stored single */
static inline float kgc_sub(float m, float g, xz_t dx)
{
    return (float)(m - g * dx);
}

static inline __attribute__((always_inline)) void
pair_kgc_2d(struct sph_state *s, struct sph_visit_acc *acc, struct sph_combo c,
            int i, int j, xz_t drx, xz_t drz, float rr2)
{
    (void)acc;
    float frx, frz, wab;
    kernel_2d_of(c.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    float a = s->pVol[j] * frx;
    float b = s->pVol[j] * frz;
    s->kgc_M11[i] = kgc_sub(s->kgc_M11[i], a, drx);
    s->kgc_M12[i] = kgc_sub(s->kgc_M12[i], a, drz);
    s->kgc_M21[i] = kgc_sub(s->kgc_M21[i], b, drx);
    s->kgc_M22[i] = kgc_sub(s->kgc_M22[i], b, drz);
    a = s->pVol[i] * frx;
    b = s->pVol[i] * frz;
    s->kgc_M11[j] = kgc_sub(s->kgc_M11[j], a, drx);
    s->kgc_M12[j] = kgc_sub(s->kgc_M12[j], a, drz);
    s->kgc_M21[j] = kgc_sub(s->kgc_M21[j], b, drx);
    s->kgc_M22[j] = kgc_sub(s->kgc_M22[j], b, drz);
}

#endif /* MSPH_PAIR_KGC_2D_H */
