/* energy_2d.h -- one ENERGY record, appended to ENERGY (twin of
 * legacy_f/energy_2D.f; spec algorithm.md 17.16, file-formats.md 3.4). */
#ifndef MSPH_ENERGY_2D_H
#define MSPH_ENERGY_2D_H

#include "sph_state.h"

int energy_2d(struct sph_state *s);

#endif /* MSPH_ENERGY_2D_H */
