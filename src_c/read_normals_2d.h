/* read_normals_2d.h -- repulsive boundaries: the neighbour links of
 * NORMALS.init (twin of legacy_f/read_normals_2D.f; spec file-formats.md
 * 2.3). */
#ifndef MSPH_READ_NORMALS_2D_H
#define MSPH_READ_NORMALS_2D_H

#include "sph_state.h"

int read_normals_2d(struct sph_state *s);

#endif /* MSPH_READ_NORMALS_2D_H */
