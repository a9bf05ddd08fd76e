/* read_microsph_2d.h -- the Micro-SPH options of the run folder's
 * MICROSPH file (twin of legacy_f/read_microsph_2D.f; layout in
 * docs/microsph.md). */
#ifndef MSPH_READ_MICROSPH_2D_H
#define MSPH_READ_MICROSPH_2D_H

#include "sph_state.h"

/* without the file: a legacy run (i_microsph = 0); with it the options
 * and the derived adhesion and time-step constants; MSPH_EINPUT naming
 * the line and item on a bad value */
int read_microsph_2d(struct sph_state *s);

#endif /* MSPH_READ_MICROSPH_2D_H */
