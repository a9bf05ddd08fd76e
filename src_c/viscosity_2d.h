/* viscosity_2d.h -- the run's viscosity (i_viscos: 1 artificial,
 * 2 laminar, 3 laminar + SPS), selected here and nowhere else (twin of
 * legacy_f/viscosity_2D.f; spec algorithm.md 5.5, deck-format.md 7). */
#ifndef MSPH_VISCOSITY_2D_H
#define MSPH_VISCOSITY_2D_H

#include "sph_pair.h"
#include "sph_state.h"
#include "viscosity_artificial_2d.h"
#include "viscosity_laminar_2d.h"
#include "viscosity_laminar_sps_2d.h"

/* the viscosity of the id viscos (i_viscos's values, any other one
 * laminar + SPS) with the kernel correction kcor, inlined: in the pair
 * loops both are constants of each copy (sph_combo.h) */
static inline __attribute__((always_inline)) void
viscosity_2d_of(int viscos, int kcor, struct sph_state *s,
                const struct sph_pair *q, float *termi, float *termj)
{
    switch (viscos) {
    case 1:
        viscosity_artificial_2d_inline(s, q, termi, termj, kcor);
        break;
    case 2:
        viscosity_laminar_2d_inline(s, q, termi, termj, kcor);
        break;
    default:
        viscosity_laminar_sps_2d_inline(s, q, termi, termj, kcor);
        break;
    }
}

/* the same into the sums si of i and sj of j (sph_pair.h) */
static inline __attribute__((always_inline)) void
viscosity_2d_sums_of(int viscos, int kcor, const struct sph_state *s,
                     const struct sph_pair *q, struct sph_sums *si,
                     struct sph_sums *sj, float *termi, float *termj)
{
    switch (viscos) {
    case 1:
        viscosity_artificial_2d_sums(s, q, si, sj, termi, termj, kcor);
        break;
    case 2:
        viscosity_laminar_2d_sums(s, q, si, sj, termi, termj, kcor);
        break;
    default:
        viscosity_laminar_sps_2d_sums(s, q, si, sj, termi, termj, kcor);
        break;
    }
}

/* the callable twin of viscosity_2D: the dispatch to the viscosity
 * modules (extern functions, so that a hybrid build can take any of them
 * from legacy_f) */
void viscosity_2d(struct sph_state *s, const struct sph_pair *q, float *termi,
                  float *termj);

#endif /* MSPH_VISCOSITY_2D_H */
