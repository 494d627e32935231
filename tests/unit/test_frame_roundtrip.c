/* Frames written and read back are bit-identical, for every dtype and
 * compression level; write errors (ENOSPC, EPIPE) are reported by class. */
#include <errno.h>
#include <signal.h>
#include <unistd.h>

#include "frame_fixtures.h"
#include "harness.h"

/* Values that a lossy or careless path would change: signed zeros, NaN with a
 * payload, infinities, subnormals, and irregular numbers. */
static void fill_tricky(pv_frame *f)
{
    double *v = f->data;
    size_t n = (size_t)f->count * (f->dtype == PV_C128 ? 2 : 1);
    uint64_t nan_bits = 0x7ff8000000c0ffeeULL, x = 88172645463325252ULL;
    for (size_t j = 0; j < n; j++) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        switch (j % 7) {
        case 0: v[j] = -0.0; break;
        case 1: memcpy(&v[j], &nan_bits, 8); break;
        case 2: v[j] = (j & 8) ? INFINITY : -INFINITY; break;
        case 3: v[j] = 4.9e-324 * (double)(j % 5); break;
        default: v[j] = (double)(int64_t)x / 3e15; break;
        }
    }
}

static void fill_smooth(pv_frame *f)
{
    double *v = f->data;
    size_t n = (size_t)f->count * (f->dtype == PV_C128 ? 2 : 1);
    for (size_t j = 0; j < n; j++)
        v[j] = (double)(j % 16);
}

static int same_meta(const pv_meta *a, const pv_meta *b)
{
    if (a->n != b->n)
        return 0;
    for (size_t i = 0; i < a->n; i++)
        if (strcmp(a->kv[i].key, b->kv[i].key) || strcmp(a->kv[i].val, b->kv[i].val))
            return 0;
    return 1;
}

static void roundtrip(int dtype, int level, int tricky)
{
    char name[64];
    snprintf(name, sizeof name, "%s/level%d/%s", pv_dtype_name(dtype), level,
             tricky ? "tricky" : "smooth");
    pv_frame in;
    pv_err err;
    pv_frame_init(&in, PV_KIND_GROUND, dtype, 1200, &err);
    (tricky ? fill_tricky : fill_smooth)(&in);
    const char *comps[] = {"ux", "uy", "uz"};
    double xs[4] = {0.5, 1, 2.25, 1e300};
    pv_frame_set_axis(&in, 1, "f", 100, 0.1, 0.25, "Hz");
    pv_frame_set_axis_labels(&in, 2, "component", 3, comps);
    pv_frame_set_axis_coords(&in, 3, "x", 4, xs, "m");
    pv_meta_set(&in.meta, "note", "tab\there, unicode \xc3\xa9\xe2\x82\xac, = signs = ok");
    pv_meta_add(&in.meta, "history", "pvtest 1 a=1");
    pv_meta_add(&in.meta, "history", "pvtest 2 b='x y'");
    if (tricky) /* NaN and Inf on purpose: the writer refuses them unless told so */
        pv_meta_set(&in.meta, PV_META_NONFINITE, "test: special values round trip");

    fx_bytes b = fx_write(&in, 1, level);
    FILE *fp = fmemopen(b.buf, b.len, "rb");
    pv_reader *r = pv_reader_new(fp, "<mem>");
    pv_frame out;
    int rc = pv_read(r, &out, &err);
    CHECK(name, rc == 1, "read failed: %s", err.msg);
    if (rc == 1) {
        size_t bytes = (size_t)in.count * pv_dtype_size(dtype);
        uint64_t stored;
        int deflated;
        pv_reader_last(r, &stored, &deflated);
        CHECK(name, out.kind == in.kind && out.dtype == in.dtype && out.count == in.count,
              "kind/dtype/count changed");
        CHECK(name, memcmp(out.data, in.data, bytes) == 0, "payload not bit-exact");
        CHECK(name, same_meta(&out.meta, &in.meta), "metadata changed");
        CHECK(name, pv_frame_check_axes(&out, &err) == 0, "axes: %s", err.msg);
        if (!tricky)
            CHECK(name, deflated == (level > 0), "deflated=%d for level %d", deflated, level);
        CHECK(name, deflated ? stored < bytes : stored == bytes, "stored %llu of %zu",
              (unsigned long long)stored, bytes);
        pv_axis ax;
        pv_frame_axis(&out, 3, &ax, &err);
        CHECK(name, ax.coords && memcmp(ax.coords, xs, sizeof xs) == 0 &&
                        strcmp(ax.unit, "m") == 0,
              "coords not exact");
        pv_axis_free(&ax);
        pv_frame_axis(&out, 2, &ax, &err);
        CHECK(name, pv_axis_find_label(&ax, "uz") == 2 && strcmp(ax.label, "component") == 0,
              "labels lost");
        pv_axis_free(&ax);
        pv_frame_free(&out);
        pv_frame end;
        CHECK(name, pv_reader_offset(r) == b.len && pv_read(r, &end, &err) == 0,
              "no clean end after the frame");
    }
    pv_reader_free(r);
    fclose(fp);
    free(b.buf);
    pv_frame_free(&in);
}

static void multi_frame(void)
{
    pv_frame fr[4];
    pv_err err;
    for (int i = 0; i < 4; i++) {
        pv_frame_init(&fr[i], (pv_kind)(i + 1), i % 2 ? PV_C128 : PV_F64, (uint64_t)(i * 7),
                      &err);
        if (i)
            fill_smooth(&fr[i]);
        pv_frame_set_axis(&fr[i], 1, "t", (size_t)(i * 7), 0, 0.01, "s");
    }
    fx_bytes b = fx_write(fr, 4, 6);
    uint64_t n;
    int rc = fx_read_all(b.buf, b.len, &n, &err);
    CHECK("multi/four-frames", rc == 0 && n == 4, "rc=%d n=%llu %s", rc, (unsigned long long)n,
          rc ? err.msg : "");
    FILE *fp = fmemopen(b.buf, b.len, "rb");
    pv_reader *r = pv_reader_new(fp, "<mem>");
    pv_frame f;
    int ok = 1;
    for (int i = 0; i < 4; i++) {
        if (pv_read(r, &f, &err) != 1) {
            ok = 0;
            break;
        }
        size_t bytes = (size_t)f.count * pv_dtype_size(f.dtype);
        ok &= f.kind == fr[i].kind && f.count == fr[i].count &&
              (bytes == 0 || memcmp(f.data, fr[i].data, bytes) == 0);
        pv_frame_free(&f);
    }
    CHECK("multi/each-frame-exact", ok, "a frame differs");
    CHECK("multi/empty-frame-kept", fr[0].count == 0, "setup");
    pv_reader_free(r);
    fclose(fp);
    free(b.buf);
    for (int i = 0; i < 4; i++)
        pv_frame_free(&fr[i]);

    CHECK("multi/empty-stream", fx_read_all("", 0, &n, &err) == 0 && n == 0,
          "an empty stream is a clean end");
}

static void write_errors(void)
{
    pv_frame f;
    pv_err err = {0, ""};
    pv_frame_init(&f, PV_KIND_TABLE, PV_F64, 100000, &err);
    FILE *full = fopen("/dev/full", "wb");
    CHECK("write/enospc-device", full != NULL, "cannot open /dev/full: the full-disk check needs it");
    if (full) {
        pv_writer *w = pv_writer_new(full, "/dev/full", 0);
        int rc = pv_write(w, &f, &err);
        if (rc == 0)
            rc = pv_writer_close(w, &err);
        else
            pv_writer_close(w, NULL);
        CHECK("write/enospc", rc != 0 && err.cls == PV_ERR_RUNTIME &&
                                  strstr(err.msg, "/dev/full") &&
                                  strstr(err.msg, strerror(ENOSPC)),
              "rc=%d cls=%d msg='%s'", rc, err.cls, err.msg);
        fclose(full);
    }

    int fds[2];
    if (pipe(fds) == 0) {
        void (*old)(int) = signal(SIGPIPE, SIG_IGN);
        close(fds[0]);
        FILE *wp = fdopen(fds[1], "wb");
        pv_writer *w = pv_writer_new(wp, "<pipe>", 1);
        int rc = pv_write(w, &f, &err);
        pv_writer_close(w, NULL);
        CHECK("write/epipe-class", rc != 0 && err.cls == PV_ERR_EPIPE, "rc=%d cls=%d msg='%s'",
              rc, err.cls, err.msg);
        CHECK("write/epipe-exit-0", pv_exit_code(&err) == 0, "exit code %d",
              pv_exit_code(&err));
        fclose(wp);
        signal(SIGPIPE, old);
    }

    /* A frame whose metadata was filled around the API is refused, not written. */
    pv_frame bad;
    pv_frame_init(&bad, PV_KIND_TABLE, PV_F64, 1, &err);
    pv_meta_set(&bad.meta, "ok", "1");
    bad.meta.kv[0].val[0] = '\n';
    char *mem = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&mem, &len);
    pv_writer *w = pv_writer_new(fp, "<mem>", 0);
    int rc = pv_write(w, &bad, &err);
    pv_writer_close(w, NULL);
    fclose(fp);
    CHECK("write/invalid-meta-refused", rc != 0 && len == 0, "rc=%d len=%zu", rc, len);
    free(mem);
    pv_frame_free(&bad);
    pv_frame_free(&f);
}

/* The example frame of docs/FORMAT.md, byte for byte. */
static void documented_example(void)
{
    static const unsigned char want[88] = {
        0x50, 0x56, 0x46, 0x52, 0x01, 0x00, 0x01, 0x00, 0x01, 0x00, 0x00, 0x00, 0x20, 0x00, 0x00,
        0x00, 0x02, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x00, 0x00, 0x00, 0x00,
        0x00, 0x00, 0xd9, 0x80, 0x9f, 0x97, 0x6e, 0x31, 0x3d, 0x32, 0x0a, 0x6f, 0x31, 0x3d, 0x30,
        0x0a, 0x64, 0x31, 0x3d, 0x31, 0x0a, 0x6c, 0x61, 0x62, 0x65, 0x6c, 0x31, 0x3d, 0x78, 0x0a,
        0x75, 0x6e, 0x69, 0x74, 0x31, 0x3d, 0x6d, 0x0a, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf0,
        0x3f, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xe0, 0xbf, 0x76, 0x29, 0x01, 0x57};
    pv_frame f;
    pv_err err;
    pv_frame_init(&f, PV_KIND_TABLE, PV_F64, 2, &err);
    ((double *)f.data)[0] = 1;
    ((double *)f.data)[1] = -0.5;
    pv_frame_set_axis(&f, 1, "x", 2, 0, 1, "m");
    fx_bytes b = fx_write(&f, 1, 0);
    CHECK("format/documented-example", b.len == sizeof want && !memcmp(b.buf, want, b.len),
          "%zu bytes differ from docs/FORMAT.md", b.len);
    free(b.buf);
    pv_frame_free(&f);
}

int main(void)
{
    PVT_SUITE("frame_roundtrip");
    int levels[] = {0, 1, 6, 9};
    for (int d = PV_F64; d <= PV_C128; d++)
        for (int l = 0; l < 4; l++)
            for (int t = 0; t < 2; t++)
                roundtrip(d, levels[l], t);
    multi_frame();
    write_errors();
    documented_example();
    PVT_END();
}
