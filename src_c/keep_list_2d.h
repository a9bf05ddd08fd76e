/* keep_list_2d.h -- saves (iop = 1) or restores (iop = 2) the cell counts
 * of the fixed boundary particles (twin of legacy_f/keep_list_2D.f; spec
 * algorithm.md 2 item 13, 5.1). */
#ifndef MSPH_KEEP_LIST_2D_H
#define MSPH_KEEP_LIST_2D_H

#include "sph_state.h"

void keep_list_2d(struct sph_state *s, int iop);

#endif /* MSPH_KEEP_LIST_2D_H */
