/* gen_particles.h -- the container boundaries (spec
 * particle-generation.md 3), the initial density, pressure and mass
 * (6.1, 6.2) and the Monaghan normals (3.2, 8). */
#ifndef MSPH_GEN_PARTICLES_H
#define MSPH_GEN_PARTICLES_H

#include "gen_state.h"

/* boundary_dalrymple_2d.c: two staggered layers per wall (IBC = 2) */
int boundary_dalrymple_2d(struct gen_state *g);

/* boundary_monaghan_2d.c: one layer with neighbour links (IBC = 1) */
int boundary_monaghan_2d(struct gen_state *g);

/* dalrymple_row_2d.c: one horizontal two-layer wall: inner layer
 * (i dx, zb + (i dx) t), i = 1..ilast, outer layer ((i+1/2) dx,
 * zb + (i dx) t + dzo), i = 0..N-1 (the floor, the ceiling) */
int dalrymple_row_2d(struct gen_state *g, int ilast, double zb, double dzo,
                     float t);

/* boundary_ceiling_2d.c: the Micro-SPH ceiling at L dz (if given) */
int boundary_ceiling_2d(struct gen_state *g);

/* boundary_cylinder_2d.c: the Micro-SPH cylinders, two rings each */
int boundary_cylinder_2d(struct gen_state *g);

/* boundary_wall_layers_2d.c: wall_treatment adami, the wall layers that
 * fill the kernel support outside the box walls */
int boundary_wall_layers_2d(struct gen_state *g);

/* cylinder_ring_2d.c: one ring of radius r of cylinder k (0-based), the
 * angles 2 pi (j + s)/n */
int cylinder_ring_2d(struct gen_state *g, int k, double r, double s);

/* boundary_pressure_2d.c: rho, p, m of the boundary particles 1..nb */
void boundary_pressure_2d(struct gen_state *g);

/* hydrostatic_2d.c: rho, p, m of a fluid particle at height z below the
 * free surface Zs */
void hydrostatic_2d(const struct gen_state *g, double z, double Zs, float *rho,
                    float *p, float *pmass);

/* normals_2d.c: normals xnb, znb of the Monaghan boundary particles */
int normals_2d(struct gen_state *g);

/* The particles of the objects and of the BEACH container
 * (moving-boundaries.md 8; particle-generation.md 3.2, 5) */

/* paddle_x_2d.c: the x of wavemaker w at height z (8.3) */
double paddle_x_2d(const struct gen_wm *w, double z);

/* trap_point_2d.c: a trapezoid point and, with Dalrymple BC, its
 * companion (8.5) */
int trap_point_2d(struct gen_state *g, double x, double z);

/* fill_exclude_2d.c: 1 when the fluid candidate (x, z) is left out by the
 * last wavemaker (BEACH) or the trapezoids (8.3, 8.5) */
int fill_exclude_2d(const struct gen_state *g, double x, double z);

/* beach_dalrymple_2d.c, beach_monaghan_2d.c: the BEACH container (8.6)
 * with Dalrymple and with Monaghan BC; nbf = np after it */
int beach_dalrymple_2d(struct gen_state *g);
int beach_monaghan_2d(struct gen_state *g);

/* links_default_2d.c: the legacy default links at the ends of the fixed
 * and of the moving boundary particles (walls, gates) */
void links_default_2d(struct gen_state *g);

/* notes_objects_2d.c: the log's note lines of the family's legacy
 * behaviours (moving-boundaries.md 9 items 2, 3, 12) */
void notes_objects_2d(struct gen_state *g);

/* notes_bodies_2d.c: the log's note lines of the floating-body and wedge
 * family's legacy behaviours (floating-bodies.md 10 items 2, 9, 12,
 * deck-format.md 4.6, particle-generation.md 4) */
void notes_bodies_2d(struct gen_state *g);

/* link_chain_2d.c: Monaghan links of the open polyline ia..ie, idir = 1
 * forward, -1 backward */
void link_chain_2d(struct gen_state *g, int ia, int ie, int idir);

/* The floating-body layouts (particle-generation.md 4, 6.2): the
 * particles of body b, single running coordinates on the dx, dz grid,
 * rotated by theta, with the rigid-body velocity of b */

/* body_square_2d.c: a square body, typed corner (xbl, zbl) and sizes X, Z,
 * rotated about the centre */
int body_square_2d(struct gen_state *g, const struct gen_body *b, float xbl,
                   float zbl, float X, float Z, float theta);

/* body_antifer_2d.c: an Antifer block: bottom length bot, top length top,
 * height hgt, typed corner; rotated about the snapped bottom-left corner */
int body_antifer_2d(struct gen_state *g, const struct gen_body *b, float xbl,
                    float zbl, float bot, float top, float hgt, float theta);

/* body_point_2d.c: appends the body point (x, z) rotated about (xr, zr)
 * by (cs, sn) = (cos theta, sin theta), velocity of body b */
int body_point_2d(struct gen_state *g, const struct gen_body *b, float x,
                  float z, float xr, float zr, float cs, float sn);

#endif /* MSPH_GEN_PARTICLES_H */
