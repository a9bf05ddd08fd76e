/* common_state.c -- the state over the COMMON blocks (common_state.h). */
#include "common_state.h"

#include <stdio.h>
#include <stdlib.h>

#include "common_2d.h"

struct sph_state *msph_common_state(void)
{
    static struct sph_state s;
    static int ready = 0;
    if (ready)
        return &s;
    s.ii = &FORTRAN_NAME(indat_i);
    s.ir = &FORTRAN_NAME(indat_r);
    s.ci = &FORTRAN_NAME(const_i);
    s.cr = &FORTRAN_NAME(const_r);
    s.gi = &FORTRAN_NAME(grid_i);
    s.gr = &FORTRAN_NAME(grid_r);
    s.gd = &FORTRAN_NAME(grid_d);
    s.si = &FORTRAN_NAME(step_i);
    s.sr = &FORTRAN_NAME(step_r);
    s.du = &FORTRAN_NAME(dumps);
    s.mi = &FORTRAN_NAME(msph_i);
    s.mr = &FORTRAN_NAME(msph_r);
    struct common_msph_pi *mpi = &FORTRAN_NAME(msph_pi);
    s.iphase = mpi->iphase;
    s.i_interface = mpi->i_interface;
    struct common_msph_pr *mpr = &FORTRAN_NAME(msph_pr);
    s.colour = mpr->colour;
    s.anx = mpr->anx;
    s.anz = mpr->anz;
    s.anorm = mpr->anorm;
    s.unx = mpr->unx;
    s.unz = mpr->unz;
    s.curv_num = mpr->curv_num;
    s.curv_den = mpr->curv_den;
    s.curv = mpr->curv;
    s.fst_x = mpr->fst_x;
    s.fst_z = mpr->fst_z;
    struct common_part_xz *x = &FORTRAN_NAME(part_xz);
    s.xp = x->xp;
    s.zp = x->zp;
    s.xo = x->xo;
    s.zo = x->zo;
    struct common_part_r *r = &FORTRAN_NAME(part_r);
    s.up = r->up;
    s.wp = r->wp;
    s.rhop = r->rhop;
    s.p = r->p;
    s.pm = r->pm;
    s.cs = r->cs;
    s.pVol = r->pVol;
    s.TEp = r->TEp;
    s.pr = r->pr;
    s.ax = r->ax;
    s.az = r->az;
    s.ar = r->ar;
    s.aTE = r->aTE;
    s.xcor = r->xcor;
    s.zcor = r->zcor;
    s.udot = r->udot;
    s.wdot = r->wdot;
    s.rdot = r->rdot;
    s.TEdot = r->TEdot;
    s.ux = r->ux;
    s.wx = r->wx;
    s.xdot = r->xdot;
    s.zdot = r->zdot;
    s.uo = r->uo;
    s.wo = r->wo;
    s.rhoo = r->rhoo;
    s.po = r->po;
    s.TEo = r->TEo;
    s.um1 = r->um1;
    s.wm1 = r->wm1;
    s.rhom1 = r->rhom1;
    s.TEm1 = r->TEm1;
    struct common_part_sps *q = &FORTRAN_NAME(part_sps);
    s.dudx = q->dudx;
    s.dudz = q->dudz;
    s.dwdx = q->dwdx;
    s.dwdz = q->dwdz;
    s.tau_xx = q->tau_xx;
    s.tau_xz = q->tau_xz;
    s.tau_zz = q->tau_zz;
    s.vort_a = q->vort_a;
    s.vort_b = q->vort_b;
    struct common_part_filter *f = &FORTRAN_NAME(part_filter);
    s.sum_wab = f->sum_wab;
    s.rhop_sum = f->rhop_sum;
    s.A_MLS = &f->A_MLS[0][0];
    s.beta0_MLS = f->beta0_MLS;
    s.beta1x_MLS = f->beta1x_MLS;
    s.beta1z_MLS = f->beta1z_MLS;
    struct common_part_dump *d = &FORTRAN_NAME(part_dump);
    s.ax_dump = d->ax_dump;
    s.az_dump = d->az_dump;
    s.ar_dump = d->ar_dump;
    struct common_part_bc *b = &FORTRAN_NAME(part_bc);
    s.xnb = b->xnb;
    s.znb = b->znb;
    s.tnx = b->tnx;
    s.tnz = b->tnz;
    s.deltap_back = b->deltap_back;
    s.deltap_fwd = b->deltap_fwd;
    struct common_part_i *pi = &FORTRAN_NAME(part_i);
    s.iflag = pi->iflag;
    s.iBP_prev = pi->iBP_prev;
    s.iBP_next = pi->iBP_next;
    struct common_cells *c = &FORTRAN_NAME(cells);
    s.nc = &c->nc[0][0];
    s.nc_keep = c->nc_keep;
    s.ibox = &c->ibox[0][0][0];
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
