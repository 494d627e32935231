/* Metadata rules, axis helpers, history lines, kinds, statistics, .npy
 * headers and frame index sets. */
#include <stdlib.h>
#include <string.h>

#include "frame.h"
#include "frame_stats.h"
#include "frameset.h"
#include "harness.h"
#include "npy.h"

static void meta(void)
{
    pv_meta m = {0};
    CHECK("meta/set", pv_meta_set(&m, "speed", "%g", 69.5) == 0 && m.n == 1, "set failed");
    pv_meta_set(&m, "speed", "%d", 70);
    CHECK("meta/set-replaces", m.n == 1 && strcmp(pv_meta_get(&m, "speed"), "70") == 0,
          "n=%zu", m.n);
    pv_meta_add(&m, "history", "a");
    pv_meta_add(&m, "history", "b");
    CHECK("meta/add-appends", m.n == 3 && strcmp(pv_meta_get(&m, "history"), "a") == 0,
          "n=%zu", m.n);
    CHECK("meta/bad-key-space", pv_meta_set(&m, "a b", "1") != 0, "accepted");
    CHECK("meta/bad-key-empty", pv_meta_set(&m, "", "1") != 0, "accepted");
    CHECK("meta/bad-key-eq", pv_meta_set(&m, "a=b", "1") != 0, "accepted");
    CHECK("meta/good-key-chars", pv_meta_set(&m, "A-z_0.9:x", "1") == 0, "refused");
    CHECK("meta/bad-value-newline", pv_meta_set(&m, "k", "a\nb") != 0, "accepted");
    CHECK("meta/bad-value-cr", pv_meta_add(&m, "k", "a\rb") != 0, "accepted");
    CHECK("meta/bad-value-utf8", pv_meta_add(&m, "k", "\xff") != 0, "accepted");
    CHECK("meta/tab-utf8-ok", pv_meta_add(&m, "k", "a\tb \xce\xbc") == 0, "refused");
    double d;
    long l;
    pv_meta_set(&m, "x", "2.5e3");
    pv_meta_set(&m, "y", "2.5e3junk");
    pv_meta_set(&m, "z", "nan");
    CHECK("meta/get-double", pv_meta_get_double(&m, "x", &d) == 0 && d == 2500, "d=%g", d);
    CHECK("meta/get-double-junk", pv_meta_get_double(&m, "y", &d) != 0, "accepted");
    CHECK("meta/get-double-nan", pv_meta_get_double(&m, "z", &d) != 0, "accepted NaN");
    CHECK("meta/get-double-missing", pv_meta_get_double(&m, "nope", &d) != 0, "found");
    CHECK("meta/get-long", pv_meta_get_long(&m, "speed", &l) == 0 && l == 70, "l=%ld", l);
    CHECK("meta/get-long-float", pv_meta_get_long(&m, "x", &l) != 0, "accepted 2.5e3");
    pv_meta c = {0};
    pv_meta_copy(&c, &m);
    CHECK("meta/copy", c.n == m.n, "copied %zu of %zu", c.n, m.n);
    CHECK("meta/del", pv_meta_del(&c, "history") == 2 && !pv_meta_get(&c, "history") &&
                          c.n == m.n - 2,
          "n=%zu", c.n);
    pv_meta_free(&c);
    pv_meta_free(&m);
    CHECK("meta/free-resets", m.n == 0 && m.kv == NULL, "not reset");
    CHECK("meta/axis-keys", pv_meta_is_axis_key("n1") && pv_meta_is_axis_key("labels8") &&
                                !pv_meta_is_axis_key("n") && !pv_meta_is_axis_key("n10") &&
                                !pv_meta_is_axis_key("node1") && !pv_meta_is_axis_key("n0"),
          "axis key classification");
}

static void axes(void)
{
    pv_frame f;
    pv_err err;
    pv_frame_init(&f, PV_KIND_TABLE, PV_C128, 24, &err);
    const char *names[] = {"ux", "uy", "uz"};
    double xs[2] = {0.1, 7};
    pv_frame_set_axis(&f, 1, "f", 4, 1, 0.5, "Hz");
    pv_frame_set_axis_labels(&f, 2, "component", 3, names);
    pv_frame_set_axis_coords(&f, 3, "x", 2, xs, "m");
    CHECK("axes/naxes", pv_frame_naxes(&f) == 3, "naxes=%d", pv_frame_naxes(&f));
    CHECK("axes/check-ok", pv_frame_check_axes(&f, &err) == 0, "%s", err.msg);
    pv_axis ax;
    pv_frame_axis(&f, 1, &ax, &err);
    CHECK("axes/uniform", ax.n == 4 && ax.o == 1 && ax.d == 0.5 && !strcmp(ax.label, "f") &&
                              !strcmp(ax.unit, "Hz") && pv_axis_coord(&ax, 3) == 2.5,
          "n=%zu o=%g d=%g", ax.n, ax.o, ax.d);
    pv_axis_free(&ax);
    pv_frame_axis(&f, 2, &ax, &err);
    CHECK("axes/labels", ax.labels && pv_axis_find_label(&ax, "uy") == 1 &&
                             pv_axis_find_label(&ax, "pf") == -1,
          "labels");
    pv_axis_free(&ax);
    pv_frame_axis(&f, 3, &ax, &err);
    CHECK("axes/coords", ax.coords && pv_axis_coord(&ax, 1) == 7, "coords");
    pv_axis_free(&ax);
    CHECK("axes/bad-names", pv_frame_set_axis_labels(&f, 2, "c", 1, (const char *[]){"a,b"}) != 0,
          "comma in a name accepted");
    CHECK("axes/bad-index", pv_frame_set_axis(&f, 0, "x", 1, 0, 1, "") != 0 &&
                                pv_frame_set_axis(&f, PV_MAX_AXES + 1, "x", 1, 0, 1, "") != 0,
          "axis 0 or 9 accepted");

    char longname[80];
    memset(longname, 'x', 79);
    longname[79] = '\0';
    CHECK("axes/label-too-long", pv_frame_set_axis(&f, 1, longname, 4, 0, 1, "Hz") != 0 &&
                                     pv_frame_set_axis(&f, 1, "f", 4, 0, 1, longname) != 0 &&
                                     pv_meta_get(&f.meta, "label1") &&
                                     !strcmp(pv_meta_get(&f.meta, "label1"), "f"),
          "a label readers cannot hold was accepted, or the axis was cleared");
    /* Re-setting an axis replaces its description entirely. */
    pv_frame_set_axis(&f, 2, "component", 3, 0, 1, NULL);
    CHECK("axes/reset-drops-labels", !pv_meta_get(&f.meta, "labels2") &&
                                         !pv_meta_get(&f.meta, "unit2"),
          "labels2 kept");

    pv_meta_set(&f.meta, "n1", "5");
    CHECK("axes/mismatch", pv_frame_check_axes(&f, &err) != 0 && err.cls == PV_ERR_FORMAT &&
                               strstr(err.msg, "n1=5 x n2=3 x n3=2 give 30") &&
                               strstr(err.msg, "holds 24"),
          "'%s'", err.msg);
    pv_meta_set(&f.meta, "n1", "4x");
    CHECK("axes/bad-n", pv_frame_check_axes(&f, &err) != 0 && strstr(err.msg, "n1"), "'%s'",
          err.msg);
    pv_meta_set(&f.meta, "n1", "4");
    pv_meta_set(&f.meta, "coords3", "1,2,3");
    CHECK("axes/bad-coords-count", pv_frame_check_axes(&f, &err) != 0 &&
                                       strstr(err.msg, "coords3"),
          "'%s'", err.msg);
    pv_meta_set(&f.meta, "coords3", "1,inf");
    CHECK("axes/bad-coords-inf", pv_frame_check_axes(&f, &err) != 0, "inf accepted");
    pv_meta_del(&f.meta, "coords3");
    pv_meta_del(&f.meta, "n2");
    CHECK("axes/gap", pv_frame_check_axes(&f, &err) != 0 && strstr(err.msg, "but no n2"),
          "'%s'", err.msg);
    pv_frame_free(&f);

    pv_frame_init(&f, PV_KIND_TABLE, PV_F64, 3, &err);
    CHECK("axes/none", pv_frame_check_axes(&f, &err) != 0 && strstr(err.msg, "no axes"), "'%s'",
          err.msg);
    pv_frame_free(&f);
}

static void history_and_kinds(void)
{
    pv_frame f;
    pv_err err;
    pv_frame_init(&f, PV_KIND_GROUND, PV_F64, 1, &err);
    char *argv[] = {"pvx", "speed=250km/h", "label=two words", "it's", "a\nb", NULL};
    pv_frame_add_history(&f, "pvx", 5, argv);
    const char *h = pv_meta_get(&f.meta, "history");
    CHECK("history/line", h && !strcmp(h, "pvx " PV_VERSION
                                           " speed=250km/h 'label=two words' 'it'\\''s' a b"),
          "'%s'", h ? h : "(none)");
    CHECK("kind/expect-ok", pv_frame_expect_kind(&f, PV_KIND_GROUND, "pvcouple", &err) == 0,
          "refused");
    CHECK("kind/expect-wrong", pv_frame_expect_kind(&f, PV_KIND_COUPLED, "pvload", &err) != 0 &&
                                   err.cls == PV_ERR_FORMAT && strstr(err.msg, "'coupled'") &&
                                   strstr(err.msg, "'ground'") && strstr(err.msg, "pvload"),
          "'%s'", err.msg);
    pv_frame_free(&f);
    int ok = 1;
    for (int k = 1; k <= PV_KIND_MAX; k++)
        ok &= pv_kind_from_name(pv_kind_name(k)) == k;
    CHECK("kind/names-roundtrip", ok && pv_kind_from_name("nope") == -1 &&
                                      !strcmp(pv_kind_name(99), "unknown"),
          "kind names");
    CHECK("dtype/sizes", pv_dtype_size(PV_F64) == 8 && pv_dtype_size(PV_C128) == 16 &&
                             pv_dtype_size(7) == 0,
          "sizes");
    CHECK("frame/init-too-big",
          pv_frame_init(&f, PV_KIND_TABLE, PV_F64, PV_PAYLOAD_MAX_BYTES, &err) != 0,
          "accepted a payload over the limit");
}

static void stats(void)
{
    pv_frame f;
    pv_err err;
    pv_frame_init(&f, PV_KIND_TABLE, PV_C128, 4, &err);
    double v[8] = {3, 4, -1, 0, NAN, 0, 1, INFINITY};
    memcpy(f.data, v, sizeof v);
    pv_stats s;
    pv_frame_stats(&f, &s);
    CHECK("stats/complex", s.nan == 1 && s.inf == 1 && s.finite == 2 && s.min == 1 &&
                               s.max == 5 && fabs(s.rms - sqrt(13)) < 1e-15 && s.re_min == -1 &&
                               s.im_max == 4,
          "nan=%llu inf=%llu min=%g max=%g rms=%g", (unsigned long long)s.nan,
          (unsigned long long)s.inf, s.min, s.max, s.rms);
    pv_frame_free(&f);
    pv_frame_init(&f, PV_KIND_TABLE, PV_F64, 3, &err);
    ((double *)f.data)[0] = -2;
    ((double *)f.data)[2] = 2;
    pv_frame_stats(&f, &s);
    CHECK("stats/real", s.min == -2 && s.max == 2 && fabs(s.rms - sqrt(8.0 / 3)) < 1e-15,
          "min=%g max=%g rms=%g", s.min, s.max, s.rms);
    pv_frame_free(&f);
}

static int has(const unsigned char *h, int n, const char *s)
{
    size_t l = strlen(s);
    for (int i = 0; n > 0 && i + (int)l <= n; i++)
        if (!memcmp(h + i, s, l))
            return 1;
    return 0;
}

static void npy(void)
{
    unsigned char h[PV_NPY_HEADER_MAX];
    uint64_t shape[2] = {3, 8};
    int n = pv_npy_header(h, sizeof h, PV_C128, shape, 2);
    CHECK("npy/length-aligned", n > 0 && n % 64 == 0, "n=%d", n);
    CHECK("npy/magic", n > 10 && !memcmp(h, "\x93NUMPY\x01\x00", 8) && h[8] + 256 * h[9] == n - 10,
          "magic/version/length");
    CHECK("npy/dict", has(h, n, "'descr': '<c16'") && has(h, n, "'shape': (3, 8,)") &&
                          has(h, n, "'fortran_order': False") && h[n - 1] == '\n',
          "dict");
    uint64_t one[1] = {5};
    n = pv_npy_header(h, sizeof h, PV_F64, one, 1);
    CHECK("npy/1d", n == 128 && has(h, n, "'<f8'") && has(h, n, "(5,)"), "n=%d", n);
    CHECK("npy/bad-dtype", pv_npy_header(h, sizeof h, 9, one, 1) < 0, "accepted");
}

static void framesets(void)
{
    pv_frameset s;
    pv_err err;
    CHECK("frames/parse", pv_frameset_parse(&s, "0,2,5-9", &err) == 0 && s.n == 3, "%s",
          err.msg);
    CHECK("frames/members", pv_frameset_has(&s, 0) && !pv_frameset_has(&s, 1) &&
                                pv_frameset_has(&s, 2) && pv_frameset_has(&s, 7) &&
                                pv_frameset_has(&s, 9) && !pv_frameset_has(&s, 10),
          "membership");
    CHECK("frames/done", !pv_frameset_done(&s, 9) && pv_frameset_done(&s, 10), "done");
    CHECK("frames/open-range", pv_frameset_parse(&s, "3-", &err) == 0 &&
                                   pv_frameset_has(&s, 1000000) && !pv_frameset_done(&s, 1u << 30),
          "3-");
    CHECK("frames/all", pv_frameset_parse(&s, "", &err) == 0 && pv_frameset_has(&s, 42), "all");
    const char *bad[] = {"a", "1,,2", "5-2", "-3", "1;2", "1,"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        CHECK("frames/bad", pv_frameset_parse(&s, bad[i], &err) != 0 && err.cls == PV_ERR_USAGE,
              "'%s' accepted", bad[i]);
}

int main(void)
{
    PVT_SUITE("frame_meta");
    meta();
    axes();
    history_and_kinds();
    stats();
    npy();
    framesets();
    PVT_END();
}
