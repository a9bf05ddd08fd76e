/* sph_blocks.h -- the scalar parts of the solver's shared state: one C
 * struct per scalar COMMON block of legacy_f/common.2D, made from the
 * block's list in sph_fields.h, member for member in the same order and
 * with the same types and names, so that a struct can be laid over its
 * COMMON block (compat/bind/common_2d.h) and the C modules read like their
 * Fortran twins (s->ii->np is np of /indat_i/).  The meaning and unit of
 * every member are in sph_fields.h.  Kind-independent (no positions here). */
#ifndef MSPH_SPH_BLOCKS_H
#define MSPH_SPH_BLOCKS_H

#include "sph_fields.h"

struct sph_indat_i { /* COMMON /indat_i/ */
    SPH_INDAT_I(SPH_MEMBER)
};

struct sph_indat_r { /* COMMON /indat_r/ */
    SPH_INDAT_R(SPH_MEMBER)
};

struct sph_const_i { /* COMMON /const_i/ */
    SPH_CONST_I(SPH_MEMBER)
};

struct sph_const_r { /* COMMON /const_r/ */
    SPH_CONST_R(SPH_MEMBER)
};

struct sph_grid_i { /* COMMON /grid_i/ */
    SPH_GRID_I(SPH_MEMBER)
};

struct sph_grid_r { /* COMMON /grid_r/ */
    SPH_GRID_R(SPH_MEMBER)
};

struct sph_grid_d { /* COMMON /grid_d/ */
    SPH_GRID_D(SPH_MEMBER)
};

struct sph_step_i { /* COMMON /step_i/ */
    SPH_STEP_I(SPH_MEMBER)
};

struct sph_step_r { /* COMMON /step_r/ */
    SPH_STEP_R(SPH_MEMBER)
};

struct sph_msph_i { /* COMMON /msph_i/ (Micro-SPH) */
    SPH_MSPH_I(SPH_MEMBER)
};

struct sph_msph_r { /* COMMON /msph_r/ (Micro-SPH) */
    SPH_MSPH_R(SPH_MEMBER)
};

struct sph_dumps { /* COMMON /dumps/ */
    SPH_DUMPS(SPH_MEMBER)
};

struct sph_objects_i { /* COMMON /objects_i/ (gate, wavemaker) */
    SPH_OBJECTS_I(SPH_MEMBER)
};

struct sph_objects_r { /* COMMON /objects_r/ (gate, wavemaker) */
    SPH_OBJECTS_R(SPH_MEMBER)
};

struct sph_bodies_i { /* COMMON /bodies_i/ (floating bodies, wedge) */
    SPH_BODIES_I(SPH_MEMBER)
};

struct sph_bodies_r { /* COMMON /bodies_r/ (floating bodies, wedge) */
    SPH_BODIES_R(SPH_MEMBER)
};

#endif /* MSPH_SPH_BLOCKS_H */
