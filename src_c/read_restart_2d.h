/* read_restart_2d.h -- start options 1-3: RESTART (twin of
 * legacy_f/read_restart_2D.f; spec file-formats.md 3.5, 4.6). */
#ifndef MSPH_READ_RESTART_2D_H
#define MSPH_READ_RESTART_2D_H

#include "sph_state.h"

/* with a positive step the run continues from PART_<ngrab> with the
 * RESTART time and dt (itime, ngrab, time, dt are set) */
int read_restart_2d(struct sph_state *s);

#endif /* MSPH_READ_RESTART_2D_H */
