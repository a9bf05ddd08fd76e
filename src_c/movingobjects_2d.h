/* movingobjects_2d.h -- the moving objects of a step: gate, paddle and the
 * paddle's normals (twin of legacy_f/movingObjects_2D.f; spec
 * moving-boundaries.md 5, 6.6). */
#ifndef MSPH_MOVINGOBJECTS_2D_H
#define MSPH_MOVINGOBJECTS_2D_H

#include "sph_state.h"

/* i_half = 1: the call after the predictor positions (floating bodies
 * only: nothing here); i_half = 2: the end of the step */
void movingobjects_2d(struct sph_state *s, int i_half);

#endif /* MSPH_MOVINGOBJECTS_2D_H */
