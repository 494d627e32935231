/* pvgen: synthetic frames with known values, for tests, demos and for trying
 * the inspection tools without running the physics. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "tool.h"

#define TWO_PI 6.283185307179586476925286766559

#define AXIS_PARAMS(i, def_n)                                                                  \
    {"n" #i, PV_P_INT, def_n, PV_U_NONE, 1, 1e9, NULL, "samples on axis " #i},                 \
        {"o" #i, PV_P_DOUBLE, "0", PV_U_NONE, 1, 0, NULL, "first coordinate on axis " #i},     \
        {"d" #i, PV_P_DOUBLE, "1", PV_U_NONE, 1, 0, NULL, "coordinate step on axis " #i},      \
        {"label" #i, PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "name of axis " #i},              \
        {"unit" #i, PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "unit of axis " #i},               \
        {"coords" #i, PV_P_LIST, "", PV_U_NONE, 1, 0, NULL,                                    \
         "explicit coordinates of axis " #i " (non-uniform)"},                                 \
        {"labels" #i, PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,                                  \
         "names along axis " #i " (categorical), comma-separated"}

static const pv_param params[] = {
    {"kind", PV_P_CHOICE, "table", PV_U_NONE, 1, 0,
     "table|kernel|ground|coupled|loaded|history|spectrum|stat", "frame kind"},
    {"dtype", PV_P_CHOICE, "f64", PV_U_NONE, 1, 0, "f64|c128", "element type"},
    {"func", PV_P_CHOICE, "ramp", PV_U_NONE, 1, 0, "ramp|sin|zero|nan",
     "values: ramp = element index (+ frame * count), sin = sinusoid along axis 1, nan = ramp "
     "with a NaN and an Inf"},
    {"nframes", PV_P_INT, "1", PV_U_NONE, 1, 100000, NULL, "frames to write"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level (0: store)"},
    AXIS_PARAMS(1, "8"),
    AXIS_PARAMS(2, ""),
    AXIS_PARAMS(3, ""),
};

static const pv_tool tool = {
    .name = "pvgen",
    .purpose = "write synthetic frames with known values (tests, demos)",
    .synopsis = "pvgen [key=value ...] > out.pv",
    .details = "Up to three axes; axis i exists when n<i> is given (n1 always). Axis values\n"
               "come from o<i>/d<i>, or coords<i>, or the names labels<i>. With func=ramp,\n"
               "element j of frame k is j + k*count (imaginary part the negative of that).",
    .example = "pvgen n1=16 d1=0.5 label1=f unit1=Hz n2=3 labels2=ux,uy,uz dtype=c128 | pvinfo",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 0,
    .reads_frames = 0,
};

static void set_axis(pv_frame *f, const pv_args *a, int i, size_t n)
{
    char key[32]; /* "coords" + any int */
    const char *label, *unit, *labels;
    snprintf(key, sizeof key, "label%d", i);
    label = pv_get_string(a, key);
    snprintf(key, sizeof key, "unit%d", i);
    unit = pv_get_string(a, key);
    snprintf(key, sizeof key, "labels%d", i);
    labels = pv_get_string(a, key);
    snprintf(key, sizeof key, "coords%d", i);
    const double *coords;
    size_t nc = pv_get_list(a, key, &coords);
    int rc;
    if (labels) {
        /* split at every comma: an empty name is refused below, not skipped */
        size_t k = 1;
        for (const char *c = labels; *c; c++)
            k += *c == ',';
        if (k != n)
            pv_tool_fail(&tool, PV_ERR_USAGE, "labels%d has %zu names but n%d=%zu", i, k, i, n);
        char *copy = pv_tool_strdup(&tool, labels), **names = pv_tool_alloc(&tool, k, sizeof *names);
        names[0] = copy;
        for (size_t j = 1, c = 0; copy[c]; c++)
            if (copy[c] == ',') {
                copy[c] = '\0';
                names[j++] = copy + c + 1;
            }
        rc = pv_frame_set_axis_labels(f, i, label, n, (const char *const *)names);
        free(names);
        free(copy);
    } else if (nc) {
        if (nc != n)
            pv_tool_fail(&tool, PV_ERR_USAGE, "coords%d has %zu values but n%d=%zu", i, nc, i,
                         n);
        rc = pv_frame_set_axis_coords(f, i, label, n, coords, unit);
    } else {
        snprintf(key, sizeof key, "o%d", i);
        double o = pv_get_double(a, key);
        snprintf(key, sizeof key, "d%d", i);
        rc = pv_frame_set_axis(f, i, label, n, o, pv_get_double(a, key), unit);
    }
    if (rc != 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "axis %d: invalid label, unit or names", i);
}

static void fill(pv_frame *f, int func, uint64_t frame, size_t n1)
{
    double *v = f->data;
    int cplx = f->dtype == PV_C128;
    for (uint64_t j = 0; j < f->count; j++) {
        double re = 0, im = 0;
        if (func == 0 || func == 3) {
            re = (double)(j + frame * f->count);
            im = -re;
        } else if (func == 1) {
            double ph = TWO_PI * (double)(j % n1) / (double)n1, amp = 1.0 + (double)(j / n1);
            re = amp * cos(ph);
            im = amp * sin(ph);
            if (!cplx)
                re = amp * sin(ph);
        }
        if (cplx) {
            v[2 * j] = re;
            v[2 * j + 1] = im;
        } else {
            v[j] = re;
        }
    }
    if (func == 3 && f->count >= 3) {
        v[cplx ? 2 : 1] = NAN;
        v[cplx ? 4 : 2] = INFINITY;
    }
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start_writing(&tool, argc, argv);
    size_t n[3] = {(size_t)pv_get_int(a, "n1"), 1, 1};
    int naxes = 1;
    if (pv_is_set(a, "n2"))
        n[1] = (size_t)pv_get_int(a, "n2"), naxes = 2;
    if (pv_is_set(a, "n3")) {
        if (naxes < 2)
            pv_tool_fail(&tool, PV_ERR_USAGE, "n3 given without n2");
        n[2] = (size_t)pv_get_int(a, "n3"), naxes = 3;
    }
    uint64_t count = (uint64_t)n[0] * n[1] * n[2];
    int dtype = pv_get_choice(a, "dtype") == 1 ? PV_C128 : PV_F64;
    if (count > PV_PAYLOAD_MAX_BYTES / pv_dtype_size(dtype))
        pv_tool_fail(&tool, PV_ERR_USAGE, "n1*n2*n3 = %llu elements exceed the frame limit",
                     (unsigned long long)count);
    pv_writer *w = pv_tool_stdout_writer(&tool, a);
    pv_err err = {0, ""};
    long nframes = pv_get_int(a, "nframes");
    for (long k = 0; k < nframes; k++) {
        pv_frame f;
        if (pv_frame_init(&f, (pv_kind)(pv_get_choice(a, "kind") + 1), (pv_dtype)dtype, count,
                          &err) != 0)
            pv_tool_die(&tool, &err);
        for (int i = 1; i <= naxes; i++)
            set_axis(&f, a, i, n[i - 1]);
        fill(&f, pv_get_choice(a, "func"), (uint64_t)k, n[0]);
        pv_meta_set(&f.meta, "frame", "%ld", k);
        if (pv_get_choice(a, "func") == 3)
            pv_meta_set(&f.meta, PV_META_NONFINITE, "test data: a NaN and an Inf on purpose");
        pv_tool_history(&tool, &f);
        if (pv_write(w, &f, &err) != 0)
            pv_tool_die(&tool, &err);
        pv_frame_free(&f);
    }
    if (pv_writer_close(w, &err) != 0)
        pv_tool_die(&tool, &err);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
