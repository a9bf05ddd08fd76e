/* sph_combo.h -- the run constants a pair loop is compiled for: the
 * kernel (i_kernel, spec algorithm.md 3), the viscosity (i_viscos, 5.5)
 * and the kernel correction (i_kernelcorrection,
 * riemann-and-corrections.md 2, 3), and the one place that turns the run's
 * values into constants of an inlined visit (docs/performance.md "Exact
 * mode per combination").  A visit module writes its visit once, as an
 * always_inline body over a combination; sph_combo_forces or
 * sph_combo_kernel selects, once per visit call, the copy of that body
 * compiled for the run's combination (nested switches on the run's
 * values, each case passing constants that GCC propagates into the body
 * and the pair function it inlines, as cell_visit.h relies on for the
 * pair function itself).  The arithmetic of every copy is the one of the
 * generic code: only the tests of run constants are decided at compile
 * time. */
#ifndef MSPH_SPH_COMBO_H
#define MSPH_SPH_COMBO_H

#include "sph_pass.h"
#include "sph_state.h"

/* a combination of run constants (the deck's numbers) */
struct sph_combo {
    int kernel; /* 5 Wendland, 3 cubic, 2 quadratic, 1 Gaussian (the
                   default of kernel_2d for any other i_kernel) */
    int viscos; /* 1 artificial, 2 laminar, 3 laminar + SPS (the default
                   of viscosity_2d for any other i_viscos) */
    int kercor; /* enum sph_kercor */
};

/* the arguments of one visit call (the cells and kinds of celij_* and
 * self_*: j1, j2, kind_p1, ini_kind_p2, lx2, and the MLS step ipass of
 * pre_celij/pre_self_mls_2d; unused ones are 0) */
struct sph_cells {
    int j1, j2, kind_p1, ini_kind_p2, lx2, ipass;
};

struct sph_visit_acc;

/* the kernel corrections a visit is compiled for: every one, or those the
 * start-up checks allow with it (read_bodies_2d refuses KGC with floating
 * bodies, check_riemann_2d every correction with a Riemann solver); a
 * run's correction outside the set (refused before any visit) would get
 * the copy without correction */
enum sph_combo_kercors {
    SPH_COMBO_KERCOR_ALL,   /* none, KC, KGC */
    SPH_COMBO_KERCOR_NOKGC, /* none, KC */
    SPH_COMBO_KERCOR_NONE   /* none */
};

/* a visit module's visit, compiled per combination c */
typedef void (*sph_combo_body)(struct sph_state *s, struct sph_visit_acc *acc,
                               const struct sph_cells *v, struct sph_combo c);

/* the run's combination as variables (for the callers that need no copy
 * of their own) */
static inline struct sph_combo sph_combo_of_run(const struct sph_state *s)
{
    struct sph_combo c = {s->ii->i_kernel, s->ii->i_viscos,
                          s->ii->i_kernelcorrection};
    return c;
}

/* the third level: the kernel correction */
static inline __attribute__((always_inline)) void
sph_combo_kercor(struct sph_state *s, struct sph_visit_acc *acc,
                 const struct sph_cells *v, sph_combo_body body,
                 enum sph_combo_kercors set, int kernel, int viscos)
{
    int kcor = s->ii->i_kernelcorrection;
    if (kcor == SPH_KERCOR_KGC && set == SPH_COMBO_KERCOR_ALL)
        body(s, acc, v, (struct sph_combo){kernel, viscos, SPH_KERCOR_KGC});
    else if (kcor == SPH_KERCOR_KC && set != SPH_COMBO_KERCOR_NONE)
        body(s, acc, v, (struct sph_combo){kernel, viscos, SPH_KERCOR_KC});
    else
        body(s, acc, v, (struct sph_combo){kernel, viscos, SPH_KERCOR_NONE});
}

/* the second level: the viscosity */
static inline __attribute__((always_inline)) void
sph_combo_viscos(struct sph_state *s, struct sph_visit_acc *acc,
                 const struct sph_cells *v, sph_combo_body body,
                 enum sph_combo_kercors set, int kernel)
{
    switch (s->ii->i_viscos) {
    case 1:
        sph_combo_kercor(s, acc, v, body, set, kernel, 1);
        break;
    case 2:
        sph_combo_kercor(s, acc, v, body, set, kernel, 2);
        break;
    default:
        sph_combo_kercor(s, acc, v, body, set, kernel, 3);
        break;
    }
}

/* a force visit: body compiled for every kernel, viscosity and kernel
 * correction of set, the run's copy called */
static inline __attribute__((always_inline)) void
sph_combo_forces(struct sph_state *s, struct sph_visit_acc *acc,
                 const struct sph_cells *v, sph_combo_body body,
                 enum sph_combo_kercors set)
{
    switch (s->ii->i_kernel) {
    case 5:
        sph_combo_viscos(s, acc, v, body, set, 5);
        break;
    case 3:
        sph_combo_viscos(s, acc, v, body, set, 3);
        break;
    case 2:
        sph_combo_viscos(s, acc, v, body, set, 2);
        break;
    default:
        sph_combo_viscos(s, acc, v, body, set, 1);
        break;
    }
}

/* a pass that evaluates only the kernel (filters, Micro-SPH, KGC matrix):
 * body compiled for every kernel; viscos and kercor are the run's, as
 * variables */
static inline __attribute__((always_inline)) void
sph_combo_kernel(struct sph_state *s, struct sph_visit_acc *acc,
                 const struct sph_cells *v, sph_combo_body body)
{
    struct sph_combo c = sph_combo_of_run(s);
    switch (s->ii->i_kernel) {
    case 5:
        c.kernel = 5;
        body(s, acc, v, c);
        break;
    case 3:
        c.kernel = 3;
        body(s, acc, v, c);
        break;
    case 2:
        c.kernel = 2;
        body(s, acc, v, c);
        break;
    default:
        c.kernel = 1;
        body(s, acc, v, c);
        break;
    }
}

#endif /* MSPH_SPH_COMBO_H */
