/* body_point_2d.c -- one floating-body particle (the twin of
 * legacy_f/gen/body_point_2D.f; spec particle-generation.md 4, floating
 * body square, and 6.2): the running point (x, z) rotated about (xr, zr),
 * a = x - xr, b = z - zr, x' = a cos - b sin, z' = a sin + b cos, all
 * single, position (xr + x', zr + z'); velocity of the rigid body with
 * Omega anticlockwise, u = U - Omega (z1 - Zc), w = W + Omega (x1 - Xc),
 * evaluated in double from the stored position, rounded to single. */
#include "gen_msg.h"
#include "gen_particles.h"

/* the rigid-body velocity at the stored position (x1, z1) */
static inline float body_u(const struct gen_body *b, double z1)
{
    return (float)((double)b->u - (double)b->om * (z1 - (double)b->zc));
}
static inline float body_w(const struct gen_body *b, double x1)
{
    return (float)((double)b->w + (double)b->om * (x1 - (double)b->xc));
}

int body_point_2d(struct gen_state *g, const struct gen_body *b, float x,
                  float z, float xr, float zr, float cs, float sn)
{
    float a = x - xr, c = z - zr;
    float xq = a * cs - c * sn, zq = a * sn + c * cs;
    GEN_TRY(add_particle(g, (double)(xr + xq), (double)(zr + zq)));
    g->up[g->np] = body_u(b, g->zp[g->np]);
    g->wp[g->np] = body_w(b, g->xp[g->np]);
    return MSPH_OK;
}
