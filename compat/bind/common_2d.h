/* common_2d.h -- legacy_f's COMMON blocks (legacy_f/common.2D) as C sees
 * them, for hybrid builds.  The scalar blocks are the structs of
 * sph_blocks.h; the array blocks follow, each made from its list in
 * src_c/state/sph_fields.h (the meaning and unit of every member are
 * there), member for member, with the same index ranges (from 0) and
 * Fortran's column-major layout written as C arrays with the indices
 * reversed:
 *   nc(0:nct_max, 2)                    -> nc[kind-1][c]
 *   ibox(0:nplink_max, 0:nct_max, 2)    -> ibox[kind-1][c][k]
 *   A_MLS(6, 0:npar)                    -> A_MLS[i][k-1]
 * tests/test_state_table.sh checks the table against common.2D (members,
 * types, ranges, offsets); tests/test_c_units.sh (common_layout) writes
 * values from Fortran and reads them back through this description.
 * Kind-dependent (positions are xz_t). */
#ifndef MSPH_COMMON_2D_H
#define MSPH_COMMON_2D_H

#include "fortran_names.h"
#include "sph_blocks.h"
#include "xz_kind.h"

struct common_part_xz {
    SPH_PART_XZ(SPH_MEMBER)
};

struct common_part_r {
    SPH_PART_R(SPH_MEMBER)
};

struct common_part_sps {
    SPH_PART_SPS(SPH_MEMBER)
};

struct common_part_filter {
    SPH_PART_FILTER(SPH_MEMBER)
};

struct common_part_dump {
    SPH_PART_DUMP(SPH_MEMBER)
};

struct common_part_bc {
    SPH_PART_BC(SPH_MEMBER)
};

struct common_part_i {
    SPH_PART_I(SPH_MEMBER)
};

struct common_cells {
    SPH_CELLS(SPH_MEMBER)
};

struct common_msph_pi {
    SPH_MSPH_PI(SPH_MEMBER)
};

struct common_msph_pr {
    SPH_MSPH_PR(SPH_MEMBER)
};

struct common_objects_nb {
    SPH_OBJECTS_NB(SPH_MEMBER)
};

struct common_bodies_xz {
    SPH_BODIES_XZ(SPH_MEMBER)
};

struct common_bodies_nb {
    SPH_BODIES_NB(SPH_MEMBER)
};

struct common_riemann_r {
    SPH_RIEMANN_R(SPH_MEMBER)
};

struct common_kercor_r {
    SPH_KERCOR_R(SPH_MEMBER)
};

/* the COMMON blocks themselves: extern struct sph_indat_i indat_i_; ...
 * extern struct common_part_xz part_xz_; ... (every block of SPH_BLOCKS) */
#define COMMON_EXTERN_SCALAR(block, member, LIST)                              \
    extern struct sph_##block FORTRAN_NAME(block);
#define COMMON_EXTERN_ARRAY(block, LIST)                                       \
    extern struct common_##block FORTRAN_NAME(block);
SPH_BLOCKS(COMMON_EXTERN_SCALAR, COMMON_EXTERN_ARRAY)

#endif /* MSPH_COMMON_2D_H */
