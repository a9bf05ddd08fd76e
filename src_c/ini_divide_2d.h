/* ini_divide_2d.h -- empties the cell lists of one kind (twin of
 * legacy_f/ini_divide_2D.f; spec algorithm.md 5.1). */
#ifndef MSPH_INI_DIVIDE_2D_H
#define MSPH_INI_DIVIDE_2D_H

#include "sph_state.h"

void ini_divide_2d(struct sph_state *s, int ikind);

#endif /* MSPH_INI_DIVIDE_2D_H */
