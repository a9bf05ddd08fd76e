/* poute_2d.h -- one particle snapshot: PART_<ngrab> (ikind 1),
 * DETPART_<ngrabdet> (2) or EPART (3), the DT line, Floating_Bodies.RESTART
 * and VORT_<ngrab> (twin of legacy_f/poute_2D.f; spec file-formats.md
 * 3.1-3.3, 3.6). */
#ifndef MSPH_POUTE_2D_H
#define MSPH_POUTE_2D_H

#include "sph_state.h"

int poute_2d(struct sph_state *s, int ikind);

#endif /* MSPH_POUTE_2D_H */
