/* source.h -- one side of a comparison: a run folder (with its
 * sub-folders), a single legacy file, or an archive made by --pack
 * (docs/compare.md "Inputs").  Lists its files in step order, loads one
 * file at a time, and knows the XZ kind of the run. */
#ifndef MSPH_SOURCE_H
#define MSPH_SOURCE_H

#include "archive.h"
#include "legacy_files.h"
#include "util.h"

typedef enum { SRC_FOLDER, SRC_FILE, SRC_ARCHIVE } src_type;

typedef struct {
    src_type type;
    char path[4096];
    char dir[4096];       /* the folder; for a single file its folder */
    int xz;               /* 4 or 8 */
    char xz_source[64];   /* precision_kind.2D, deck.txt, archive, --xz, default */
    ar_reader *ar;
    strlist names;        /* files, relative names, in step order */
} source;

/* xz_option: the --xz value (0 when not given), used when the input does
 * not tell.  MSPH_EINPUT (or MSPH_EIO, MSPH_ENOMEM) when the path cannot
 * be used. */
int src_open(const char *path, int xz_option, source *s, msph_error *e);

/* loads the file name (for a single-file source: that file, whatever name
 * says; name gives the kind).  Numeric kinds are parsed.  MSPH_ENOENT when
 * the source has no such file, MSPH_EINPUT or MSPH_EIO when it cannot be
 * used, MSPH_ENOMEM when memory runs out. */
int src_load(source *s, const char *name, lf_file *f, msph_error *e);

const char *src_type_label(src_type t);
void src_sort(strlist *names);   /* step order, see lf_order_key */
void src_close(source *s);

#endif /* MSPH_SOURCE_H */
