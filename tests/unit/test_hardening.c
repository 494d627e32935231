/* The hardening of issue 8, class by class, on the library itself:
 * a frame whose metadata setters failed or whose payload is not finite is
 * never written; history lines survive bytes that are not UTF-8; case
 * fingerprints tell cases apart and ignore what varies per q; q streams are
 * checked for completeness; names made from numbers are unique; numbers that
 * overflow in unit conversion or beyond the shared limits are refused. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "casemeta.h"
#include "chainframe.h"
#include "cli.h"
#include "frame_fixtures.h"
#include "ground.h"
#include "harness.h"
#include "qstream.h"
#include "train.h"

/* Writes f alone into memory: returns pv_write's result; *len gets the bytes written. */
static int write_one(const pv_frame *f, size_t *len, pv_err *err)
{
    char *mem = NULL;
    size_t n = 0;
    FILE *fp = open_memstream(&mem, &n);
    pv_writer *w = pv_writer_new(fp, "<mem>", 0);
    int rc = pv_write(w, f, err);
    pv_err e2;
    pv_writer_close(w, &e2);
    fclose(fp);
    free(mem);
    *len = n;
    return rc;
}

static void small_frame(pv_frame *f)
{
    pv_err err;
    pv_frame_init(f, PV_KIND_TABLE, PV_F64, 4, &err);
    pv_frame_set_axis(f, 1, "x", 4, 0, 1, "m");
}

static void test_sticky_metadata(void)
{
    pv_frame f;
    pv_err err = {0};
    size_t len;
    small_frame(&f);
    CHECK("sticky/setter-fails", pv_meta_set(&f.meta, "note", "a\nb") != 0 && f.meta.failed,
          "a value with a newline was accepted");
    pv_meta_set(&f.meta, "later", "fine"); /* a later success does not clear it */
    int rc = write_one(&f, &len, &err);
    CHECK("sticky/write-refused", rc != 0 && len == 0 && strstr(err.msg, "'note'"),
          "rc %d, %zu bytes written, message '%s'", rc, len, err.msg);
    pv_frame_free(&f);

    small_frame(&f);
    pv_frame_set_axis_labels(&f, 2, "component", 2, (const char *[]){"a,b", "c"});
    rc = write_one(&f, &len, &err);
    CHECK("sticky/axis-setter", rc != 0 && len == 0 && strstr(err.msg, "axis 2"),
          "rc %d, %zu bytes, '%s'", rc, len, err.msg);
    pv_frame_free(&f);

    pv_meta a = {0}, b = {0};
    pv_meta_set(&a, "bad key", "x");
    pv_meta_copy(&b, &a);
    CHECK("sticky/copy-carries-failure", b.failed == 1, "a copy of a failed list looks whole");
    pv_meta_free(&a);
    pv_meta_free(&b);
    CHECK("sticky/free-resets", a.failed == 0 && b.failed == 0, "failed survives pv_meta_free");

    small_frame(&f);
    rc = write_one(&f, &len, &err);
    CHECK("sticky/whole-frame-written", rc == 0 && len > 0, "%s", err.msg);
    pv_frame_free(&f);
}

static void test_nonfinite_payload(void)
{
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int dt = 0; dt < 2; dt++)
        for (int k = 0; k < 3; k++) {
            pv_frame f;
            pv_err err = {0};
            size_t len;
            pv_frame_init(&f, PV_KIND_HISTORY, dt ? PV_C128 : PV_F64, 4, &err);
            pv_frame_set_axis(&f, 1, "t", 4, 0, 1, "s");
            ((double *)f.data)[dt ? 5 : 2] = bad[k];
            char name[64];
            snprintf(name, sizeof name, "nonfinite/refused/%s/%d", dt ? "c128" : "f64", k);
            int rc = write_one(&f, &len, &err);
            CHECK(name, rc != 0 && len == 0 && strstr(err.msg, "element 2"),
                  "rc %d, %zu bytes, '%s'", rc, len, err.msg);
            pv_meta_set(&f.meta, PV_META_NONFINITE, "test");
            snprintf(name, sizeof name, "nonfinite/allowed-when-declared/%s/%d", dt ? "c128" : "f64", k);
            rc = write_one(&f, &len, &err);
            CHECK(name, rc == 0 && len > 0, "%s", err.msg);
            pv_frame_free(&f);
        }
}

static void test_history_bytes(void)
{
    pv_frame f;
    pv_err err = {0};
    size_t len;
    small_frame(&f);
    char *argv[] = {"pvtool", "file=\xff\xfe.pv", "label=caf\xc3\xa9", "x=a\tb", NULL};
    int rc = pv_frame_add_history_resolved(&f, "pvtool", 4, argv, "in='\xc0.pv' speed=69.4");
    const char *h = pv_meta_get(&f.meta, "history"), *r = pv_meta_get(&f.meta, "history.resolved");
    CHECK("history/not-utf8-escaped", rc == 0 && h && strstr(h, "\\xFF\\xFE.pv") && strstr(h, "caf\xc3\xa9"),
          "history '%s'", h ? h : "(none)");
    CHECK("history/resolved-escaped", r && strstr(r, "\\xC0.pv") && strstr(r, "speed=69.4"),
          "resolved '%s'", r ? r : "(none)");
    rc = write_one(&f, &len, &err);
    CHECK("history/frame-written", rc == 0 && len > 0, "%s", err.msg);
    pv_frame_free(&f);
}

static void put_case(pv_meta *m, const char *z, const char *hyd, long qi)
{
    pv_meta_set(m, "soil.mu", "6000000");
    pv_meta_set(m, "load.speed", "69.44");
    pv_meta_set(m, "receivers.y", "0,0");
    pv_meta_set(m, "receivers.z", "%s", z);
    pv_meta_set(m, "hydraulic", "%s", hyd);
    pv_meta_set(m, "q.count", "8");
    pv_meta_set(m, "q.index", "%ld", qi);
    pv_meta_set(m, "q", "%g", 0.1 * (double)qi);
    pv_meta_set(m, "omega", "%g", 6.9 * (double)qi);
    pv_meta_add(m, "history", "pvkernel q=%ld", qi);
}

static void test_fingerprint(void)
{
    pv_meta a = {0}, b = {0}, c = {0}, d = {0};
    put_case(&a, "1,5", "permeable,impermeable", 0);
    put_case(&b, "1,5", "permeable,impermeable", 3);
    pv_meta_set(&b, "part", "receivers");
    pv_meta_set(&b, "couple.rcond", "1e-3");
    pv_meta_set(&b, "n1", "12");
    CHECK("case/ignores-per-q-keys", pv_case_fingerprint(&a) == pv_case_fingerprint(&b),
          "q, q.index, omega, part, history, axes changed the case");
    put_case(&c, "1,25", "permeable,impermeable", 0);
    CHECK("case/receivers-differ", pv_case_fingerprint(&a) != pv_case_fingerprint(&c), "z=1,5 vs 1,25 alike");
    put_case(&d, "1,5", "impermeable,permeable", 0);
    CHECK("case/hydraulic-order-differs", pv_case_fingerprint(&a) != pv_case_fingerprint(&d),
          "hydraulic order ignored");
    /* the same keys in another order are the same case */
    pv_meta e = {0};
    for (size_t i = a.n; i-- > 0;)
        pv_meta_add(&e, a.kv[i].key, "%s", a.kv[i].val);
    CHECK("case/order-free", pv_case_fingerprint(&a) == pv_case_fingerprint(&e), "key order matters");
    pv_case_stamp(&a);
    CHECK("case/stamp-excluded", pv_meta_get(&a, PV_META_CASE_ID) && pv_case_fingerprint(&a) == pv_case_fingerprint(&e),
          "the stamp changed the fingerprint");
    pv_meta_free(&a);
    pv_meta_free(&b);
    pv_meta_free(&c);
    pv_meta_free(&d);
    pv_meta_free(&e);
}

static int track_seq(pv_qtrack *t, const char *shard, const long *qi, size_t n, const char *z, pv_err *err)
{
    for (size_t i = 0; i < n; i++) {
        pv_meta m = {0};
        put_case(&m, z, "permeable", qi[i]);
        if (shard)
            pv_meta_set(&m, "q.shard", "%s", shard);
        int rc = pv_qtrack_add(t, &m, "f", NULL, err);
        pv_meta_free(&m);
        if (rc)
            return -1;
    }
    return 0;
}

static void test_qtrack(void)
{
    pv_qtrack t;
    pv_err err = {0};
    long all[] = {0, 1, 2, 3, 4, 5, 6, 7}, gap[] = {0, 1, 2, 4, 5, 6, 7}, dup[] = {0, 1, 1};
    pv_qtrack_init(&t, "s");
    CHECK("qtrack/complete", track_seq(&t, NULL, all, 8, "1", &err) == 0 && pv_qtrack_finish(&t, 1, &err) == 0,
          "%s", err.msg);
    pv_qtrack_free(&t);
    pv_qtrack_init(&t, "s");
    int rc = track_seq(&t, NULL, gap, 7, "1", &err);
    CHECK("qtrack/gap-refused", rc == 0 && pv_qtrack_finish(&t, 0, &err) != 0 && strstr(err.msg, "q.index 3"),
          "'%s'", err.msg);
    CHECK("qtrack/first-missing", pv_qtrack_first_missing(&t) == 3, "%ld", pv_qtrack_first_missing(&t));
    pv_qtrack_free(&t);
    pv_qtrack_init(&t, "s");
    CHECK("qtrack/duplicate-refused", track_seq(&t, NULL, dup, 3, "1", &err) != 0 && strstr(err.msg, "second time"),
          "'%s'", err.msg);
    pv_qtrack_free(&t);
    /* a cut at a frame boundary: 5 of 8 */
    pv_qtrack_init(&t, "s");
    rc = track_seq(&t, NULL, all, 5, "1", &err);
    CHECK("qtrack/cut-stream-refused", rc == 0 && pv_qtrack_finish(&t, 0, &err) != 0, "a cut stream passed");
    pv_qtrack_free(&t);
    /* shards: the first half alone is whole as a shard, not as the grid */
    pv_qtrack_init(&t, "s");
    rc = track_seq(&t, "0/2", all, 4, "1", &err);
    CHECK("qtrack/shard-whole", rc == 0 && pv_qtrack_finish(&t, 0, &err) == 0, "%s", err.msg);
    CHECK("qtrack/shard-not-grid", pv_qtrack_finish(&t, 1, &err) != 0 && strstr(err.msg, "shard 1/2"),
          "'%s'", err.msg);
    CHECK("qtrack/shard-out-of-block", track_seq(&t, "0/2", all + 5, 1, "1", &err) != 0, "q.index 5 in shard 0/2");
    pv_qtrack_free(&t);
    pv_qtrack_init(&t, "s");
    rc = track_seq(&t, "0/2", all, 4, "1", &err);
    CHECK("qtrack/mixed-case-refused", rc == 0 && track_seq(&t, "1/2", all + 4, 1, "25", &err) != 0 &&
                                           strstr(err.msg, "another case"),
          "'%s'", err.msg);
    pv_qtrack_free(&t);
    pv_qtrack_init(&t, "s");
    rc = track_seq(&t, "0/2", all, 4, "1", &err) || track_seq(&t, "1/2", all + 4, 4, "1", &err);
    CHECK("qtrack/shards-joined", rc == 0 && pv_qtrack_finish(&t, 1, &err) == 0, "%s", err.msg);
    pv_qtrack_free(&t);
}

static void test_names_from_numbers(void)
{
    double ys[] = {1.0000001, 1.0000002, 0.1 + 0.2, 0.3, -0.0, 1e-300, 123456789.123};
    char n[7][PV_RECEIVER_NAME_MAX];
    int ok = 1;
    for (int i = 0; i < 7; i++) {
        pv_receiver_name(n[i], ys[i], 2.5);
        double y, z;
        ok &= sscanf(n[i], "y%lg:z%lg", &y, &z) == 2 && y == ys[i] && z == 2.5;
    }
    CHECK("names/round-trip", ok, "a receiver name does not read back to its numbers");
    int uniq = 1;
    for (int i = 0; i < 7; i++)
        for (int j = i + 1; j < 7; j++)
            uniq &= ys[i] == ys[j] || strcmp(n[i], n[j]) != 0;
    CHECK("names/unique", uniq, "two different receivers share a name (%s, %s)", n[0], n[1]);
    char buf[16];
    pv_axis ax = {0};
    char *labels[] = {"alpha", "beta", "gamma", "delta"};
    ax.n = 4;
    ax.labels = labels;
    pv_axis_join(&ax, buf, sizeof buf);
    CHECK("names/join-marks-truncation", strcmp(buf, "alpha,beta,...") == 0, "'%s'", buf);
}

static void test_limits_and_overflow(void)
{
    pv_err err = {0};
    double v;
    CHECK("units/overflow-after-conversion", pv_parse_quantity("1e305MN", PV_U_FORCE, &v, &err) != 0,
          "1e305MN gave %g", v);
    CHECK("units/underflow-after-conversion", pv_parse_quantity("1e-320mm", PV_U_LENGTH, &v, &err) != 0,
          "1e-320mm gave %g", v);
    CHECK("units/plain-large-ok", pv_parse_quantity("1e305", PV_U_FORCE, &v, &err) == 0 && v == 1e305, "%s", err.msg);
    pv_qgrid g;
    CHECK("qgrid/cap-is-an-error", pv_qgrid_default(1.0, 1e5, 1e5, &g, &err) != 0 && strstr(err.msg, "fmax"),
          "window=1e5 fmax=1e5 gave nq %zu", g.nq);
    CHECK("qgrid/ordinary", pv_qgrid_default(69.4, 8.3, 80, &g, &err) == 0 && g.nq == 2048, "nq %zu: %s", g.nq, err.msg);
    struct {
        const char *name, *text, *want;
    } bad[] = {
        {"train/load-overflow-unit", "0 1e305MN\n", "t.train:1"},
        {"train/load-overflow-bare", "units MN\n0 1e305\n", "t.train:2"},
        {"train/load-above-limit", "0 20MN\n", "t.train"},
        {"train/position-above-limit", "units kN\n0 100\n20km 100\n", "t.train"},
        {"train/name-too-long", "name a b c d e f g h i\nunits kN\n0 100\n", "t.train:1"},
        {"train/name-not-utf8", "name caf\xe9\nunits kN\n0 100\n", "t.train:1"},
        {"train/load-text-too-long", "units kN\n0 1 000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000\n",
         "t.train:2"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        pv_train t;
        int rc = pv_train_parse(bad[i].text, "t.train", &t, &err);
        CHECK(bad[i].name, rc != 0 && strstr(err.msg, bad[i].want), "rc %d: '%s'", rc, err.msg);
        if (rc == 0)
            pv_train_free(&t);
    }
    pv_train t;
    int rc = pv_train_parse("name my seven word long test train\nunits kN\n0 100\n", "t.train", &t, &err);
    CHECK("train/name-seven-words", rc == 0 && strcmp(t.name, "my seven word long test train") == 0,
          "rc %d '%s' (%s)", rc, rc ? "" : t.name, err.msg);
    if (rc == 0)
        pv_train_free(&t);
}

int main(void)
{
    PVT_SUITE("hardening");
    test_sticky_metadata();
    test_nonfinite_payload();
    test_history_bytes();
    test_fingerprint();
    test_qtrack();
    test_names_from_numbers();
    test_limits_and_overflow();
    PVT_END();
}
