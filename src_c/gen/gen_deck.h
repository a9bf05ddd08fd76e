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

/* ask_object.c: the "add a floating body?" question; answer 1 refused */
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

#endif /* MSPH_GEN_DECK_H */
