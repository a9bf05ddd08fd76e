/* check_riemann_2d.h -- the INDAT combinations a Riemann solver cannot run
 * with (twin of legacy_f/check_riemann_2D.f; spec
 * riemann-and-corrections.md 1, 11). */
#ifndef MSPH_CHECK_RIEMANN_2D_H
#define MSPH_CHECK_RIEMANN_2D_H

#include "sph_state.h"

/* MSPH_OK, or MSPH_EINPUT / MSPH_ESCOPE naming the INDAT line and item */
int check_riemann_2d(struct sph_state *s);

#endif /* MSPH_CHECK_RIEMANN_2D_H */
