/* fcurv_function.h -- surface-tension force and acceleration (twin of
 * legacy_f/fcurv_function.f; thesis Eq. 17; spec microsph.md 2 item 4). */
#ifndef MSPH_FCURV_FUNCTION_H
#define MSPH_FCURV_FUNCTION_H

#include "sph_state.h"

void fcurv_function(struct sph_state *s);

#endif /* MSPH_FCURV_FUNCTION_H */
