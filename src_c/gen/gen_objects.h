/* gen_objects.h -- interior walls, gates, wavemakers, rectangular and
 * trapezoid obstacles and the BEACH geometry (spec deck-format.md 3.2,
 * 4.1-4.4; moving-boundaries.md 8; particle-generation.md 4, 5.2).  Each
 * routine reads its deck answers and appends its particles; the data of
 * the files gate, obstacle, wavemaker and fort.66 are kept in the state
 * (write_side_files). */
#ifndef MSPH_GEN_OBJECTS_H
#define MSPH_GEN_OBJECTS_H

#include "gen_state.h"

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

/* paddle_x_2d.c: the x of wavemaker w at height z (8.3) */
double paddle_x_2d(const struct gen_wm *w, double z);

/* obstacle_2d.c: obstacle n (4.2): the shape, then rect_obstacle_2d or
 * trapezoid_2d */
int obstacle_2d(struct gen_state *g, int n);

/* rect_obstacle_2d.c: obstacle n a rectangular block (8.4); iline = the
 * line of the shape answer */
int rect_obstacle_2d(struct gen_state *g, int n, int iline);

/* trapezoid_2d.c: a trapezoid obstacle, corners asked here (8.5); iline =
 * the line of the shape answer */
int trapezoid_2d(struct gen_state *g, int n, int iline);

/* trap_point_2d.c: a trapezoid point and, with Dalrymple BC, its
 * companion (8.5) */
int trap_point_2d(struct gen_state *g, double x, double z);

/* fill_exclude_2d.c: 1 when the fluid candidate (x, z) is left out by the
 * last wavemaker (BEACH) or the trapezoids (8.3, 8.5) */
int fill_exclude_2d(const struct gen_state *g, double x, double z);

/* beach_2d.c: the BEACH block C1 .. C14 (3.2) */
int beach_2d(struct gen_state *g);

/* beach_dalrymple_2d.c, beach_monaghan_2d.c: the BEACH container (8.6)
 * with Dalrymple and with Monaghan BC; nbf = np after it */
int beach_dalrymple_2d(struct gen_state *g);
int beach_monaghan_2d(struct gen_state *g);

/* links_default_2d.c: the legacy default links at the ends of the fixed
 * and of the moving boundary particles (walls, gates) */
void links_default_2d(struct gen_state *g);

/* link_chain_2d.c: Monaghan links of the open polyline ia..ie, idir = 1
 * forward, -1 backward */
void link_chain_2d(struct gen_state *g, int ia, int ie, int idir);

#endif /* MSPH_GEN_OBJECTS_H */
