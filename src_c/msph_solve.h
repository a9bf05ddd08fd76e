/* msph_solve.h -- `msph solve`: the C solver run in a folder, the
 * counterpart of SPHYSICS_2D.  The solver modules exist once per XZ kind
 * (Makefile): msph_solve is the single-precision build, msph_solve_xz8
 * the double-precision one; msph.c chooses from precision_kind.2D. */
#ifndef MSPH_MSPH_SOLVE_H
#define MSPH_MSPH_SOLVE_H

#include "msph_error.h"

struct msph_solve_options {
    int progress; /* 1: one progress line on stderr */
    int summary;  /* 1: one summary line on stdout at the end */
};

/* runs the solver in the current folder; MSPH_OK or an error with *e */
int msph_solve(const struct msph_solve_options *opt, msph_error *e);
int msph_solve_xz8(const struct msph_solve_options *opt, msph_error *e);

#endif /* MSPH_MSPH_SOLVE_H */
