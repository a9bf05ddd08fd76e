/* gen_init.c -- constants of the generator and a defined start state
 * (legacy_f/gen/gen_init.f): the Tait constants of spec deck-format.md 5,
 * pi = 4 atan(1) in single (particle-generation.md 1), the answers that
 * are not asked on every path; plus gen_free, which releases the arrays
 * that the Fortran keeps in COMMON. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gen_state.h"

void gen_init(struct gen_state *g, const char *deck, const char *text,
              long size, FILE *log, msph_error *err)
{
    memset(g, 0, sizeof *g);
    g->deck = deck;
    g->log = log;
    g->err = err;
    ld_init(&g->rd, text, size, deck);

    g->np = 0;
    g->nb = 0;
    g->nbf = 0;
    g->nbfm = 0;
    g->nfill = 0;
    g->ln_alg = 0;
    g->ln_dbc = 0;
    g->ln_box = 0;
    g->ln_dxdz = 0;
    g->ln_per = 0;
    g->ln_cfg = 0;
    g->ln_fluid = 0;
    g->ln_coefh = 0;
    g->gen_line = 0;
    snprintf(g->gen_item, sizeof g->gen_item, "particle generation");

    /* physical constants (Tait EoS, deck-format.md 5), all single */
    g->g = 9.81f;
    g->rho0 = 1000.f;
    g->gamma = 7.f;
    g->expont = 1.f / g->gamma;
    g->pi = 4.f * atanf(1.f);
    g->eps = 0.5f;
    g->TE0 = 0.f;
    g->vly = 0.f;
    g->dy = 0.0;

    /* answers that are not asked on every path */
    g->ndt_VerletPerform = 0;
    g->ndt_FilterPerform = 0;
    g->ndt_DBCPerform = 0;
    g->visc_wall = 0.f;
    g->iTVD = 0;
    g->beta_lim = 0.f;
    g->i_correct = 0;
    g->iopt_wall = 0;
    g->iopt_obst = 0;
    g->iopt_wavemaker = 0;
    g->iopt_gate = 0;
    g->iopt_FB = 0;
    g->iopt_RaichlenWedge = 0;
    g->nbody = 0;
    g->bodies = NULL;
    g->iw1 = 0;
    g->iw2 = -1;
    g->tan_wedge = 0.f;
    g->fX1 = 0.0;
    g->fX2 = 0.0;
    g->fZ1 = 0.0;
    g->fZ2 = 0.0;

    /* Micro-SPH block: absent; the defaults of docs/microsph.md */
    g->i_msph = 0;
    g->ms_ln_open = 0;
    for (int k = 0; k < MS_NKEY; k++)
        g->ms_ln[k] = 0;
    g->ms_nph = 1;
    g->ms_icol = 1;
    g->ms_sigma = 0.f;
    g->ms_epsn = 0.05f;
    g->ms_iadh = 1;
    g->ms_gamma = 0.f;
    g->ms_c0 = 0.f;
    g->ms_grav[0] = 0.f;
    g->ms_grav[1] = -9.81f;
    g->ms_body[0] = 0.f;
    g->ms_body[1] = 0.f;
    g->ms_label[0] = 0.3f;
    g->ms_label[1] = 0.5f;
    g->ms_nvis = 0;
    g->ms_nbeta = 0;
    g->ms_nrho = 0;
    for (int k = 0; k < MS_NPHMAX; k++) {
        g->ms_vis[k] = 0.f;
        g->ms_beta[k] = 0.f;
        g->ms_rho[k] = 0.f;
    }
    g->ms_nreg = 0;
    g->ms_ncyl = 0;
    g->ms_ic1 = 0;
    g->ms_ic2 = -1;
    g->ms_iwall = 0;
    g->ms_eta = 0.f;
    g->ms_iw1 = 0;
    g->ms_iw2 = -1;
    g->ms_nexcl = 0;
    g->ms_uceil = 0.f;
    g->ms_off[0] = 0.0;
    g->ms_off[1] = 0.0;
    g->g_hyd = g->g;
}

void gen_free(struct gen_state *g)
{
    for (int k = 0; k < g->nwm; k++) {
        free(g->wms[k].A);
        free(g->wms[k].T);
        free(g->wms[k].ph);
        free(g->wms[k].tw);
    }
    free(g->wms);
    free(g->gates);
    free(g->obsts);
    free(g->bodies);
    g->bodies = NULL;
    g->nbody = 0;
    g->wms = NULL;
    g->gates = NULL;
    g->obsts = NULL;
    g->nwm = g->ngate = g->nobst = 0;
    free(g->xp);
    free(g->zp);
    free(g->up);
    free(g->wp);
    free(g->rhop);
    free(g->pp);
    free(g->pm);
    free(g->iprev);
    free(g->inext);
    free(g->xnb);
    free(g->znb);
    free(g->ckey);
    free(g->cidx);
    g->xp = g->zp = NULL;
    g->up = g->wp = g->rhop = g->pp = g->pm = g->xnb = g->znb = NULL;
    g->iprev = g->inext = g->cidx = NULL;
    g->ckey = NULL;
    g->cap = 0;
}
