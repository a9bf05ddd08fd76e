/* msph_checkpoint.c -- the exact checkpoint (msph_checkpoint.h; issue 17,
 * docs/checkpoint.md): every block of the state table sph_fields.h,
 * walked generically (no field is named here), written to and read from
 * one HDF5 file, with the step's place in the appended output files.
 * The same walk serves both directions, and an FNV-1a hash of every
 * byte walked detects a damaged file. */
#define _POSIX_C_SOURCE 200809L /* fsync, truncate */

#include "msph_checkpoint.h"

#include <errno.h>
#include <fcntl.h>
#include <hdf5.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "list_directed.h"

#define CK_FILE MSPH_CHECKPOINT_FILE
#define CK_PARTIAL MSPH_CHECKPOINT_FILE ".partial"

/* the files the solver appends to: their lengths at the checkpoint */
static const char *const appended[] = {"DT", "ENERGY", "MovingBodyHistory.out"};
enum { N_APPENDED = sizeof appended / sizeof appended[0] };

/* the HDF5 memory type of a C type of the table */
#define CK_H5TYPE(type)                                                        \
    _Generic((type)0, int: H5T_NATIVE_INT, float: H5T_NATIVE_FLOAT,            \
             double: H5T_NATIVE_DOUBLE)

struct ck {
    struct sph_state *s;
    hid_t f;
    int writing;   /* 1: state -> file; 0: file -> state */
    uint64_t hash; /* FNV-1a over the bytes walked */
    size_t n1, b1, c1, l1; /* np + 1, nb + 1, cells + 1, list slots + 1 */
};

/* the number of elements of an array of each index range (sph_fields.h) */
#define CK_COUNT_PAR(c) ((c)->n1)
#define CK_COUNT_PAR6(c) (6 * (c)->n1)
#define CK_COUNT_NB(c) ((c)->b1)
#define CK_COUNT_FB(c) ((size_t)NFB_MAX + 1)
#define CK_COUNT_CELL(c) ((c)->c1)
#define CK_COUNT_CELL2(c) (2 * (c)->c1)
#define CK_COUNT_LINK(c) (2 * (c)->c1 * (c)->l1)

static int bad(struct ck *c, const char *what, const char *name)
{
    return msph_error_set(&c->s->err, c->writing ? MSPH_EIO : MSPH_EINPUT,
                          c->writing ? CK_PARTIAL : CK_FILE, 0, name, "%s",
                          what);
}

static void hash_bytes(struct ck *c, const void *p, size_t n)
{
    const unsigned char *b = p;
    uint64_t h = c->hash;
    for (size_t k = 0; k < n; k++)
        h = (h ^ b[k]) * 1099511628211ull;
    c->hash = h;
}

/* one dataset of n elements of a native type: written, or read after its
 * type class, size and length are checked */
static int xfer(struct ck *c, const char *group, const char *name, hid_t type,
                void *buf, size_t n)
{
    char path[160];
    snprintf(path, sizeof path, "%s/%s", group, name);
    hid_t d;
    if (c->writing) {
        hsize_t dim = n;
        hid_t sp = H5Screate_simple(1, &dim, NULL);
        d = H5Dcreate2(c->f, path, type, sp, H5P_DEFAULT, H5P_DEFAULT,
                       H5P_DEFAULT);
        H5Sclose(sp);
        if (d < 0 || (n > 0 && H5Dwrite(d, type, H5S_ALL, H5S_ALL,
                                        H5P_DEFAULT, buf) < 0)) {
            if (d >= 0)
                H5Dclose(d);
            return bad(c, "cannot write the dataset", path);
        }
    } else {
        d = H5Dopen2(c->f, path, H5P_DEFAULT);
        if (d < 0)
            return bad(c, "the dataset is missing (damaged file or another "
                          "version)",
                       path);
        hid_t ft = H5Dget_type(d), sp = H5Dget_space(d);
        hsize_t dim = 0;
        int ok = ft >= 0 && sp >= 0 && H5Tget_class(ft) == H5Tget_class(type) &&
                 H5Tget_size(ft) == H5Tget_size(type) &&
                 H5Sget_simple_extent_ndims(sp) == 1 &&
                 H5Sget_simple_extent_dims(sp, &dim, NULL) == 1 && dim == n;
        if (ft >= 0)
            H5Tclose(ft);
        if (sp >= 0)
            H5Sclose(sp);
        if (!ok) {
            H5Dclose(d);
            return bad(c, "the dataset's type or length does not match this "
                          "run (another XZ kind, particle count or cell "
                          "grid)",
                       path);
        }
        if (n > 0 && H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0) {
            H5Dclose(d);
            return bad(c, "cannot read the dataset (damaged file)", path);
        }
    }
    H5Dclose(d);
    hash_bytes(c, buf, n * H5Tget_size(type));
    return MSPH_OK;
}

static int make_group(struct ck *c, const char *path)
{
    if (!c->writing)
        return MSPH_OK;
    hid_t g = H5Gcreate2(c->f, path, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0)
        return bad(c, "cannot create the group", path);
    H5Gclose(g);
    return MSPH_OK;
}

/* every block of the table: /scalars/<block>/<member> (a scalar block's
 * member with its fixed dimensions flattened), /arrays/<block>/<name>
 * (indices 0..np, 0..nb, 0..nfb_max or the cell ranges) */
static int walk_state(struct ck *c)
{
    struct sph_state *s = c->s;
    int st = make_group(c, "scalars");
    if (st == MSPH_OK)
        st = make_group(c, "arrays");
#define XFER_MEMBER(type, name, range, meaning, unit)                          \
    if (st == MSPH_OK)                                                         \
        st = xfer(c, group, #name, CK_H5TYPE(type), &b->name,                  \
                  sizeof b->name / sizeof(type));
#define XFER_SCALARS(block, member, LIST)                                      \
    if (st == MSPH_OK) {                                                       \
        struct sph_##block *b = s->member;                                     \
        const char *group = "scalars/" #block;                                 \
        st = make_group(c, group);                                             \
        LIST(XFER_MEMBER)                                                      \
    }
#define XFER_ARRAY(type, name, range, meaning, unit)                           \
    if (st == MSPH_OK)                                                         \
        st = xfer(c, group, #name, CK_H5TYPE(type), s->name,                   \
                  CK_COUNT_##range(c));
#define XFER_ARRAYS(block, LIST)                                               \
    if (st == MSPH_OK) {                                                       \
        const char *group = "arrays/" #block;                                  \
        st = make_group(c, group);                                             \
        LIST(XFER_ARRAY)                                                       \
    }
    SPH_BLOCKS(XFER_SCALARS, XFER_ARRAYS)
#undef XFER_ARRAYS
#undef XFER_ARRAY
#undef XFER_SCALARS
#undef XFER_MEMBER
    return st;
}

/* an integer attribute of the root */
static int put_attr(struct ck *c, const char *name, hid_t type, const void *v)
{
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(c->f, name, type, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Sclose(sp);
    int ok = a >= 0 && H5Awrite(a, type, v) >= 0;
    if (a >= 0)
        H5Aclose(a);
    return ok ? MSPH_OK : bad(c, "cannot write the attribute", name);
}

static int get_attr(struct ck *c, const char *name, hid_t type, void *v)
{
    if (H5Aexists(c->f, name) <= 0)
        return bad(c, "the attribute is missing (not an msph checkpoint, or "
                      "a damaged one)",
                   name);
    hid_t a = H5Aopen(c->f, name, H5P_DEFAULT);
    int ok = a >= 0 && H5Aread(a, type, v) >= 0;
    if (a >= 0)
        H5Aclose(a);
    return ok ? MSPH_OK : bad(c, "cannot read the attribute", name);
}

/* INDAT's bytes, to tie the checkpoint to its run */
static int load_indat(struct ck *c, char **text, long *size)
{
    msph_error e = {0};
    if (ld_load_file("INDAT", text, size, &e) != MSPH_OK) {
        c->s->err = e;
        return e.status;
    }
    return MSPH_OK;
}

/* the run-level records: counts and capacities, the appended files'
 * lengths, INDAT */
static int walk_run(struct ck *c, long long lengths[N_APPENDED])
{
    struct sph_state *s = c->s;
    int caps[4] = {s->np_cap, s->nb_cap, s->nct_cap, s->nplink};
    int st = make_group(c, "run");
    if (st == MSPH_OK)
        st = xfer(c, "run", "capacities", H5T_NATIVE_INT, caps, 4);
    if (st == MSPH_OK)
        st = xfer(c, "run", "file_lengths", H5T_NATIVE_LLONG, lengths,
                  N_APPENDED);
    return st;
}

int msph_checkpoint_write(struct sph_state *s)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    struct ck c = {.s = s, .writing = 1, .hash = 1469598103934665603ull};
    c.n1 = (size_t)s->np_cap + 1;
    c.b1 = (size_t)s->nb_cap + 1;
    c.c1 = (size_t)(s->nct_cap + 1);
    c.l1 = (size_t)s->nplink + 1;
    long long lengths[N_APPENDED];
    for (int k = 0; k < N_APPENDED; k++) {
        struct stat sb;
        lengths[k] = stat(appended[k], &sb) == 0 ? (long long)sb.st_size : -1;
    }
    char *indat = NULL;
    long indat_size = 0;
    int st = load_indat(&c, &indat, &indat_size);
    if (st != MSPH_OK)
        return st;
    c.f = H5Fcreate(CK_PARTIAL, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (c.f < 0) {
        free(indat);
        return msph_error_set(&s->err, MSPH_EIO, CK_PARTIAL, 0, NULL,
                              "cannot create the file");
    }
    int version = MSPH_CHECKPOINT_VERSION, kind = (int)sizeof(xz_t);
    st = put_attr(&c, "format_version", H5T_NATIVE_INT, &version);
    if (st == MSPH_OK)
        st = put_attr(&c, "xz_kind", H5T_NATIVE_INT, &kind);
    if (st == MSPH_OK)
        st = put_attr(&c, "itime", H5T_NATIVE_INT, &s->si->itime);
    if (st == MSPH_OK)
        st = put_attr(&c, "ngrab", H5T_NATIVE_INT, &s->si->ngrab);
    if (st == MSPH_OK)
        st = put_attr(&c, "time", H5T_NATIVE_FLOAT, &s->sr->time);
    if (st == MSPH_OK)
        st = walk_run(&c, lengths);
    if (st == MSPH_OK)
        st = xfer(&c, "run", "INDAT", H5T_NATIVE_UCHAR, indat,
                  (size_t)indat_size);
    free(indat);
    if (st == MSPH_OK)
        st = walk_state(&c);
    if (st == MSPH_OK)
        st = put_attr(&c, "state_hash", H5T_NATIVE_UINT64, &c.hash);
    if (H5Fclose(c.f) < 0 && st == MSPH_OK)
        st = bad(&c, "write error", NULL);
    if (st == MSPH_OK) { /* on the disk before it replaces the last one */
        int fd = open(CK_PARTIAL, O_RDONLY);
        if (fd < 0 || fsync(fd) != 0)
            st = bad(&c, "write error", NULL);
        if (fd >= 0)
            close(fd);
    }
    if (st == MSPH_OK && rename(CK_PARTIAL, CK_FILE) != 0)
        st = msph_error_set(&s->err, MSPH_EIO, CK_FILE, 0, NULL,
                            "cannot rename %s: %s", CK_PARTIAL,
                            strerror(errno));
    if (st != MSPH_OK)
        remove(CK_PARTIAL);
    return st;
}

/* frees the cell arrays and makes them anew with exactly nct and nplink,
 * the layout of the checkpointed run */
static int cells_as_saved(struct sph_state *s, int nct, int nplink)
{
    free(s->nc);
    free(s->nc_keep);
    free(s->ibox);
    s->nc = s->nc_keep = s->ibox = NULL;
    s->nct_cap = -1;
    s->nplink = 0;
    if (nct < 0)
        return MSPH_OK;
    return sph_cells_reserve(s, nct, nplink);
}

static int resume_open(struct ck *c)
{
    struct sph_state *s = c->s;
    if (access(CK_FILE, F_OK) != 0)
        return msph_error_set(&s->err, MSPH_ENOENT, CK_FILE, 0, NULL,
                              "no checkpoint in this folder: run `msph solve "
                              "--checkpoint` first");
    c->f = H5Fopen(CK_FILE, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (c->f < 0)
        return msph_error_set(&s->err, MSPH_EINPUT, CK_FILE, 0, NULL,
                              "not a readable HDF5 file (damaged or cut "
                              "checkpoint)");
    int version = 0, kind = 0;
    int st = get_attr(c, "format_version", H5T_NATIVE_INT, &version);
    if (st == MSPH_OK && version != MSPH_CHECKPOINT_VERSION)
        st = msph_error_set(&s->err, MSPH_EINPUT, CK_FILE, 0,
                            "format_version",
                            "format version %d, this msph reads version %d",
                            version, MSPH_CHECKPOINT_VERSION);
    if (st == MSPH_OK)
        st = get_attr(c, "xz_kind", H5T_NATIVE_INT, &kind);
    if (st == MSPH_OK && kind != (int)sizeof(xz_t))
        st = msph_error_set(&s->err, MSPH_EINPUT, CK_FILE, 0, "xz_kind",
                            "written by a run of XZ kind %d, this run "
                            "(precision_kind.2D) is of kind %d",
                            kind, (int)sizeof(xz_t));
    return st;
}

/* INDAT of the folder against the checkpoint's copy */
static int resume_indat(struct ck *c)
{
    char *now = NULL;
    long now_size = 0;
    int st = load_indat(c, &now, &now_size);
    if (st != MSPH_OK)
        return st;
    hid_t d = H5Dopen2(c->f, "run/INDAT", H5P_DEFAULT);
    hid_t sp = d >= 0 ? H5Dget_space(d) : -1;
    hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
    char *saved = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (saved == NULL ||
        (n > 0 && H5Dread(d, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                          saved) < 0))
        st = bad(c, "cannot read the dataset (damaged file)", "run/INDAT");
    else if (n != now_size || memcmp(saved, now, (size_t)n) != 0)
        st = msph_error_set(&c->s->err, MSPH_EINPUT, CK_FILE, 0, "run/INDAT",
                            "the checkpoint belongs to another run: INDAT "
                            "of this folder differs from the one it was "
                            "written with");
    else
        hash_bytes(c, now, (size_t)n);
    if (sp >= 0)
        H5Sclose(sp);
    if (d >= 0)
        H5Dclose(d);
    free(saved);
    free(now);
    return st;
}

/* DT, ENERGY, MovingBodyHistory.out back to their lengths: all checked
 * before any is cut */
static int resume_files(struct ck *c, const long long lengths[N_APPENDED])
{
    for (int k = 0; k < N_APPENDED; k++) {
        struct stat sb;
        long long now = stat(appended[k], &sb) == 0 ? (long long)sb.st_size : -1;
        if (now < lengths[k])
            return msph_error_set(&c->s->err, MSPH_EINPUT, appended[k], 0,
                                  NULL,
                                  "%lld bytes, shorter than the %lld bytes it "
                                  "had at the checkpoint %s: not the run the "
                                  "checkpoint was written in",
                                  now < 0 ? 0 : now, lengths[k], CK_FILE);
    }
    for (int k = 0; k < N_APPENDED; k++) {
        if (lengths[k] < 0 ? remove(appended[k]) != 0 && errno != ENOENT
                           : truncate(appended[k], (off_t)lengths[k]) != 0)
            return msph_error_set(&c->s->err, MSPH_EIO, appended[k], 0, NULL,
                                  "cannot cut the file back to its length at "
                                  "the checkpoint: %s",
                                  strerror(errno));
    }
    return MSPH_OK;
}

int msph_checkpoint_resume(struct sph_state *s)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    struct ck c = {.s = s, .writing = 0, .hash = 1469598103934665603ull,
                   .f = -1};
    int st = resume_open(&c);
    long long lengths[N_APPENDED];
    int caps[4] = {0};
    if (st == MSPH_OK)
        st = xfer(&c, "run", "capacities", H5T_NATIVE_INT, caps, 4);
    if (st == MSPH_OK && (caps[0] != s->np_cap || caps[1] != s->nb_cap))
        st = msph_error_set(&s->err, MSPH_EINPUT, CK_FILE, 0, "run/capacities",
                            "written for %d particles (%d boundary), this "
                            "run has %d (%d)",
                            caps[0], caps[1], s->np_cap, s->nb_cap);
    if (st == MSPH_OK)
        st = xfer(&c, "run", "file_lengths", H5T_NATIVE_LLONG, lengths,
                  N_APPENDED);
    if (st == MSPH_OK)
        st = resume_indat(&c);
    if (st == MSPH_OK && (st = cells_as_saved(s, caps[2], caps[3])) == MSPH_OK) {
        c.n1 = (size_t)s->np_cap + 1;
        c.b1 = (size_t)s->nb_cap + 1;
        c.c1 = (size_t)(s->nct_cap + 1);
        c.l1 = (size_t)s->nplink + 1;
        st = walk_state(&c);
    }
    uint64_t saved = 0;
    if (st == MSPH_OK)
        st = get_attr(&c, "state_hash", H5T_NATIVE_UINT64, &saved);
    if (st == MSPH_OK && saved != c.hash)
        st = msph_error_set(&s->err, MSPH_EINPUT, CK_FILE, 0, "state_hash",
                            "the state read does not match its hash "
                            "(damaged file)");
    if (c.f >= 0)
        H5Fclose(c.f);
    if (st == MSPH_OK)
        st = resume_files(&c, lengths);
    return st;
}
