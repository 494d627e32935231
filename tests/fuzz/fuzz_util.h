/* Helpers shared by the libFuzzer harnesses in tests/fuzz. Each harness is
 * its own program for libFuzzer (tests/fuzz/run.sh), and the replay test
 * (tests/unit/test_fuzz_replay.c) includes them all into one: so the
 * helpers here are static inline (not every harness uses all of them), and
 * each harness prefixes the names of its own. With PV_FUZZ_REPLAY defined the harnesses leave out LLVMFuzzerTestOneInput. */
#ifndef PV_FUZZ_UTIL_H
#define PV_FUZZ_UTIL_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frame.h"
#include "frame_priv.h"

/* Frames built from fuzzed metadata get a payload only up to this size. */
#define PV_FUZZ_MAX_COUNT ((uint64_t)1 << 16)

/* With PV_FUZZ_VERBOSE set, prints why an input was refused (to check
 * that a bad_* seed is refused for the reason it was written for). */
static inline void pv_fuzz_why(const char *harness, const char *msg)
{
    static int verbose = -1;
    if (verbose < 0)
        verbose = getenv("PV_FUZZ_VERBOSE") != NULL;
    if (verbose)
        fprintf(stderr, "%s: refused: %s\n", harness, msg);
}

/* data[0..size) as a NUL-terminated string (stops at an embedded NUL). */
static inline char *pv_fuzz_cstr(const uint8_t *data, size_t size)
{
    char *s = malloc(size + 1);
    if (!s)
        abort();
    if (size)
        memcpy(s, data, size);
    s[size] = '\0';
    return s;
}

/* Product of the axis sizes of f, or 0 when an axis does not parse or the
 * product exceeds PV_FUZZ_MAX_COUNT. */
static inline uint64_t pv_fuzz_axes_count(const pv_frame *f)
{
    int k = pv_frame_naxes(f);
    uint64_t prod = k ? 1 : 0;
    for (int i = 1; i <= k; i++) {
        pv_axis ax;
        if (pv_frame_axis(f, i, &ax, NULL) != 0)
            return 0;
        pv_axis_free(&ax);
        if (ax.n && prod > PV_FUZZ_MAX_COUNT / ax.n)
            return 0;
        prod *= ax.n;
    }
    return prod;
}

/* A float64 frame of the given kind whose metadata is text ("key=value\n"
 * lines, as the frame reader decodes them). Its payload holds as many zero
 * elements as the axes describe, or fuzz.count if that key is present, so
 * that frames whose axes disagree with the payload can be built too.
 * Returns -1 (f empty) when the text is not valid metadata. */
static inline int pv_fuzz_frame_from_meta(pv_frame *f, pv_kind kind, const char *text, size_t len)
{
    pv_meta m = {0};
    char why[256];
    if (pv_meta_decode(&m, text, len, why, sizeof why) != 0) {
        pv_fuzz_why("metadata", why);
        pv_meta_free(&m);
        memset(f, 0, sizeof *f);
        return -1;
    }
    pv_frame probe = {0};
    probe.meta = m;
    uint64_t count = pv_fuzz_axes_count(&probe);
    long forced;
    if (pv_meta_get_long(&m, "fuzz.count", &forced) == 0 && forced >= 0 &&
        (uint64_t)forced <= PV_FUZZ_MAX_COUNT)
        count = (uint64_t)forced;
    if (pv_frame_init(f, kind, PV_F64, count, NULL) != 0)
        abort();
    f->meta = m;
    return 0;
}

/* 1 when a and b hold the same entries in the same order. */
static inline int pv_fuzz_same_meta(const pv_meta *a, const pv_meta *b)
{
    if (a->n != b->n)
        return 0;
    for (size_t i = 0; i < a->n; i++)
        if (strcmp(a->kv[i].key, b->kv[i].key) != 0 || strcmp(a->kv[i].val, b->kv[i].val) != 0)
            return 0;
    return 1;
}

/* Writes f to memory and reads it back into g (1), or -1 if either fails. */
static inline int pv_fuzz_roundtrip(const pv_frame *f, pv_frame *g)
{
    char *mem = NULL;
    size_t len = 0;
    FILE *w = open_memstream(&mem, &len);
    if (!w)
        abort();
    pv_writer *pw = pv_writer_new(w, "<fuzz-out>", 0);
    pv_err err;
    int wrote = pw && pv_write(pw, f, &err) == 0;
    if (pv_writer_close(pw, &err) != 0)
        wrote = 0;
    fclose(w);
    int rc = -1;
    if (wrote && len) {
        FILE *r = fmemopen(mem, len, "rb");
        pv_reader *pr = pv_reader_new(r, "<fuzz-back>");
        if (pv_read(pr, g, &err) == 1)
            rc = 1;
        pv_reader_free(pr);
        fclose(r);
    }
    free(mem);
    return rc;
}

#endif
