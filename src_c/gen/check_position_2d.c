/* check_position_2d.c -- the position check (legacy_f/gen/
 * check_position_2D.f; spec particle-generation.md 7).  All particles are
 * binned into square cells of side 2h whose grid starts at (-4h, -4h).
 * More than 50 particles in one cell stops the generator (legacy stop,
 * kept in the C port: it is a physics check).  Pairs in the same or an
 * adjacent cell (E, N, NE, SE) closer than 0.1 dx AND 0.1 dz are reported
 * (a warning only).  The cells are found by sorting the cell keys, so the
 * check works for any box size.  INTEGER*8 arithmetic wraps as in
 * gfortran. */
#include <math.h>
#include <stdlib.h>

#include "fortran_intrinsics.h"
#include "gen_checks.h"
#include "gen_msg.h"

int check_position_2d(struct gen_state *g)
{
    double h2, x0, z0, adx, adz;
    int64_t kx, kz, nkz, key;
    int i, j, n, ia, ie, jc, ja, je, nmax, nclose, ncrash;
    int ioff, imax;
    int64_t koff[5];
    int np = g->np;
    const double *xp = g->xp, *zp = g->zp;

    if (np < 1)
        return MSPH_OK;
    free(g->ckey);
    free(g->cidx);
    g->ckey = malloc(((size_t)np + 1) * sizeof *g->ckey);
    g->cidx = malloc(((size_t)np + 1) * sizeof *g->cidx);
    if (g->ckey == NULL || g->cidx == NULL)
        return gen_fail(g, MSPH_ENOMEM, g->ln_coefh,
                        "smoothing-length coefficient",
                        "out of memory for the position check of %s "
                        "particles",
                        fmt_int(np).s);
    int64_t *ckey = g->ckey;
    int *cidx = g->cidx;

    h2 = 2.0 * g->h;
    x0 = -4.0 * g->h;
    z0 = -4.0 * g->h;
    for (i = 1; i <= np; i++) {
        x0 = fort_min_r8(x0, xp[i]);
        z0 = fort_min_r8(z0, zp[i]);
    }
    /* keep the cell borders at -4h + j*2h */
    x0 = -4.0 * g->h - h2 * fort_ceiling_r8((-4.0 * g->h - x0) / h2);
    z0 = -4.0 * g->h - h2 * fort_ceiling_r8((-4.0 * g->h - z0) / h2);
    nkz = 1;
    for (i = 1; i <= np; i++) {
        kz = fort_int8_r8((zp[i] - z0) / h2);
        nkz = nkz > fort_i8_add(kz, 3) ? nkz : fort_i8_add(kz, 3);
    }
    for (i = 1; i <= np; i++) {
        kx = fort_int8_r8((xp[i] - x0) / h2);
        kz = fort_int8_r8((zp[i] - z0) / h2);
        ckey[i] = fort_i8_add(
            fort_i8_add(fort_i8_mul(fort_i8_add(kx, 1), nkz), kz), 1);
        cidx[i] = i;
    }
    sort_keys(np, ckey, cidx);

    /* particles per cell */
    nmax = 0;
    imax = 1;
    ia = 1;
    while (ia <= np) {
        ie = ia;
        while (ie < np) {
            if (ckey[ie + 1] != ckey[ia])
                break;
            ie = ie + 1;
        }
        if (ie - ia + 1 > nmax) {
            nmax = ie - ia + 1;
            imax = cidx[ia];
        }
        ia = ie + 1;
    }
    gen_log_list(g, "cic", " position check: at most ", nmax,
                 " particles in one 2h cell");
    if (nmax > 50)
        return gen_fail(g, MSPH_EINPUT, g->ln_coefh,
                        "smoothing-length coefficient",
                        "%s particles in one 2h cell (near x = %s, z = %s): "
                        "more than 50 is a legacy stop; reduce the "
                        "coefficient or remove duplicate particles",
                        fmt_int(nmax).s, fmt_real((float)xp[imax]).s,
                        fmt_real((float)zp[imax]).s);

    /* close pairs: same cell, then E, N, NE, SE */
    koff[0] = 0;
    koff[1] = nkz;
    koff[2] = 1;
    koff[3] = fort_i8_add(nkz, 1);
    koff[4] = fort_i8_add(nkz, -1);
    nclose = 0;
    ncrash = 0;
    for (jc = 1; jc <= np; jc++) {
        i = cidx[jc];
        key = ckey[jc];
        for (ioff = 0; ioff <= 4; ioff++) {
            int64_t kwant = fort_i8_add(key, koff[ioff]);
            if (ioff == 0) {
                ja = jc + 1;
                je = np;
            } else {
                ja = ifind(np, ckey, kwant);
                je = np;
            }
            for (n = ja; n <= je; n++) {
                if (ckey[n] != kwant)
                    break;
                j = cidx[n];
                adx = fabs(xp[i] - xp[j]);
                adz = fabs(zp[i] - zp[j]);
                if (adx < 0.1f * g->dx && adz < 0.1f * g->dz) {
                    int lo = i < j ? i : j, hi = i > j ? i : j;
                    nclose = nclose + 1;
                    if (nclose <= 20)
                        gen_log_list(g, "ciicc", " particles ", lo, hi,
                                     " are closer than the ", "threshold");
                    if (adx < 0.01f * g->dx && adz < 0.01f * g->dz &&
                        (g->IBC == 2 || i > g->nb || j > g->nb)) {
                        ncrash = ncrash + 1;
                        if (ncrash <= 20)
                            gen_log_list(g, "ciicc", " particles ", lo, hi,
                                         " will cause the ", "code to crash");
                    }
                }
            }
        }
    }
    if (nclose > 0)
        gen_log_list(g, "cicic", " WARNING: ", nclose,
                     " pairs closer than 0.1 dx and 0.1 dz (", ncrash,
                     " nearly coincident)");
    return MSPH_OK;
}
