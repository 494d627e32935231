/* libFuzzer target: pvcat's set= (pv_metaset_apply). The input is the set=
 * text, then optionally a NUL byte and the metadata of the frame it edits
 * ("key=value\n" lines; without the NUL, a small frame with one axis and a
 * history line). As pvcat does, set= is tried on empty metadata first, then
 * applied to the frame; both must agree. An accepted set= must leave every
 * key it names with the value of its last item (or gone, for an empty
 * value), and a frame that writes and reads back to the same metadata; the
 * result then goes through the axis readers, as pvinfo would read it.
 * pv_fuzz_set returns 0 when set= is accepted, -1 when refused. Built by
 * tests/fuzz/run.sh; the replay test runs tests/fuzz/corpus/set through it
 * in `make check`. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "metaset.h"

static const char set_default_meta[] = "n1=4\no1=0\nd1=1\nlabel1=x\nunit1=m\n"
                                       "history=pvgen 0.1.0 n1=4\n";

/* Every KEY=VALUE item of set holds in m: the last item for a key wins,
 * and an empty value leaves the key absent. Items are split at ';' and empty
 * ones skipped, as pvcat does. */
static void set_check_items(const pv_meta *m, const char *set)
{
    for (const char *p = set; *p; p += *p == ';') {
        size_t il = strcspn(p, ";");
        if (il) {
            const char *eq = memchr(p, '=', il);
            if (!eq)
                abort(); /* accepted, so every item is KEY=VALUE */
            size_t kl = (size_t)(eq - p);
            const char *val = eq + 1;
            size_t vl = il - kl - 1;
            for (const char *q = p + il; *q;) {
                q += *q == ';';
                size_t jl = strcspn(q, ";");
                if (jl > kl && strncmp(q, p, kl) == 0 && q[kl] == '=') {
                    val = q + kl + 1;
                    vl = jl - kl - 1;
                }
                q += jl;
            }
            char *key = strndup(p, kl);
            if (!key)
                abort();
            const char *got = pv_meta_get(m, key);
            if (vl == 0 ? got != NULL : !got || strlen(got) != vl || strncmp(got, val, vl) != 0)
                abort();
            free(key);
        }
        p += il;
    }
}

static void set_read_axes(const pv_frame *f)
{
    pv_err err;
    pv_frame_check_axes(f, &err);
    for (int i = 1; i <= pv_frame_naxes(f); i++) {
        pv_axis ax;
        if (pv_frame_axis(f, i, &ax, &err) == 0) {
            if (ax.n)
                (void)pv_axis_coord(&ax, ax.n - 1);
            pv_axis_free(&ax);
        }
    }
}

static int pv_fuzz_set(const uint8_t *data, size_t size)
{
    const char *nul = memchr(data, '\0', size);
    size_t sl = nul ? (size_t)(nul - (const char *)data) : size;
    char *set = pv_fuzz_cstr(data, sl);
    pv_frame f;
    int built = nul ? pv_fuzz_frame_from_meta(&f, PV_KIND_TABLE, nul + 1, size - sl - 1)
                    : pv_fuzz_frame_from_meta(&f, PV_KIND_TABLE, set_default_meta,
                                              strlen(set_default_meta));
    pv_err err = {0, ""};
    pv_meta probe = {0};
    int rc = pv_metaset_apply(&probe, set, &err);
    if (rc != 0 && (!err.msg[0] || err.cls != PV_ERR_USAGE))
        abort();
    if (rc != 0)
        pv_fuzz_why("set", err.msg);
    pv_meta_free(&probe);
    if (built == 0) {
        pv_err ferr = {0, ""};
        int frc = pv_metaset_apply(&f.meta, set, &ferr);
        if (frc != rc || strcmp(ferr.msg, err.msg) != 0)
            abort(); /* whether set= is good cannot depend on the frame */
        if (frc == 0) {
            set_check_items(&f.meta, set);
            pv_frame g;
            if (pv_fuzz_roundtrip(&f, &g) != 1)
                abort();
            if (!pv_fuzz_same_meta(&f.meta, &g.meta))
                abort();
            pv_frame_free(&g);
            set_read_axes(&f);
        }
        pv_frame_free(&f);
    }
    free(set);
    return rc;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_set(data, size);
    return 0;
}
#endif
