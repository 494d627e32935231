/* pvimport: a measured record (CSV/TSV, WAV/FLAC, MiniSEED, .npy) as history
 * frames like pvifft's, so that pvstat and pvassess measure it as they
 * measure a prediction (docs/MEASURED.md). Memory: one frame (frame=). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "casemeta.h"
#include "chanmap.h"
#include "convert.h"
#include "record.h"
#include "tool.h"

static const pv_param params[] = {
    {"format", PV_P_CHOICE, "auto", PV_U_NONE, 1, 0, "auto|csv|wav|flac|sndfile|mseed|npy",
     "the record's format (auto: from the name's ending, then the first bytes)"},
    {"map", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "channel:component@receiver, comma list (default: channels named as components, at receiver=)"},
    {"receiver", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "the receiver y<Y>:z<Z> of map entries without '@'"},
    {"unit", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "each channel's unit after scale=: m mm um m/s mm/s um/s nm/s in/s m/s^2 mm/s^2 g Pa kPa (one for all, or "
     "one per map entry; default: the CSV header's, else the component's SI unit)"},
    {"scale", PV_P_LIST, "1", PV_U_NONE, 1, 0, NULL,
     "units per file value (a WAV's full scale, a logger's 1/gain), one for all or one per map entry"},
    {"gain", PV_P_LIST, "1", PV_U_NONE, 1, 0, NULL, "file values per unit (counts per m/s); divides, with scale="},
    {"rate", PV_P_DOUBLE, "0", PV_U_FREQ, 0, 1e7, NULL,
     "sample rate (a CSV without a time column, .npy; given for a CSV with one, its steps are checked against it)"},
    {"time", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "CSV: the time column's name (default: t or time, if any)"},
    {"highpass", PV_P_DOUBLE, "1", PV_U_FREQ, 1e-3, 1e5, NULL,
     "integrating (acceleration to velocity, ...): the 2nd-order Butterworth high pass's corner"},
    {"start", PV_P_DOUBLE, "0", PV_U_TIME, 0, 1e9, NULL, "skip this much of the record's start"},
    {"duration", PV_P_DOUBLE, "0", PV_U_TIME, 0, 1e9, NULL, "import this much from start= (0: to the end)"},
    {"frame", PV_P_DOUBLE, "60", PV_U_TIME, 0, 1e6, NULL,
     "length of one history frame (0: one frame for the whole cut; memory is one frame)"},
    {"fullscale", PV_P_DOUBLE, "-1", PV_U_NONE, 1, 0, NULL,
     "file values at or beyond which a sample counts as clipped (-1: a PCM file's largest code; 0: none)"},
    {"clip", PV_P_CHOICE, "warn", PV_U_NONE, 1, 0, "warn|error", "clipped samples: a warning (and record.clipped) "
     "or an error"},
    {"hydraulic", PV_P_STRING, "measured", PV_U_NONE, 1, 0, NULL, "the hydraulic axis's one label"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the output (0: store)"},
};

static const pv_tool tool = {
    .name = "pvimport",
    .purpose = "a measured record (CSV, WAV/FLAC, MiniSEED, .npy) as history frames for pvstat and pvassess",
    .synopsis = "pvimport [key=value ...] record > history.pv",
    .details =
        "Reads the record in blocks and writes history frames of frame= seconds each (t x\n"
        "component x receiver x hydraulic, as pvifft's), the record's time from start= on\n"
        "the t axis (s after its first sample, plus a CSV time column's first value).\n"
        "map= says which channel is which component at which receiver (y<Y>:z<Z>, m); each\n"
        "component at each receiver needs one channel. A channel in acceleration imported\n"
        "as a velocity is integrated (trapezoid, a 2nd-order Butterworth high pass at\n"
        "highpass=, a correction of the trapezoid's gain), a velocity imported as an\n"
        "acceleration differentiated (five-point stencil). Gaps, overlaps, sample-rate\n"
        "changes and channels that do not start together are errors; clipped samples are\n"
        "reported. Each frame carries record.* keys: the file, format, channels, start\n"
        "time (UTC), rate, conversion and clipped counts.",
    .example = "pvimport map=FHZ:vz@y16:z0 unit=m/s gain=1.2e9 site.mseed | pvstat measure=passage format=text\n"
               "    pvimport map=1:az@y8:z0 unit=g scale=2 highpass=1Hz passage.wav > passage.pv",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 1,
    .reads_frames = 0,
};

#define BLOCK 4096

typedef struct {
    pv_record *rec;
    pv_map_entry e[PV_MAP_MAX];
    int chan[PV_MAP_MAX];     /* the record's channel of each entry */
    pv_conv conv[PV_MAP_MAX];
    size_t n;                 /* entries */
    size_t nc, nr;            /* components, receivers */
    char comps[PV_MAP_MAX][4];
    double ry[PV_MAP_MAX], rz[PV_MAP_MAX];
    size_t cell[PV_MAP_MAX];  /* the series of each entry: c + nc * r */
    double fullscale, highpass;
    int clip_error;
    const char *hyd;
} importer;

typedef struct {
    size_t N;            /* samples per frame */
    uint64_t skip, want; /* samples before start=, samples to import (0: all) */
    double *x;           /* N x entries, series-major as the frame's payload */
    size_t fill;
    int whole;           /* frame=0: one frame for the whole cut */
    uint64_t index, taken;
    uint64_t clipped[2][PV_MAP_MAX]; /* in this frame and the next */
    uint64_t *total_clipped;         /* in the whole cut */
    double *in, *out;                /* run's blocks (here, so that a failure's exit leaves them reachable) */
} framer;

static void open_record(importer *im, const pv_args *a)
{
    static const int fmt_of[] = {PV_REC_AUTO, PV_REC_CSV, PV_REC_SNDFILE, PV_REC_SNDFILE, PV_REC_SNDFILE,
                                 PV_REC_MSEED, PV_REC_NPY};
    if (pv_args_nfiles(a) != 1)
        pv_tool_fail(&tool, PV_ERR_USAGE, "give the record's file (or - for a CSV or .npy on stdin)");
    pv_rec_opts o = {pv_get_double(a, "rate"), pv_get_string(a, "time"), 1};
    pv_err err = {0};
    if (pv_record_open(pv_args_file(a, 0), fmt_of[pv_get_choice(a, "format")], &o, &im->rec, &err))
        pv_tool_die(&tool, &err);
    double fs = pv_get_double(a, "fullscale");
    im->fullscale = fs < 0 ? im->rec->fullscale : fs;
    im->clip_error = pv_get_choice(a, "clip") == 1;
}

/* map= or, by default, the channels named as components. */
static void read_map(importer *im, const pv_args *a)
{
    pv_err err = {0};
    const char *text = pv_get_string(a, "map"), *recv = pv_get_string(a, "receiver");
    char def[PV_REC_MAX_CHANNELS * (PV_REC_NAME_MAX + 8)] = "";
    if (!text || !*text) {
        size_t len = 0;
        for (size_t c = 0; c < im->rec->nch; c++) {
            const char *nm = im->rec->name[c];
            pv_map_entry probe;
            size_t one;
            char w[PV_REC_NAME_MAX + 8];
            snprintf(w, sizeof w, "%s:%s", nm, nm);
            if (pv_map_parse(w, "y0:z0", &probe, &one, &err) == 0)
                len += (size_t)snprintf(def + len, sizeof def - len, "%s%s", len ? "," : "", w);
        }
        if (!len)
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s: no channel is named as a component (vz, az, ...): give map=",
                         im->rec->path);
        text = def;
    }
    if (pv_map_parse(text, recv, im->e, &im->n, &err))
        pv_tool_die(&tool, &err);
    for (size_t i = 0; i < im->n; i++)
        if ((im->chan[i] = pv_record_find_channel(im->rec, im->e[i].channel, &err)) < 0)
            pv_tool_die(&tool, &err);
}

/* The components and receivers in the map's order; every pair needs a channel. */
static void layout(importer *im)
{
    for (size_t i = 0; i < im->n; i++) {
        const pv_map_entry *e = &im->e[i];
        size_t c = 0, r = 0;
        while (c < im->nc && strcmp(im->comps[c], e->comp))
            c++;
        if (c == im->nc)
            memcpy(im->comps[im->nc++], e->comp, sizeof im->comps[0]);
        while (r < im->nr && !(im->ry[r] == e->y && im->rz[r] == e->z))
            r++;
        if (r == im->nr) {
            im->ry[im->nr] = e->y;
            im->rz[im->nr++] = e->z;
        }
        im->cell[i] = c + im->nc * r; /* nc may still grow: recomputed below */
    }
    if (im->nc * im->nr != im->n)
        pv_tool_fail(&tool, PV_ERR_USAGE, "map= gives %zu channels for %zu components at %zu receivers: each "
                     "component at each receiver needs one (import receivers with other components apart)", im->n,
                     im->nc, im->nr);
    for (size_t i = 0; i < im->n; i++) {
        size_t c = 0, r = 0;
        while (strcmp(im->comps[c], im->e[i].comp))
            c++;
        while (!(im->ry[r] == im->e[i].y && im->rz[r] == im->e[i].z))
            r++;
        im->cell[i] = c + im->nc * r;
    }
}

static double list_item(const pv_args *a, const char *key, size_t i, size_t n)
{
    const double *v;
    size_t k = pv_get_list(a, key, &v);
    if (k != 1 && k != n)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s= gives %zu values for %zu map entries: one for all, or one each", key,
                     k, n);
    double x = v[k == 1 ? 0 : i];
    if (!(x > 0) || !isfinite(x))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s=%g: a positive factor, please", key, x);
    return x;
}

/* unit=, scale=, gain= per entry, and the conversion each needs. */
static void units_and_conversions(importer *im, const pv_args *a)
{
    const char *ut = pv_get_string(a, "unit");
    char *words = pv_tool_strdup(&tool, ut ? ut : ""), *save = NULL;
    char *w[PV_MAP_MAX + 1];
    size_t nw = 0;
    for (char *t = strtok_r(words, ",", &save); t; t = strtok_r(NULL, ",", &save))
        if (nw <= PV_MAP_MAX)
            w[nw++] = t;
    if (nw > 1 && nw != im->n)
        pv_tool_fail(&tool, PV_ERR_USAGE, "unit= gives %zu units for %zu map entries: one for all, or one each", nw,
                     im->n);
    for (size_t i = 0; i < im->n; i++) {
        pv_map_entry *e = &im->e[i];
        const char *u = nw ? w[nw == 1 ? 0 : i] : im->rec->unit[im->chan[i]];
        if (!*u)
            u = pv_order_unit(e->comp_order);
        if (pv_unit_lookup(u, &e->unit_order, &e->to_si))
            pv_tool_fail(&tool, PV_ERR_USAGE, "unit=%s (channel %s): not one of m mm um m/s mm/s um/s nm/s in/s "
                         "m/s^2 mm/s^2 g Pa kPa", u, e->channel);
        snprintf(e->unit, sizeof e->unit, "%s", u);
        if ((e->unit_order == 3) != (e->comp_order == 3))
            pv_tool_fail(&tool, PV_ERR_USAGE, "channel %s in %s cannot be %s", e->channel, u, e->comp);
        e->scale = list_item(a, "scale", i, im->n) / list_item(a, "gain", i, im->n);
        pv_err err = {0};
        int steps = e->comp_order == 3 ? 0 : e->unit_order - e->comp_order;
        if (pv_conv_init(&im->conv[i], steps, im->rec->rate, pv_get_double(a, "highpass"), &err))
            pv_tool_die(&tool, &err);
    }
    free(words);
}

static void setup_framer(framer *F, const importer *im, const pv_args *a)
{
    double rate = im->rec->rate;
    F->skip = (uint64_t)llround(pv_get_double(a, "start") * rate);
    F->want = (uint64_t)llround(pv_get_double(a, "duration") * rate);
    uint64_t total = im->rec->nsamples;
    if (total && F->skip >= total)
        pv_tool_fail(&tool, PV_ERR_USAGE, "start=%g s is past the record's end (%.9g s)", pv_get_double(a, "start"),
                     (double)total / rate);
    double frame = pv_get_double(a, "frame");
    F->whole = frame == 0;
    uint64_t N = frame > 0 ? (uint64_t)llround(frame * rate) : F->want ? F->want : total ? total - F->skip : BLOCK;
    if (total && N > total - F->skip && !F->want)
        N = total - F->skip;
    if (F->want && N > F->want)
        N = F->want;
    if (N < 2 * PV_CONV_LAG)
        pv_tool_fail(&tool, PV_ERR_USAGE, "a frame of %llu samples at %.9g Hz (frame=%g s, duration=%g s, %llu samples "
                     "after start=): %d at least", (unsigned long long)N, rate, frame, pv_get_double(a, "duration"),
                     (unsigned long long)(total ? total - F->skip : 0), 2 * PV_CONV_LAG);
    /* a header's sample count is a claim: a frame is allocated for at most 2^27 values (1 GiB) */
    if (N > ((uint64_t)1 << 27) / im->n)
        pv_tool_fail(&tool, PV_ERR_USAGE, "a frame of %llu samples x %zu channels: too large, give a shorter frame=",
                     (unsigned long long)N, im->n);
    F->N = (size_t)N;
    F->x = pv_tool_alloc(&tool, F->N * im->n, sizeof *F->x);
}

/* frame=0 on a record of unknown length: twice the samples per series. */
static void grow(framer *F, size_t nser)
{
    size_t M = 2 * F->N;
    double *x = pv_tool_alloc(&tool, M * nser, sizeof *x);
    for (size_t s = 0; s < nser; s++)
        memcpy(x + s * M, F->x + s * F->N, F->fill * sizeof *x);
    free(F->x);
    F->x = x;
    F->N = M;
}

static void frame_meta(pv_frame *f, const importer *im, const framer *F, uint64_t k0)
{
    const pv_record *r = im->rec;
    char when[48];
    pv_record_time_text(r->start + (double)k0 / r->rate, when, sizeof when);
    pv_meta_set(&f->meta, "units", "ux uy uz: m, vx vy vz: m/s, ax ay az: m/s^2, pf: Pa");
    pv_meta_set(&f->meta, "hydraulic", "%s", im->hyd);
    pv_meta_set(&f->meta, "record.file", "%s", r->path);
    pv_meta_set(&f->meta, "record.format", "%s %s", r->format_name, r->encoding);
    pv_meta_set(&f->meta, "record.rate", "%.17g", r->rate);
    pv_meta_set(&f->meta, "record.start", "%s", when);
    pv_meta_set(&f->meta, "record.start_s", "%.17g", (double)k0 / r->rate);
    if (isfinite(r->start))
        pv_meta_set(&f->meta, "record.start_utc", "%.17g", r->start + (double)k0 / r->rate);
    pv_meta_set(&f->meta, "record.frame", "%llu", (unsigned long long)F->index);
    char map[PV_MAP_MAX * 160] = "", conv[PV_MAP_MAX * 120] = "", clip[PV_MAP_MAX * 24] = "";
    size_t lm = 0, lc = 0, lk = 0;
    for (size_t i = 0; i < im->n; i++) {
        const pv_map_entry *e = &im->e[i];
        int s = im->conv[i].steps;
        lm += (size_t)snprintf(map + lm, sizeof map - lm, "%s%s:%s@%s %s x %.9g", i ? ", " : "",
                               r->name[im->chan[i]], e->comp, e->receiver, e->unit, e->scale);
        lc += (size_t)snprintf(conv + lc, sizeof conv - lc, "%s%s %s", i ? ", " : "", e->comp,
                               s == 0 ? "as recorded" : s > 0 ? (s == 1 ? "integrated" : "integrated twice")
                                                              : (s == -1 ? "differentiated" : "differentiated twice"));
        lk += (size_t)snprintf(clip + lk, sizeof clip - lk, "%s%llu", i ? "," : "",
                               (unsigned long long)F->clipped[0][i]);
    }
    pv_meta_set(&f->meta, "record.channels", "%s", map);
    pv_meta_set(&f->meta, "record.conversion", "%s (high pass %.6g Hz where integrated; docs/MEASURED.md)", conv,
                im->highpass);
    pv_meta_set(&f->meta, "record.fullscale", "%.9g", im->fullscale);
    pv_meta_set(&f->meta, "record.clipped", "%s", clip);
}

static void write_frame(const importer *im, framer *F, pv_writer *wr, const pv_args *a)
{
    if (F->fill < 2) {
        fprintf(stderr, "pvimport: warning: the record's last sample is not written (a frame needs 2)\n");
        F->fill = 0;
        return;
    }
    size_t nser = im->n;
    for (size_t s = 1; s < nser && F->fill < F->N; s++) /* a short last frame: the series close up */
        memmove(F->x + s * F->fill, F->x + s * F->N, F->fill * sizeof *F->x);
    pv_err err = {0};
    pv_frame f;
    if (pv_frame_init(&f, PV_KIND_HISTORY, PV_F64, 0, &err))
        pv_tool_die(&tool, &err);
    f.data = F->x;
    f.count = (uint64_t)F->fill * nser;
    uint64_t k0 = F->skip + F->taken;
    const pv_record *r = im->rec;
    char names[PV_MAP_MAX][PV_RECEIVER_NAME_MAX];
    const char *cn[PV_MAP_MAX], *rn[PV_MAP_MAX], *hn[1] = {im->hyd};
    for (size_t c = 0; c < im->nc; c++)
        cn[c] = im->comps[c];
    for (size_t i = 0; i < im->nr; i++) {
        pv_receiver_name(names[i], im->ry[i], im->rz[i]);
        rn[i] = names[i];
    }
    pv_frame_set_axis(&f, 1, "t", F->fill, r->t0 + (double)k0 / r->rate, 1 / r->rate, "s");
    pv_frame_set_axis_labels(&f, 2, "component", im->nc, cn);
    pv_frame_set_axis_labels(&f, 3, "receiver", im->nr, rn);
    pv_frame_set_axis_labels(&f, 4, "hydraulic", 1, hn);
    pv_meta_put_list(&f.meta, "receivers.y", im->ry, im->nr);
    pv_meta_put_list(&f.meta, "receivers.z", im->rz, im->nr);
    frame_meta(&f, im, F, k0);
    pv_tool_history(&tool, &f);
    (void)a;
    if (pv_write(wr, &f, &err))
        pv_tool_die(&tool, &err);
    f.data = NULL;
    pv_frame_free(&f);
    F->taken += F->fill;
    F->fill = 0;
    F->index++;
    memcpy(F->clipped[0], F->clipped[1], sizeof F->clipped[0]);
    memset(F->clipped[1], 0, sizeof F->clipped[1]);
}

/* Samples at or beyond full scale among in[0..got) (raw index from raw),
 * counted in the frame they fall in. */
static void count_clipped(const importer *im, framer *F, const double *in, size_t got, uint64_t raw)
{
    if (!(im->fullscale > 0))
        return;
    for (size_t j = 0; j < got; j++) {
        uint64_t k = raw + j;
        if (k < F->skip || (F->want && k >= F->skip + F->want))
            continue;
        for (size_t i = 0; i < im->n; i++) {
            if (fabs(in[j * im->rec->nch + (size_t)im->chan[i]]) < im->fullscale)
                continue;
            if (im->clip_error)
                pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: channel %s is clipped at %.9g s (|x| >= fullscale=%g; "
                             "clip=warn imports it with a warning)", im->rec->path, im->e[i].channel,
                             (double)k / im->rec->rate, im->fullscale);
            uint64_t fr = F->whole ? 0 : (k - F->skip) / F->N; /* index or index + 1 (run's block size) */
            F->clipped[fr > F->index][i]++;
            F->total_clipped[i]++;
        }
    }
}

/* m converted samples (out[j * n + i]) from index k into the frames;
 * returns 1 when the cut is complete. */
static int deliver(const importer *im, framer *F, pv_writer *wr, const pv_args *a, const double *out, size_t m,
                   uint64_t k)
{
    for (size_t j = 0; j < m; j++, k++) {
        if (k < F->skip)
            continue;
        if (F->want && k >= F->skip + F->want)
            return 1;
        if (F->fill == F->N && F->whole)
            grow(F, im->n);
        for (size_t i = 0; i < im->n; i++)
            F->x[im->cell[i] * F->N + F->fill] = out[j * im->n + i] * im->e[i].scale * im->e[i].to_si;
        if (++F->fill == F->N && !F->whole)
            write_frame(im, F, wr, a);
    }
    return 0;
}

/* The record through the conversions into frames, block by block; a block
 * spans at most two frames (count_clipped's slots). */
static void run(importer *im, framer *F, pv_writer *wr, const pv_args *a)
{
    size_t nch = im->rec->nch, n = im->n;
    size_t block = F->whole || F->N - PV_CONV_LAG > BLOCK ? BLOCK : F->N - PV_CONV_LAG;
    double *in = F->in = pv_tool_alloc(&tool, block * nch, sizeof *in);
    double *out = F->out = pv_tool_alloc(&tool, (block + PV_CONV_LAG) * n, sizeof *out);
    uint64_t raw = 0, k = 0;
    pv_err err = {0};
    int done = 0;
    while (!done) {
        size_t got, m = 0;
        if (pv_record_read(im->rec, in, block, &got, &err))
            pv_tool_die(&tool, &err);
        if (got == 0)
            break;
        count_clipped(im, F, in, got, raw);
        raw += got;
        for (size_t i = 0; i < n; i++)
            m = pv_conv_run(&im->conv[i], in + im->chan[i], got, nch, out + i, n);
        done = deliver(im, F, wr, a, out, m, k);
        k += m;
    }
    if (!done) {
        size_t m = 0;
        for (size_t i = 0; i < n; i++)
            m = pv_conv_flush(&im->conv[i], out + i, n);
        deliver(im, F, wr, a, out, m, k);
    }
    if (F->fill)
        write_frame(im, F, wr, a);
    if (F->index == 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: nothing to import (%llu samples, start= skips %llu)", im->rec->path,
                     (unsigned long long)raw, (unsigned long long)F->skip);
    if (F->want && F->taken < F->want)
        fprintf(stderr, "pvimport: warning: the record ends %.9g s after start=, before duration=\n",
                (double)F->taken / im->rec->rate);
    free(in);
    free(out);
    F->in = F->out = NULL;
}

/* The record's clipped samples, once, on stderr. */
static void report_clipping(const importer *im, uint64_t *total)
{
    for (size_t i = 0; i < im->n; i++)
        if (total[i])
            fprintf(stderr, "pvimport: warning: channel %s: %llu samples at or beyond full scale (%g): clipped? "
                    "(record.clipped counts them per frame)\n", im->e[i].channel, (unsigned long long)total[i],
                    im->fullscale);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    importer im;
    memset(&im, 0, sizeof im);
    im.hyd = pv_get_string(a, "hydraulic");
    im.highpass = pv_get_double(a, "highpass");
    if (!*im.hyd || strchr(im.hyd, ','))
        pv_tool_fail(&tool, PV_ERR_USAGE, "hydraulic='%s': one label, please", im.hyd);
    open_record(&im, a);
    read_map(&im, a);
    layout(&im);
    units_and_conversions(&im, a);
    framer F;
    memset(&F, 0, sizeof F);
    setup_framer(&F, &im, a);
    pv_tool_refuse_terminal_output(&tool);
    pv_writer *wr = pv_writer_new(stdout, "<stdout>", (int)pv_get_int(a, "compress"));
    if (!wr)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    uint64_t total[PV_MAP_MAX] = {0};
    F.total_clipped = total;
    run(&im, &F, wr, a);
    pv_err err = {0};
    if (pv_writer_close(wr, &err))
        pv_tool_die(&tool, &err);
    report_clipping(&im, total);
    pv_record_close(im.rec);
    free(F.x);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
