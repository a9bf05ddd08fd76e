/* forces_gather_2d.c -- the force pass of the fast mode in gather form
 * (forces_gather_2d.h; the physics of spec algorithm.md 5.4, 5.5, 17.2,
 * 17.5 steps 1-14, 17.7 with dynamic boundaries, IBC = 2).
 *
 * Each evaluation copies what the pairs read into structure-of-arrays
 * order by cell (cell 1..nct, in a cell its boundary list, then its
 * fluid list: the lists of divide_2d), so that the three cells of a row
 * of the 3x3 block around a cell are one contiguous range.  Every
 * particle i then sums, over those ranges, its own side of each pair
 * (i, j) the legacy visits (fluid-fluid and boundary-fluid pairs with
 * 1e-18 < r^2 < 4h^2; spec 5.2): with dx = x_i - x_j and du = u_i - u_j
 * each term of 17.5 for j is the term for i with i and j exchanged, so
 * one formula serves both sides and every pair is computed twice, once
 * for each particle, and nothing is scattered.  The SIMD lanes are the
 * particles of a cell, GATHER_LANES at a time, all against one j of the
 * block at a time (single precision, masked by the pair conditions); the
 * cells are shared among the threads, and each particle's sum is formed
 * by one thread in a fixed order, so the bytes do not depend on the
 * thread count.  The arithmetic is reordered (the pressure and artificial
 * viscosity terms combined, products with reciprocals, FMA), which the
 * rounding envelope judges (docs/performance.md). */
#include "forces_gather_2d.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sph_pass.h"

/* the kernels (i_kernel) and viscosities (i_viscos) implemented here */
enum { GK_GAUSSIAN = 1, GK_QUADRATIC = 2, GK_CUBIC = 3, GK_WENDLAND = 5 };
enum { GV_ARTIFICIAL = 1, GV_LAMINAR = 2 };
/* 1: the Gaussian kernel takes the gather pass too (forces_gather_supported) */
enum { GATHER_GAUSSIAN = 0 };
/* the pair conditions of the legacy visits (cell_visit.h) */
static const float GATHER_RR2_MIN = 1.e-18f;
/* the alignment of the SoA arrays */
enum { GATHER_ALIGN = 64 };
/* the particles computed together, one per SIMD lane (the floats of the
 * widest vector, AVX-512) */
enum { GATHER_LANES = 16 };
/* the squared reach of the box test of gather_lanes, in units of 4h^2: a
 * little more than 1, so that rounding keeps every j with a pair r^2 <
 * 4h^2 (the lanes test r^2 itself) */
static const float GATHER_REACH = 1.001f;
/* the position of the padding particles: out of reach of every particle */
static const xz_t GATHER_FAR = (xz_t)1.e15;

/* per-particle copies of what the pairs read */
struct gather_arrays {
    xz_t *x, *z;
    float *u, *w, *rho, *cs, *pr, *pm;
    float *rt; /* tensile R = 0.01 p/rho^2 (p > 0) or 0.2 |p/rho^2|; 0 when off */
    float *fl; /* 1 fluid, 0 boundary */
};

/* the particles of the cell lists in cell order */
struct gather_soa {
    struct gather_arrays a;
    int *idx;    /* sorted index -> particle index */
    int *cstart; /* cell c holds cstart[c] .. cstart[c + 1] - 1 */
};

/* the constants of the pair terms */
struct gather_par {
    float oh, fourh2, hh, eta2, h, od_w, visc;
    float a2, a24, c1, c2, d1, b1, e1, f1, awen, bwen;
};

/* what the cell loop needs */
struct gather_ctx {
    struct gather_soa g;
    struct gather_par k;
    int ncx, ncz;
    int periodic;  /* x-periodic: the block wraps round in x */
    xz_t period;   /* the container's width, x_max - x_min (spec 12) */
    float *ax, *az, *ar, *ae, *xc, *zc;
};

/* a range j0..j1-1 of the sorted arrays, its particles seen at x + shift
 * (the images across the x-periodic boundary) */
struct gather_seg {
    int j0, j1;
    xz_t shift;
};

/* the most segments of a block: three rows of a wrapped and a plain range
 * (or a plain range and a wrapped one) */
enum { GATHER_SEGS = 6 };

int forces_gather_supported(const struct sph_state *s)
{
    /* MSPH_FAST_GATHER=0 keeps the generic visits (tests compare the two) */
    const char *env = getenv("MSPH_FAST_GATHER");
    if (env != NULL && strcmp(env, "0") == 0)
        return 0;
    const struct sph_indat_i *ii = s->ii;
    int k = ii->i_kernel;
    int snapshot_vort = s->si->iSnapshot == 1 && ii->i_vort == 1;
    return ii->IBC == 2 && s->fi->num_FB == 0 &&
           ii->i_kernelcorrection == SPH_KERCOR_NONE &&
           ii->iRiemannSolver == 0 &&
           (ii->i_viscos == GV_ARTIFICIAL || ii->i_viscos == GV_LAMINAR) &&
           /* the Gaussian's expf keeps the lanes scalar: slower than the
            * generic visits (W7: 4.0 s against 2.6 s), so not taken until
            * a vector exponential is there (its copy is kept: W7 agrees) */
           (k == GK_QUADRATIC || k == GK_CUBIC || k == GK_WENDLAND ||
            (k == GK_GAUSSIAN && GATHER_GAUSSIAN)) &&
           (ii->i_periodicOBs[0] != 1 || s->gi->ncx >= 3) &&
           s->mi->i_visc_phases != 1 &&
           !snapshot_vort;
}

/* kernel W and F = (1/r) dW/dr at r^2 = rr2 (spec 3, 17.2; reordered:
 * q = r (1/h), one reciprocal of r) */
static inline __attribute__((always_inline)) void
gather_kernel(const struct gather_par *k, int kernel, float rr2, float *fac,
              float *wab)
{
    float rad = sqrtf(rr2);
    float orad = 1.0f / rad;
    float qq = rad * k->oh;
    if (kernel == GK_WENDLAND) {
        float t = 1.0f - 0.5f * qq;
        float t3 = t * t * t;
        *wab = k->awen * (2.0f * qq + 1.0f) * (t3 * t);
        *fac = k->bwen * qq * t3 * orad;
    } else if (kernel == GK_CUBIC) {
        float tmq = 2.0f - qq;
        float tm2 = tmq * tmq;
        float q2 = qq * qq;
        float q3 = q2 * qq;
        int outer = rr2 > k->hh;
        *wab = outer ? k->a24 * tm2 * tmq
                     : k->a2 * (1.0f - 1.5f * q2 + 0.75f * q3);
        *fac = (outer ? k->c2 * tm2 : k->c1 * qq + k->d1 * q2) * orad;
    } else if (kernel == GK_QUADRATIC) {
        *wab = k->b1 * (0.25f * qq * qq - qq + 1.0f);
        *fac = k->e1 * (0.5f * qq - 1.0f) * orad;
    } else {
        float ex = expf(-(qq * qq));
        *wab = k->a2 * ex;
        *fac = k->f1 * qq * ex * orad;
    }
}

/* what a particle sums over its pairs; vm: the viscous monitor's maximum */
struct gather_acc {
    float ax, az, ar, ae, xc, zc, vm;
};

/* one particle's values as the pair terms read them */
struct gather_pt {
    xz_t x, z;
    float u, w, rho, cs, pr, pm, rt, fl;
};

/* i's side of the pair (i, j), added to a (spec 17.5 steps 1-14, 17.7,
 * reordered): every term carries m_j, which the mask zeroes when the
 * legacy does not visit the pair; wrap: j is an image across the
 * x-periodic boundary */
static inline __attribute__((always_inline)) void
gather_pair(const struct gather_par *k, int kernel, int visc,
            const struct gather_pt *pi, const struct gather_pt *pj, int wrap,
            struct gather_acc *a)
{
    xz_t dxx = pi->x - pj->x, dzx = pi->z - pj->z;
    /* across the x-periodic boundary the separation is rounded to single
     * also in double-XZ runs (spec 1.2, 17.9) */
    if (wrap)
        dxx = (xz_t)(float)dxx;
    float rr2 = (float)(dxx * dxx + dzx * dzx);
    float drx = (float)dxx, drz = (float)dzx;
    int ok = (rr2 < k->fourh2) & (rr2 > GATHER_RR2_MIN) & (pi->fl + pj->fl > 0.5f);
    float mj = ok ? pj->pm : 0.0f;
    /* a harmless separation for the lanes that are not pairs */
    float r2 = ok ? rr2 : k->hh;
    float fac, wab;
    gather_kernel(k, kernel, r2, &fac, &wab);
    float frx = fac * drx, frz = fac * drz;
    float dux = pi->u - pj->u, dwz = pi->w - pj->w;
    float robar = 2.0f / (pi->rho + pj->rho);
    float dot = drx * dux + drz * dwz;
    float ore = 1.0f / (r2 + k->eta2);
    float vdt = ok ? dot * ore : -INFINITY;
    a->vm = a->vm > vdt ? a->vm : vdt;
    float fw = wab * k->od_w;
    fw = fw * fw;
    fw = fw * fw;
    float pmp = pi->pr + pj->pr + (pi->rt + pj->rt) * fw;
    float dvgw = dux * frx + dwz * frz;
    float term;
    if (visc == GV_ARTIFICIAL) {
        /* Pi = -(alpha cbar mu)/rhobar with 1/rhobar = robar */
        float cbar = 0.5f * (pi->cs + pj->cs);
        float amu = k->h * dot * ore;
        float piv = dot <= 0.0f ? -(k->visc * cbar * amu * robar) : 0.0f;
        float fp = pmp + piv;
        term = 0.5f * piv * dvgw;
        a->ax -= mj * fp * frx;
        a->az -= mj * fp * frz;
    } else {
        float kl = 2.0f * k->visc * robar * ((drx * frx + drz * frz) * ore);
        term = -(0.5f * kl * (dux * dux + dwz * dwz));
        a->ax += mj * (kl * dux - pmp * frx);
        a->az += mj * (kl * dwz - pmp * frz);
    }
    a->ae += mj * (0.5f * pmp * dvgw + term);
    a->ar += mj * dvgw;
    float sx = mj * wab * robar;
    a->xc -= dux * sx;
    a->zc -= dwz * sx;
}

static inline __attribute__((always_inline)) struct gather_pt
gather_at(const struct gather_arrays *a, int j)
{
    struct gather_pt p = {a->x[j],  a->z[j],  a->u[j],  a->w[j], a->rho[j],
                          a->cs[j], a->pr[j], a->pm[j], a->rt[j], a->fl[j]};
    return p;
}

/* the sums of GATHER_LANES particles, lane by lane */
struct gather_lanes {
    float ax[GATHER_LANES], az[GATHER_LANES], ar[GATHER_LANES],
        ae[GATHER_LANES], xc[GATHER_LANES], zc[GATHER_LANES],
        vm[GATHER_LANES];
};

/* the sums of the particles i0..i0+GATHER_LANES-1 of the sorted arrays g
 * (one per lane, the first ni of them wanted) over the particles of the
 * segments seg[0..ns-1], in this order, into o; a j out of reach
 * of the box around the wanted i (and a boundary j when they are all
 * boundary particles) is skipped: the lanes would mask all its pairs */
static inline __attribute__((always_inline)) void
gather_lanes(const struct gather_ctx *x, const struct gather_seg *seg, int ns,
             int kernel, int visc, const struct gather_arrays *g, int i0,
             int ni, struct gather_lanes *restrict o)
{
    for (int l = 0; l < GATHER_LANES; l++) {
        o->ax[l] = o->az[l] = o->ar[l] = o->ae[l] = o->xc[l] = o->zc[l] = 0.0f;
        o->vm[l] = -INFINITY;
    }
    /* i's values: the lanes' own copies, which no store can change */
    struct gather_lanes_pt {
        xz_t x[GATHER_LANES], z[GATHER_LANES];
        float u[GATHER_LANES], w[GATHER_LANES], rho[GATHER_LANES],
            cs[GATHER_LANES], pr[GATHER_LANES], pm[GATHER_LANES],
            rt[GATHER_LANES], fl[GATHER_LANES];
    } q;
    for (int l = 0; l < GATHER_LANES; l++) {
        struct gather_pt p = gather_at(g, i0 + l);
        q.x[l] = p.x;
        q.z[l] = p.z;
        q.u[l] = p.u;
        q.w[l] = p.w;
        q.rho[l] = p.rho;
        q.cs[l] = p.cs;
        q.pr[l] = p.pr;
        q.pm[l] = p.pm;
        q.rt[l] = p.rt;
        q.fl[l] = p.fl;
    }
    xz_t xlo = q.x[0], xhi = q.x[0], zlo = q.z[0], zhi = q.z[0];
    float fluid = 0.0f;
    for (int l = 0; l < ni && l < GATHER_LANES; l++) {
        xlo = q.x[l] < xlo ? q.x[l] : xlo;
        xhi = q.x[l] > xhi ? q.x[l] : xhi;
        zlo = q.z[l] < zlo ? q.z[l] : zlo;
        zhi = q.z[l] > zhi ? q.z[l] : zhi;
        fluid = fluid + q.fl[l];
    }
    const struct gather_par k = x->k;
    xz_t reach2 = (xz_t)(k.fourh2 * GATHER_REACH);
    for (int r = 0; r < ns; r++)
    for (int j = seg[r].j0; j < seg[r].j1; j++) {
        struct gather_pt pj = gather_at(g, j);
        pj.x = pj.x + seg[r].shift;
        int wrap = seg[r].shift != 0;
        xz_t ex = pj.x < xlo ? xlo - pj.x : pj.x > xhi ? pj.x - xhi : 0;
        xz_t ez = pj.z < zlo ? zlo - pj.z : pj.z > zhi ? pj.z - zhi : 0;
        if (ex * ex + ez * ez >= reach2 || (fluid == 0.0f && pj.fl == 0.0f))
            continue;
#pragma omp simd
        for (int l = 0; l < GATHER_LANES; l++) {
            struct gather_pt pi = {q.x[l],  q.z[l],  q.u[l],  q.w[l],  q.rho[l],
                                   q.cs[l], q.pr[l], q.pm[l], q.rt[l], q.fl[l]};
            struct gather_acc a = {o->ax[l], o->az[l], o->ar[l], o->ae[l],
                                   o->xc[l], o->zc[l], o->vm[l]};
            gather_pair(&k, kernel, visc, &pi, &pj, wrap, &a);
            o->ax[l] = a.ax;
            o->az[l] = a.az;
            o->ar[l] = a.ar;
            o->ae[l] = a.ae;
            o->xc[l] = a.xc;
            o->zc[l] = a.zc;
            o->vm[l] = a.vm;
        }
    }
}

/* element d of b: a boundary particle of no mass, far from everything
 * (the padding after the last particle) */
static inline void gather_pad(struct gather_arrays *b, int d)
{
    b->x[d] = GATHER_FAR;
    b->z[d] = GATHER_FAR;
    b->u[d] = b->w[d] = 0.0f;
    b->rho[d] = 1.0f;
    b->cs[d] = b->pr[d] = b->pm[d] = b->rt[d] = b->fl[d] = 0.0f;
}

/* the segments of the 3x3 block of cells around cell c, rows bottom
 * first, each row's cells one range of the sorted arrays; with
 * x-periodicity the first column's west neighbour is the last column
 * (before the row's range, its images at x - period) and the last
 * column's east neighbour the first (after it, at x + period; spec 12);
 * returns the number of segments */
static int gather_segs(const struct gather_ctx *x, int c,
                       struct gather_seg *seg)
{
    const struct gather_soa *g = &x->g;
    int ncx = x->ncx, ncz = x->ncz;
    int lx = (c - 1) % ncx + 1, lz = (c - 1) / ncx + 1;
    int clo = lx > 1 ? -1 : 0, chi = lx < ncx ? 1 : 0;
    int ns = 0;
    for (int dz = -1; dz <= 1; dz++) {
        if (lz + dz < 1 || lz + dz > ncz)
            continue;
        int cc = c + dz * ncx;
        int first = cc - lx + 1, last = first + ncx - 1;
        if (x->periodic && lx == 1)
            seg[ns++] = (struct gather_seg){g->cstart[last], g->cstart[last + 1],
                                            -x->period};
        seg[ns++] = (struct gather_seg){g->cstart[cc + clo],
                                        g->cstart[cc + chi + 1], 0};
        if (x->periodic && lx == ncx)
            seg[ns++] = (struct gather_seg){g->cstart[first],
                                            g->cstart[first + 1], x->period};
    }
    return ns;
}

/* the particles of cell c, GATHER_LANES at a time (one per lane), over
 * the segments of the 3x3 block of cells around c */
static inline __attribute__((always_inline)) void
gather_cell_body(const struct gather_ctx *x, int c, int kernel, int visc,
                 float *vmax)
{
    const struct gather_soa *g = &x->g;
    struct gather_seg seg[GATHER_SEGS];
    int ns = gather_segs(x, c, seg);
    struct gather_lanes o;
    for (int i0 = g->cstart[c]; i0 < g->cstart[c + 1]; i0 += GATHER_LANES) {
        int ni = g->cstart[c + 1] - i0;
        gather_lanes(x, seg, ns, kernel, visc, &g->a, i0, ni, &o);
        for (int l = 0; l < GATHER_LANES && l < ni; l++) {
            int p = g->idx[i0 + l];
            x->ax[p] += o.ax[l];
            x->az[p] += o.az[l];
            x->ar[p] += o.ar[l];
            x->ae[p] += o.ae[l];
            x->xc[p] += o.xc[l];
            x->zc[p] += o.zc[l];
            *vmax = o.vm[l] > *vmax ? o.vm[l] : *vmax;
        }
    }
}

/* cell c with the copy of the loop compiled for the run's kernel and
 * viscosity */
static void gather_cell(const struct gather_ctx *x, int kernel, int visc,
                        int c, float *vmax)
{
    int art = visc == GV_ARTIFICIAL;
    switch (kernel) {
    case GK_WENDLAND:
        art ? gather_cell_body(x, c, GK_WENDLAND, GV_ARTIFICIAL, vmax)
            : gather_cell_body(x, c, GK_WENDLAND, GV_LAMINAR, vmax);
        break;
    case GK_CUBIC:
        art ? gather_cell_body(x, c, GK_CUBIC, GV_ARTIFICIAL, vmax)
            : gather_cell_body(x, c, GK_CUBIC, GV_LAMINAR, vmax);
        break;
    case GK_QUADRATIC:
        art ? gather_cell_body(x, c, GK_QUADRATIC, GV_ARTIFICIAL, vmax)
            : gather_cell_body(x, c, GK_QUADRATIC, GV_LAMINAR, vmax);
        break;
    default:
        art ? gather_cell_body(x, c, GK_GAUSSIAN, GV_ARTIFICIAL, vmax)
            : gather_cell_body(x, c, GK_GAUSSIAN, GV_LAMINAR, vmax);
        break;
    }
}

/* bytes of n elements of size sz, rounded up to the alignment */
static size_t gather_round(size_t n, size_t sz)
{
    return (n * sz + GATHER_ALIGN - 1) / GATHER_ALIGN * GATHER_ALIGN;
}

static size_t gather_arrays_bytes(int n)
{
    return 2 * gather_round((size_t)n, sizeof(xz_t)) +
           8 * gather_round((size_t)n, sizeof(float));
}

/* a's arrays for n elements from q (aligned); returns the end */
static char *gather_arrays_place(struct gather_arrays *a, char *q, int n)
{
    size_t nx = gather_round((size_t)n, sizeof(xz_t));
    size_t nf = gather_round((size_t)n, sizeof(float));
    a->x = (xz_t *)q;
    a->z = (xz_t *)(q + nx);
    q += 2 * nx;
    float **fa[] = {&a->u, &a->w, &a->rho, &a->cs, &a->pr, &a->pm, &a->rt, &a->fl};
    for (size_t k = 0; k < sizeof fa / sizeof fa[0]; k++, q += nf)
        *fa[k] = (float *)q;
    return q;
}

/* room for n sorted particles and nct cells in one aligned allocation
 * (returned; NULL: no memory) */
static void *gather_alloc(struct gather_soa *g, int n, int nct)
{
    size_t bytes = gather_arrays_bytes(n) + gather_round((size_t)n, sizeof(int)) +
                   gather_round((size_t)nct + 2, sizeof(int));
    char *b = aligned_alloc(GATHER_ALIGN, bytes);
    if (b == NULL)
        return NULL;
    char *q = gather_arrays_place(&g->a, b, n);
    g->idx = (int *)q;
    g->cstart = (int *)(q + gather_round((size_t)n, sizeof(int)));
    return b;
}

/* copies the listed particles in cell order (boundary, then fluid), the
 * cells shared among nthr threads */
static void gather_fill(const struct sph_state *s, struct gather_soa *g,
                        int tensile, int nthr)
{
    struct gather_arrays *a = &g->a;
    int nct = s->gi->nct, n = 0;
    for (int c = 1; c <= nct; c++) {
        g->cstart[c] = n;
        n += *sph_nc(s, c, 1) + *sph_nc(s, c, 2);
    }
    g->cstart[nct + 1] = n;
    for (int d = n; d < n + GATHER_LANES; d++)
        gather_pad(a, d);
#pragma omp parallel for schedule(static) num_threads(nthr)
    for (int c = 1; c <= nct; c++) {
        int d = g->cstart[c];
        for (int kind = 1; kind <= 2; kind++) {
            const int *list = sph_cell_list(s, c, kind);
            int nk = *sph_nc(s, c, kind);
            for (int m = 1; m <= nk; m++, d++) {
                int p = list[m];
                g->idx[d] = p;
                a->x[d] = s->xp[p];
                a->z[d] = s->zp[p];
                a->u[d] = s->up[p];
                a->w[d] = s->wp[p];
                a->rho[d] = s->rhop[p];
                a->cs[d] = s->cs[p];
                a->pr[d] = s->pr[p];
                a->pm[d] = s->pm[p];
                a->rt[d] = !tensile      ? 0.0f
                           : s->p[p] > 0 ? 0.01f * s->pr[p]
                                         : 0.2f * fabsf(s->pr[p]);
                a->fl[d] = kind == 2 ? 1.0f : 0.0f;
            }
        }
    }
}

int forces_gather_2d(struct sph_state *s)
{
    int nct = s->gi->nct, n = 0;
    for (int c = 1; c <= nct; c++)
        n += *sph_nc(s, c, 1) + *sph_nc(s, c, 2);
    int nthr = s->threads > 1 ? s->threads : 1;
    struct gather_ctx x = {
        .ncx = s->gi->ncx,
        .ncz = s->gi->ncz,
        .periodic = s->ii->i_periodicOBs[0] == 1,
        .period = (xz_t)(s->gd->xmax_container_double -
                         s->gd->xmin_container_double),
        .ax = s->ax,
        .az = s->az,
        .ar = s->ar,
        .ae = s->aTE,
        .xc = s->xcor,
        .zc = s->zcor,
    };
    /* the lanes of a cell's last particles read up to GATHER_LANES - 1
     * past the end: padding */
    void *block = gather_alloc(&x.g, n + GATHER_LANES, nct);
    if (block == NULL)
        return MSPH_ENOMEM;
    const struct sph_const_r *cr = s->cr;
    x.k = (struct gather_par){
        .oh = 1.0f / s->ir->h, .fourh2 = cr->fourh2, .hh = cr->hh,
        .eta2 = cr->eta2, .h = s->ir->h, .od_w = cr->od_Wdeltap,
        .visc = s->mr->visc_pair, .a2 = cr->a2, .a24 = cr->a24,
        .c1 = cr->c1, .c2 = cr->c2, .d1 = cr->d1, .b1 = cr->b1,
        .e1 = cr->e1, .f1 = cr->f1, .awen = cr->Awen, .bwen = cr->Bwen};
    int tensile = s->ci->i_tensile == 1;
    if (!tensile)
        x.k.od_w = 0.0f;
    gather_fill(s, &x.g, tensile, nthr);

    int kernel = s->ii->i_kernel, visc = s->ii->i_viscos;
    float vmax = -INFINITY;
#pragma omp parallel for schedule(dynamic, 4) num_threads(nthr) \
    reduction(max : vmax)
    for (int c = 1; c <= nct; c++)
        if (x.g.cstart[c + 1] > x.g.cstart[c])
            gather_cell(&x, kernel, visc, c, &vmax);
    s->sr->visc_dt = vmax > s->sr->visc_dt ? vmax : s->sr->visc_dt;
    free(block);
    return MSPH_OK;
}
