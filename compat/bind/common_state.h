/* common_state.h -- the solver state laid over legacy_f's COMMON blocks,
 * for the Fortran bindings of hybrid builds (compat/bind/modules.txt).
 * Kind-dependent. */
#ifndef MSPH_COMMON_STATE_H
#define MSPH_COMMON_STATE_H

#include "sph_state.h"

/* the state whose pointers point into the COMMON blocks, with the legacy
 * capacities (not dynamic); the same object on every call */
struct sph_state *msph_common_state(void);

/* the top level of a C module called from Fortran: on an error status,
 * reports "SPHYSICS_2D: <file> line N: <item>: <message>" on stderr and
 * stops the program with exit status 1, as legacy_f does */
void msph_common_check(int status);

#endif /* MSPH_COMMON_STATE_H */
