/* viscosity_2d.c -- dispatch to the run's viscosity (twin of
 * legacy_f/viscosity_2D.f). */
#include "viscosity_2d.h"

#include "viscosity_artificial_2d.h"
#include "viscosity_laminar_2d.h"
#include "viscosity_laminar_sps_2d.h"

void viscosity_2d(struct sph_state *s, const struct sph_pair *q, float *termi,
                  float *termj)
{
    switch (s->ii->i_viscos) {
    case 1:
        viscosity_artificial_2d(s, q, termi, termj);
        break;
    case 2:
        viscosity_laminar_2d(s, q, termi, termj);
        break;
    default:
        viscosity_laminar_sps_2d(s, q, termi, termj);
        break;
    }
}
