/* xz_kind.h -- the XZ kind: the C type of particle positions and pair
 * separations (spec algorithm.md 1.2), REAL*4 or REAL*8 as the legacy
 * precision_kind.2D chooses.  The solver modules are compiled once per
 * kind with -DMSPH_XZ_KIND=4 or 8 (Makefile), like legacy_f's kind_p;
 * this is the one place where the kind becomes a type. */
#ifndef MSPH_XZ_KIND_H
#define MSPH_XZ_KIND_H

#if MSPH_XZ_KIND == 8
typedef double xz_t;
#elif MSPH_XZ_KIND == 4
typedef float xz_t;
#else
#error "compile the solver modules with -DMSPH_XZ_KIND=4 or -DMSPH_XZ_KIND=8"
#endif

#endif /* MSPH_XZ_KIND_H */
