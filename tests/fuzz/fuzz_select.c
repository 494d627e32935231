/* libFuzzer target: pvdump's select= and the frames= of pvdump and pvcat.
 * The input is three parts: line 1 is the select= text, line 2 the frames=
 * text, and the rest the metadata of the frame select= applies to
 * ("key=value\n" lines; when there are none, a frame with a uniform, a
 * categorical, a non-uniform and an unlabelled axis). As in pvdump, the
 * frame's axes are checked first and select= then applied to them
 * (pv_select_parse), and the frame set is parsed (pv_frameset_parse). What
 * is accepted must be consistent: a kept index lies on its axis, and a frame
 * set contains its ranges and says it is done only past all of them.
 * pv_fuzz_select returns 0 when both texts (and the axes) are accepted, -1
 * otherwise. Built by tests/fuzz/run.sh; the replay test runs
 * tests/fuzz/corpus/select through it in `make check`. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frameset.h"
#include "fuzz_util.h"
#include "select.h"

static const char select_default_meta[] = "n1=4\no1=0\nd1=0.5\nlabel1=f\nunit1=Hz\n"
                                          "n2=3\nlabel2=component\nlabels2=ux,uy,uz\n"
                                          "n3=2\nlabel3=z\ncoords3=0.5,2\nunit3=m\n"
                                          "n4=2\n";

/* pvdump's load_layout: axes checked, read, then select= applied. */
static int select_apply(const char *select, const pv_frame *f)
{
    pv_err err = {0, ""};
    if (pv_frame_check_axes(f, &err) != 0) {
        pv_fuzz_why("select", err.msg);
        return -1;
    }
    pv_axis ax[PV_MAX_AXES];
    long fixed[PV_MAX_AXES];
    int n = pv_frame_naxes(f), got = 0, rc = 0;
    for (; got < n; got++)
        if (pv_frame_axis(f, got + 1, &ax[got], &err) != 0)
            abort(); /* checked axes are readable */
    if (pv_select_parse(select, ax, n, 7, fixed, &err) != 0) {
        if (!err.msg[0] || (err.cls != PV_ERR_USAGE && err.cls != PV_ERR_FORMAT))
            abort();
        pv_fuzz_why("select", err.msg);
        rc = -1;
    } else {
        for (int i = 0; i < n; i++)
            if (fixed[i] < -1 || (fixed[i] >= 0 && (size_t)fixed[i] >= ax[i].n))
                abort();
    }
    for (int i = 0; i < got; i++)
        pv_axis_free(&ax[i]);
    return rc;
}

static int select_frames(const char *text)
{
    pv_frameset s;
    pv_err err = {0, ""};
    if (pv_frameset_parse(&s, text, &err) != 0) {
        pv_fuzz_why("frames", err.msg);
        return -1;
    }
    if (s.n > PV_FRAMESET_MAX || (s.n == 0 && text && *text))
        abort();
    uint64_t probe[3 * PV_FRAMESET_MAX + 2];
    size_t np = 0;
    probe[np++] = 0;
    probe[np++] = UINT64_MAX;
    for (size_t i = 0; i < s.n; i++) {
        if (s.lo[i] > s.hi[i] || !pv_frameset_has(&s, s.lo[i]) || !pv_frameset_has(&s, s.hi[i]) ||
            pv_frameset_done(&s, s.lo[i]) || pv_frameset_done(&s, s.hi[i]))
            abort();
        probe[np++] = s.lo[i];
        probe[np++] = s.hi[i];
        if (s.hi[i] < UINT64_MAX)
            probe[np++] = s.hi[i] + 1;
    }
    /* done at x: nothing at x or after it is selected */
    for (size_t a = 0; a < np; a++)
        if (pv_frameset_done(&s, probe[a]))
            for (size_t b = 0; b < np; b++)
                if (probe[b] >= probe[a] && pv_frameset_has(&s, probe[b]))
                    abort();
    return 0;
}

static int pv_fuzz_select(const uint8_t *data, size_t size)
{
    const char *p = (const char *)data, *end = p + size;
    const char *nl1 = memchr(p, '\n', size);
    const char *l2 = nl1 ? nl1 + 1 : end;
    const char *nl2 = memchr(l2, '\n', (size_t)(end - l2));
    const char *rest = nl2 ? nl2 + 1 : end;
    /* a command-line word ends at a NUL */
    char *select = pv_fuzz_cstr(data, (size_t)((nl1 ? nl1 : end) - p));
    char *frames = pv_fuzz_cstr((const uint8_t *)l2, (size_t)((nl2 ? nl2 : end) - l2));
    pv_frame f;
    int rc = rest < end ? pv_fuzz_frame_from_meta(&f, PV_KIND_TABLE, rest, (size_t)(end - rest))
                        : pv_fuzz_frame_from_meta(&f, PV_KIND_TABLE, select_default_meta,
                                                  strlen(select_default_meta));
    if (rc == 0) {
        rc = select_apply(select, &f);
        pv_frame_free(&f);
    }
    if (select_frames(frames) != 0)
        rc = -1;
    free(select);
    free(frames);
    return rc;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_select(data, size);
    return 0;
}
#endif
