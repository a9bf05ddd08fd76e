/* sph_pass.h -- what a visit of the cell lists computes: the passes of
 * cell_pairs_2d, celij_2d and self_2d, by name, with the numbers of
 * legacy_f's iwhat (legacy_f/cell_pairs_2D.f; spec algorithm.md 5.2, 8,
 * microsph.md 2-3).  The modules' arguments stay int, the type of the
 * Fortran twins' iwhat. */
#ifndef MSPH_SPH_PASS_H
#define MSPH_SPH_PASS_H

enum sph_pass {
    SPH_PASS_FORCES = 1,      /* ac_2d: the force evaluation */
    SPH_PASS_SHEPARD = 2,     /* Shepard filter sums */
    SPH_PASS_MLS_MOMENTS = 3, /* MLS moment matrix */
    SPH_PASS_MLS_DENSITY = 4, /* MLS corrected density */
    SPH_PASS_COLOUR = 5,      /* Micro-SPH colour */
    SPH_PASS_NORMAL = 6,      /* colour gradient, the normal */
    SPH_PASS_CURVATURE = 7,   /* curvature sums */
    SPH_PASS_ADHESION = 8,    /* wall adhesion and fluid cohesion */
    SPH_PASS_KGC = 9,         /* ac_kgc_2d: the KGC matrix pass
                                 (riemann-and-corrections.md 3.1) */
    SPH_PASS_WALL = 10        /* wall_function: the Adami wall sums */
};

/* the kernel correction of the force pass (INDAT line 40,
 * riemann-and-corrections.md 2, 3): each force visit selects its pair
 * function by it once, so that the value is a constant of each inlined
 * pair loop and the loop without correction is the one it always was */
enum sph_kercor {
    SPH_KERCOR_NONE = 0, /* none */
    SPH_KERCOR_KC = 1,   /* kernel correction (of the XSPH term) */
    SPH_KERCOR_KGC = 2   /* kernel-gradient correction */
};

/* the passes over fluid pairs only: no boundary particle takes part, so
 * cell_pairs_2d skips pass A and the boundary partners */
static inline int sph_pass_fluid_only(int pass)
{
    return pass >= SPH_PASS_SHEPARD && pass <= SPH_PASS_CURVATURE;
}

/* the MLS step of an MLS pass (ipass of pre_celij_mls_2d: 1 moments,
 * 2 density) */
static inline int sph_pass_mls_step(int pass)
{
    return pass - SPH_PASS_MLS_MOMENTS + 1;
}

#endif /* MSPH_SPH_PASS_H */
