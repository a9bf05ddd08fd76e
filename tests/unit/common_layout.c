/* common_layout.c -- C side of the COMMON layout test (see
 * common_layout.f): the values the Fortran program stored must appear at
 * the same places through the state over the COMMON blocks. */
#include "common_state.h"
#include "fortran_names.h"
#include "unit.h"

void FORTRAN_NAME(check_layout)(int *nfail)
{
    struct sph_state *s = msph_common_state();
    check_true("layout /indat_i/ i_kernel", s->ii->i_kernel == 5, "");
    check_true("layout /indat_i/ i_periodicOBs(3)", s->ii->i_periodicOBs[2] == 7, "");
    check_true("layout /indat_i/ ndt_DBCPerform", s->ii->ndt_DBCPerform == 15, "");
    check_true("layout /indat_r/ h_SWL", s->ir->h_SWL == 1.25f, "");
    check_true("layout /indat_r/ beta_lim", s->ir->beta_lim == 0.75f, "");
    check_true("layout /const_i/ nstart", s->ci->nstart == 801, "");
    check_true("layout /const_r/ grz", s->cr->grz == -9.81f, "");
    check_true("layout /const_r/ one_over_2h", s->cr->one_over_2h == 12.5f, "");
    check_true("layout /grid_i/ nct_ini", s->gi->nct_ini == 2704, "");
    check_true("layout /grid_r/ zmin_container", s->gr->zmin_container == -0.015f, "");
    check_true("layout /grid_d/ xmin_container_double", s->gd->xmin_container_double == -0.5, "");
    check_true("layout /step_i/ nlost", s->si->nlost == 3, "");
    check_true("layout /step_r/ D_acc", s->sr->D_acc == 0.125f, "");
    check_true("layout /part_xz/ xp(1)", s->xp[1] == 1.5, "");
    check_true("layout /part_xz/ zo(npar)", s->zo[NPAR] == 2.5, "");
    check_true("layout /part_r/ up(7)", s->up[7] == 3.5f, "");
    check_true("layout /part_r/ TEm1(npar)", s->TEm1[NPAR] == 4.5f, "");
    check_true("layout /part_sps/ vort_b(9)", s->vort_b[9] == 5.5f, "");
    check_true("layout /part_filter/ A_MLS(4,10)", s->A_MLS[6 * 10 + 3] == 6.5f, "");
    check_true("layout /part_filter/ beta1z_MLS(11)", s->beta1z_MLS[11] == 7.5f, "");
    check_true("layout /part_dump/ ar_dump(12)", s->ar_dump[12] == 8.5f, "");
    check_true("layout /part_bc/ deltap_fwd(nb_max)", s->deltap_fwd[NB_MAX] == 9.5f, "");
    check_true("layout /part_i/ iBP_next(13)", s->iBP_next[13] == 14, "");
    check_true("layout /part_i/ iflag(npar)", s->iflag[NPAR] == 1, "");
    check_true("layout /cells/ nc(9,1)", *sph_nc(s, 9, 1) == 11, "");
    check_true("layout /cells/ nc(nct_max,2)", *sph_nc(s, NCT_MAX, 2) == 12, "");
    check_true("layout /cells/ nc_keep(5)", s->nc_keep[5] == 13, "");
    check_true("layout /cells/ ibox(3,5,2)", sph_cell_list(s, 5, 2)[3] == 77, "");
    check_true("layout /cells/ ibox(nplink,nct,1)",
               sph_cell_list(s, NCT_MAX, 1)[NPLINK_MAX] == 78, "");
    check_true("layout /dumps/ idump_steps(64)", s->du->idump_steps[63] == 30, "");
    check_true("layout /msph_i/ i_adhesion_model", s->mi->i_adhesion_model == 2, "");
    check_true("layout /msph_i/ iregion_line(nregion_max)",
               s->mi->iregion_line[NREGION_MAX - 1] == 41, "");
    check_true("layout /msph_r/ adh_c2", s->mr->adh_c2 == 0.375f, "");
    check_true("layout /msph_r/ region_val(3,2)", s->mr->region_val[1][2] == 0.625f, "");
    check_true("layout /msph_r/ beta_phase(nphase_max)",
               s->mr->beta_phase[NPHASE_MAX - 1] == 0.875f, "");
    check_true("layout /msph_pi/ iphase(npar)", s->iphase[NPAR] == 3, "");
    check_true("layout /msph_pi/ i_interface(5)", s->i_interface[5] == 1, "");
    check_true("layout /msph_pr/ anorm(6)", s->anorm[6] == 10.5f, "");
    check_true("layout /msph_pr/ fst_z(npar)", s->fst_z[NPAR] == 11.5f, "");
    check_true("layout /objects_i/ iopt_gate", s->bi->iopt_gate == 1, "");
    check_true("layout /objects_i/ nprescr", s->bi->nprescr == 17, "");
    check_true("layout /objects_r/ VXgate", s->br->VXgate == 0.05f, "");
    check_true("layout /objects_r/ tw_wavem(nfreq_max)",
               s->br->tw_wavem[NFREQ_MAX] == 1.75f, "");
    check_true("layout /objects_r/ u_prescr(nprescr_max)",
               s->br->u_prescr[NPRESCR_MAX] == 2.25f, "");
    check_true("layout /objects_nb/ x_ini(nb_max)", s->x_ini[NB_MAX] == 3.25f, "");
    *nfail = unit_failures;
}
