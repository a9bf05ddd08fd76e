/* archive.c -- HDF5 archives of run folders: pack, unpack, read back
 * (docs/compare.md "Archive layout"; issue 3).  Numeric tables (PART_*,
 * DETPART_*, EPART, IPART, ENERGY, DT, RESTART, VORT_*, the Micro-SPH
 * CPART_*, CDETPART_*, CEPART) become 2-D float64
 * datasets, chunked, shuffled and deflated; a table is stored only when
 * the text writers of legacy_files.c give back its exact bytes, otherwise
 * (and for every other file) the bytes themselves are stored.  File format
 * of HDF5 1.8+ (checksummed metadata) and Fletcher-32 on every chunk, so a
 * damaged archive is refused; objects are created without time stamps, so
 * packing the same folder twice gives the same archive. */
#define _POSIX_C_SOURCE 200809L

#include "archive.h"

#include <hdf5.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define CHUNK_BYTES (1L << 20)

struct ar_reader {
    hid_t file;
    char path[4096];
    int xz;
    char xz_source[64];
    strlist files;
    strlist dirs;
};

/* ------------------------------------------------------------ attributes */

static hid_t str_type(long len)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    if (t < 0)
        return t;
    if (H5Tset_size(t, len > 0 ? (size_t)len : 1) < 0 ||
        H5Tset_strpad(t, H5T_STR_NULLPAD) < 0) {
        H5Tclose(t);
        return -1;
    }
    return t;
}

static int put_attr(hid_t obj, const char *name, hid_t ftype, hid_t mtype,
                    hid_t space, const void *buf)
{
    hid_t a = H5Acreate2(obj, name, ftype, space, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0)
        return -1;
    int bad = H5Awrite(a, mtype, buf) < 0;
    bad |= H5Aclose(a) < 0;
    return bad ? -1 : 0;
}

static int put_str(hid_t obj, const char *name, const char *val)
{
    long len = (long)strlen(val);
    hid_t t = str_type(len), s = H5Screate(H5S_SCALAR);
    int st = (t < 0 || s < 0) ? -1
                              : put_attr(obj, name, t, t, s, len ? val : "");
    if (t >= 0)
        H5Tclose(t);
    if (s >= 0)
        H5Sclose(s);
    return st;
}

static int put_long(hid_t obj, const char *name, long v)
{
    hid_t s = H5Screate(H5S_SCALAR);
    int st = s < 0 ? -1
                   : put_attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_LONG, s, &v);
    if (s >= 0)
        H5Sclose(s);
    return st;
}

static int put_double(hid_t obj, const char *name, double v)
{
    hid_t s = H5Screate(H5S_SCALAR);
    int st = s < 0 ? -1
                   : put_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s,
                              &v);
    if (s >= 0)
        H5Sclose(s);
    return st;
}

static int put_columns(hid_t obj, lf_kind k)
{
    char buf[LF_MAXCOLS][16];
    int n = lf_ncols(k);
    memset(buf, 0, sizeof buf);
    for (int c = 0; c < n; c++)
        snprintf(buf[c], sizeof buf[c], "%s", lf_column(k, c));
    hsize_t dim = (hsize_t)n;
    hid_t t = str_type(16), s = H5Screate_simple(1, &dim, NULL);
    int st = (t < 0 || s < 0) ? -1 : put_attr(obj, "columns", t, t, s, buf);
    if (t >= 0)
        H5Tclose(t);
    if (s >= 0)
        H5Sclose(s);
    return st;
}

/* string attribute into buf (NUL-terminated); -1 missing or not a string */
static int get_str(hid_t obj, const char *name, char *buf, int sz)
{
    buf[0] = '\0';
    if (H5Aexists(obj, name) <= 0)
        return -1;
    hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    if (a < 0)
        return -1;
    hid_t t = H5Aget_type(a);
    int st = -1;
    if (t >= 0 && H5Tget_class(t) == H5T_STRING && !H5Tis_variable_str(t)) {
        long len = (long)H5Tget_size(t);
        char *tmp = calloc(len + 1, 1);
        hid_t m = str_type(len);
        if (tmp && m >= 0 && H5Aread(a, m, tmp) >= 0) {
            snprintf(buf, sz, "%s", tmp);
            st = 0;
        }
        if (m >= 0)
            H5Tclose(m);
        free(tmp);
    }
    if (t >= 0)
        H5Tclose(t);
    H5Aclose(a);
    return st;
}

static int get_num(hid_t obj, const char *name, hid_t mtype, void *v)
{
    if (H5Aexists(obj, name) <= 0)
        return -1;
    hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    if (a < 0)
        return -1;
    hid_t s = H5Aget_space(a);
    int st = -1;
    if (s >= 0 && H5Sget_simple_extent_npoints(s) == 1 &&
        H5Aread(a, mtype, v) >= 0)
        st = 0;
    if (s >= 0)
        H5Sclose(s);
    H5Aclose(a);
    return st;
}

/* ------------------------------------------------------------ datasets */

static hid_t new_dcpl(int rank, const hsize_t *dims, int shuffle)
{
    hid_t p = H5Pcreate(H5P_DATASET_CREATE);
    if (p < 0)
        return p;
    int bad = H5Pset_obj_track_times(p, 0) < 0;
    if (dims[0] > 0) {
        /* tables: one chunk per column (up to CHUNK_BYTES of it), so that
         * shuffle and deflate see the bytes of one quantity together */
        hsize_t ch[2];
        long rows = rank == 2 ? CHUNK_BYTES / 8 : CHUNK_BYTES;
        ch[0] = (long)dims[0] < rows ? dims[0] : (hsize_t)rows;
        if (rank == 2)
            ch[1] = 1;
        bad |= H5Pset_chunk(p, rank, ch) < 0;
        if (shuffle)
            bad |= H5Pset_shuffle(p) < 0;
        bad |= H5Pset_deflate(p, 6) < 0;
        bad |= H5Pset_fletcher32(p) < 0; /* checksum of every chunk */
    }
    if (bad) {
        H5Pclose(p);
        return -1;
    }
    return p;
}

static int write_dataset(hid_t g, const char *name, int rank,
                         const hsize_t *dims, hid_t ftype, hid_t mtype,
                         const void *buf)
{
    hid_t s = H5Screate_simple(rank, dims, NULL);
    hid_t p = new_dcpl(rank, dims, ftype != H5T_STD_U8LE);
    hid_t d = (s < 0 || p < 0)
                  ? -1
                  : H5Dcreate2(g, name, ftype, s, H5P_DEFAULT, p, H5P_DEFAULT);
    int bad = d < 0;
    if (!bad && dims[0] > 0)
        bad |= H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0;
    if (d >= 0)
        bad |= H5Dclose(d) < 0;
    if (p >= 0)
        H5Pclose(p);
    if (s >= 0)
        H5Sclose(s);
    return bad ? -1 : 0;
}

/* reads dataset name of g: rank 1 or 2, dims returned, buffer malloc'ed
 * with elsize bytes per element (plus one spare byte).  The number of
 * rows must be rows,, with rows < 0, the row size of the text gives
 * the count: (size - extra) / (-rows)), checked before anything is
 * allocated, so that a damaged archive cannot ask for huge buffers. */
static int read_dataset(hid_t g, const char *name, int rank, hid_t mtype,
                        long elsize, long rows, hsize_t *dims, void **buf)
{
    *buf = NULL;
    if (rows < 0 || H5Lexists(g, name, H5P_DEFAULT) <= 0)
        return -1;
    hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
    if (d < 0)
        return -1;
    hid_t s = H5Dget_space(d);
    int st = -1;
    if (s >= 0 && H5Sget_simple_extent_ndims(s) == rank &&
        H5Sget_simple_extent_dims(s, dims, NULL) == rank &&
        (long)dims[0] == rows && (rank == 1 || dims[1] <= LF_MAXCOLS)) {
        long n = (long)dims[0] * (rank == 2 ? (long)dims[1] : 1);
        char *b = malloc(n * elsize + 1);
        if (b && (n == 0 || H5Dread(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                    b) >= 0)) {
            *buf = b;
            st = 0;
        } else {
            free(b);
        }
    }
    if (s >= 0)
        H5Sclose(s);
    H5Dclose(d);
    return st;
}

/* ------------------------------------------------------------ pack */

static hid_t new_group(hid_t parent, const char *name)
{
    hid_t p = H5Pcreate(H5P_GROUP_CREATE);
    if (p < 0)
        return p;
    hid_t g = H5Pset_obj_track_times(p, 0) < 0
                  ? -1
                  : H5Gcreate2(parent, name, H5P_DEFAULT, p, H5P_DEFAULT);
    H5Pclose(p);
    return g;
}

/* creates the groups of the folders above rel (a/b/FILE -> a, a/b) */
static int ensure_parents(hid_t f, const char *rel)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", rel);
    for (char *s = strchr(buf, '/'); s; s = strchr(s + 1, '/')) {
        *s = '\0';
        htri_t ex = H5Lexists(f, buf, H5P_DEFAULT);
        if (ex < 0)
            return -1;
        if (!ex) {
            hid_t g = new_group(f, buf);
            if (g < 0 || put_str(g, "kind", "folder") < 0) {
                if (g >= 0)
                    H5Gclose(g);
                return -1;
            }
            H5Gclose(g);
        }
        *s = '/';
    }
    return 0;
}

typedef struct {
    int valid;
    char dir[4096];   /* folder (relative) whose frames.txt is cached */
    char *frames;     /* its text, NULL if none */
    long nframes;
} frames_cache;

/* step and time of the file rel from the frames.txt of its folder */
static void frames_for(frames_cache *fc, const char *folder, const char *rel,
                       long *step, double *time)
{
    char dir[4096], path[8300];
    const char *slash = strrchr(rel, '/');
    int dl = slash ? (int)(slash - rel) : 0;
    snprintf(dir, sizeof dir, "%.*s", dl, rel);
    if (!fc->valid || strcmp(dir, fc->dir) != 0) {
        msph_error e;
        free(fc->frames);
        fc->frames = NULL;
        snprintf(fc->dir, sizeof fc->dir, "%s", dir);
        snprintf(path, sizeof path, "%s/%s%sframes.txt", folder, dir,
                 dl ? "/" : "");
        if (util_read_file(path, &fc->frames, &fc->nframes, &e) != MSPH_OK)
            fc->frames = NULL;
        fc->valid = 1;
    }
    *step = -1;
    *time = -1;
    const char *b = util_basename(rel);
    /* a Micro-SPH side file (CPART_0003) has the row of its snapshot
     * (PART_0003) when frames.txt does not list it */
    if (fc->frames && !lf_frames_lookup(fc->frames, fc->nframes, b, step,
                                        time) &&
        lf_kind_of_name(b) == LF_MICROSPH)
        lf_frames_lookup(fc->frames, fc->nframes, b + 1, step, time);
}

static int pack_table(hid_t g, const lf_file *t, int xz, long step,
                      double time)
{
    hsize_t dims[2] = {(hsize_t)t->nrows, (hsize_t)t->ncols};
    if (put_str(g, "kind", lf_kind_label(t->kind)) < 0 ||
        put_columns(g, t->kind) < 0 || put_double(g, "time", time) < 0 ||
        put_long(g, "step", step) < 0 || put_long(g, "xz_kind", xz) < 0 ||
        put_str(g, "format", lf_row_format(t->kind)) < 0)
        return -1;
    if (t->kind == LF_DT &&
        (put_long(g, "has_header", t->has_header) < 0 ||
         put_str(g, "header", t->header) < 0))
        return -1;
    return write_dataset(g, "data", 2, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                         t->v);
}

static int pack_file(hid_t f, const char *folder, const char *rel, int xz,
                     frames_cache *fc, ar_pack_info *info, msph_error *e)
{
    char path[8300];
    lf_file t = {0};
    snprintf(path, sizeof path, "%s/%s", folder, rel);
    int st = util_read_file(path, &t.bytes, &t.nbytes, e);
    if (st == MSPH_ENOENT) /* listed, then gone: not a missing file */
        e->status = st = MSPH_EINPUT;
    if (st != MSPH_OK)
        return st;
    t.kind = lf_kind_of_name(rel);
    int as_table = 0;
    if (lf_is_table(t.kind)) {
        msph_error pe;
        char *text = NULL;
        long n = 0;
        if (lf_parse(&t, rel, &pe) != MSPH_OK) {
            char why[1024], note[1100];
            msph_error_text(&pe, why, sizeof why);
            snprintf(note, sizeof note, "%s; stored as bytes", why);
            sl_push(&info->notes, note);
        } else if (lf_format(&t, &text, &n, &pe) != MSPH_OK || n != t.nbytes ||
                   memcmp(text, t.bytes, n) != 0) {
            char note[1400];
            snprintf(note, sizeof note, "%s: the writer does not give back "
                     "its exact text; stored as bytes", rel);
            sl_push(&info->notes, note);
        } else {
            as_table = 1;
        }
        free(text);
    }
    hid_t g = -1;
    int bad = ensure_parents(f, rel) < 0;
    if (!bad)
        g = new_group(f, rel);
    bad |= g < 0;
    if (!bad)
        bad |= put_long(g, "size", t.nbytes) < 0;
    if (!bad && as_table) {
        long step;
        double time;
        frames_for(fc, folder, rel, &step, &time);
        if (t.kind == LF_RESTART && t.nrows > 0) {
            step = (long)t.v[0];
            time = t.v[1];
        }
        bad |= pack_table(g, &t, xz, step, time) < 0;
        info->ntables++;
    } else if (!bad) {
        hsize_t dim = (hsize_t)t.nbytes;
        bad |= put_str(g, "kind", "bytes") < 0;
        if (!bad)
            bad |= write_dataset(g, "bytes", 1, &dim, H5T_STD_U8LE,
                                 H5T_NATIVE_UCHAR, t.bytes) < 0;
    }
    if (g >= 0)
        bad |= H5Gclose(g) < 0;
    info->nfiles++;
    info->text_bytes += t.nbytes;
    lf_free(&t);
    if (bad)
        return msph_error_set(e, MSPH_EIO, path, 0, NULL,
                              "HDF5 cannot store %s", rel);
    return MSPH_OK;
}

static int verify(const char *archive, const char *folder, msph_error *e);

int ar_pack(const char *folder, const char *archive, int xz_option,
            const strlist *only, const strlist *skip, ar_pack_info *info,
            msph_error *e)
{
    strlist tree = {0}, skipped = {0};
    memset(info, 0, sizeof *info);
    if (util_path_type(folder) != 1)
        return msph_error_set(e, MSPH_EINPUT, folder, 0, NULL, "not a folder");
    int st = util_list_tree(folder, &tree, e);
    if (st != MSPH_OK)
        return st;
    if (!lf_folder_xz(folder, &info->xz, info->xz_source,
                      sizeof info->xz_source)) {
        info->xz = xz_option ? xz_option : 4;
        snprintf(info->xz_source, sizeof info->xz_source, "%s",
                 xz_option ? "--xz" : "default");
    }
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0 ||
        H5Zfilter_avail(H5Z_FILTER_SHUFFLE) <= 0) {
        sl_free(&tree);
        return msph_error_set(e, MSPH_EIO, NULL, 0, NULL,
                              "this HDF5 library has no deflate or shuffle "
                              "filter");
    }
    /* an archive written into the folder it packs is not packed itself */
    struct stat ast;
    int have_old = stat(archive, &ast) == 0;
    /* file format of HDF5 1.8 or later: its metadata carry checksums, so a
     * damaged archive is refused instead of misread */
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    hid_t f = -1;
    if (fapl >= 0 && fcpl >= 0 &&
        H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST) >= 0 &&
        H5Pset_obj_track_times(fcpl, 0) >= 0) /* no time stamp on / */
        f = H5Fcreate(archive, H5F_ACC_TRUNC, fcpl, fapl);
    if (fapl >= 0)
        H5Pclose(fapl);
    if (fcpl >= 0)
        H5Pclose(fcpl);
    if (f >= 0 && !have_old)
        have_old = stat(archive, &ast) == 0;
    if (f < 0) {
        sl_free(&tree);
        return msph_error_set(e, MSPH_EIO, archive, 0, NULL,
                              "cannot create the archive");
    }
    if (put_str(f, "format", AR_FORMAT) < 0 ||
        put_long(f, "version", AR_VERSION) < 0 ||
        put_long(f, "xz_kind", info->xz) < 0 ||
        put_str(f, "xz_source", info->xz_source) < 0)
        st = msph_error_set(e, MSPH_EIO, archive, 0, NULL,
                            "cannot write the archive attributes");
    frames_cache fc = {0, {0}, NULL, 0};
    for (int i = 0; i < tree.n && st == MSPH_OK; i++) {
        const char *rel = tree.v[i];
        long len = (long)strlen(rel);
        int under_skipped = 0;
        for (int k = 0; k < skipped.n && !under_skipped; k++)
            under_skipped = !strncmp(rel, skipped.v[k], strlen(skipped.v[k]));
        if (under_skipped)
            continue;
        if (rel[len - 1] == '/') {
            char dname[4096];
            snprintf(dname, sizeof dname, "%.*s", (int)len - 1, rel);
            if (!util_selected(dname, NULL, skip)) {
                st = sl_push(&skipped, rel);
                if (st != MSPH_OK)
                    msph_error_set(e, st, NULL, 0, NULL, "out of memory");
                continue;
            }
            if (only && only->n > 0)
                continue; /* folders come with their selected files */
            hid_t g = -1;
            if (ensure_parents(f, dname) < 0 || (g = new_group(f, dname)) < 0 ||
                put_str(g, "kind", "folder") < 0)
                st = msph_error_set(e, MSPH_EIO, archive, 0, NULL,
                                    "HDF5 cannot store folder %s", dname);
            if (g >= 0)
                H5Gclose(g);
            continue;
        }
        if (!util_selected(rel, only, skip))
            continue;
        char path[8300];
        struct stat fst;
        snprintf(path, sizeof path, "%s/%s", folder, rel);
        if (have_old && stat(path, &fst) == 0 && fst.st_dev == ast.st_dev &&
            fst.st_ino == ast.st_ino)
            continue;
        st = pack_file(f, folder, rel, info->xz, &fc, info, e);
    }
    free(fc.frames);
    sl_free(&tree);
    sl_free(&skipped);
    if (H5Fclose(f) < 0 && st == MSPH_OK)
        st = msph_error_set(e, MSPH_EIO, archive, 0, NULL,
                            "cannot close the archive");
    if (st == MSPH_OK)
        st = verify(archive, folder, e);
    if (st != MSPH_OK)
        remove(archive);
    return st;
}

/* ------------------------------------------------------------ reading */

int ar_is_archive(const char *path)
{
    return util_path_type(path) == 2 && H5Fis_hdf5(path) > 0;
}

static int walk(ar_reader *r, hid_t g, const char *prefix, int depth,
                msph_error *e)
{
    H5G_info_t gi;
    if (depth > 64 || H5Gget_info(g, &gi) < 0)
        return msph_error_set(e, MSPH_EINPUT, r->path, 0, NULL,
                              "cannot read group %s", prefix);
    for (hsize_t i = 0; i < gi.nlinks; i++) {
        char name[4096], full[4096];
        ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i,
                                         name, sizeof name, H5P_DEFAULT);
        if (len < 0 || len >= (ssize_t)sizeof name)
            return msph_error_set(e, MSPH_EINPUT, r->path, 0, NULL,
                                  "bad entry in group %s", prefix);
        snprintf(full, sizeof full, "%s%s", prefix, name);
        hid_t c = H5Gopen2(g, name, H5P_DEFAULT);
        char kind[32];
        if (c < 0 || get_str(c, "kind", kind, sizeof kind) < 0) {
            if (c >= 0)
                H5Gclose(c);
            return msph_error_set(e, MSPH_EINPUT, r->path, 0, NULL,
                                  "%s is not a file or folder group of an "
                                  "msph-compare archive", full);
        }
        int st;
        if (!strcmp(kind, "folder")) {
            char sub[4200];
            snprintf(sub, sizeof sub, "%s/", full);
            st = sl_push(&r->dirs, full);
            if (st == MSPH_OK)
                st = walk(r, c, sub, depth + 1, e);
        } else {
            st = sl_push(&r->files, full);
        }
        H5Gclose(c);
        if (st != MSPH_OK) {
            if (st == MSPH_ENOMEM)
                msph_error_set(e, st, r->path, 0, NULL, "out of memory");
            return st;
        }
    }
    return MSPH_OK;
}

int ar_open(const char *path, ar_reader **rp, msph_error *e)
{
    char fmt[64];
    long xz = 0;
    *rp = NULL;
    ar_reader *r = calloc(1, sizeof *r);
    if (!r)
        return msph_error_set(e, MSPH_ENOMEM, path, 0, NULL, "out of memory");
    snprintf(r->path, sizeof r->path, "%s", path);
    r->file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (r->file < 0) {
        free(r);
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                              "cannot open as an HDF5 file");
    }
    if (get_str(r->file, "format", fmt, sizeof fmt) < 0 ||
        strcmp(fmt, AR_FORMAT) != 0 ||
        get_num(r->file, "xz_kind", H5T_NATIVE_LONG, &xz) < 0 ||
        (xz != 4 && xz != 8)) {
        ar_close(r);
        return msph_error_set(e, MSPH_EINPUT, path, 0, NULL,
                              "not an archive made by msph-compare --pack");
    }
    r->xz = (int)xz;
    if (get_str(r->file, "xz_source", r->xz_source, sizeof r->xz_source) < 0)
        snprintf(r->xz_source, sizeof r->xz_source, "archive");
    int st = walk(r, r->file, "", 0, e);
    if (st != MSPH_OK) {
        ar_close(r);
        return st;
    }
    *rp = r;
    return MSPH_OK;
}

int ar_xz(const ar_reader *r, char *source, int sourcesz)
{
    if (source)
        snprintf(source, sourcesz, "%s", r->xz_source);
    return r->xz;
}

const strlist *ar_names(const ar_reader *r) { return &r->files; }

int ar_load(ar_reader *r, const char *name, int parse, lf_file *f,
            msph_error *e)
{
    char label[8300], kind[32];
    long size = -1;
    memset(f, 0, sizeof *f);
    f->kind = lf_kind_of_name(name);
    if (sl_find(&r->files, name) < 0)
        return msph_error_set(e, MSPH_ENOENT, r->path, 0, NULL,
                              "no file %s in the archive", name);
    snprintf(label, sizeof label, "%s:%s", r->path, name);
    hid_t g = H5Gopen2(r->file, name, H5P_DEFAULT);
    lf_kind stored;
    if (g < 0 || get_str(g, "kind", kind, sizeof kind) < 0 ||
        lf_kind_from_label(kind, &stored) != 0 ||
        get_num(g, "size", H5T_NATIVE_LONG, &size) < 0 || size < 0) {
        if (g >= 0)
            H5Gclose(g);
        return msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                              "damaged archive entry (kind or size)");
    }
    int st = MSPH_OK;
    hsize_t dims[2];
    void *buf = NULL;
    long hh = 0, hl = 0;
    if (stored == LF_BYTES) {
        if (read_dataset(g, "bytes", 1, H5T_NATIVE_UCHAR, 1, size, dims,
                         &buf) < 0) {
            free(buf);
            st = msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                                "damaged archive entry (bytes)");
        } else {
            f->bytes = buf;
            f->bytes[size] = '\0';
            f->nbytes = size;
            if (parse && lf_is_numeric(f->kind))
                st = lf_parse(f, label, e);
        }
    } else if (!lf_is_table(stored)) {
        st = msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                            "damaged archive entry (kind %s)", kind);
    } else if (stored != f->kind) {
        st = msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                            "the archive holds a %s table where the file name "
                            "says %s", kind, lf_kind_label(f->kind));
    } else if (f->kind == LF_DT &&
               (get_num(g, "has_header", H5T_NATIVE_LONG, &hh) < 0 ||
                get_str(g, "header", f->header, sizeof f->header) < 0)) {
        st = msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                            "damaged archive entry (DT header)");
    } else if ((hl = hh ? (long)strlen(f->header) + 1 : 0) > size ||
               (size - hl) % lf_row_bytes(f->kind) != 0 ||
               read_dataset(g, "data", 2, H5T_NATIVE_DOUBLE, sizeof(double),
                            (size - hl) / lf_row_bytes(f->kind), dims,
                            &buf) < 0 ||
               (long)dims[1] != lf_ncols(f->kind)) {
        free(buf);
        st = msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                            "damaged archive entry (data)");
    } else {
        f->v = buf;
        f->nrows = (long)dims[0];
        f->ncols = (int)dims[1];
        f->has_table = 1;
        f->has_header = hh != 0;
        msph_error fe;
        st = lf_format(f, &f->bytes, &f->nbytes, &fe);
        if (st == MSPH_OK && f->nbytes != size)
            st = msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                                "damaged archive entry (the table gives %ld "
                                "bytes of text, the archive says %ld)",
                                f->nbytes, size);
        else if (st != MSPH_OK) /* lf_format names no file */
            msph_error_set(e, st, label, 0, NULL, "%s", fe.msg);
    }
    H5Gclose(g);
    return st;
}

int ar_describe(ar_reader *r, int i, char *line, int linesz,
                msph_error *e)
{
    const char *name = r->files.v[i];
    char kind[32];
    long size = -1, step = -1, xz = 0;
    double time = -1;
    hid_t g = H5Gopen2(r->file, name, H5P_DEFAULT);
    if (g < 0 || get_str(g, "kind", kind, sizeof kind) < 0 ||
        get_num(g, "size", H5T_NATIVE_LONG, &size) < 0) {
        if (g >= 0)
            H5Gclose(g);
        char label[8300];
        snprintf(label, sizeof label, "%s:%s", r->path, name);
        return msph_error_set(e, MSPH_EINPUT, label, 0, NULL,
                              "damaged archive entry");
    }
    if (!strcmp(kind, "bytes")) {
        snprintf(line, linesz, "%-32s %-8s %10ld bytes", name, kind, size);
    } else {
        hid_t d = H5Dopen2(g, "data", H5P_DEFAULT);
        hsize_t dims[2] = {0, 0};
        if (d >= 0) {
            hid_t s = H5Dget_space(d);
            if (s >= 0) {
                if (H5Sget_simple_extent_ndims(s) == 2)
                    H5Sget_simple_extent_dims(s, dims, NULL);
                H5Sclose(s);
            }
            H5Dclose(d);
        }
        get_num(g, "step", H5T_NATIVE_LONG, &step);
        get_num(g, "time", H5T_NATIVE_DOUBLE, &time);
        get_num(g, "xz_kind", H5T_NATIVE_LONG, &xz);
        snprintf(line, linesz,
                 "%-32s %-8s %10ld bytes  %ld x %ld values  time %.9g  step "
                 "%ld  xz_kind %ld",
                 name, kind, size, (long)dims[0], (long)dims[1], time, step,
                 xz);
    }
    H5Gclose(g);
    return MSPH_OK;
}

void ar_close(ar_reader *r)
{
    if (!r)
        return;
    if (r->file >= 0)
        H5Fclose(r->file);
    sl_free(&r->files);
    sl_free(&r->dirs);
    free(r);
}

/* reads every file of a new archive back and checks it against the
 * folder it was made from, byte for byte */
static int verify(const char *archive, const char *folder, msph_error *e)
{
    ar_reader *r;
    int st = ar_open(archive, &r, e);
    for (int i = 0; st == MSPH_OK && i < r->files.n; i++) {
        lf_file f;
        char path[8300], *orig;
        long n;
        snprintf(path, sizeof path, "%s/%s", folder, r->files.v[i]);
        st = ar_load(r, r->files.v[i], 0, &f, e);
        if (st == MSPH_OK && util_read_file(path, &orig, &n, e) == MSPH_OK) {
            if (n != f.nbytes || memcmp(orig, f.bytes, n) != 0)
                st = msph_error_set(e, MSPH_EIO, archive, 0, NULL,
                                    "%s does not read back as it was packed",
                                    r->files.v[i]);
            free(orig);
        } else if (st == MSPH_OK) {
            st = e->status; /* the folder's file cannot be read again */
        }
        lf_free(&f);
    }
    ar_close(r);
    return st;
}

/* ------------------------------------------------------------ unpack */

int ar_unpack(const char *archive, const char *folder, int *nfiles,
              msph_error *e)
{
    ar_reader *r;
    *nfiles = 0;
    int st = ar_open(archive, &r, e);
    if (st != MSPH_OK)
        return st;
    st = util_mkdirs(folder, e);
    for (int i = 0; i < r->dirs.n && st == MSPH_OK; i++) {
        char path[8300];
        snprintf(path, sizeof path, "%s/%s", folder, r->dirs.v[i]);
        st = util_mkdirs(path, e);
    }
    for (int i = 0; i < r->files.n && st == MSPH_OK; i++) {
        lf_file f;
        char path[8300];
        st = ar_load(r, r->files.v[i], 0, &f, e);
        if (st == MSPH_OK) {
            snprintf(path, sizeof path, "%s/%s", folder, r->files.v[i]);
            st = util_write_file(path, f.bytes, f.nbytes, e);
            if (st == MSPH_OK)
                (*nfiles)++;
        }
        lf_free(&f);
    }
    ar_close(r);
    return st;
}
