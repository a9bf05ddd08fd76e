/* ac_kc_2d.h -- the kernel correction after the pair loop: the XSPH
 * corrections of the fluid particles divided by S (twin of
 * legacy_f/ac_KC_2D.f; spec riemann-and-corrections.md 2, 8). */
#ifndef MSPH_AC_KC_2D_H
#define MSPH_AC_KC_2D_H

#include "sph_state.h"

void ac_kc_2d(struct sph_state *s);

#endif /* MSPH_AC_KC_2D_H */
