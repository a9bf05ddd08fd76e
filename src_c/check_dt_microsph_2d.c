/* check_dt_microsph_2d.c -- dt above 0.25 sqrt(rho0 h^3/(2 pi sigma)) or
 * 0.125 h^2/nu_max is an error naming dt, the values written as the
 * Fortran twin writes them (G15.7, blanks trimmed) (spec microsph.md 4;
 * twin of legacy_f/check_dt_microsph_2D.f). */
#include "check_dt_microsph_2d.h"

#include <string.h>

#include "fortran_format.h"

/* v in G15.7 without its leading and trailing blanks */
static const char *g_trim(float v, char buf[16])
{
    fort_g15_7(v, buf);
    for (int k = 14; k >= 0 && buf[k] == ' '; k--)
        buf[k] = '\0';
    return buf + strspn(buf, " ");
}

static int too_large(struct sph_state *s, float limit, const char *what)
{
    char a[16], b[16];
    return msph_error_set(&s->err, MSPH_EINPUT, "INDAT", 30, "dt",
                          "%s is above the %s = %s", g_trim(s->ir->dt, a),
                          what, g_trim(limit, b));
}

int check_dt_microsph_2d(struct sph_state *s)
{
    const struct sph_msph_r *mr = s->mr;
    float dt = s->ir->dt;
    if (mr->dt_capillary > 0.0f && dt > mr->dt_capillary)
        return too_large(s, mr->dt_capillary,
                         "capillary limit 0.25 sqrt(rho0 h^3/(2 pi sigma))");
    if (mr->dt_viscous > 0.0f && dt > mr->dt_viscous)
        return too_large(s, mr->dt_viscous, "viscous limit 0.125 h^2/nu_max");
    return MSPH_OK;
}
