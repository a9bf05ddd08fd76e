/* archive.h -- HDF5 archives of run folders (msph-compare --pack/--unpack,
 * docs/compare.md "Archive layout"): one group per file, numeric tables
 * as compressed 2-D datasets with their kind, columns, time, step and XZ
 * kind as attributes, every other file as bytes; unpacking gives back
 * every file byte for byte. */
#ifndef MSPH_ARCHIVE_H
#define MSPH_ARCHIVE_H

#include "legacy_files.h"
#include "util.h"

#define AR_FORMAT "msph-compare archive"
#define AR_VERSION 1

typedef struct {
    int nfiles;      /* files stored */
    int ntables;     /* of which as numeric tables */
    long text_bytes; /* their total size */
    int xz;          /* XZ kind recorded */
    char xz_source[64];
    strlist notes;   /* numeric files kept as bytes, with the reason */
} ar_pack_info;

/* packs every file below folder (relative names selected by only/skip,
 * see util_selected) into archive (overwritten).  The XZ kind comes from
 * the folder (lf_folder_xz), else xz_option (4/8), else 4. */
int ar_pack(const char *folder, const char *archive, int xz_option,
            const strlist *only, const strlist *skip, ar_pack_info *info,
            msph_error *e);

/* writes every file of the archive below folder (created if needed) */
int ar_unpack(const char *archive, const char *folder, int *nfiles,
              msph_error *e);

/* 1 if path is an HDF5 file */
int ar_is_archive(const char *path);

typedef struct ar_reader ar_reader;

int ar_open(const char *path, ar_reader **r, msph_error *e);
int ar_xz(const ar_reader *r, char *source, int sourcesz);
const strlist *ar_names(const ar_reader *r); /* file names, '/'-separated */
/* loads one file: its text (regenerated for tables) and, for numeric
 * kinds, its values (a numeric file stored as bytes is parsed only when
 * parse is 1).  MSPH_ENOENT if the archive has no such file. */
int ar_load(ar_reader *r, const char *name, int parse, lf_file *f,
            msph_error *e);
/* one line describing file i of ar_names (msph-compare --list) */
int ar_describe(ar_reader *r, int i, char *line, int linesz,
                msph_error *e);
void ar_close(ar_reader *r);

#endif /* MSPH_ARCHIVE_H */
