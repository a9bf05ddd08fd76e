/* getdata_2d.h -- start-up of the solver (twin of legacy_f/getdata_2D.f;
 * spec algorithm.md 2, 17.1; file-formats.md 2, 4.6). */
#ifndef MSPH_GETDATA_2D_H
#define MSPH_GETDATA_2D_H

#include "sph_state.h"

/* reads INDAT, the particles (IPART or the restart PART file),
 * NORMALS.init and the object files in the current folder, validates
 * them, sizes the state (msph) and sets the derived constants and the
 * cell grid.  Nothing is written. */
int getdata_2d(struct sph_state *s);

#endif /* MSPH_GETDATA_2D_H */
