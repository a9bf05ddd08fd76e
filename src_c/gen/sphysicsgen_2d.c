/* sphysicsgen_2d.c -- the generator as one call, msph_gen_run
 * (msph_gen.h): the C twin of the program legacy_f/gen/SPHYSICSgen_2D.f
 * (spec deck-format.md, particle-generation.md, file-formats.md 2;
 * docs/decks.md).  The deck is read whole from its file; the whole deck
 * is read and validated and every particle generated in memory before the
 * first file is written, so a bad deck leaves the folder as it was.  A deck
 * that starts with a Micro-SPH block also gets MICROSPH (docs/microsph.md). */
#include <stdlib.h>
#include <time.h>

#include "gen_checks.h"
#include "gen_deck.h"
#include "gen_msg.h"
#include "gen_particles.h"
#include "gen_state.h"
#include "gen_write.h"
#include "msph_gen.h"

static int gen_all(struct gen_state *g)
{
    GEN_TRY(getdata_gen(g));
    boundary_pressure_2d(g);
    timestep_checks_2d(g);
    GEN_TRY(check_position_2d(g));
    notes_objects_2d(g);
    notes_bodies_2d(g);
    if (g->IBC == 1)
        links_default_2d(g);
    if (g->IBC == 1)
        GEN_TRY(normals_2d(g));

    /* everything is known: write the files */
    GEN_TRY(write_indat(g));
    GEN_TRY(write_ipart(g));
    GEN_TRY(write_side_files(g));
    if (g->IBC == 1)
        GEN_TRY(write_normals(g));
    GEN_TRY(write_precision(g));
    if (g->i_msph == 1)
        GEN_TRY(write_microsph(g));
    return MSPH_OK;
}

int msph_gen_run(const char *deck_path, const char *outdir, FILE *log,
                 msph_error *e)
{
    char *text;
    long size;
    clock_t t0 = clock();
    int rc = ld_load_file(deck_path, &text, &size, e);
    if (rc != MSPH_OK)
        return rc;

    struct gen_state *g = malloc(sizeof *g);
    if (g == NULL) {
        free(text);
        return msph_error_set(e, MSPH_ENOMEM, deck_path, 0, NULL,
                              "out of memory");
    }
    gen_init(g, deck_path, text, size, log, e);
    g->outdir = outdir;
    gen_log_a(g, " msph gen (C port of the Micro-SPH legacy_f generator, "
                 "BOX and BEACH geometries)");
    rc = gen_all(g);
    if (rc == MSPH_OK) {
        double t = (double)(clock() - t0) / CLOCKS_PER_SEC;
        gen_log_list(g, "ci", " nbf  = ", g->nbf);
        gen_log_list(g, "ci", " nbfm = ", g->nbfm);
        gen_log_list(g, "ci", " nb   = ", g->nb);
        gen_log_list(g, "ci", " np   = ", g->np);
        gen_log_list(g, "cr", " h    = ", (double)g->h);
        gen_log_list(g, "cr", " generation CPU time (s) = ", t);
    } else {
        gen_log_a(g, " ");
        gen_log_a(g, " msph gen stopped; no file has been written.");
    }
    if (log != NULL)
        fflush(log);
    gen_free(g);
    free(g);
    free(text);
    return rc;
}
