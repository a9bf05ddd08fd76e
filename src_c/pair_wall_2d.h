/* pair_wall_2d.h -- one boundary-fluid pair of the Adami wall pass
 * (wall_treatment adami, docs/microsph.md "Wall treatment"; Adami, Hu &
 * Adams 2012, Eqs. 22 and 27): the Shepard sums of the wall particle b
 * over its fluid neighbours f, W_bf, u_f W_bf, w_f W_bf, p_f W_bf and
 * rho_f (x_b - x_f) W_bf, d_f W_bf.  A small inline function, visited by
 * wall_cal_celij and wall_cal_selfij through cell_visit.h; fluid pairs
 * add nothing.  Twin of legacy_f/pair_wall_2D.f. */
#ifndef MSPH_PAIR_WALL_2D_H
#define MSPH_PAIR_WALL_2D_H

#include "cell_visit.h"
#include "kernel_2d.h"

/* the sums of wall particle b from fluid particle f at separation
 * (rx, rz) = x_b - x_f, kernel value w */
static inline void pair_wall_add(struct sph_state *s, int b, int f, float rx,
                                 float rz, float w)
{
    float rw = s->rhop[f] * w;
    s->wall_sw[b] = s->wall_sw[b] + w;
    s->wall_sd[b] = s->wall_sd[b] + s->wall_d[f] * w;
    s->wall_su[b] = s->wall_su[b] + s->up[f] * w;
    s->wall_sv[b] = s->wall_sv[b] + s->wp[f] * w;
    s->wall_sp[b] = s->wall_sp[b] + s->p[f] * w;
    s->wall_sx[b] = s->wall_sx[b] + rx * rw;
    s->wall_sz[b] = s->wall_sz[b] + rz * rw;
}

/* stage 2: fluid particle f's density rate and XSPH velocity back to the
 * prescribed velocity of wall particle b (the force pass saw the
 * extrapolated one): with D = v_b(extrapolated) - v_b(prescribed),
 * rdot_f += m_b D . grad_f W and ux_f -= eps m_b D W 2/(rho_f + rho_b);
 * (gx, gz) = grad_f W */
static inline void pair_wall_fix(struct sph_state *s, int b, int f, float gx,
                                 float gz, float w)
{
    float dx = s->up[b] - s->wall_u0[b], dz = s->wp[b] - s->wall_w0[b];
    s->rdot[f] = s->rdot[f] + s->pm[b] * (dx * gx + dz * gz);
    float fx = s->ir->eps * (s->pm[b] * w * (2.0f / (s->rhop[f] + s->rhop[b])));
    s->ux[f] = s->ux[f] - dx * fx;
    s->wx[f] = s->wx[f] - dz * fx;
}

static inline __attribute__((always_inline)) void
pair_wall_2d(struct sph_state *s, struct sph_visit_acc *acc,
             struct sph_combo combo, int i, int j, xz_t drx, xz_t drz,
             float rr2)
{
    (void)acc;
    int nb = s->ii->nb;
    if ((i <= nb) == (j <= nb))
        return;
    float frx, frz, wab;
    kernel_2d_of(combo.kernel, s, drx, drz, rr2, &frx, &frz, &wab);
    if (s->mi->i_wall_stage == 2) {
        if (i <= nb)
            pair_wall_fix(s, i, j, -frx, -frz, wab);
        else
            pair_wall_fix(s, j, i, frx, frz, wab);
        return;
    }
    if (i <= nb)
        pair_wall_add(s, i, j, (float)drx, (float)drz, wab);
    else
        pair_wall_add(s, j, i, (float)(-drx), (float)(-drz), wab);
}

#endif /* MSPH_PAIR_WALL_2D_H */
