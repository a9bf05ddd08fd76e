/* test_allpairs.c -- the neighbour search against a slow, obvious
 * reference.  Run in a folder holding generator files: getdata_2d reads
 * them, the cell lists are built as sphysics_2d builds them (fixed
 * boundary lists once, then check_limits_2d and rebuild_cells_2d), and the
 * real cell scan cell_pairs_2d (with ac_periodic_2d, cell_visit.h and the
 * periodic separation correction) visits the pairs of the fluid lattice
 * disordered by up to 0.45 dx; this program replaces
 * celij_2d and self_2d by recorders.  The reference loops over all pairs
 * (i < j, not both boundary) with the x distance taken through the
 * periodic boundary when the run is x-periodic.  Checks: every pair within
 * 2h is visited exactly once, no pair beyond 2h is passed on, and the
 * squared distance the scan computes equals the reference's
 * (spec algorithm.md 5.2, 12, 17.9). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cell_pairs_2d.h"
#include "cell_visit.h"
#include "check_limits_2d.h"
#include "divide_2d.h"
#include "getdata_2d.h"
#include "ini_divide_2d.h"
#include "keep_list_2d.h"
#include "rebuild_cells_2d.h"
#include "unit.h"

static int npairs, cap;
static int *pi_, *pj_;
static float *pr2;

static void record(struct sph_state *s, struct sph_visit_acc *acc,
                   struct sph_combo c, int i, int j, xz_t drx, xz_t drz,
                   float rr2)
{
    (void)s;
    (void)acc;
    (void)c;
    (void)drx;
    (void)drz;
    if (npairs == cap) {
        cap = cap ? 2 * cap : 1 << 16;
        pi_ = realloc(pi_, cap * sizeof *pi_);
        pj_ = realloc(pj_, cap * sizeof *pj_);
        pr2 = realloc(pr2, cap * sizeof *pr2);
    }
    pi_[npairs] = i < j ? i : j;
    pj_[npairs] = i < j ? j : i;
    pr2[npairs] = rr2;
    npairs++;
}

/* the recorders that replace the dispatch modules */
void celij_2d(struct sph_state *s, int iwhat, int j1, int j2, int kind_p1,
              int ini_kind_p2, int lx2)
{
    (void)iwhat;
    struct sph_visit_acc acc = {0};
    visit_neighbour_cells(s, &acc, j1, j2, kind_p1, ini_kind_p2, lx2, record,
                          sph_combo_of_run(s));
}

void self_2d(struct sph_state *s, int iwhat, int j1, int kind_p1,
             int ini_kind_p2)
{
    (void)iwhat;
    (void)ini_kind_p2;
    struct sph_visit_acc acc = {0};
    visit_same_cell(s, &acc, j1, kind_p1, record, sph_combo_of_run(s));
}

static int cmp_pair(const void *a, const void *b)
{
    const long *x = a, *y = b;
    return (*x > *y) - (*x < *y);
}

int main(void)
{
    struct sph_state s;
    int ok = sph_state_init(&s) == MSPH_OK && getdata_2d(&s) == MSPH_OK;
    if (ok) {
        ini_divide_2d(&s, 1);
        ok = divide_2d(&s, 1, s.ii->nbf, 1) == MSPH_OK;
        keep_list_2d(&s, 1);
        /* disorder the fluid lattice (deterministic), so that pairs sit at
         * every distance and some particles cross the periodic boundary */
        unsigned long long r = 12345;
        for (int i = s.ii->nb + 1; i <= s.ii->np; i++) {
            for (int c = 0; c < 2; c++) {
                r = r * 6364136223846793005ULL + 1442695040888963407ULL;
                double u = (double)(r >> 11) / 9007199254740992.0 - 0.5;
                if (c == 0)
                    s.xp[i] += (xz_t)(0.9 * u * s.ir->dx);
                else
                    s.zp[i] += (xz_t)(0.9 * u * s.ir->dz);
            }
        }
    }
    if (!ok || check_limits_2d(&s) != MSPH_OK ||
        rebuild_cells_2d(&s) != MSPH_OK) {
        printf("FAIL allpairs: start-up: %s\n", s.err.msg);
        return 1;
    }
    cell_pairs_2d(&s, 1);
    int np = s.ii->np, nb = s.ii->nb, periodic = s.ii->i_periodicOBs[0] == 1;
    double L = s.gd->xmax_container_double - s.gd->xmin_container_double;
    float fourh2 = s.cr->fourh2;

    /* visited pairs: sorted keys, duplicates are a failure */
    long *key = malloc(((size_t)npairs + 1) * sizeof *key);
    for (int k = 0; k < npairs; k++)
        key[k] = (long)pi_[k] * (np + 1) + pj_[k];
    qsort(key, (size_t)npairs, sizeof *key, cmp_pair);
    int dup = 0;
    for (int k = 1; k < npairs; k++)
        dup += key[k] == key[k - 1];
    char detail[160];
    snprintf(detail, sizeof detail, "%d pairs visited twice", dup);
    check_true("allpairs: no pair visited twice", dup == 0, detail);

    /* reference: all pairs within 2h */
    long nref = 0, missing = 0, rr2_bad = 0;
    for (int i = 1; i <= np; i++) {
        for (int j = i + 1; j <= np; j++) {
            if (j <= nb)
                continue; /* boundary-boundary pairs are never computed */
            if (s.iflag[i] == 0 || s.iflag[j] == 0)
                continue; /* lost particles are in no cell list */
            double dx = (double)s.xp[i] - (double)s.xp[j];
            double dz = (double)s.zp[i] - (double)s.zp[j];
            if (periodic) {
                if (dx > L / 2)
                    dx -= L;
                else if (dx < -L / 2)
                    dx += L;
            }
            double r2 = dx * dx + dz * dz;
            if (!(r2 < 0.999 * fourh2) || r2 <= 1e-18)
                continue; /* pairs at the 2h edge may round either way */
            nref++;
            long k = (long)i * (np + 1) + j;
            long *hit = bsearch(&k, key, (size_t)npairs, sizeof *key, cmp_pair);
            if (hit == NULL) {
                if (missing < 5)
                    printf("  missing pair %d %d r2 = %g\n", i, j, r2);
                missing++;
                continue;
            }
            int at = -1;
            for (int q = 0; q < npairs && at < 0; q++)
                if (pi_[q] == i && pj_[q] == j)
                    at = q;
            if (at >= 0 && fabs(pr2[at] - r2) > 1e-5 * fourh2)
                rr2_bad++;
        }
    }
    snprintf(detail, sizeof detail, "%ld of %ld pairs within 2h not visited",
             missing, nref);
    check_true("allpairs: every pair within 2h visited", missing == 0, detail);
    snprintf(detail, sizeof detail, "%ld visited pairs with a wrong distance",
             rr2_bad);
    check_true("allpairs: scan distance = reference distance", rr2_bad == 0,
               detail);
    int beyond = 0;
    for (int k = 0; k < npairs; k++)
        beyond += !(pr2[k] < fourh2);
    snprintf(detail, sizeof detail, "%d pairs beyond 2h passed on", beyond);
    check_true("allpairs: no pair beyond 2h", beyond == 0, detail);
    printf("  %d particles, %d pairs visited, %ld reference pairs\n", np,
           npairs, nref);
    sph_state_free(&s);
    return unit_failures;
}
