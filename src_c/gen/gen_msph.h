/* gen_msph.h -- the Micro-SPH block of the deck (docs/microsph.md,
 * "Deck extension"): the C twins of legacy_f/gen/msph_*.f (the writer
 * write_microsph is in gen_write.h).  Positions are 0-based offsets in the
 * reader's current line (g->rd.line, g->rd.len, g->rd.pos).  The functions that
 * return an int return MSPH_OK or the status of a stop with g->err
 * filled. */
#ifndef MSPH_GEN_MSPH_H
#define MSPH_GEN_MSPH_H

#include "gen_state.h"

/* msph_block.c: the optional block before the legacy answers; without it
 * the reader is left as it was (the legacy deck is read as before) */
int msph_block(struct gen_state *g);

/* msph_skipbl.c: moves rd.pos over blanks, tabs and CRs */
void msph_skipbl(struct gen_state *g);

/* msph_word.c: the next word of the line (blanks, commas, semicolons
 * skipped; up to the next separator; a '/' is a word of its own):
 * line[*ist .. *ist + *n - 1], *n = 0 at the end of the line */
void msph_word(struct gen_state *g, int *ist, int *n);

/* msph_eq.c: s[0..n-1] is word, ignoring the case of ASCII letters */
int msph_eq(const char *s, int n, const char *word);

/* msph_isnum.c: the field is a value, not comment text: a real that
 * gfortran's list-directed READ accepts, or r*... with 1 to 9 digits r */
int msph_isnum(const char *tok, int n);

/* msph_conv.c: value j (1-based) of a keyword, tok[0..n-1], type 'I', 'R'
 * or 'D', into g->rd.vi / vr / vd [j-1], its line in g->rd.ln[j-1] */
int msph_conv(struct gen_state *g, char type, const char *tok, int n, int j,
              const char *item);

/* msph_vals.c: nmin to nmax values of one keyword from the current line
 * (*n of them in g->rd.vi / vr / vd [0..*n-1]) */
int msph_vals(struct gen_state *g, char type, int nmin, int nmax,
              const char *item, int *n);

/* msph_phase_vals.c: 1 to MS_NPHMAX REAL*4 values of a one-or-per-phase
 * keyword into v[0..*nv-1], each >= 0 (> 0 when strict) */
int msph_phase_vals(struct gen_state *g, const char *item, float *v, int *nv,
                    int strict);

/* msph_regions_box.c: every region inside the box [0, LX] x [0, LZ] */
int msph_regions_box(struct gen_state *g);

/* msph_geom_box.c: the checks of ceiling, cylinder and fluid_offset that
 * need the spacing, the boundary type and the periodicity */
int msph_geom_box(struct gen_state *g);

#endif /* MSPH_GEN_MSPH_H */
