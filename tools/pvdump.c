/* pvdump: frames to text columns, CSV or NumPy .npy, optionally picking
 * frames and slices along axes. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "frameset.h"
#include "npy.h"
#include "select.h"
#include "tool.h"

static const pv_param params[] = {
    {"format", PV_P_CHOICE, "text", PV_U_NONE, 1, 0, "text|csv|npy", "output format"},
    {"frames", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "frame indices to dump, e.g. 0,2,5-9 (0-based; default all)"},
    {"select", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "AXIS:NAME_OR_INDEX[,...]: keep one index along an axis (by label or number)"},
    {"out", PV_P_FILE, "", PV_U_NONE, 1, 0, NULL,
     "format=npy: write OUT_000.npy, ... per frame (default: one frame to stdout)"},
    {"polar", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "complex: also abs and phase columns"},
    {"header", PV_P_BOOL, "y", PV_U_NONE, 1, 0, NULL, "text/csv: print the column header"},
    {"digits", PV_P_INT, "10", PV_U_NONE, 1, 17, NULL, "significant digits of numbers"},
};

static const pv_tool tool = {
    .name = "pvdump",
    .purpose = "print frames as text columns or CSV, or write NumPy .npy files",
    .synopsis = "pvdump [key=value ...] [file.pv] > out.txt",
    .details =
        "Text and CSV have one line per element: a column per axis (its coordinate, or its\n"
        "name on a categorical axis), then the value (complex: re im). Axis 1 varies fastest.\n"
        "Text output separates rows of axis 1 by a blank line and frames by two (gnuplot\n"
        "'index'); CSV repeats its header line for each frame. Selected axes are dropped.\n"
        "In .npy files the shape is the axes in reverse order (C order), dtype <f8 or <c16.",
    .example = "pvgen n1=4 n2=3 labels2=ux,uy,uz label2=component | pvdump select=component:uz",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 1,
    .reads_frames = 1,
};

typedef struct {
    int naxes;
    pv_axis ax[PV_MAX_AXES];
    long fixed[PV_MAX_AXES]; /* selected index per axis, or -1 */
} layout;

static void layout_free(layout *l)
{
    for (int i = 0; i < l->naxes; i++)
        pv_axis_free(&l->ax[i]);
    l->naxes = 0;
}

static void load_layout(layout *l, const pv_frame *f, const char *select, uint64_t index)
{
    pv_err err;
    if (pv_frame_check_axes(f, &err) != 0)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "frame %llu: %s", (unsigned long long)index,
                     err.msg);
    l->naxes = pv_frame_naxes(f);
    for (int i = 0; i < l->naxes; i++)
        if (pv_frame_axis(f, i + 1, &l->ax[i], &err) != 0)
            pv_tool_die(&tool, &err);
    if (pv_select_parse(select, l->ax, l->naxes, index, l->fixed, &err) != 0)
        pv_tool_die(&tool, &err);
}

/* ---- text and CSV ---- */

static void out(const char *s)
{
    if (fputs(s, stdout) < 0)
        pv_tool_write_error(&tool, errno, "<stdout>");
}

static void put_num(char *buf, size_t len, int digits, double v)
{
    snprintf(buf, len, "%.*g", digits, v == 0 ? 0.0 : v); /* no "-0" */
}

static void text_header(const pv_frame *f, const layout *l, int csv, int polar, uint64_t index)
{
    char buf[256];
    const char *sep = csv ? "," : " ";
    if (!csv) {
        snprintf(buf, sizeof buf, "# frame %llu: kind=%s dtype=%s\n", (unsigned long long)index,
                 pv_kind_name(f->kind), pv_dtype_name(f->dtype));
        out(buf);
        out("#");
    }
    int first = 1;
    for (int i = 0; i < l->naxes; i++) {
        if (l->fixed[i] >= 0)
            continue;
        const pv_axis *ax = &l->ax[i];
        char name[128], field[260];
        if (ax->label[0])
            snprintf(name, sizeof name, "%s%s%s%s", ax->label, ax->unit[0] ? (csv ? " [" : "[") : "",
                     ax->unit, ax->unit[0] ? "]" : "");
        else
            snprintf(name, sizeof name, "axis%d", i + 1);
        if (csv && strpbrk(name, ",\"")) { /* RFC 4180 quoting */
            size_t n = 0;
            field[n++] = '"';
            for (const char *c = name; *c; c++) {
                if (*c == '"')
                    field[n++] = '"';
                field[n++] = *c;
            }
            field[n++] = '"';
            field[n] = '\0';
        } else {
            snprintf(field, sizeof field, "%s", name);
        }
        if (!(first && csv))
            out(sep);
        out(field);
        first = 0;
    }
    const char *vl = pv_meta_get(&f->meta, "label"), *vu = pv_meta_get(&f->meta, "unit");
    char unit[64] = "";
    if (vu && *vu)
        snprintf(unit, sizeof unit, "%s%s]", csv ? " [" : "[", vu);
    const char *lead = first && csv ? "" : sep;
    if (f->dtype == PV_C128) {
        snprintf(buf, sizeof buf, "%sre%s%sim%s", lead, unit, sep, unit);
        out(buf);
        if (polar) {
            snprintf(buf, sizeof buf, "%sabs%s%sphase%s", sep, unit, sep, csv ? " [rad]" : "[rad]");
            out(buf);
        }
    } else {
        snprintf(buf, sizeof buf, "%s%s%s", lead, vl && *vl ? vl : "value", unit);
        out(buf);
    }
    out("\n");
}

/* One element's line: its free axes' coordinates or names, then its value. */
static void element_line(const pv_frame *f, const layout *l, const size_t *idx, uint64_t e, const char *sep,
                         int polar, int digits, char *line, size_t len)
{
    size_t n = 0;
    int first = 1;
    char num[40];
    for (int i = 0; i < l->naxes; i++) {
        if (l->fixed[i] >= 0)
            continue;
        const pv_axis *ax = &l->ax[i];
        if (ax->labels)
            snprintf(num, sizeof num, "%s", ax->labels[idx[i]]);
        else
            put_num(num, sizeof num, digits, pv_axis_coord(ax, idx[i]));
        n += (size_t)snprintf(line + n, len - n, "%s%s", first ? "" : sep, num);
        first = 0;
    }
    const double *v = f->data;
    if (f->dtype == PV_C128) {
        double re = v[2 * e], im = v[2 * e + 1];
        double vals[4] = {re, im, hypot(re, im), atan2(im, re)};
        for (int k = 0; k < (polar ? 4 : 2); k++) {
            put_num(num, sizeof num, digits, vals[k]);
            n += (size_t)snprintf(line + n, len - n, "%s%s", first ? "" : sep, num);
            first = 0;
        }
    } else {
        put_num(num, sizeof num, digits, v[e]);
        n += (size_t)snprintf(line + n, len - n, "%s%s", first ? "" : sep, num);
    }
    snprintf(line + (n < len - 2 ? n : len - 2), 2, "\n");
}

static void dump_text(const pv_frame *f, const layout *l, const pv_args *a, uint64_t index,
                      int nth)
{
    int csv = pv_get_choice(a, "format") == 1, polar = pv_get_bool(a, "polar");
    int digits = (int)pv_get_int(a, "digits");
    int free_axes = 0, first_free = -1;
    for (int i = 0; i < l->naxes; i++) {
        free_axes += l->fixed[i] < 0;
        if (l->fixed[i] < 0 && first_free < 0)
            first_free = i;
    }
    if (nth > 0)
        out(csv ? "\n" : "\n\n");
    if (pv_get_bool(a, "header"))
        text_header(f, l, csv, polar, index);
    size_t idx[PV_MAX_AXES] = {0};
    int started_row = 0;
    for (uint64_t e = 0; e < f->count; e++) {
        /* idx is the multi-index of element e (axis 1 fastest). */
        int keep = 1;
        for (int i = 0; i < l->naxes; i++)
            if (l->fixed[i] >= 0 && idx[i] != (size_t)l->fixed[i])
                keep = 0;
        if (keep) {
            if (!csv && free_axes >= 2 && started_row && idx[first_free] == 0)
                out("\n");
            started_row = 1;
            char line[1024];
            element_line(f, l, idx, e, csv ? "," : " ", polar, digits, line, sizeof line);
            out(line);
        }
        for (int i = 0; i < l->naxes; i++) {
            if (++idx[i] < l->ax[i].n)
                break;
            idx[i] = 0;
        }
    }
}

/* ---- npy ---- */

/* The selected elements in storage order (= C order of the reversed axes). */
static double *gather(const pv_frame *f, const layout *l, uint64_t *kept)
{
    size_t es = pv_dtype_size(f->dtype) / 8;
    double *buf = malloc((f->count ? f->count : 1) * es * sizeof *buf);
    if (!buf)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    const double *v = f->data;
    size_t idx[PV_MAX_AXES] = {0};
    uint64_t n = 0;
    for (uint64_t e = 0; e < f->count; e++) {
        int keep = 1;
        for (int i = 0; i < l->naxes; i++)
            if (l->fixed[i] >= 0 && idx[i] != (size_t)l->fixed[i])
                keep = 0;
        if (keep)
            memcpy(buf + es * n++, v + es * e, es * sizeof *buf);
        for (int i = 0; i < l->naxes; i++) {
            if (++idx[i] < l->ax[i].n)
                break;
            idx[i] = 0;
        }
    }
    *kept = n;
    return buf;
}

/* Writes one .npy to fp; returns 0 or an errno. */
static int write_npy(FILE *fp, const pv_frame *f, const layout *l)
{
    uint64_t shape[PV_MAX_AXES], kept;
    int nd = 0;
    for (int i = l->naxes - 1; i >= 0; i--)
        if (l->fixed[i] < 0)
            shape[nd++] = l->ax[i].n;
    if (nd == 0)
        shape[nd++] = 1;
    unsigned char head[PV_NPY_HEADER_MAX];
    int hl = pv_npy_header(head, sizeof head, f->dtype, shape, nd);
    if (hl < 0)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "cannot form an .npy header");
    double *data = gather(f, l, &kept);
    size_t es = pv_dtype_size(f->dtype) / 8, nv = (size_t)kept * es;
    /* .npy says little-endian: write byte by byte where the host is not. */
    const uint16_t one = 1;
    int le = *(const unsigned char *)&one == 1;
    int rc = 0;
    errno = 0;
    if (fwrite(head, 1, (size_t)hl, fp) != (size_t)hl)
        rc = errno ? errno : EIO;
    for (size_t j = 0; j < nv && !rc; j++) {
        unsigned char b[8];
        memcpy(b, &data[j], 8);
        if (!le)
            for (int k = 0; k < 4; k++) {
                unsigned char t = b[k];
                b[k] = b[7 - k];
                b[7 - k] = t;
            }
        if (fwrite(b, 1, 8, fp) != 8)
            rc = errno ? errno : EIO;
    }
    free(data);
    return rc;
}

/* PREFIX_NNN.npy, written to a temporary name and renamed when complete. */
static void npy_file(const pv_frame *f, const layout *l, const char *prefix, uint64_t index)
{
    char path[4096], tmp[4200];
    snprintf(path, sizeof path, "%s_%03llu.npy", prefix, (unsigned long long)index);
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *fp = fopen(tmp, "wb");
    if (!fp)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "cannot create '%s': %s", tmp, strerror(errno));
    int rc = write_npy(fp, f, l);
    if (fflush(fp) != 0 && !rc)
        rc = errno ? errno : EIO;
    if (fclose(fp) != 0 && !rc)
        rc = errno ? errno : EIO;
    if (!rc && rename(tmp, path) != 0)
        rc = errno;
    if (rc) {
        remove(tmp);
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "write error on '%s': %s", path, strerror(rc));
    }
}

/* What main keeps across frames: format=npy to stdout holds its one frame
 * until the stream shows it is alone. */
typedef struct {
    int npy, nth, have_held;
    const char *prefix;
    pv_frame held;
    layout held_l;
} dumping;

/* One frame picked by frames=: dumped, written as a .npy file or held; 1 when held (kept). */
static int dump_frame(dumping *d, pv_frame *f, const pv_args *a, uint64_t index)
{
    layout l = {0};
    load_layout(&l, f, pv_get_string(a, "select"), index);
    if (!d->npy) {
        dump_text(f, &l, a, index, d->nth);
    } else if (d->prefix) {
        npy_file(f, &l, d->prefix, index);
    } else if (d->have_held) {
        pv_tool_fail(&tool, PV_ERR_USAGE,
                     "format=npy on stdout holds one frame, and frame %llu is the second; "
                     "give out=PREFIX or frames=N",
                     (unsigned long long)index);
    } else {
        d->held = *f;
        d->held_l = l;
        d->have_held = 1;
        d->nth++;
        return 1;
    }
    d->nth++;
    layout_free(&l);
    return 0;
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_err err = {0, ""};
    pv_frameset set;
    if (pv_frameset_parse(&set, pv_get_string(a, "frames"), &err) != 0)
        pv_tool_die(&tool, &err);
    dumping d = {.npy = pv_get_choice(a, "format") == 2, .prefix = pv_get_string(a, "out")};
    if (d.prefix && !d.npy)
        pv_tool_fail(&tool, PV_ERR_USAGE, "out= is for format=npy; text goes to stdout");
    if (d.npy && !d.prefix)
        pv_tool_refuse_terminal_output(&tool);
    const char *name;
    FILE *fp;
    pv_reader *r = pv_tool_open_input_reader(&tool, a, &name, &fp);
    pv_frame f;
    int rc = 0;
    while (!pv_frameset_done(&set, pv_reader_frames(r)) && (rc = pv_read(r, &f, &err)) > 0) {
        uint64_t index = pv_reader_frames(r) - 1;
        if (!pv_frameset_has(&set, index) || !dump_frame(&d, &f, a, index))
            pv_frame_free(&f);
    }
    if (rc < 0)
        pv_tool_die(&tool, &err);
    if (d.have_held) {
        int e = write_npy(stdout, &d.held, &d.held_l);
        if (e)
            pv_tool_write_error(&tool, e, "<stdout>");
        layout_free(&d.held_l);
        pv_frame_free(&d.held);
    }
    if (d.nth == 0 && set.n)
        pv_tool_fail(&tool, PV_ERR_USAGE, "frames=%s: the stream has only %llu frames",
                     pv_get_string(a, "frames"), (unsigned long long)pv_reader_frames(r));
    pv_tool_close_reader(r, fp);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
