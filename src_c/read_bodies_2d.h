/* read_bodies_2d.h -- the floating bodies of Floating_Bodies.txt or, on a
 * restart, Floating_Bodies.RESTART (twin of legacy_f/read_bodies_2D.f;
 * spec floating-bodies.md 1, 7; file-formats.md 2.7, 3.6). */
#ifndef MSPH_READ_BODIES_2D_H
#define MSPH_READ_BODIES_2D_H

#include "sph_state.h"

/* nbfm, num_FB, the per-body items, nb_FB, ibody, the offsets FB_xi,
 * FB_zi from the current positions, FB_XnF = FB_ZnF = 0, upar_max and
 * oupar_max; status */
int read_bodies_2d(struct sph_state *s);

#endif /* MSPH_READ_BODIES_2D_H */
