/* Train files and presets: parsing, validation messages (file:line and what),
 * the axle sum S(q), and the presets' published geometry. */
#include <string.h>

#include "harness.h"
#include "train.h"

static int parse_fails(const char *text, const char *want, char *msg)
{
    pv_train t;
    pv_err err = {0};
    int rc = pv_train_parse(text, "t.train", &t, &err);
    snprintf(msg, 512, "%s", err.msg);
    if (rc == 0) {
        pv_train_free(&t);
        return 0;
    }
    return strstr(err.msg, want) != NULL && err.cls == PV_ERR_USAGE;
}

static double gap(const pv_train *t, size_t k) { return t->ax[k + 1].pos - t->ax[k].pos; }

int main(void)
{
    PVT_SUITE("train");
    pv_train t;
    pv_err err = {0};
    int rc = pv_train_parse("# two axles\nname my bogie\nunits kN\n0 100\n2.5 50kN # in kN\n", "b.train", &t, &err);
    CHECK("parse", rc == 0 && t.n == 2 && strcmp(t.name, "my bogie") == 0, "%s", err.msg);
    if (rc == 0) {
        CHECK("loads-in-N", t.ax[0].load == 1e5 && t.ax[1].load == 5e4, "%g %g", t.ax[0].load, t.ax[1].load);
        double q = 0.7;
        CHECK_CLOSE("axle-sum", pv_train_sum(&t, q), 1e5 + 5e4 * cexp(I * q * 2.5), 1e-15, 0);
        CHECK_CLOSE("axle-sum-at-0", pv_train_sum(&t, 0), 1.5e5, 1e-15, 0);
        char buf[1024];
        pv_train_format(&t, buf, sizeof buf);
        pv_train u;
        CHECK("format-roundtrip", pv_train_parse(buf, "again", &u, &err) == 0 && u.n == 2 &&
                                      u.ax[1].pos == 2.5 && u.ax[1].load == 5e4, "%s", err.msg);
        pv_train_free(&u);
        pv_train_free(&t);
    }
    char m[512];
    CHECK("negative-load", parse_fails("units kN\n0 100\n2.5 -100\n", "t.train:3: axle load -100 is negative", m), "%s", m);
    CHECK("zero-load", parse_fails("0 0kN\n", "t.train:1: axle load 0kN is zero", m), "%s", m);
    CHECK("unsorted", parse_fails("units N\n0 1\n5 1\n3 1\n", "t.train:4: axle at 3 m is ahead of the previous one at 5 m", m), "%s", m);
    CHECK("duplicate", parse_fails("units N\n0 1\n\n2.5 1\n2.5 1\n", "t.train:5: duplicate axle at 2.5 m (also on line 4)", m), "%s", m);
    CHECK("empty", parse_fails("# nothing\nname x\n", "t.train: no axles (an empty train)", m), "%s", m);
    CHECK("first-not-zero", parse_fails("1 100kN\n", "t.train:1: the first axle is at 1 m", m), "%s", m);
    CHECK("no-unit", parse_fails("0 152\n", "t.train:1: axle load '152' has no unit", m), "%s", m);
    CHECK("bad-keyword", parse_fails("speed 3\n", "t.train:1: unknown keyword 'speed'", m), "%s", m);
    CHECK("bad-units", parse_fails("units t\n", "t.train:1: 'units' must be N, kN or MN", m), "%s", m);
    CHECK("bad-load", parse_fails("0 5MPa\n", "t.train:1: bad axle load '5MPa'", m), "%s", m);
    CHECK("missing-file", pv_train_read_file("/nonexistent/x.train", &t, &err) != 0 &&
                              strstr(err.msg, "train file '/nonexistent/x.train': cannot open"), "%s", err.msg);
    CHECK("unknown-preset", pv_train_get("ice9", &t, &err) != 0 && strstr(err.msg, "unknown train 'ice9'"), "%s", err.msg);

    /* presets: valid, and the geometry of docs/TRAINS.md */
    const char *names[] = {"paper5", "ice3", "thalys", "tgv", "x2000", "single"};
    size_t axles[] = {20, 32, 26, 30, 24, 1};
    for (int i = 0; i < 6; i++) {
        char nm[64];
        snprintf(nm, sizeof nm, "preset-%s", names[i]);
        rc = pv_train_preset(names[i], &t, &err);
        CHECK(nm, rc == 0 && t.n == axles[i] && pv_train_check(&t, &err) == 0, "%s: n=%zu", err.msg,
              rc == 0 ? t.n : 0);
        if (rc == 0)
            pv_train_free(&t);
    }
    if (pv_train_preset("paper5", &t, &err) == 0) {
        CHECK_CLOSE("paper5-length", pv_train_length(&t), 4 * 24.775 + 17.375 + 2.5, 1e-12, 0);
        CHECK("paper5-gaps", fabs(gap(&t, 0) - 2.5) < 1e-12 && fabs(gap(&t, 1) - 14.875) < 1e-12 &&
                                 fabs(t.ax[4].pos - 24.775) < 1e-12 && fabs(t.ax[2].pos - 17.375) < 1e-12,
              "gaps %g %g, car %g", gap(&t, 0), gap(&t, 1), t.ax[4].pos);
        CHECK_CLOSE("paper5-load", pv_train_total_load(&t), 20 * 152e3, 1e-12, 0);
        pv_train_free(&t);
    }
    if (pv_train_preset("ice3", &t, &err) == 0) {
        /* 200.32 m over the couplers less the end cars' noses (4.76 - 1.25 m each) */
        CHECK_CLOSE("ice3-length", pv_train_length(&t), 200.32 - 2 * (4.76 - 1.25), 1e-12, 0);
        pv_train_free(&t);
    }
    if (pv_train_preset("thalys", &t, &err) == 0) {
        CHECK("thalys-power-car", fabs(gap(&t, 0) - 3) < 1e-12 && fabs(t.ax[2].pos - 14) < 1e-12 &&
                                      t.ax[0].load == 170e3, "%g %g", gap(&t, 0), t.ax[2].pos);
        /* power car's rear bogie centre to the first trailer bogie: 4.075 + 3.14 m; then 18.7 m */
        CHECK("thalys-trailers", fabs(t.ax[4].pos + 1.5 - (15.5 + 7.215)) < 1e-9 &&
                                     fabs(t.ax[6].pos - t.ax[4].pos - 18.7) < 1e-9,
              "%g %g", t.ax[4].pos, t.ax[6].pos);
        /* total length of 200.18 m less the noses (2.575 m each) */
        CHECK_CLOSE("thalys-length", pv_train_length(&t), 200.18 - 2 * 2.575, 1e-12, 0);
        pv_train_free(&t);
    }
    PVT_END();
}
