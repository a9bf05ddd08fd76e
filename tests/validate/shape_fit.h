/* shape_fit.h -- shape measurements shared by the thesis cases of make
 * validate (issue 6, docs/validation.md): a circle fitted to particle
 * positions (drop_on_surface: contact angles; parallel_plates: meniscus
 * radii) and the largest connected set of particles (the main drop). */
#ifndef MSPH_SHAPE_FIT_H
#define MSPH_SHAPE_FIT_H

#include <stddef.h>

/* the circle through n >= 3 points (x, z): Kasa's algebraic fit
 * x^2 + z^2 = A x + B z + C in coordinates centred on the points' mean
 * (GSL linear least squares), refined by the geometric fit (GSL
 * multifit_nlinear, trust region, when n > 3).  Returns 0 with the centre,
 * the radius and the rms distance of the points to the circle; a set of
 * points too straight for the algebraic fit gives *R = INFINITY and NaN
 * centre and rms (returned as 0 too).  -1 when n < 3. */
int sf_circle_fit(const double *x, const double *z, size_t n, double *xc,
                  double *zc, double *R, double *rms);

/* the largest set of the n points connected by links shorter than link
 * (all pairs, union-find): member[i] = 1 for its points, 0 for the others;
 * returns the number of its points (0 when n = 0) */
long sf_largest_cluster(const double *x, const double *z, long n, double link,
                        int *member);

#endif /* MSPH_SHAPE_FIT_H */
