/* color_index.h -- the phase of every particle at start-up (twin of
 * legacy_f/color_index.f; thesis Appendix A; spec microsph.md 1). */
#ifndef MSPH_COLOR_INDEX_H
#define MSPH_COLOR_INDEX_H

#include "sph_state.h"

/* phases from the regions (or from CPART_<ngrab> on a restart);
 * MSPH_EINPUT when a phase gets no fluid particle */
int color_index(struct sph_state *s);

#endif /* MSPH_COLOR_INDEX_H */
