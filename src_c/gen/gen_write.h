/* gen_write.h -- the files written by the generator (spec file-formats.md
 * 2.1-2.9, docs/decks.md 4), in the gfortran layouts of
 * compat/io/fortran_format.h.  Called only once the whole deck is valid.
 * Each returns MSPH_OK or MSPH_EIO with g->err naming the file. */
#ifndef MSPH_GEN_WRITE_H
#define MSPH_GEN_WRITE_H

#include <stdio.h>

#include "gen_state.h"

/* open_out.c: creates or replaces the file fname in g->outdir (*f);
 * close_out closes it and reports any write error */
int open_out(struct gen_state *g, const char *fname, FILE **f);
int close_out(struct gen_state *g, const char *fname, FILE *f);

/* write_indat.c: INDAT, 47 lines */
int write_indat(struct gen_state *g);

/* write_ipart.c: IPART, 7E16.8 per particle */
int write_ipart(struct gen_state *g);

/* write_normals.c: NORMALS.init (Monaghan boundaries) */
int write_normals(struct gen_state *g);

/* write_precision.c: precision_kind.2D */
int write_precision(struct gen_state *g);

/* write_microsph.c: MICROSPH (only with the Micro-SPH block) */
int write_microsph(struct gen_state *g);

/* write_side_files.c: matlabin, RESTART (start option 2), gate,
 * obstacle, wavemaker, Floating_Bodies.txt, Tsunami_Landslide.txt */
int write_side_files(struct gen_state *g);

/* write_wedge_positions_2d.c: Benchmark_4_initialPositions.dat, x, z of
 * the wedge particles (only with the wedge) */
int write_wedge_positions_2d(struct gen_state *g);

/* record helpers (open_out.c): one list-directed item per record */
void put_list_int(FILE *f, int v);
void put_list_real4(FILE *f, float v);

#endif /* MSPH_GEN_WRITE_H */
