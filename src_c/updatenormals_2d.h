/* updatenormals_2d.h -- normals, tangents and neighbour spacings of
 * repulsive boundary particles (twin of legacy_f/updateNormals_2D.f; spec
 * algorithm.md 7.2). */
#ifndef MSPH_UPDATENORMALS_2D_H
#define MSPH_UPDATENORMALS_2D_H

#include "sph_state.h"

void updatenormals_2d(struct sph_state *s, int n1, int n2);

#endif /* MSPH_UPDATENORMALS_2D_H */
