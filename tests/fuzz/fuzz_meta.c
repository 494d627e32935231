/* libFuzzer target: frame metadata as the chain tools read it. The input is
 * metadata text ("key=value\n" lines, as the frame reader decodes them) of
 * one frame; every reader the tools apply to an input frame runs on it:
 * the case of a ground frame (pv_meta_get_case, pv_meta_get_soil: pvcouple),
 * the number lists (receivers.y/z, harmonic.omega: pvifft, pvstat), the
 * named axes of pvload, pvifft and pvstat (pv_chain_axes_get) and every
 * axis (pv_frame_axis, pv_frame_check_axes: pvdump, pvinfo), and the copy of
 * the case metadata into an output frame (pv_meta_copy_case). What a reader
 * accepts must be consistent (sizes, ranges, labels); anything else aborts.
 * pv_fuzz_meta returns the readers that accepted as a bit mask, or -1 when
 * none did (or the text is not metadata). Built by tests/fuzz/run.sh; the
 * replay test runs tests/fuzz/corpus/meta through it in `make check`. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "casemeta.h"
#include "chainframe.h"
#include "fuzz_util.h"

enum {
    META_CASE = 1 << 0,
    META_SOIL = 1 << 1,
    META_LIST = 1 << 2,
    META_CHAIN = 1 << 3,
    META_AXES = 1 << 4
};

/* The axis label sets of the chain tools' inputs. */
static const char *const meta_load_axes[] = {"component", "receiver", "hydraulic", NULL};
static const char *const meta_ifft_axes[] = {"component", "receiver", "hydraulic", "harmonic",
                                             NULL};
static const char *const meta_stat_axes[] = {"t", "component", "receiver", "hydraulic", NULL};

static int meta_case(const pv_frame *f)
{
    pv_ground_case gc;
    pv_receiver *rc = NULL;
    pv_err err;
    if (pv_meta_get_case(&f->meta, &gc, &rc, &err) != 0) {
        if (rc)
            abort(); /* nothing may be left to free on failure */
        pv_fuzz_why("meta case", err.msg);
        return 0;
    }
    if (gc.rc != rc || gc.proj.M < 1 || gc.proj.M > 4096 || gc.nhyd < 1 ||
        gc.nhyd > PV_HYD_COUNT || !isfinite(gc.V) || !isfinite(gc.Omega) ||
        !isfinite(gc.proj.a) || pv_soil_check(&gc.soil, &err) != 0)
        abort();
    for (int i = 0; i < gc.nhyd; i++)
        for (int j = 0; j < i; j++)
            if (gc.hyd[i] == gc.hyd[j])
                abort();
    for (size_t r = 0; r < gc.nr; r++)
        (void)(rc[r].y + rc[r].z); /* every receiver is readable */
    free(rc);
    return META_CASE;
}

static int meta_soil(const pv_frame *f)
{
    pv_soil s;
    pv_err err;
    if (pv_meta_get_soil(&f->meta, &s, &err) != 0) {
        pv_fuzz_why("meta soil", err.msg);
        return 0;
    }
    if (pv_soil_check(&s, &err) != 0)
        abort();
    return META_SOIL;
}

static int meta_lists(const pv_frame *f)
{
    static const char *const keys[] = {"receivers.y", "receivers.z", "harmonic.omega"};
    int ok = 0;
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        double *v = NULL;
        size_t n = 99;
        pv_err err;
        if (pv_meta_get_list(&f->meta, keys[k], &v, &n, &err) != 0) {
            if (v || n)
                abort();
            pv_fuzz_why("meta list", err.msg);
            continue;
        }
        const char *s = pv_meta_get(&f->meta, keys[k]);
        size_t commas = 0;
        for (const char *c = s; *c; c++)
            commas += *c == ',';
        if (n > commas + 1 || (n && !v))
            abort();
        for (size_t j = 0; j < n; j++)
            if (!isfinite(v[j]))
                abort(); /* receivers and frequencies are finite numbers */
        free(v);
        ok = META_LIST;
    }
    return ok;
}

static int meta_chain(const pv_frame *f)
{
    static const char *const *const sets[] = {meta_load_axes, meta_ifft_axes, meta_stat_axes};
    int ok = 0;
    for (size_t s = 0; s < sizeof sets / sizeof sets[0]; s++) {
        pv_chain_axes ca;
        pv_err err;
        if (pv_chain_axes_get(f, sets[s], "<fuzz> frame 0", &ca, &err) != 0) {
            if (ca.n)
                abort();
            pv_fuzz_why("meta chain", err.msg);
            continue;
        }
        uint64_t prod = 1;
        for (int i = 0; i < ca.n; i++) {
            const pv_axis *ax = &ca.ax[i];
            if (!sets[s][i] || strcmp(ax->label, sets[s][i]) != 0)
                abort();
            int numeric = !strcmp(ax->label, "t") || !strcmp(ax->label, "f") ||
                          !strcmp(ax->label, "z");
            if (!numeric && !ax->labels)
                abort();
            for (size_t j = 0; ax->labels && j < ax->n; j++)
                if (pv_axis_find_label(ax, ax->labels[j]) > (int)j)
                    abort();
            prod *= ax->n;
        }
        if (sets[s][ca.n] || prod != f->count)
            abort();
        char joined[64];
        pv_axis_join(&ca.ax[ca.n - 1], joined, sizeof joined); /* as in pvload's messages */
        pv_chain_axes_free(&ca);
        ok = META_CHAIN;
    }
    return ok;
}

static int meta_axes(const pv_frame *f)
{
    pv_err err;
    int k = pv_frame_naxes(f), good = 0;
    for (int i = 1; i <= k + 1; i++) {
        pv_axis ax;
        if (pv_frame_axis(f, i, &ax, &err) != 0)
            continue;
        if (i > k)
            abort(); /* axis k + 1 has no n: it cannot be read */
        if (ax.n) {
            double c = pv_axis_coord(&ax, ax.n - 1);
            if (ax.coords && !isfinite(c))
                abort();
        }
        for (size_t j = 0; ax.labels && j < ax.n; j++)
            if (!ax.labels[j][0] || strchr(ax.labels[j], ','))
                abort();
        pv_axis_free(&ax);
        good++;
    }
    int checked = pv_frame_check_axes(f, &err) == 0;
    if (!checked)
        pv_fuzz_why("meta axes", err.msg);
    if (checked && good != k)
        abort(); /* consistent axes are readable axes */
    return checked ? META_AXES : 0;
}

/* The case metadata copied to an output frame must stay valid metadata. */
static void meta_copy(const pv_frame *f)
{
    static const char *const drop[] = {"q", "omega", "units", NULL};
    for (int history = 0; history <= 1; history++) {
        pv_meta out = {0};
        if (pv_meta_copy_case(&out, &f->meta, history ? NULL : drop, history) == 0) {
            char *text = NULL;
            size_t len = 0;
            if (pv_meta_encode(&out, &text, &len) != 0)
                abort();
            free(text);
            for (size_t i = 0; i < out.n; i++)
                if (pv_meta_is_axis_key(out.kv[i].key))
                    abort();
        }
        pv_meta_free(&out);
    }
}

static int pv_fuzz_meta(const uint8_t *data, size_t size)
{
    pv_frame f;
    if (pv_fuzz_frame_from_meta(&f, PV_KIND_GROUND, (const char *)data, size) != 0)
        return -1;
    int ok = meta_case(&f) | meta_soil(&f) | meta_lists(&f) | meta_chain(&f) | meta_axes(&f);
    meta_copy(&f);
    pv_frame_free(&f);
    return ok ? ok : -1;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_meta(data, size);
    return 0;
}
#endif
