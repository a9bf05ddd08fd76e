/* test_pair_symmetry.c -- the pair functions of the C port are functions
 * of the pair alone (SWIFT's pair-symmetry test, issue 11 item 1).  Run in
 * a folder holding generator files: getdata_2d reads them, the particles'
 * velocities, densities and stresses are then disordered (deterministic),
 * and for every pair within 2h of a sample of particles each pair function
 * the run uses is evaluated as (i, j) and as (j, i).  Checks:
 *  - the same contributions to i and to j, bit for bit, whichever order
 *    the pair is visited in (the visits see a pair once, in list order);
 *  - equal and opposite momentum of fluid pairs of equal mass, exactly
 *    (da_i = -da_j bit for bit);
 *  - the same viscous-monitor term (the visit's accumulator);
 *  - nothing a pair computes lands in the shared state: the scalar blocks
 *    (with visc_dt and visc_pair, where legacy_f keeps per-pair values)
 *    are unchanged, byte for byte, by every pair evaluation.
 * Spec algorithm.md 5.4, 17.5; microsph.md 2, 3. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eos_tait_2d.h"
#include "getdata_2d.h"
#include "pair_coh_2d.h"
#include "pair_colour_2d.h"
#include "pair_dalrymple_2d.h"
#include "pair_div_2d.h"
#include "pair_mls_2d.h"
#include "pair_monaghan_2d.h"
#include "pair_norm_2d.h"
#include "pair_shepard_2d.h"
#include "unit.h"

/* the per-particle arrays a pair function may write: 21 arrays and the
 * 6 entries of A_MLS */
enum { NARRAY = 21, NFIELD = NARRAY + 6 };
static float *fields(struct sph_state *s, int k, int i)
{
    if (k >= NARRAY)
        return &s->A_MLS[6 * i + (k - NARRAY)];
    float *a[NARRAY] = {s->ax,        s->az,       s->ar,       s->aTE,
                        s->xcor,      s->zcor,     s->dudx,     s->dudz,
                        s->dwdx,      s->dwdz,     s->vort_a,   s->vort_b,
                        s->sum_wab,   s->rhop_sum, s->colour,   s->anx,
                        s->anz,       s->curv_num, s->curv_den, s->beta0_MLS,
                        s->beta1x_MLS};
    return &a[k][i];
}

struct contrib {
    float v[2][NFIELD]; /* [0] particle i, [1] particle j */
    float visc_dt;
};

static void zero(struct sph_state *s, int i, int j)
{
    for (int k = 0; k < NFIELD; k++) {
        *fields(s, k, i) = 0.0f;
        *fields(s, k, j) = 0.0f;
    }
}

static unsigned long long rng = 2718281828ULL;
static double urand(void) /* in [-0.5, 0.5) */
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(rng >> 11) / 9007199254740992.0 - 0.5;
}

/* the scalar blocks, for the shared-state check */
struct scalars {
    struct sph_step_r sr;
    struct sph_msph_r mr;
    struct sph_const_r cr;
    struct sph_step_i si;
};
static struct scalars scalars_of(const struct sph_state *s)
{
    struct scalars c;
    memcpy(&c.sr, s->sr, sizeof c.sr);
    memcpy(&c.mr, s->mr, sizeof c.mr);
    memcpy(&c.cr, s->cr, sizeof c.cr);
    memcpy(&c.si, s->si, sizeof c.si);
    return c;
}

/* evaluates pair (a, b) and returns what it gave to i (v[0]) and j (v[1]) */
static struct contrib eval(struct sph_state *s, sph_pair_fn f, int i, int j,
                           int a, int b, int *shared_changed)
{
    zero(s, i, j);
    struct scalars before = scalars_of(s);
    struct sph_visit_acc acc = {.visc_dt = -INFINITY};
    xz_t drx = s->xp[a] - s->xp[b], drz = s->zp[a] - s->zp[b];
    f(s, &acc, sph_combo_of_run(s), a, b, drx, drz,
      (float)(drx * drx + drz * drz));
    struct scalars after = scalars_of(s);
    if (memcmp(&before, &after, sizeof before) != 0)
        (*shared_changed)++;
    struct contrib c;
    for (int k = 0; k < NFIELD; k++) {
        c.v[0][k] = *fields(s, k, i);
        c.v[1][k] = *fields(s, k, j);
    }
    c.visc_dt = acc.visc_dt;
    return c;
}

struct pairfn {
    const char *name;
    sph_pair_fn f;
    int fluid_only; /* the visits give it fluid pairs only */
    int momentum;   /* check m_i da_i = -m_j da_j on fluid pairs */
    int needs_msph; /* a Micro-SPH pass */
};

int main(void)
{
    struct sph_state s;
    if (sph_state_init(&s) != MSPH_OK || getdata_2d(&s) != MSPH_OK) {
        printf("FAIL pair_symmetry: start-up: %s\n", s.err.msg);
        return 1;
    }
    int np = s.ii->np, nb = s.ii->nb;
    /* disorder the state so that every term of every pair is non-zero;
     * one mass for every fluid particle (the generator's masses follow the
     * hydrostatic density), so that the momentum of a fluid pair must be
     * equal and opposite exactly: with unequal masses the products round
     * differently on the two sides, and where the pressure and viscous
     * terms nearly cancel that rounding has no useful bound */
    float mf = s.pm[nb + 1];
    for (int i = 1; i <= np; i++) {
        if (i > nb)
            s.pm[i] = mf;
        s.rhop[i] = s.ir->rho0 * (float)(1.0 + 0.02 * urand());
        s.up[i] = (float)(0.3 * urand());
        s.wp[i] = (float)(0.3 * urand());
        eos_tait_2d(&s, s.rhop[i], &s.p[i], &s.cs[i]);
        s.pr[i] = s.p[i] / (s.rhop[i] * s.rhop[i]);
        s.pVol[i] = s.pm[i] / s.rhop[i];
        s.tau_xx[i] = (float)urand();
        s.tau_xz[i] = (float)urand();
        s.tau_zz[i] = (float)urand();
        s.unx[i] = (float)urand();
        s.unz[i] = (float)urand();
        s.i_interface[i] = 1;
    }
    s.si->iSnapshot = 1; /* the vorticity sums too */
    s.ii->i_vort = 1;

    struct pairfn fns[] = {
        {"dalrymple", pair_dalrymple_2d, 0, 1, 0},
        {"monaghan", pair_monaghan_2d, 0, 1, 0},
        {"shepard", pair_shepard_2d, 1, 0, 0},
        {"mls_moments", pair_mls_moments_2d, 1, 0, 0},
        {"mls_density", pair_mls_density_2d, 1, 0, 0},
        {"colour", pair_colour_2d, 1, 0, 1},
        {"norm", pair_norm_2d, 1, 0, 1},
        {"div", pair_div_2d, 1, 0, 1},
        {"coh", pair_coh_2d, 0, 0, 1},
    };
    int nfn = (int)(sizeof fns / sizeof fns[0]);
    float fourh2 = s.cr->fourh2;
    for (int m = 0; m < nfn; m++) {
        if (fns[m].needs_msph && s.mi->i_microsph != 1)
            continue;
        if (m == 0 && s.ii->IBC != 2)
            continue;
        if (m == 1 && s.ii->IBC != 1)
            continue;
        long npairs = 0, order_bad = 0, mom_bad = 0, mon_bad = 0;
        int shared = 0;
        double worst_mom = 0.0;
        char first[200] = "";
        /* a sample of particles, boundary ones included, with all their
         * partners within 2h */
        for (int i = 1; i <= np; i += 1 + np / 300) {
            for (int j = 1; j <= np; j++) {
                if (j == i || (i <= nb && j <= nb))
                    continue;
                if (fns[m].fluid_only && (i <= nb || j <= nb))
                    continue;
                xz_t dx = s.xp[i] - s.xp[j], dz = s.zp[i] - s.zp[j];
                float rr2 = (float)(dx * dx + dz * dz);
                if (!(rr2 < fourh2 && rr2 > 1.e-18f))
                    continue;
                npairs++;
                struct contrib c1 = eval(&s, fns[m].f, i, j, i, j, &shared);
                struct contrib c2 = eval(&s, fns[m].f, i, j, j, i, &shared);
                if (memcmp(c1.v, c2.v, sizeof c1.v) != 0) {
                    if (order_bad++ == 0)
                        for (int k = 0; k < NFIELD; k++)
                            if (c1.v[0][k] != c2.v[0][k] ||
                                c1.v[1][k] != c2.v[1][k]) {
                                snprintf(first, sizeof first,
                                         "pair (%d, %d) field %d: %.9g %.9g "
                                         "as (i, j), %.9g %.9g as (j, i)",
                                         i, j, k, c1.v[0][k], c1.v[1][k],
                                         c2.v[0][k], c2.v[1][k]);
                                break;
                            }
                }
                if (fns[m].momentum && c1.visc_dt != c2.visc_dt)
                    mon_bad++;
                if (fns[m].momentum && i > nb && j > nb) {
                    for (int k = 0; k < 2; k++) { /* ax, az */
                        double e = fabs((double)c1.v[0][k] + c1.v[1][k]);
                        if (e > worst_mom)
                            worst_mom = e;
                        if (c1.v[0][k] != -c1.v[1][k])
                            mom_bad++;
                    }
                }
            }
        }
        char name[128], detail[400];
        snprintf(name, sizeof name,
                 "pair_symmetry %s: (i, j) and (j, i) give "
                 "the same contributions (%ld pairs)",
                 fns[m].name, npairs);
        snprintf(detail, sizeof detail, "%ld pairs differ; first: %s",
                 order_bad, first);
        check_true(name, npairs > 0 && order_bad == 0, detail);
        snprintf(name, sizeof name,
                 "pair_symmetry %s: nothing written to "
                 "the shared scalars",
                 fns[m].name);
        snprintf(detail, sizeof detail,
                 "%d of %ld evaluations changed "
                 "/step_r/, /msph_r/, /const_r/ or /step_i/",
                 shared, 2 * npairs);
        check_true(name, shared == 0, detail);
        if (fns[m].momentum) {
            snprintf(name, sizeof name,
                     "pair_symmetry %s: equal and "
                     "opposite accelerations of fluid pairs (largest |da_i + "
                     "da_j| %.2g)",
                     fns[m].name, worst_mom);
            snprintf(detail, sizeof detail, "%ld components off", mom_bad);
            check_true(name, mom_bad == 0, detail);
            snprintf(name, sizeof name,
                     "pair_symmetry %s: the same "
                     "viscous-monitor term both ways",
                     fns[m].name);
            snprintf(detail, sizeof detail, "%ld pairs differ", mon_bad);
            check_true(name, mon_bad == 0, detail);
        }
    }
    sph_state_free(&s);
    return unit_failures != 0;
}
