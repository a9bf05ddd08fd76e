/* wall_restore.h -- wall_treatment adami: the walls' prescribed velocity
 * back after the force pass, no density rate (twin of
 * legacy_f/wall_restore.f; docs/microsph.md "Wall treatment"). */
#ifndef MSPH_WALL_RESTORE_H
#define MSPH_WALL_RESTORE_H

#include "sph_state.h"

void wall_restore(struct sph_state *s);

#endif /* MSPH_WALL_RESTORE_H */
