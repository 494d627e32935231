/* porovib frame streams (specified in docs/FORMAT.md).
 *
 * A stream is a sequence of self-describing frames. On the wire, all integers
 * are little-endian and written field by field:
 *
 *   offset size  field
 *   0      4     magic "PVFR"
 *   4      2     format version (1)
 *   6      2     kind (pv_kind)
 *   8      2     dtype (pv_dtype)
 *   10     2     flags (bit 0: payload deflate-compressed with zlib)
 *   12     4     meta_len: bytes of metadata text that follow the header
 *   16     8     count: number of payload elements
 *   24     8     stored_len: payload bytes as stored (compressed or not)
 *   32     4     CRC-32 (zlib) of bytes 0..31
 *   36     meta_len bytes of metadata: "key=value\n" lines, UTF-8
 *   ...    stored_len payload bytes
 *   ...    4     CRC-32 of everything from offset 0 to the end of the payload
 *
 * Payload elements are float64 or complex128 (re, im float64), little-endian.
 * The metadata describes the axes: n1, o1, d1, label1, unit1 (axis 1 varies
 * fastest), optional coords1 (explicit comma list for a non-uniform axis) or
 * labels1 (comma list for a categorical axis such as a component); the
 * product of n1..nK equals count. Repeated key "history" lines record each
 * tool that touched the frame. Readers validate every size before allocating.
 */
#ifndef PV_FRAME_H
#define PV_FRAME_H

#include <stdio.h>

#include "pv_common.h"

#define PV_FRAME_MAGIC "PVFR"
#define PV_FRAME_VERSION 1
#define PV_FRAME_HEADER_BYTES 36
#define PV_META_MAX_BYTES (1u << 20)                  /* 1 MiB of metadata text */
#define PV_PAYLOAD_MAX_BYTES ((uint64_t)1 << 31)      /* 2 GiB decoded payload */
#define PV_MAX_AXES 8
/* Metadata key that allows non-finite payload values; its value says what they mean
 * (e.g. "NaN: quantity does not apply to this component"). */
#define PV_META_NONFINITE "payload.nonfinite"

typedef enum {
    PV_KIND_TABLE = 1,    /* generic numbers (tests, pvstat tables) */
    PV_KIND_KERNEL = 2,   /* raw half-space transfer functions (pvkernel raw=y) */
    PV_KIND_GROUND = 3,   /* projected ground compliance + receiver functions (pvkernel) */
    PV_KIND_COUPLED = 4,  /* per-unit-axle-load transfer functions (pvcouple) */
    PV_KIND_LOADED = 5,   /* train-weighted response spectra (pvload) */
    PV_KIND_HISTORY = 6,  /* time histories (pvifft) */
    PV_KIND_SPECTRUM = 7, /* receiver-frequency spectra (pvifft) */
    PV_KIND_STAT = 8      /* maxima and vibration measures (pvstat) */
} pv_kind;
#define PV_KIND_MAX 8

typedef enum { PV_F64 = 1, PV_C128 = 2 } pv_dtype;

typedef struct {
    char *key;
    char *val;
} pv_kv;

/* Ordered key=value list. Keys are [A-Za-z0-9_.:-]+, values contain no newline.
 * A setter that fails (invalid key or value, out of memory) marks the list:
 * failed stays set and failed_key names the first key that could not be set,
 * so that pv_write refuses a frame whose metadata is incomplete even where the
 * caller did not check the setter's return value. */
typedef struct {
    pv_kv *kv;
    size_t n, cap;
    int failed;
    char failed_key[48];
} pv_meta;

typedef struct {
    pv_kind kind;
    pv_dtype dtype;
    uint64_t count; /* elements */
    void *data;     /* count * pv_dtype_size(dtype) bytes, owned */
    pv_meta meta;
} pv_frame;

typedef struct {
    char label[64];
    char unit[32];
    size_t n;
    double o, d;     /* uniform axis: coordinate j is o + j d */
    double *coords;  /* non-uniform axis: n explicit coordinates (owned), else NULL */
    char **labels;   /* categorical axis: n names (owned), else NULL */
} pv_axis;

/* ---- kinds and types ---- */
const char *pv_kind_name(int kind);          /* "ground", ...; "unknown" */
int pv_kind_from_name(const char *name);     /* -1 if unknown */
size_t pv_dtype_size(int dtype);             /* 8, 16; 0 if unknown */
const char *pv_dtype_name(int dtype);        /* "float64", "complex128" */

/* ---- metadata ---- */
int pv_meta_set(pv_meta *m, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ; /* replaces the first entry with that key, or appends */
int pv_meta_add(pv_meta *m, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ; /* always appends (history lines) */
const char *pv_meta_get(const pv_meta *m, const char *key); /* first match or NULL */
int pv_meta_get_double(const pv_meta *m, const char *key, double *out); /* -1 missing/bad */
int pv_meta_get_long(const pv_meta *m, const char *key, long *out);
int pv_meta_copy(pv_meta *dst, const pv_meta *src); /* appends all of src */
void pv_meta_free(pv_meta *m);
int pv_meta_del(pv_meta *m, const char *key);       /* removes every entry; returns how many */
int pv_meta_valid_key(const char *key);             /* 1 if [A-Za-z0-9_.:-]+ */
int pv_meta_valid_value(const char *val);           /* 1 if UTF-8 without control chars but tab */

/* ---- frames ---- */
/* Allocates a zeroed payload of count elements; meta starts empty. */
int pv_frame_init(pv_frame *f, pv_kind kind, pv_dtype dtype, uint64_t count, pv_err *err);
void pv_frame_free(pv_frame *f);
/* Axis i is 1-based. */
int pv_frame_set_axis(pv_frame *f, int i, const char *label, size_t n, double o, double d,
                      const char *unit);
int pv_frame_set_axis_coords(pv_frame *f, int i, const char *label, size_t n,
                             const double *coords, const char *unit);
int pv_frame_set_axis_labels(pv_frame *f, int i, const char *label, size_t n,
                             const char *const *names);
int pv_frame_naxes(const pv_frame *f);                        /* consecutive n1..nK present */
int pv_frame_axis(const pv_frame *f, int i, pv_axis *ax, pv_err *err); /* fills ax */
void pv_axis_free(pv_axis *ax);
double pv_axis_coord(const pv_axis *ax, size_t j);
int pv_axis_find_label(const pv_axis *ax, const char *name); /* index or -1 */
/* Checks that the axes are consistent with count (product of n equals count). */
int pv_frame_check_axes(const pv_frame *f, pv_err *err);
/* Appends "history=<tool> <version> <args...>" (args quoted if they contain
 * spaces; bytes that are not UTF-8 written as \xNN), and, if resolved is not
 * NULL, "history.resolved=<tool> <resolved>" (every parameter as the tool used it). */
int pv_frame_add_history(pv_frame *f, const char *tool, int argc, char **argv);
int pv_frame_add_history_resolved(pv_frame *f, const char *tool, int argc, char **argv,
                                  const char *resolved);
/* 1 for the keys that repeat, one entry per tool: history, history.resolved. */
int pv_meta_is_history_key(const char *key);
/* Marks the metadata as failed (see pv_meta) for key. */
void pv_meta_mark_failed(pv_meta *m, const char *key);
/* True for a metadata key that belongs to axis i's description (n1, o1, ...). */
int pv_meta_is_axis_key(const char *key);
/* Fails with a message naming the expected and the actual kind. */
int pv_frame_expect_kind(const pv_frame *f, pv_kind kind, const char *tool, pv_err *err);

/* ---- streams ---- */
typedef struct pv_reader pv_reader;
typedef struct pv_writer pv_writer;

/* name is used in messages ("<stdin>" or a path). The FILE is not closed. */
pv_reader *pv_reader_new(FILE *fp, const char *name);
/* Returns 1 and fills *f (caller frees with pv_frame_free), 0 at a clean end of
 * stream, -1 on error (message names the stream and the byte offset). */
int pv_read(pv_reader *r, pv_frame *f, pv_err *err);
uint64_t pv_reader_offset(const pv_reader *r); /* bytes consumed so far */
uint64_t pv_reader_frames(const pv_reader *r); /* frames read so far */
/* How the last frame read was stored: payload bytes on the wire, and 1 if deflated. */
void pv_reader_last(const pv_reader *r, uint64_t *stored_len, int *deflated);
void pv_reader_free(pv_reader *r);

/* level: 0 = store, 1..9 = deflate level. */
pv_writer *pv_writer_new(FILE *fp, const char *name, int level);
/* Writes one frame; an EPIPE from the reader downstream gives cls PV_ERR_EPIPE.
 * Refuses (writing nothing) a frame whose metadata setters failed, and a
 * payload with a NaN or an infinity unless the frame's metadata key
 * PV_META_NONFINITE says what such values mean there. */
int pv_write(pv_writer *w, const pv_frame *f, pv_err *err);
/* Flushes and checks for deferred write errors; frees w. */
int pv_writer_close(pv_writer *w, pv_err *err);

#endif
