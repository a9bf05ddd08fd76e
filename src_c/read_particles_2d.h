/* read_particles_2d.h -- np particles from IPART (ifile 0) or
 * PART_<ifile> (twin of legacy_f/read_particles_2D.f; spec file-formats.md
 * 2.2, 3.1). */
#ifndef MSPH_READ_PARTICLES_2D_H
#define MSPH_READ_PARTICLES_2D_H

#include "sph_state.h"

int read_particles_2d(struct sph_state *s, int ifile);

#endif /* MSPH_READ_PARTICLES_2D_H */
