/* sphysics_2d.h -- the solver: start-up and main time loop (twin of
 * legacy_f/SPHYSICS_2D.f; spec algorithm.md 14, file-formats.md 3-4). */
#ifndef MSPH_SPHYSICS_2D_H
#define MSPH_SPHYSICS_2D_H

#include "sph_state.h"

/* called after every step with the state (progress display), may be NULL */
typedef void (*sph_progress_fn)(const struct sph_state *s, void *data);

/* runs the solver in the current folder: reads INDAT, IPART (or the
 * restart files), writes PART_*, EPART, DT, ENERGY, RESTART, ...  Returns
 * MSPH_OK or an error status with s->err filled; outputs already written
 * stay intact. */
int sphysics_2d(struct sph_state *s);

/* the same with a progress callback */
int sphysics_2d_run(struct sph_state *s, sph_progress_fn progress, void *data);

#endif /* MSPH_SPHYSICS_2D_H */
