/* gen_deck.h -- the modules that read the deck (spec deck-format.md 2,
 * 3.1, 4.7, 4.8) and generate the particles while doing so.  Each returns
 * MSPH_OK or the status of a stop with g->err filled. */
#ifndef MSPH_GEN_DECK_H
#define MSPH_GEN_DECK_H

#include "gen_state.h"

/* getdata_gen.c: the question sequence Q1 .. Q24 */
int getdata_gen(struct gen_state *g);

/* box_2d.c: the BOX block B1 .. B10 */
int box_2d(struct gen_state *g);

/* ask_object.c: the "add a floating body?" question and, while the
 * answers are 1, the floating-body sub-blocks (4.6) */
int ask_object(struct gen_state *g, const char *item, const char *prompt,
               int *iopt);

/* ask_flag.c: a yes/no question (1 = yes, other answers no) */
int ask_flag(struct gen_state *g, const char *item, const char *prompt,
             int *iopt);

/* check_flag.c: a yes/no answer other than 0 or 1 means "no" (a note) */
void check_flag(struct gen_state *g, int iflag, int iline, const char *item);

/* fill_part_2d.c: one rectangular fill region (initial fluid 2) */
int fill_part_2d(struct gen_state *g);

/* fill_drop_2d.c: a circular drop (initial fluid 3) */
int fill_drop_2d(struct gen_state *g);

/* fill_list_2d.c: particles typed one by one (initial fluid 1) */
int fill_list_2d(struct gen_state *g);

/* The objects and the BEACH block (spec deck-format.md 3.2, 4.1-4.4;
 * moving-boundaries.md 8): each routine reads its answers and appends its
 * particles; the data of the files gate, obstacle, wavemaker and fort.66
 * are kept in the state (write_side_files). */

/* wall_2d.c: interior wall n (BOX, 4.1; 8.1) */
int wall_2d(struct gen_state *g, int n);

/* gate_2d.c: gate n (4.4; 8.2) */
int gate_2d(struct gen_state *g, int n);

/* wavemaker_2d.c: wavemaker n (4.3; 8.3) */
int wavemaker_2d(struct gen_state *g, int n);

/* paddle_file_2d.c: *x = the x of the first record of the motion file
 * name (8.3; deck-format.md 4.3); line, it: the answer's line and item */
int paddle_file_2d(struct gen_state *g, const char *name, int line,
                   const char *it, float *x);

/* deck_word.c: the first token of the next deck record, at most maxlen
 * characters, into word (maxlen + 1 bytes) */
int deck_word(struct gen_state *g, char *word, int maxlen, const char *item);

/* obstacle_2d.c: obstacle n (4.2): the shape, then rect_obstacle_2d or
 * trapezoid_2d */
int obstacle_2d(struct gen_state *g, int n);

/* rect_obstacle_2d.c: obstacle n a rectangular block (8.4); iline = the
 * line of the shape answer */
int rect_obstacle_2d(struct gen_state *g, int n, int iline);

/* trapezoid_2d.c: a trapezoid obstacle, corners asked here (8.5); iline =
 * the line of the shape answer */
int trapezoid_2d(struct gen_state *g, int n, int iline);

/* floating_body_2d.c: floating body n (4.6): its answers, M, I, the
 * centre (deck-format.md 5), then its particles (body_square_2d or
 * body_antifer_2d); the body is appended to g->bodies */
int floating_body_2d(struct gen_state *g, int n);

/* wedge_2d.c: the sliding-wedge sub-block (4.5) and its particles
 * (particle-generation.md 4), kept as g->iw1..g->iw2 */
int wedge_2d(struct gen_state *g);

/* beach_2d.c: the BEACH block C1 .. C14 (3.2) */
int beach_2d(struct gen_state *g);

#endif /* MSPH_GEN_DECK_H */
