/* write_indat.c -- INDAT: 47 lines, one value per line, list-directed
 * (gfortran layout) except dx, dy, dz in ES13.7 (legacy_f/gen/
 * write_INDAT.f; spec file-formats.md 2.1, deck-format.md 6). */
#include <stdio.h>

#include "fortran_format.h"
#include "gen_write.h"

static void put_es13_7(FILE *f, double v)
{
    char s[14];
    fort_es13_7(v, s);
    fputs(s, f);
    fputc('\n', f);
}

int write_indat(struct gen_state *g)
{
    FILE *f;
    GEN_TRY(open_out(g, "INDAT", &f));
    put_list_int(f, g->i_kernel);
    put_list_int(f, g->i_algorithm);
    put_list_int(f, g->i_densityFilter);
    put_list_int(f, g->i_viscos);
    put_list_int(f, g->IBC);
    put_list_int(f, g->i_periodicOBs[0]);
    put_list_int(f, g->i_periodicOBs[1]);
    put_list_int(f, g->i_periodicOBs[2]);
    put_list_int(f, g->lattice);
    put_list_int(f, g->i_EoS);
    put_list_real4(f, g->h_SWL);
    put_list_real4(f, g->B);
    put_list_real4(f, g->gamma);
    put_list_real4(f, g->coef);
    put_list_real4(f, g->eps);
    put_list_real4(f, g->rho0);
    put_list_real4(f, g->viscos_val);
    put_list_real4(f, g->visc_wall);
    put_list_real4(f, g->vlx);
    put_list_real4(f, g->vly);
    put_list_real4(f, g->vlz);
    put_es13_7(f, g->dx);
    put_es13_7(f, g->dy);
    put_es13_7(f, g->dz);
    put_list_real4(f, g->h);
    put_list_int(f, g->np);
    put_list_int(f, g->nb);
    put_list_int(f, g->nbf);
    put_list_int(f, g->ivar_dt);
    put_list_real4(f, g->dt);
    put_list_real4(f, g->tmax);
    put_list_real4(f, g->out);
    put_list_real4(f, g->trec_ini);
    put_list_real4(f, g->dtrec_det);
    put_list_real4(f, g->t_sta_det);
    put_list_real4(f, g->t_end_det);
    put_list_int(f, g->i_restartRun);
    put_list_real4(f, g->CFL_number);
    put_list_real4(f, g->TE0);
    put_list_int(f, g->i_kernelcorrection);
    put_list_int(f, g->iRiemannSolver);
    put_list_int(f, g->iTVD);
    put_list_real4(f, g->beta_lim);
    put_list_int(f, g->i_vort);
    put_list_int(f, g->ndt_VerletPerform);
    put_list_int(f, g->ndt_FilterPerform);
    put_list_int(f, g->ndt_DBCPerform);
    return close_out(g, "INDAT", f);
}
