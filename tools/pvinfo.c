/* pvinfo: describe and check every frame of a stream: header, axes,
 * metadata, history, statistics, and whether the payload matches the axes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "casemeta.h"
#include "frame_stats.h"
#include "qstream.h"
#include "tool.h"

static const pv_param params[] = {
    {"brief", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "one line per frame (and the first frame's history)"},
    {"stats", PV_P_BOOL, "y", PV_U_NONE, 1, 0, NULL, "compute min, max, rms, NaN/Inf counts"},
    {"meta", PV_P_BOOL, "y", PV_U_NONE, 1, 0, NULL, "list metadata and history lines"},
};

static const pv_tool tool = {
    .name = "pvinfo",
    .purpose = "describe and check the frames of a porovib stream",
    .synopsis = "pvinfo [key=value ...] [file.pv ...] (or: ... | pvinfo)",
    .details = "Reads every frame, validating the format as it goes. For each frame it prints\n"
               "the index, byte offset, kind, dtype, element count, payload bytes stored and\n"
               "decoded, the axes, metadata and history, and statistics over the finite\n"
               "values (of |z| for complex data, with the ranges of re and im). A frame whose\n"
               "axes do not account for its payload is reported as a problem; any problem or\n"
               "stream error gives exit status 3 after the summary line.",
    .example = "pvgen n1=8 n2=3 labels2=ux,uy,uz dtype=c128 | pvinfo brief=y",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 4096,
    .reads_frames = 1,
};

typedef struct {
    uint64_t frames, problems;
    uint64_t kinds[PV_KIND_MAX + 1];
} totals;

/* The q frames of one stream, per case and part (a ground stream has a
 * compliance and a receivers frame per q). */
typedef struct {
    uint64_t fp;
    char part[32];
    int half; /* q.half=conj */
    pv_qtrack t;
    double *q, dq; /* q by q.index, and q.dq: the grid's values, checked at the end */
} qgroup;

typedef struct {
    qgroup *g;
    size_t n;
} qgroups;

/* Records a q frame; a frame that breaks its group (duplicate, out of its
 * shard) is reported as a problem. */
static void track_q(qgroups *qs, const pv_frame *f, const char *name, uint64_t index, totals *tot)
{
    if (!pv_meta_get(&f->meta, "q.index"))
        return;
    const char *part = pv_meta_get(&f->meta, "part");
    part = part ? part : "";
    uint64_t fp = pv_case_fingerprint(&f->meta);
    size_t i = 0;
    while (i < qs->n && !(qs->g[i].fp == fp && strncmp(qs->g[i].part, part, sizeof qs->g[i].part - 1) == 0))
        i++;
    if (i == qs->n) {
        qs->g = pv_tool_realloc(&tool, qs->g, qs->n + 1, sizeof *qs->g);
        qgroup *g = &qs->g[qs->n++];
        g->fp = fp;
        snprintf(g->part, sizeof g->part, "%s", part);
        g->half = pv_meta_get(&f->meta, "q.half") != NULL;
        g->q = NULL;
        pv_qtrack_init(&g->t, name);
    }
    char what[300];
    pv_err err = {0, ""};
    snprintf(what, sizeof what, "frame %llu", (unsigned long long)index);
    pv_qframe qf;
    qgroup *g = &qs->g[i];
    if (pv_qtrack_add(&g->t, &f->meta, what, &qf, &err)) {
        printf("  PROBLEM: %s\n", err.msg);
        fprintf(stderr, "pvinfo: %s: %s\n", name, err.msg);
        tot->problems++;
        return;
    }
    if (!g->q)
        g->q = pv_tool_alloc(&tool, (size_t)g->t.count, sizeof *g->q);
    g->q[qf.index] = qf.q;
    g->dq = qf.dq;
}

/* A whole grid's q values against its q.dq, as every reader checks them (pv_q_grid_check). */
static void check_q_values(const qgroup *g, totals *tot)
{
    pv_err err = {0, ""};
    double dq;
    if (g->q && pv_qtrack_first_missing(&g->t) < 0 && pv_q_grid_check(g->q, g->t.count, g->dq, g->half, g->t.name,
                                                                       &dq, &err)) {
        printf("  PROBLEM: %s\n", err.msg);
        fprintf(stderr, "pvinfo: %s\n", err.msg);
        tot->problems++;
    }
}

/* One line per case: how many of its q arrived; an incomplete one is a problem. */
static void report_q(qgroups *qs, totals *tot)
{
    size_t ncases = 0;
    for (size_t i = 0; i < qs->n; i++) {
        int dup = 0;
        for (size_t j = 0; j < i; j++)
            dup |= qs->g[j].fp == qs->g[i].fp;
        ncases += !dup;
    }
    for (size_t i = 0; i < qs->n; i++) {
        const pv_qtrack *t = &qs->g[i].t;
        pv_err err = {0, ""};
        int bad = pv_qtrack_finish(t, 0, &err);
        printf("  q frames%s%s: case %016llx, %ld of q.count %ld%s%s%s\n", qs->g[i].part[0] ? " part=" : "",
               qs->g[i].part, (unsigned long long)qs->g[i].fp, t->frames, t->count,
               qs->g[i].half ? " (q > 0 of a conjugate-symmetric grid of twice as many)" : "",
               t->shards > 1 ? " (sharded)" : "", bad ? ": INCOMPLETE" : ", complete");
        if (bad) {
            fprintf(stderr, "pvinfo: %s\n", err.msg);
            tot->problems++;
        } else {
            check_q_values(&qs->g[i], tot);
        }
        pv_qtrack_free(&qs->g[i].t);
        free(qs->g[i].q);
    }
    if (ncases > 1) {
        printf("  PROBLEM: q frames of %zu different cases in one stream (no tool combines them)\n", ncases);
        fprintf(stderr, "pvinfo: q frames of %zu different cases in one stream\n", ncases);
        tot->problems++;
    }
    free(qs->g);
    qs->g = NULL;
    qs->n = 0;
}

/* "f[8] x component[3]" */
static void axes_brief(const pv_frame *f, char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    int k = pv_frame_naxes(f);
    for (int i = 1; i <= k && n < len; i++) {
        pv_axis ax;
        if (pv_frame_axis(f, i, &ax, NULL) != 0) {
            n += (size_t)snprintf(buf + n, len - n, "%s?", i > 1 ? " x " : "");
            continue;
        }
        n += (size_t)snprintf(buf + n, len - n, "%s%s[%zu]", i > 1 ? " x " : "",
                              ax.label[0] ? ax.label : "-", ax.n);
        pv_axis_free(&ax);
    }
    if (k == 0)
        snprintf(buf, len, "(no axes)");
}

/* A history's a-posteriori error estimates, one line: the worst receiver and
 * the tol the stream was computed for (docs/ACCURACY.md). */
static void print_errors(const pv_frame *f)
{
    if (!pv_meta_get(&f->meta, "error.estimate")) return;
    double *e = NULL, tol = 0;
    size_t n = 0;
    pv_err err = {0};
    pv_axis ax = {0};
    int found = 0;
    for (int i = 1; i <= pv_frame_naxes(f) && !found; i++) {
        if (pv_frame_axis(f, i, &ax, &err)) break;
        found = strcmp(ax.label, "receiver") == 0;
        if (!found) pv_axis_free(&ax);
    }
    if (pv_meta_get_list(&f->meta, "error.estimate", &e, &n, &err) || !found || ax.n != n || !ax.labels) {
        printf("  PROBLEM: error.estimate does not list one number per receiver\n");
    } else {
        printf("  error estimate (relative, of the peaks):");
        for (size_t r = 0; r < n; r++) printf(" %s %.2g%s", ax.labels[r], e[r], r + 1 < n ? "," : "");
        if (pv_meta_get(&f->meta, "tol") && !pv_meta_get_double(&f->meta, "tol", &tol)) printf(" (tol %g)", tol);
        printf("\n");
    }
    if (found) pv_axis_free(&ax);
    free(e);
}

static void print_axis(const pv_frame *f, int i)
{
    pv_axis ax;
    pv_err err;
    if (pv_frame_axis(f, i, &ax, &err) != 0) {
        printf("  axis %d: unreadable: %s\n", i, err.msg);
        return;
    }
    printf("  axis %d: %-10s n=%-6zu ", i, ax.label[0] ? ax.label : "-", ax.n);
    if (ax.labels) {
        printf("names=");
        for (size_t j = 0; j < ax.n && j < 16; j++)
            printf("%s%s", j ? "," : "", ax.labels[j]);
        printf("%s", ax.n > 16 ? ",..." : "");
    } else if (ax.coords) {
        printf("coords %.6g .. %.6g (non-uniform)", ax.coords[0], ax.coords[ax.n - 1]);
    } else {
        printf("o=%.6g d=%.6g (to %.6g)", ax.o, ax.d,
               ax.n ? pv_axis_coord(&ax, ax.n - 1) : ax.o);
    }
    printf("%s%s\n", ax.unit[0] ? "  " : "", ax.unit);
    pv_axis_free(&ax);
}

static void print_stats(const pv_frame *f)
{
    pv_stats s;
    pv_frame_stats(f, &s);
    /* + 0.0 shows a negative zero as 0 */
    s.min += 0.0, s.max += 0.0, s.re_min += 0.0, s.re_max += 0.0, s.im_min += 0.0, s.im_max += 0.0;
    if (f->dtype == PV_C128)
        printf("  stats: |z| min=%.6g max=%.6g rms=%.6g  re [%.6g, %.6g]  im [%.6g, %.6g]", s.min,
               s.max, s.rms, s.re_min, s.re_max, s.im_min, s.im_max);
    else
        printf("  stats: min=%.6g max=%.6g rms=%.6g", s.min, s.max, s.rms);
    printf("  nan=%llu inf=%llu\n", (unsigned long long)s.nan, (unsigned long long)s.inf);
}

/* What describe prints of a frame's sizes. */
typedef struct {
    uint64_t index, offset, decoded, stored, meta;
    int deflated, axes_ok;
    const char *comp;
} frame_sizes;

/* brief=y: one line per frame (and the history once per stream with meta=y). */
static void describe_brief(const pv_frame *f, const frame_sizes *z, const pv_args *a)
{
    char ax[256];
    axes_brief(f, ax, sizeof ax);
    const char *qi = pv_meta_get(&f->meta, "q.index");
    printf("%llu @%llu %s %s count=%llu %s bytes=%llu/%llu %s%s%s case=%016llx%s\n",
           (unsigned long long)z->index, (unsigned long long)z->offset, pv_kind_name(f->kind),
           pv_dtype_name(f->dtype), (unsigned long long)f->count, ax,
           (unsigned long long)z->stored, (unsigned long long)z->decoded, z->comp, qi ? " q.index=" : "",
           qi ? qi : "", (unsigned long long)pv_case_fingerprint(&f->meta),
           z->axes_ok ? "" : "  PROBLEM: axes/payload mismatch");
    if (z->index == 0 && pv_get_bool(a, "meta")) /* the history once per stream: how it was made */
        for (size_t i = 0; i < f->meta.n; i++)
            if (pv_meta_is_history_key(f->meta.kv[i].key))
                printf("  %s: %s\n", f->meta.kv[i].key, f->meta.kv[i].val);
}

/* The case fingerprint, and the one stamped if the metadata was edited since. */
static void print_case(const pv_frame *f)
{
    uint64_t fp = pv_case_fingerprint(&f->meta);
    const char *stamped = pv_meta_get(&f->meta, PV_META_CASE_ID);
    char mine[20];
    snprintf(mine, sizeof mine, "%016llx", (unsigned long long)fp);
    printf("  case: %s%s%s%s\n", mine, stamped && strcmp(stamped, mine) ? " (stamped " : "",
           stamped && strcmp(stamped, mine) ? stamped : "",
           stamped && strcmp(stamped, mine) ? ": metadata edited since)" : "");
}

/* The metadata besides the axes' own keys (k axes), history lines as they are. */
static void print_meta(const pv_frame *f, int k)
{
    for (size_t i = 0; i < f->meta.n; i++) {
        const pv_kv *kv = &f->meta.kv[i];
        if (pv_meta_is_history_key(kv->key))
            printf("  %s: %s\n", kv->key, kv->val);
        else if (!pv_meta_is_axis_key(kv->key) || atoi(kv->key + strcspn(kv->key, "0123456789")) > k)
            printf("  meta: %s=%s\n", kv->key, kv->val);
    }
}

static void describe_full(const pv_frame *f, const frame_sizes *z, const pv_args *a, const pv_err *err)
{
    printf("frame %llu at byte %llu: kind=%s dtype=%s count=%llu\n", (unsigned long long)z->index,
           (unsigned long long)z->offset, pv_kind_name(f->kind), pv_dtype_name(f->dtype),
           (unsigned long long)f->count);
    printf("  payload: %llu bytes decoded, %llu stored (%s", (unsigned long long)z->decoded,
           (unsigned long long)z->stored, z->comp);
    if (z->deflated && z->decoded)
        printf(", %.1f%%", 100.0 * (double)z->stored / (double)z->decoded);
    printf("); metadata %llu bytes\n", (unsigned long long)z->meta);
    int k = pv_frame_naxes(f);
    for (int i = 1; i <= k; i++)
        print_axis(f, i);
    print_case(f);
    print_errors(f);
    if (pv_get_bool(a, "meta")) print_meta(f, k);
    if (pv_get_bool(a, "stats") && f->count)
        print_stats(f);
    if (!z->axes_ok)
        printf("  PROBLEM: %s\n", err->msg);
}

static void describe(const pv_frame *f, uint64_t index, uint64_t offset, const pv_reader *r,
                     const pv_args *a, totals *tot)
{
    pv_err err = {0, ""};
    frame_sizes z = {.index = index, .offset = offset};
    z.axes_ok = pv_frame_check_axes(f, &err) == 0;
    z.decoded = f->count * pv_dtype_size(f->dtype);
    pv_reader_last(r, &z.stored, &z.deflated);
    for (size_t i = 0; i < f->meta.n; i++)
        z.meta += strlen(f->meta.kv[i].key) + strlen(f->meta.kv[i].val) + 2;
    z.comp = z.deflated ? "deflate" : "none";
    if (pv_get_bool(a, "brief")) describe_brief(f, &z, a);
    else describe_full(f, &z, a, &err);
    if (!z.axes_ok) {
        fprintf(stderr, "pvinfo: frame %llu at byte %llu: %s\n", (unsigned long long)index,
                (unsigned long long)offset, err.msg);
        tot->problems++;
    }
    tot->frames++;
    tot->kinds[f->kind]++;
}

/* Describes one stream; returns 0, or -1 after a stream error (reported). */
static int scan(FILE *fp, const char *name, const pv_args *a, totals *grand)
{
    pv_reader *r = pv_reader_new(fp, name);
    if (!r)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    totals tot = {0};
    pv_err err = {0, ""};
    pv_frame f;
    qgroups qs = {0};
    int rc;
    for (;;) {
        uint64_t off = pv_reader_offset(r), idx = pv_reader_frames(r);
        rc = pv_read(r, &f, &err);
        if (rc <= 0)
            break;
        describe(&f, idx, off, r, a, &tot);
        track_q(&qs, &f, name, idx, &tot);
        pv_frame_free(&f);
        if (ferror(stdout))
            break;
    }
    report_q(&qs, &tot);
    printf("%s: %llu frame%s, %llu bytes", name, (unsigned long long)tot.frames,
           tot.frames == 1 ? "" : "s", (unsigned long long)pv_reader_offset(r));
    const char *sep = "; kinds: ";
    for (int k = 1; k <= PV_KIND_MAX; k++)
        if (tot.kinds[k]) {
            printf("%s%s x%llu", sep, pv_kind_name(k), (unsigned long long)tot.kinds[k]);
            sep = ", ";
        }
    if (tot.problems)
        printf("; %llu problem%s", (unsigned long long)tot.problems, tot.problems == 1 ? "" : "s");
    if (rc < 0)
        printf("; STREAM ERROR");
    printf("\n");
    pv_reader_free(r);
    grand->frames += tot.frames;
    grand->problems += tot.problems;
    if (rc < 0) {
        fflush(stdout);
        fprintf(stderr, "pvinfo: %s\n", err.msg);
        return err.cls == PV_ERR_RUNTIME ? -2 : -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    totals grand = {0};
    int status = PV_EXIT_OK;
    size_t nf = pv_args_nfiles(a);
    for (size_t i = 0; i < (nf ? nf : 1); i++) {
        const char *name;
        FILE *fp = pv_tool_open_path(&tool, nf ? pv_args_file(a, i) : NULL, &name);
        int rc = scan(fp, name, a, &grand);
        if (rc == -1 && status == PV_EXIT_OK)
            status = PV_EXIT_FORMAT;
        if (rc == -2)
            status = PV_EXIT_RUNTIME;
        if (fp != stdin)
            fclose(fp);
    }
    if (grand.problems && status == PV_EXIT_OK)
        status = PV_EXIT_FORMAT;
    pv_args_free(a);
    if (status != PV_EXIT_OK) {
        fflush(stdout);
        exit(status);
    }
    pv_tool_finish(&tool);
}
