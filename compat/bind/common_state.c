/* common_state.c -- the state over the COMMON blocks (common_state.h). */
#include "common_state.h"

#include <stdio.h>
#include <stdlib.h>

#include "common_2d.h"

/* every pointer of the state into its COMMON block, from the table
 * (sph_fields.h): s.ii = &indat_i_, ...; s.xp = &part_xz_.xp[0], ...,
 * s.A_MLS = &part_filter_.A_MLS[0][0], ... */
#define POINT_SCALAR(block, member, LIST) s.member = &FORTRAN_NAME(block);
#define POINT_MEMBER(type, name, range, meaning, unit)                         \
    s.name = &blk->name SPH_FIRST_##range;
#define POINT_ARRAY(block, LIST)                                               \
    {                                                                          \
        struct common_##block *blk = &FORTRAN_NAME(block);                     \
        LIST(POINT_MEMBER)                                                     \
    }

struct sph_state *msph_common_state(void)
{
    static struct sph_state s;
    static int ready = 0;
    if (ready)
        return &s;
    SPH_BLOCKS(POINT_SCALAR, POINT_ARRAY)
    s.np_cap = NPAR;
    s.nb_cap = NB_MAX;
    s.nct_cap = NCT_MAX;
    s.nplink = NPLINK_MAX;
    s.dynamic = 0;
    ready = 1;
    return &s;
}

void msph_common_check(int status)
{
    if (status == MSPH_OK)
        return;
    char line[1024];
    msph_error_format(&msph_common_state()->err, "SPHYSICS_2D", line,
                      sizeof line);
    fflush(stdout);
    fprintf(stderr, "%s\n", line);
    exit(1);
}
