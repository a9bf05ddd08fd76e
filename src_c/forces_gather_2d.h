/* forces_gather_2d.h -- the force pass of msph's fast mode in gather form
 * (docs/performance.md "Fast mode: gather-form force pass (issue 15)"):
 * the sums of the force evaluation's pair loop (spec algorithm.md 5.2-5.6,
 * 17.4-17.7, Dalrymple branch) computed particle by particle, each
 * particle summing its own side of every pair over the 3x3 cells around
 * it, on structure-of-arrays copies ordered by cell, in single-precision
 * SIMD lanes and on the run's threads.  Not byte-identical to the legacy
 * pair order (every pair is computed twice, the sums are reordered and
 * FMA is used): judged against the rounding envelope of the reference
 * runs, and deterministic (the same bytes for any thread count).  An
 * msph-only module, not a legacy twin; cell_pairs_2d selects it. */
#ifndef MSPH_FORCES_GATHER_2D_H
#define MSPH_FORCES_GATHER_2D_H

#include "sph_state.h"

/* 1 when the run's options are those the gather pass implements
 * (Dalrymple boundaries, no floating bodies, no kernel correction, no
 * Riemann solver, artificial or laminar viscosity, the quadratic, cubic
 * or Wendland kernel, tensile
 * correction on or off, no x-periodicity, no Micro-SPH per-pair
 * viscosities, not a vorticity snapshot step) and the environment
 * variable MSPH_FAST_GATHER is not "0"; otherwise 0 and the generic pair
 * visits run */
int forces_gather_supported(const struct sph_state *s);

/* the pair sums ax, az, ar, aTE, xcor, zcor of every particle in the
 * cell lists (added to the zeroed sums of ac_prepare_2d) and the viscous
 * monitor sr->visc_dt; MSPH_OK, or MSPH_ENOMEM with nothing changed */
int forces_gather_2d(struct sph_state *s);

#endif /* MSPH_FORCES_GATHER_2D_H */
