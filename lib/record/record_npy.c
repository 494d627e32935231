/* NumPy .npy records (record.h): format 1.0-3.0, a C-order array of shape
 * (N,) or (N, C) (samples by channels), little- or big-endian float64,
 * float32, int16, int32 or int64. The file does not say the rate: it is the
 * caller's (rate=). Channels are named 1..C. The header is checked before
 * any sample is read, and a file shorter than its shape is an error. */
#include "record.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    FILE *fp;
    int own;
    size_t size;   /* bytes per value */
    char kind;     /* f, i */
    int swap;      /* big-endian file */
    unsigned char *raw;
    size_t rawcap;
} npy_state;

static int bad(const pv_record *r, const char *why, pv_err *err)
{
    return pv_fail(err, PV_ERR_FORMAT, "%s: not a .npy record: %s", r->path, why);
}

/* The value of 'key': in the header dictionary, as text up to the next
 * top-level ',' or '}'. */
static int dict_value(const char *hdr, const char *key, char *out, size_t cap)
{
    char pat[32];
    snprintf(pat, sizeof pat, "'%s'", key);
    const char *p = strstr(hdr, pat);
    if (!p)
        return -1;
    p += strlen(pat);
    while (isspace((unsigned char)*p))
        p++;
    if (*p++ != ':')
        return -1;
    while (isspace((unsigned char)*p))
        p++;
    size_t n = 0;
    int depth = 0;
    for (; *p && n + 1 < cap; p++) {
        if (*p == '(')
            depth++;
        else if (*p == ')')
            depth--;
        else if (depth == 0 && (*p == ',' || *p == '}'))
            break;
        out[n++] = *p;
    }
    out[n] = '\0';
    return depth == 0 && n > 0 ? 0 : -1;
}

static int parse_descr(pv_record *r, npy_state *s, const char *d, pv_err *err)
{
    /* '<f8', '>i4', '|i1' is not taken */
    if (strlen(d) != 5 || d[0] != '\'' || d[4] != '\'' || !strchr("<>=", d[1]))
        return bad(r, "dtype is not one of '<f8' '<f4' '<i2' '<i4' '<i8' (or big-endian)", err);
    s->swap = d[1] == '>';
    s->kind = d[2];
    s->size = (size_t)(d[3] - '0');
    int ok = (s->kind == 'f' && (s->size == 4 || s->size == 8)) ||
             (s->kind == 'i' && (s->size == 2 || s->size == 4 || s->size == 8));
    if (!ok)
        return bad(r, "dtype is not one of '<f8' '<f4' '<i2' '<i4' '<i8' (or big-endian)", err);
    snprintf(r->encoding, sizeof r->encoding, "%c%c%zu", d[1], s->kind, s->size);
    return 0;
}

/* "(N,)" or "(N, C)" */
static int parse_shape(pv_record *r, const char *t, pv_err *err)
{
    unsigned long long n = 0, c = 1;
    char tail[8] = "";
    int k = sscanf(t, " ( %llu , %llu %7s", &n, &c, tail);
    if (k == 3 && !strcmp(tail, ")"))
        ;
    else if (sscanf(t, " ( %llu , %7s", &n, tail) == 2 && !strcmp(tail, ")"))
        c = 1;
    else
        return bad(r, "shape is not (samples,) or (samples, channels)", err);
    if (strchr(t, '-'))
        return bad(r, "a negative shape", err);
    if (n < 2 || c < 1 || c > PV_REC_MAX_CHANNELS || n > (1ULL << 40))
        return pv_fail(err, PV_ERR_FORMAT, "%s: shape (%llu, %llu): 2 samples at least and 1..%d channels", r->path,
                       n, c, PV_REC_MAX_CHANNELS);
    r->nsamples = n;
    r->nch = (size_t)c;
    return 0;
}

static int read_header(pv_record *r, npy_state *s, pv_err *err)
{
    unsigned char pre[12];
    if (fread(pre, 1, 10, s->fp) != 10 || memcmp(pre, "\x93NUMPY", 6))
        return bad(r, "no \\x93NUMPY magic", err);
    int major = pre[6];
    size_t hlen = pre[8] | (size_t)pre[9] << 8;
    if (major == 2 || major == 3) {
        if (fread(pre + 10, 1, 2, s->fp) != 2)
            return bad(r, "truncated header", err);
        hlen |= (size_t)pre[10] << 16 | (size_t)pre[11] << 24;
    } else if (major != 1) {
        return bad(r, "format version is not 1, 2 or 3", err);
    }
    if (hlen == 0 || hlen > 65536)
        return bad(r, "header length out of range", err);
    char *hdr = malloc(hlen + 1);
    if (!hdr)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    int rc = fread(hdr, 1, hlen, s->fp) == hlen ? 0 : bad(r, "truncated header", err);
    hdr[hlen] = '\0';
    char descr[32], order[16], shape[96];
    if (!rc && (strlen(hdr) != hlen || dict_value(hdr, "descr", descr, sizeof descr) ||
                dict_value(hdr, "fortran_order", order, sizeof order) ||
                dict_value(hdr, "shape", shape, sizeof shape)))
        rc = bad(r, "the header lacks descr, fortran_order or shape", err);
    if (!rc && strcmp(order, "False"))
        rc = bad(r, "fortran_order is not False (save a C-order array)", err);
    if (!rc)
        rc = parse_descr(r, s, descr, err) || parse_shape(r, shape, err) ? -1 : 0;
    free(hdr);
    return rc;
}

static double value(const npy_state *s, const unsigned char *p)
{
    unsigned char b[8];
    for (size_t i = 0; i < s->size; i++)
        b[i] = s->swap ? p[s->size - 1 - i] : p[i];
    union { double d; float f; int16_t i2; int32_t i4; int64_t i8; unsigned char c[8]; } u;
    memcpy(u.c, b, s->size);
    if (s->kind == 'f')
        return s->size == 8 ? u.d : u.f;
    return s->size == 2 ? u.i2 : s->size == 4 ? u.i4 : (double)u.i8;
}

static int npy_read(pv_record *r, double *buf, size_t n, size_t *got, pv_err *err)
{
    npy_state *s = r->priv;
    uint64_t left = r->nsamples - r->done;
    size_t k = (uint64_t)n < left ? n : (size_t)left;
    size_t bytes = k * r->nch * s->size;
    if (bytes > s->rawcap) {
        unsigned char *p = realloc(s->raw, bytes);
        if (!p)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        s->raw = p;
        s->rawcap = bytes;
    }
    if (fread(s->raw, 1, bytes, s->fp) != bytes)
        return pv_fail(err, PV_ERR_FORMAT, "%s: truncated: the data end before sample %llu of %llu", r->path,
                       (unsigned long long)(r->done + k), (unsigned long long)r->nsamples);
    for (size_t i = 0; i < k * r->nch; i++)
        buf[i] = value(s, s->raw + i * s->size);
    *got = k;
    return 0;
}

static void npy_close(pv_record *r)
{
    npy_state *s = r->priv;
    if (!s)
        return;
    if (s->own && s->fp)
        fclose(s->fp);
    free(s->raw);
    free(s);
    r->priv = NULL;
}

int pv_rec_npy_open(pv_record *r, const pv_rec_opts *o, pv_err *err)
{
    npy_state *s = calloc(1, sizeof *s);
    if (!s)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    r->priv = s;
    r->close = npy_close;
    r->read = npy_read;
    s->own = strcmp(r->path, "-") != 0;
    s->fp = s->own ? fopen(r->path, "rb") : stdin;
    if (!s->fp) {
        npy_close(r);
        return pv_fail(err, PV_ERR_USAGE, "cannot open %s", r->path);
    }
    snprintf(r->format_name, sizeof r->format_name, "npy");
    if (read_header(r, s, err)) {
        npy_close(r);
        return -1;
    }
    if (!(o && o->rate > 0)) {
        npy_close(r);
        return pv_fail(err, PV_ERR_USAGE, "%s: a .npy file does not say its sample rate: give rate=", r->path);
    }
    r->rate = o->rate;
    for (size_t c = 0; c < r->nch; c++)
        snprintf(r->name[c], PV_REC_NAME_MAX, "%zu", c + 1);
    return 0;
}
