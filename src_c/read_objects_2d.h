/* read_objects_2d.h -- the flags of the moving-object files (twin of
 * legacy_f/read_objects_2D.f; spec file-formats.md 2.4-2.7). */
#ifndef MSPH_READ_OBJECTS_2D_H
#define MSPH_READ_OBJECTS_2D_H

#include "sph_state.h"

int read_objects_2d(struct sph_state *s);

#endif /* MSPH_READ_OBJECTS_2D_H */
