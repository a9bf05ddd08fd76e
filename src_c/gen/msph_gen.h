/* msph_gen.h -- the C generator: what SPHYSICSgen_2D does (spec
 * deck-format.md, particle-generation.md, file-formats.md 2), as one call.
 * A one-to-one C port of legacy_f/gen; its output files are byte-identical
 * to those of build/bin/SPHYSICSgen_2D. */
#ifndef MSPH_MSPH_GEN_H
#define MSPH_MSPH_GEN_H

#include <stdio.h>

#include "msph_error.h"

/* Reads the deck at deck_path (messages name it), generates the particles
 * in memory and, only when the whole deck was valid, writes INDAT, IPART
 * and the side files into the folder outdir ("." = current folder).
 * Prompts and diagnostics go to log (may be NULL).  Returns MSPH_OK or an
 * error status with *e filled (file = the deck, line, item, message);
 * nothing is written on error.  No fixed particle limit. */
int msph_gen_run(const char *deck_path, const char *outdir, FILE *log,
                 msph_error *e);

#endif /* MSPH_MSPH_GEN_H */
