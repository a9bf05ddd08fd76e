/* atomic_file.h -- output files that appear whole or not at all: the text
 * goes to NAME.partial, which replaces NAME only once it is completely
 * written and closed.  An error while writing leaves the previous NAME (or
 * none) and no partial file. */
#ifndef MSPH_ATOMIC_FILE_H
#define MSPH_ATOMIC_FILE_H

#include <stdio.h>

#include "msph_error.h"

typedef struct atomic_file {
    FILE *fp;
    char name[256];
    char tmp[272];
} atomic_file;

/* MSPH_EIO (naming the file) when it cannot be created */
int atomic_open(atomic_file *f, const char *name, msph_error *e);

/* closes and renames; on a write error removes the partial file and
 * returns MSPH_EIO */
int atomic_close(atomic_file *f, msph_error *e);

#endif /* MSPH_ATOMIC_FILE_H */
