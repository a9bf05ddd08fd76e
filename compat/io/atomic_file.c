/* atomic_file.c -- write to NAME.partial, rename over NAME (atomic_file.h). */
#include "atomic_file.h"

#include <errno.h>
#include <string.h>

int atomic_open(atomic_file *f, const char *name, msph_error *e)
{
    snprintf(f->name, sizeof f->name, "%s", name);
    snprintf(f->tmp, sizeof f->tmp, "%s.partial", name);
    f->fp = fopen(f->tmp, "w");
    if (f->fp == NULL)
        return msph_error_set(e, MSPH_EIO, name, 0, NULL,
                              "cannot create the file: %s", strerror(errno));
    return MSPH_OK;
}

int atomic_close(atomic_file *f, msph_error *e)
{
    int bad = ferror(f->fp);
    bad |= fclose(f->fp) != 0;
    f->fp = NULL;
    if (!bad && rename(f->tmp, f->name) == 0)
        return MSPH_OK;
    int err = errno;
    remove(f->tmp);
    return msph_error_set(e, MSPH_EIO, f->name, 0, NULL, "write error: %s",
                          strerror(err));
}
