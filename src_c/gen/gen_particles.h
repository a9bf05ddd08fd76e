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

#endif /* MSPH_GEN_PARTICLES_H */
