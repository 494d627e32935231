/* Frame streams on the wire (docs/FORMAT.md): a 36-byte little-endian header
 * protected by its own CRC, metadata text, the payload (optionally deflated),
 * and a trailer CRC over all of it. The reader trusts nothing: every size is
 * checked against the limits before any allocation, and buffers grow only as
 * bytes actually arrive, so a lying header cannot make it allocate much. */
#include "frame.h"
#include "frame_priv.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define FLAG_DEFLATE 0x0001u
#define FLAGS_KNOWN FLAG_DEFLATE
#define DEFLATE_MAX_RATIO 1032u /* no deflate stream expands more than this */
#define READ_CHUNK ((size_t)1 << 20)

/* The fuzzer cannot forge CRCs; in a fuzzing build a mismatch is ignored so
 * that it reaches the parsing code behind them. Never defined in releases. */
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
#define CRC_ENFORCED 0
#else
#define CRC_ENFORCED 1
#endif

static int host_is_le(void)
{
    const uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b == 1;
}

static void put16(unsigned char *p, uint16_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
}
static void put32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}
static void put64(unsigned char *p, uint64_t v)
{
    for (int i = 0; i < 8; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}
static uint16_t get16(const unsigned char *p)
{
    return (uint16_t)(p[0] | (p[1] << 8));
}
static uint32_t get32(const unsigned char *p)
{
    uint32_t v = 0;
    for (int i = 3; i >= 0; i--)
        v = (v << 8) | p[i];
    return v;
}
static uint64_t get64(const unsigned char *p)
{
    uint64_t v = 0;
    for (int i = 7; i >= 0; i--)
        v = (v << 8) | p[i];
    return v;
}

/* Reverses each 8-byte word in place (payload on a big-endian host). */
static void swap64(unsigned char *p, size_t nbytes)
{
    for (size_t i = 0; i + 8 <= nbytes; i += 8)
        for (int j = 0; j < 4; j++) {
            unsigned char t = p[i + j];
            p[i + j] = p[i + 7 - j];
            p[i + 7 - j] = t;
        }
}

/* zlib's crc32 takes a uInt length: feed big buffers in pieces. */
static uint32_t crc_update(uint32_t crc, const void *buf, size_t n)
{
    const unsigned char *p = buf;
    while (n) {
        uInt k = n > (1u << 30) ? (1u << 30) : (uInt)n;
        crc = (uint32_t)crc32(crc, p, k);
        p += k;
        n -= k;
    }
    return crc;
}

/* ------------------------------------------------------------------ reader */

struct pv_reader {
    FILE *fp;
    char *name;
    uint64_t offset; /* bytes consumed */
    uint64_t frames; /* frames read */
    int failed;      /* after an error the stream position is unknown */
    uint64_t last_stored;
    int last_deflated;
};

pv_reader *pv_reader_new(FILE *fp, const char *name)
{
    pv_reader *r = calloc(1, sizeof *r);
    if (!r)
        return NULL;
    r->name = strdup(name ? name : "<stream>");
    if (!r->name) {
        free(r);
        return NULL;
    }
    r->fp = fp;
    return r;
}

void pv_reader_free(pv_reader *r)
{
    if (r) {
        free(r->name);
        free(r);
    }
}

uint64_t pv_reader_offset(const pv_reader *r)
{
    return r->offset;
}

uint64_t pv_reader_frames(const pv_reader *r)
{
    return r->frames;
}

void pv_reader_last(const pv_reader *r, uint64_t *stored_len, int *deflated)
{
    if (stored_len)
        *stored_len = r->last_stored;
    if (deflated)
        *deflated = r->last_deflated;
}

/* Context of the frame being read, for messages. */
typedef struct {
    pv_reader *r;
    uint64_t start; /* byte offset of the frame */
    pv_err *err;
} rctx;

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static int rfail(const rctx *c, pv_errclass cls, const char *fmt, ...)
{
    char why[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, fmt, ap);
    va_end(ap);
    c->r->failed = 1;
    return pv_fail(c->err, cls, "%s: frame %llu at byte %llu: %s", c->r->name,
                   (unsigned long long)c->r->frames, (unsigned long long)c->start, why);
}

/* Reads exactly n bytes of `what`; returns the number read (short on EOF). */
static int read_exact(const rctx *c, void *buf, size_t n, const char *what)
{
    size_t got = fread(buf, 1, n, c->r->fp);
    uint64_t at = c->r->offset;
    c->r->offset += got;
    if (got == n)
        return 0;
    if (ferror(c->r->fp))
        return rfail(c, PV_ERR_RUNTIME, "read error in %s at byte %llu: %s", what,
                     (unsigned long long)(at + got), strerror(errno));
    return rfail(c, PV_ERR_FORMAT,
                 "truncated stream: %s needs %zu bytes at byte %llu, only %zu present", what, n,
                 (unsigned long long)at, got);
}

/* Reads n bytes into a buffer that grows as the data arrives. */
static int read_growing(const rctx *c, size_t n, unsigned char **out, const char *what)
{
    size_t cap = n < READ_CHUNK ? n : READ_CHUNK, have = 0;
    unsigned char *buf = malloc(cap ? cap : 1);
    if (!buf)
        return rfail(c, PV_ERR_RUNTIME, "out of memory for %s", what);
    uint64_t at = c->r->offset;
    while (have < n) {
        if (have == cap) {
            size_t ncap = cap > n / 2 ? n : 2 * cap;
            unsigned char *nb = realloc(buf, ncap);
            if (!nb) {
                free(buf);
                return rfail(c, PV_ERR_RUNTIME, "out of memory for %zu bytes of %s", ncap,
                             what);
            }
            buf = nb;
            cap = ncap;
        }
        size_t got = fread(buf + have, 1, cap - have, c->r->fp);
        have += got;
        c->r->offset += got;
        if (got == 0) {
            int e = errno, bad = ferror(c->r->fp);
            free(buf);
            if (bad)
                return rfail(c, PV_ERR_RUNTIME, "read error in %s at byte %llu: %s", what,
                             (unsigned long long)(at + have), strerror(e));
            return rfail(c, PV_ERR_FORMAT,
                         "truncated stream: %s needs %zu bytes at byte %llu, only %zu present",
                         what, n, (unsigned long long)at, have);
        }
    }
    *out = buf;
    return 0;
}

static int inflate_payload(const rctx *c, const unsigned char *in, size_t in_len,
                           unsigned char *out, size_t out_len)
{
    unsigned char dummy;
    uLongf dlen = out_len;
    uLong slen = in_len;
    int zr = uncompress2(out_len ? out : &dummy, &dlen, in, &slen);
    /* uncompress2 reports Z_BUF_ERROR only when the output is full: either
     * more output was coming, or the input ran out before the stream's end. */
    if (zr == Z_BUF_ERROR && slen < in_len)
        return rfail(c, PV_ERR_FORMAT,
                     "payload inflates to more than the %zu bytes the header count gives",
                     out_len);
    if (zr == Z_BUF_ERROR)
        return rfail(c, PV_ERR_FORMAT,
                     "corrupt or incomplete compressed payload (the deflate stream does not "
                     "end)");
    if (zr == Z_MEM_ERROR)
        return rfail(c, PV_ERR_RUNTIME, "out of memory inflating the payload");
    if (zr != Z_OK)
        return rfail(c, PV_ERR_FORMAT, "corrupt or incomplete compressed payload (inflate: %s)",
                     zError(zr));
    if (dlen != out_len)
        return rfail(c, PV_ERR_FORMAT, "payload inflates to %lu bytes, header count needs %zu",
                     (unsigned long)dlen, out_len);
    if (slen != in_len)
        return rfail(c, PV_ERR_FORMAT, "%zu stray bytes after the end of the deflate stream",
                     in_len - (size_t)slen);
    return 0;
}

/* The fixed header of a frame, decoded. */
typedef struct {
    unsigned char raw[PV_FRAME_HEADER_BYTES];
    unsigned kind, dtype, flags;
    uint32_t meta_len;
    uint64_t count, stored;
    size_t es, bytes; /* element size, decoded payload bytes */
} header;

static int check_sizes(const rctx *c, header *hd);

/* Reads and validates the header: every size is checked before anything is
 * allocated. Returns 1, 0 at a clean end of stream, -1 on error. */
static int read_header(const rctx *c, header *hd)
{
    pv_reader *r = c->r;
    unsigned char *h = hd->raw;
    size_t got = fread(h, 1, PV_FRAME_HEADER_BYTES, r->fp);
    r->offset += got;
    if (got == 0 && !ferror(r->fp))
        return 0; /* clean end at a frame boundary */
    if (got < PV_FRAME_HEADER_BYTES) {
        if (ferror(r->fp))
            return rfail(c, PV_ERR_RUNTIME, "read error in header: %s", strerror(errno));
        return rfail(c, PV_ERR_FORMAT, "truncated stream: header needs %d bytes, only %zu present",
                     PV_FRAME_HEADER_BYTES, got);
    }
    if (memcmp(h, PV_FRAME_MAGIC, 4) != 0) {
        char shown[5];
        for (int i = 0; i < 4; i++)
            shown[i] = (h[i] >= 0x20 && h[i] < 0x7F) ? (char)h[i] : '?';
        shown[4] = '\0';
        return rfail(c, PV_ERR_FORMAT, "bad magic '%s' (not a porovib frame stream%s)", shown,
                     r->frames ? ", or garbage after the last frame" : "");
    }
    uint32_t hcrc = get32(h + 32), hcalc = crc_update(0, h, 32);
    if (hcrc != hcalc && CRC_ENFORCED)
        return rfail(c, PV_ERR_FORMAT, "header CRC mismatch (stored 0x%08x, computed 0x%08x)", hcrc,
                     hcalc);
    unsigned version = get16(h + 4);
    hd->kind = get16(h + 6);
    hd->dtype = get16(h + 8);
    hd->flags = get16(h + 10);
    hd->meta_len = get32(h + 12);
    hd->count = get64(h + 16);
    hd->stored = get64(h + 24);
    if (version != PV_FRAME_VERSION)
        return rfail(c, PV_ERR_FORMAT, "unsupported format version %u (this reader knows %d)", version,
                     PV_FRAME_VERSION);
    if (hd->kind < 1 || hd->kind > PV_KIND_MAX)
        return rfail(c, PV_ERR_FORMAT, "unknown frame kind %u", hd->kind);
    hd->es = pv_dtype_size((int)hd->dtype);
    if (!hd->es)
        return rfail(c, PV_ERR_FORMAT, "unknown dtype %u", hd->dtype);
    if (hd->flags & ~FLAGS_KNOWN)
        return rfail(c, PV_ERR_FORMAT, "unknown flag bits 0x%04x", hd->flags & ~FLAGS_KNOWN);
    return check_sizes(c, hd);
}

/* The metadata, payload and stored lengths against the limits and each other. */
static int check_sizes(const rctx *c, header *hd)
{
    if (hd->meta_len > PV_META_MAX_BYTES)
        return rfail(c, PV_ERR_FORMAT, "metadata length %lu exceeds the limit of %u bytes",
                     (unsigned long)hd->meta_len, PV_META_MAX_BYTES);
    if (hd->count > PV_PAYLOAD_MAX_BYTES / hd->es)
        return rfail(c, PV_ERR_FORMAT, "element count %llu (%s) exceeds the payload limit of %llu bytes",
                     (unsigned long long)hd->count, pv_dtype_name((int)hd->dtype),
                     (unsigned long long)PV_PAYLOAD_MAX_BYTES);
    hd->bytes = (size_t)(hd->count * hd->es);
    if (hd->flags & FLAG_DEFLATE) {
        uLong bound = compressBound((uLong)hd->bytes);
        if (hd->stored < 8 || hd->stored > bound || hd->bytes / DEFLATE_MAX_RATIO > hd->stored)
            return rfail(c, PV_ERR_FORMAT, "stored length %llu is implausible for %zu bytes deflated",
                         (unsigned long long)hd->stored, hd->bytes);
    } else if (hd->stored != hd->bytes) {
        return rfail(c, PV_ERR_FORMAT, "stored length %llu differs from the %zu bytes of %llu %s elements",
                     (unsigned long long)hd->stored, hd->bytes, (unsigned long long)hd->count,
                     pv_dtype_name((int)hd->dtype));
    }
    return 1;
}

/* Metadata, payload and trailer; the trailer CRC covers all three. */
static int read_body(const rctx *c, const header *hd, unsigned char **meta, unsigned char **payload)
{
    *meta = *payload = NULL;
    if (read_growing(c, hd->meta_len, meta, "metadata") != 0)
        return -1;
    if (read_growing(c, (size_t)hd->stored, payload, "payload") != 0)
        return -1;
    unsigned char t[4];
    if (read_exact(c, t, 4, "trailer CRC") != 0)
        return -1;
    uint32_t tcalc = crc_update(crc_update(crc_update(0, hd->raw, sizeof hd->raw), *meta, hd->meta_len),
                                *payload, (size_t)hd->stored);
    if (get32(t) != tcalc && CRC_ENFORCED)
        return rfail(c, PV_ERR_FORMAT, "CRC mismatch (stored 0x%08lx, computed 0x%08lx)",
                     (unsigned long)get32(t), (unsigned long)tcalc);
    return 0;
}

/* The payload as host doubles: inflated if it was deflated. */
static int decode_payload(const rctx *c, const header *hd, unsigned char **payload)
{
    if (hd->flags & FLAG_DEFLATE) {
        unsigned char *dec = hd->bytes ? malloc(hd->bytes) : NULL;
        if (hd->bytes && !dec)
            return rfail(c, PV_ERR_RUNTIME, "out of memory for %zu payload bytes", hd->bytes);
        if (inflate_payload(c, *payload, (size_t)hd->stored, dec, hd->bytes) != 0) {
            free(dec);
            return -1;
        }
        free(*payload);
        *payload = dec;
    } else if (hd->bytes == 0) {
        free(*payload);
        *payload = NULL;
    }
    if (!host_is_le())
        swap64(*payload, hd->bytes);
    return 0;
}

int pv_read(pv_reader *r, pv_frame *f, pv_err *err)
{
    memset(f, 0, sizeof *f);
    rctx c = {r, r->offset, err};
    if (r->failed)
        return rfail(&c, PV_ERR_FORMAT, "stream unusable after an earlier error");
    header hd;
    int rc = read_header(&c, &hd);
    if (rc <= 0)
        return rc;
    unsigned char *meta = NULL, *payload = NULL;
    char why[256];
    if (read_body(&c, &hd, &meta, &payload) != 0)
        goto fail;
    if (pv_meta_decode(&f->meta, (const char *)meta, hd.meta_len, why, sizeof why) != 0) {
        rfail(&c, PV_ERR_FORMAT, "%s", why);
        goto fail;
    }
    free(meta);
    meta = NULL;
    if (decode_payload(&c, &hd, &payload) != 0)
        goto fail;
    f->kind = (pv_kind)hd.kind;
    f->dtype = (pv_dtype)hd.dtype;
    f->count = hd.count;
    f->data = payload;
    r->last_stored = hd.stored;
    r->last_deflated = (hd.flags & FLAG_DEFLATE) != 0;
    r->frames++;
    return 1;

fail:
    free(meta);
    free(payload);
    pv_meta_free(&f->meta);
    memset(f, 0, sizeof *f);
    return -1;
}

/* ------------------------------------------------------------------ writer */

struct pv_writer {
    FILE *fp;
    char *name;
    int level;
    int failed; /* errno of the first write error, or 0 */
    uint64_t frames; /* frames written, for messages */
};

pv_writer *pv_writer_new(FILE *fp, const char *name, int level)
{
    pv_writer *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->name = strdup(name ? name : "<stream>");
    if (!w->name) {
        free(w);
        return NULL;
    }
    w->fp = fp;
    w->level = level < 0 ? 0 : level > 9 ? 9 : level;
    return w;
}

static int write_error(pv_writer *w, int e, pv_err *err)
{
    if (!e)
        e = EIO;
    if (!w->failed)
        w->failed = e;
    return pv_fail(err, e == EPIPE ? PV_ERR_EPIPE : PV_ERR_RUNTIME, "write error on %s: %s",
                   w->name, strerror(e));
}

static int put_bytes(pv_writer *w, const void *buf, size_t n, pv_err *err)
{
    if (n == 0)
        return 0;
    errno = 0;
    if (fwrite(buf, 1, n, w->fp) != n)
        return write_error(w, errno, err);
    return 0;
}

/* What a frame must be before anything of it is written: a known kind and
 * dtype, a bounded payload, complete metadata and finite numbers (unless it
 * declares them). */
static int check_writable(const pv_writer *w, const pv_frame *f, size_t es, pv_err *err)
{
    if (!es || f->kind < 1 || f->kind > PV_KIND_MAX)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write a frame of kind %d, dtype %d",
                       (int)f->kind, (int)f->dtype);
    if (f->count > PV_PAYLOAD_MAX_BYTES / es || (f->count && !f->data))
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write a payload of %llu elements",
                       (unsigned long long)f->count);
    if (f->meta.failed)
        return pv_fail(err, PV_ERR_RUNTIME,
                       "%s frame %llu not written: its metadata is incomplete (setting '%s' failed: "
                       "invalid value or out of memory)", w->name, (unsigned long long)w->frames,
                       f->meta.failed_key);
    if (!pv_meta_get(&f->meta, PV_META_NONFINITE)) {
        size_t nd = (size_t)f->count * (es / 8);
        const double *d = f->data;
        for (size_t j = 0; j < nd; j++)
            if (!isfinite(d[j]))
                return pv_fail(err, PV_ERR_RUNTIME,
                               "%s frame %llu not written: payload element %zu is %s (a numerical "
                               "failure upstream of this write)", w->name, (unsigned long long)w->frames,
                               j / (es / 8), isnan(d[j]) ? "NaN" : "infinite");
    }
    return 0;
}

/* The payload as it is stored: little-endian bytes (swapped points to a
 * copy when the host is not), then deflated if that shrinks it (packed). */
typedef struct {
    const unsigned char *body;
    size_t stored;
    unsigned flags;
    unsigned char *swapped, *packed;
} stored_payload;

static int store_payload(const pv_writer *w, const pv_frame *f, size_t raw, stored_payload *sp, pv_err *err)
{
    const unsigned char *le = f->data;
    *sp = (stored_payload){0};
    if (!host_is_le() && raw) {
        if (!(sp->swapped = malloc(raw))) return pv_fail(err, PV_ERR_RUNTIME, "out of memory for %zu bytes", raw);
        memcpy(sp->swapped, f->data, raw);
        swap64(sp->swapped, raw);
        le = sp->swapped;
    }
    sp->body = le;
    sp->stored = raw;
    if (w->level > 0 && raw > 0) {
        uLongf plen = compressBound((uLong)raw);
        sp->packed = malloc(plen);
        if (sp->packed && compress2(sp->packed, &plen, le, (uLong)raw, w->level) == Z_OK && plen < raw) {
            sp->body = sp->packed;
            sp->stored = plen;
            sp->flags |= FLAG_DEFLATE;
        }
    }
    return 0;
}

/* The header, the metadata, the payload and the trailing CRC, then a flush:
 * downstream tools see each frame as soon as it is complete. */
static int put_frame(pv_writer *w, const pv_frame *f, const char *meta, size_t meta_len, const stored_payload *sp,
                     pv_err *err)
{
    unsigned char h[PV_FRAME_HEADER_BYTES];
    memcpy(h, PV_FRAME_MAGIC, 4);
    put16(h + 4, PV_FRAME_VERSION);
    put16(h + 6, (uint16_t)f->kind);
    put16(h + 8, (uint16_t)f->dtype);
    put16(h + 10, (uint16_t)sp->flags);
    put32(h + 12, (uint32_t)meta_len);
    put64(h + 16, f->count);
    put64(h + 24, sp->stored);
    put32(h + 32, crc_update(0, h, 32));
    unsigned char t[4];
    put32(t, crc_update(crc_update(crc_update(0, h, sizeof h), meta, meta_len), sp->body, sp->stored));
    if (put_bytes(w, h, sizeof h, err) || put_bytes(w, meta, meta_len, err) ||
        put_bytes(w, sp->body, sp->stored, err) || put_bytes(w, t, 4, err))
        return -1;
    errno = 0;
    if (fflush(w->fp) != 0) return write_error(w, errno, err);
    return 0;
}

int pv_write(pv_writer *w, const pv_frame *f, pv_err *err)
{
    if (w->failed)
        return write_error(w, w->failed, err);
    size_t es = pv_dtype_size(f->dtype);
    if (check_writable(w, f, es, err)) return -1;
    size_t raw = (size_t)f->count * es;
    char *meta;
    size_t meta_len;
    if (pv_meta_encode(&f->meta, &meta, &meta_len) != 0)
        return pv_fail(err, PV_ERR_RUNTIME, "frame metadata has an invalid key or value");
    if (meta_len > PV_META_MAX_BYTES) {
        free(meta);
        return pv_fail(err, PV_ERR_RUNTIME, "frame metadata of %zu bytes exceeds the limit %u",
                       meta_len, PV_META_MAX_BYTES);
    }
    stored_payload sp;
    int rc = store_payload(w, f, raw, &sp, err);
    if (rc == 0) rc = put_frame(w, f, meta, meta_len, &sp, err);
    free(meta);
    free(sp.swapped);
    free(sp.packed);
    if (rc == 0)
        w->frames++;
    return rc;
}

int pv_writer_close(pv_writer *w, pv_err *err)
{
    if (!w)
        return 0;
    int rc = 0;
    errno = 0;
    if (w->failed)
        rc = write_error(w, w->failed, err);
    else if (fflush(w->fp) != 0 || ferror(w->fp))
        rc = write_error(w, errno, err);
    free(w->name);
    free(w);
    return rc;
}
