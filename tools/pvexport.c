/* pvexport: history frames (pvifft's, pvimport's) as a WAV/FLAC file or a
 * MiniSEED file, for listening, other analysis software and seismology
 * tools (docs/MEASURED.md). Consecutive frames of one layout (pvimport's of
 * a long record) join into one record; memory: one frame. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "chanmap.h"
#include "history.h"
#include "recwrite.h"
#include "tool.h"

static const pv_param params[] = {
    {"out", PV_P_STRING, NULL, PV_U_NONE, 1, 0, NULL, "the file to write"},
    {"format", PV_P_CHOICE, "auto", PV_U_NONE, 1, 0, "auto|wav|flac|mseed", "auto: from out='s ending"},
    {"encoding", PV_P_CHOICE, "auto", PV_U_NONE, 1, 0,
     "auto|pcm16|pcm24|pcm32|float32|float64|int32|steim1|steim2",
     "samples in the file (auto: WAV float32, FLAC pcm24, MiniSEED float64)"},
    {"component", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "components to write, comma list (default: all)"},
    {"receiver", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "receivers to write, comma list (default: all)"},
    {"hydraulic", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "the hydraulic case (default: the first)"},
    {"unit", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "the unit of the file's values before scale=: m mm um m/s mm/s ... (default: each component's SI unit)"},
    {"scale", PV_P_DOUBLE, "1", PV_U_NONE, 1e-300, 1e300, NULL,
     "units per file value, as pvimport's (PCM: the full scale in units)"},
    {"gain", PV_P_DOUBLE, "1", PV_U_NONE, 1e-300, 1e300, NULL, "file values per unit (MiniSEED counts per m/s)"},
    {"network", PV_P_STRING, "XX", PV_U_NONE, 1, 0, NULL, "MiniSEED network code"},
    {"station", PV_P_STRING, "PV", PV_U_NONE, 1, 0, NULL, "MiniSEED station code"},
    {"epoch", PV_P_DOUBLE, "946684800", PV_U_TIME, -1e10, 1e10, NULL,
     "MiniSEED: UTC seconds of t = 0 when the frames carry no record.start_utc (default 2000-01-01)"},
};

static const pv_tool tool = {
    .name = "pvexport",
    .purpose = "history frames as a WAV/FLAC or MiniSEED file",
    .synopsis = "pvexport out=FILE [key=value ...] [history.pv] ",
    .details =
        "One channel per selected component and receiver, the component fastest (WAV\n"
        "channel 1 is the first component at the first receiver). A file value is the\n"
        "series in unit= times gain= over scale=, so pvimport with the same unit=, scale=,\n"
        "gain= reads the values back. MiniSEED channels are NET_STA_LL_BIO: LL the\n"
        "receiver's index, B the band code of the rate, I H (displacement, velocity), N\n"
        "(acceleration) or D (pressure), O Z, 1 (x), 2 (y) or F. Values beyond an\n"
        "integer encoding's range are an error, never clipped. Consecutive frames (each\n"
        "starting where the last ended) join; others are refused.",
    .example = "pvimport map=1:vz@y16:z0 rec.wav | pvexport out=rec.mseed encoding=steim2 gain=1e9\n"
               "    pvexport out=passage.wav encoding=pcm24 unit=mm/s scale=10 passage.pv",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 1,
    .reads_frames = 1,
};

typedef struct {
    size_t n;                       /* channels */
    size_t c[PV_REC_MAX_CHANNELS], r[PV_REC_MAX_CHANNELS];
    size_t k;                       /* hydraulic case */
    double factor[PV_REC_MAX_CHANNELS];
    char names[PV_REC_MAX_CHANNELS][PV_REC_NAME_MAX];
} selection;

static int in_list(const char *list, const char *word)
{
    if (!list || !*list)
        return 1;
    size_t n = strlen(word);
    for (const char *p = list; *p;) {
        size_t len = strcspn(p, ",");
        if (len == n && !strncmp(p, word, n))
            return 1;
        p += len + (p[len] == ',');
    }
    return 0;
}

static char band_code(double rate)
{
    return rate >= 1000 ? 'F' : rate >= 250 ? 'C' : rate >= 80 ? 'H' : rate >= 10 ? 'B' : 'L';
}

static void mseed_name(const pv_args *a, const char *comp, size_t r, double rate, char *out)
{
    char inst = comp[0] == 'a' ? 'N' : comp[0] == 'p' ? 'D' : 'H';
    char orient = comp[0] == 'p' ? 'F' : comp[1] == 'z' ? 'Z' : comp[1] == 'x' ? '1' : '2';
    const char *net = pv_get_string(a, "network"), *sta = pv_get_string(a, "station");
    if (strlen(net) > 2 || strlen(sta) > 5 || !*sta || r > 99 || strchr(net, '_') || strchr(sta, '_'))
        pv_tool_fail(&tool, PV_ERR_USAGE, "network=%s station=%s: 2 and 5 characters at most, no '_', and at most "
                     "100 receivers", net, sta);
    snprintf(out, PV_REC_NAME_MAX, "%s_%s_%02zu_%c%c%c", net, sta, r, band_code(rate), inst, orient);
}

static void select_series(const pv_history *h, const pv_args *a, selection *s)
{
    const char *cl = pv_get_string(a, "component"), *rl = pv_get_string(a, "receiver");
    const char *hy = pv_get_string(a, "hydraulic"), *u = pv_get_string(a, "unit");
    s->k = 0;
    if (hy && *hy) {
        int j = pv_axis_find_label(&h->ca.ax[3], hy);
        if (j < 0)
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no hydraulic case '%s'", h->where, hy);
        s->k = (size_t)j;
    }
    s->n = 0;
    for (size_t r = 0; r < h->nr; r++)
        for (size_t c = 0; c < h->nc; c++) {
            const char *comp = h->ca.ax[1].labels[c];
            if (!in_list(cl, comp) || !in_list(rl, h->ca.ax[2].labels[r]))
                continue;
            if (s->n == PV_REC_MAX_CHANNELS)
                pv_tool_fail(&tool, PV_ERR_USAGE, "more than %d series: choose with component= and receiver=",
                             PV_REC_MAX_CHANNELS);
            int order, uo = comp[0] == 'p' ? 3 : (int)(strchr("uva", comp[0]) ? strchr("uva", comp[0]) - "uva" : 0);
            double si = 1;
            if (u && *u && (pv_unit_lookup(u, &order, &si) || order != uo))
                pv_tool_fail(&tool, PV_ERR_USAGE, "unit=%s does not measure %s", u, comp);
            s->c[s->n] = c;
            s->r[s->n] = r;
            s->factor[s->n] = pv_get_double(a, "gain") / (pv_get_double(a, "scale") * si);
            mseed_name(a, comp, r, 1 / h->dt, s->names[s->n]);
            s->n++;
        }
    if (s->n == 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: component=%s receiver=%s select no series", h->where,
                     cl && *cl ? cl : "(all)", rl && *rl ? rl : "(all)");
}

static int out_format(const pv_args *a, const char *path)
{
    int f = pv_get_choice(a, "format");
    if (f > 0)
        return f - 1;
    size_t n = strlen(path);
    if (n > 4 && !strcmp(path + n - 4, ".wav"))
        return PV_W_WAV;
    if (n > 5 && !strcmp(path + n - 5, ".flac"))
        return PV_W_FLAC;
    if ((n > 6 && !strcmp(path + n - 6, ".mseed")) || (n > 9 && !strcmp(path + n - 9, ".miniseed")))
        return PV_W_MSEED;
    pv_tool_fail(&tool, PV_ERR_USAGE, "out=%s: say format=wav, flac or mseed", path);
}

/* The frame's series, interleaved, in blocks into the file. */
static void write_frame(pv_recw *w, const pv_history *h, const selection *s)
{
    enum { B = 4096 };
    double buf[B * 4];
    size_t per = B * 4 / s->n;
    pv_err err = {0};
    for (size_t i0 = 0; i0 < h->N; i0 += per) {
        size_t m = h->N - i0 < per ? h->N - i0 : per;
        for (size_t j = 0; j < s->n; j++) {
            const double *x = pv_history_series(h, s->c[j], s->r[j], s->k);
            for (size_t i = 0; i < m; i++)
                buf[i * s->n + j] = x[i0 + i] * s->factor[j];
        }
        if (pv_recw_write(w, buf, m, &err)) {
            pv_err ignore;
            pv_recw_close(w, &ignore);
            pv_tool_die(&tool, &err);
        }
    }
}

/* A later frame continues the first's record: same layout, rate, next time. */
static void check_follows(const pv_history *h, const pv_history *first, double t_next)
{
    if (h->nc != first->nc || h->nr != first->nr || h->nh != first->nh || !pv_axis_same_labels(&h->ca.ax[1],
        &first->ca.ax[1]) || !pv_axis_same_labels(&h->ca.ax[2], &first->ca.ax[2]))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: another layout than the first frame's: export it apart", h->where);
    if (fabs(h->dt - first->dt) > 1e-9 * first->dt || fabs(h->t0 - t_next) > 1e-3 * first->dt)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s starts at %.9g s (dt %.9g s) where the last ended at %.9g s: only "
                     "consecutive frames join into one record", h->where, h->t0, h->dt, t_next);
}

/* The file is written under a temporary name and renamed when complete, so
 * that a failure leaves no half-written record behind. */
static char partial[1100];
static void remove_partial(void)
{
    if (partial[0])
        remove(partial);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    const char *final = pv_get_string(a, "out"), *name;
    int format = out_format(a, final);
    if (strlen(final) > 1000)
        pv_tool_fail(&tool, PV_ERR_USAGE, "out= is too long");
    snprintf(partial, sizeof partial, "%s.part%ld", final, (long)getpid());
    const char *path = partial;
    atexit(remove_partial);
    FILE *fp;
    pv_reader *rd = pv_tool_open_reader(&tool, pv_args_nfiles(a) ? pv_args_file(a, 0) : NULL, &name, &fp);
    pv_history first, h;
    memset(&first, 0, sizeof first);
    memset(&h, 0, sizeof h);
    pv_err err = {0};
    selection s;
    pv_recw *w = NULL;
    double t_next = 0;
    for (uint64_t i = 0;; i++) {
        pv_history *cur = i == 0 ? &first : &h;
        snprintf(cur->where, sizeof cur->where, "%s frame %llu", name, (unsigned long long)i);
        int rc = pv_read(rd, &cur->f, &err);
        if (rc < 0 || (rc == 1 && pv_history_load(cur, tool.name, &err))) {
            if (w) {
                pv_err ignore;
                pv_recw_close(w, &ignore);
            }
            pv_tool_die(&tool, &err);
        }
        if (rc == 0)
            break;
        if (i == 0) {
            select_series(cur, a, &s);
            double start = pv_get_double(a, "epoch") + cur->t0, utc;
            if (pv_meta_get_double(&cur->f.meta, "record.start_utc", &utc) == 0)
                start = utc;
            if (pv_recw_open(&w, path, format, pv_get_choice(a, "encoding"), s.n, 1 / cur->dt, start, s.names, &err))
                pv_tool_die(&tool, &err);
        } else {
            check_follows(cur, &first, t_next);
        }
        write_frame(w, cur, &s);
        t_next = cur->t0 + (double)cur->N * cur->dt;
        if (i > 0)
            pv_history_clear(cur);
    }
    if (!w)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: no frame", name);
    if (pv_recw_close(w, &err))
        pv_tool_die(&tool, &err);
    if (rename(partial, final))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "cannot rename %s to %s", partial, final);
    partial[0] = '\0';
    pv_history_clear(&first);
    pv_tool_close_reader(rd, fp);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
