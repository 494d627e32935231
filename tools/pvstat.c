/* pvstat: maxima and the vibration measures engineers report, from history
 * frames: stat frames or gnuplot-ready text tables. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "casecheck.h"
#include "casemeta.h"
#include "chainframe.h"
#include "chainkeys.h"
#include "history.h"
#include "qstream.h"
#include "tool.h"
#include "units.h"
#include "passage.h"
#include "vibmeasure.h"

static const pv_param params[] = {
    {"measure", PV_P_CHOICE, "summary", PV_U_NONE, 1, 0, "summary|peak|depth|sweep|rms|kbf|bands|passage",
     "what to compute (docs/TOOLS-chain.md)"},
    {"component", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "components to use (default: all; depth: pf; sweep: vz; kbf, bands: velocities)"},
    {"receiver", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "sweep: receiver name or index (default: the first)"},
    {"sweep", PV_P_CHOICE, "auto", PV_U_NONE, 1, 0, "auto|speed|f0",
     "sweep: rows by load.speed or by load frequency f0 = load.omega / 2 pi"},
    {"value", PV_P_CHOICE, "peak", PV_U_NONE, 1, 0, "peak|rmsmax|kbfmax|vdb",
     "depth and sweep: the number per run (peak |x|, max running rms, KB_Fmax, VdB)"},
    {"tau", PV_P_DOUBLE, "0.125", PV_U_TIME, 1e-4, 100, NULL, "time constant of the running rms (F: 0.125 s)"},
    {"band", PV_P_CHOICE, "fmax", PV_U_NONE, 1, 0, "fmax|leq",
     "band levels from the max running rms (tau) or the rms over tavg"},
    {"tavg", PV_P_DOUBLE, "0", PV_U_TIME, 0, 1e6, NULL, "band=leq: averaging time (0: the whole window)"},
    {"kbfilter", PV_P_CHOICE, "fft", PV_U_NONE, 1, 0, "fft|time",
     "KB high pass applied in the frequency domain or in the time domain"},
    {"kbband", PV_P_CHOICE, "din", PV_U_NONE, 1, 0, "din|none",
     "KB: with DIN 45669-1's band limitation 1-80 Hz (kbfilter=fft) or the high pass alone"},
    {"format", PV_P_CHOICE, "frames", PV_U_NONE, 1, 0, "frames|text", "stat frames or text tables for gnuplot"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the frames (0: store)"},
};

static const pv_tool tool = {
    .name = "pvstat",
    .purpose = "maxima, KB_F, running rms, one-third-octave levels and VdB of time histories",
    .synopsis = "pvstat [key=value ...] [history.pv ...] > stat.pv",
    .details =
        "summary: per component, receiver and hydraulic case: peak |x|, its time, the max\n"
        "running rms (tau), and for velocities KB_Fmax (DIN 4150-2) and VdB (FTA).\n"
        "peak: peak |x| and its time. depth: value versus z over the receivers at y = 0.\n"
        "sweep: value at one receiver versus load.speed or f0 across runs (one history\n"
        "per file or frame). rms, kbf: the series v_tau(t), KB_F(t). bands: one-third-\n"
        "octave velocity levels 4-315 Hz, dB re 1e-9 m/s. passage: per velocity the\n"
        "numbers the national standards start from (docs/ASSESSMENT.md; pvassess\n"
        "combines them over a timetable). One table per input frame\n"
        "(sweep: one in all); format=text prints them for gnuplot, '#' header with units.",
    .example = "pvifft components=vz < loaded.pv | pvstat measure=bands format=text > bands.txt\n"
               "    pvstat measure=sweep value=kbfmax format=text run_*.pv > kb_vs_speed.txt",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 4096,
    .reads_frames = 1,
};

enum { M_SUMMARY, M_PEAK, M_DEPTH, M_SWEEP, M_RMS, M_KBF, M_BANDS, M_PASSAGE };
enum { V_PEAK, V_RMSMAX, V_KBFMAX, V_VDB };

typedef pv_history hist;

static const char *unit_of(const char *comp)
{
    switch (comp[0]) {
    case 'u': return "m";
    case 'v': return "m/s";
    case 'a': return "m/s^2";
    case 'p': return "Pa";
    default: return "";
    }
}

static int is_velocity(const char *comp) { return comp[0] == 'v'; }

static void load_hist(hist *h)
{
    pv_err err = {0};
    if (pv_history_load(h, tool.name, &err))
        pv_tool_die(&tool, &err);
}

static const double *series(const hist *h, size_t c, size_t r, size_t k) { return pv_history_series(h, c, r, k); }

/* Which components (indices) a measure uses; idx holds the axis size, and
 * a component named twice is refused, so the list always fits. */
static size_t pick_components(const hist *h, const char *arg, int measure, size_t *idx)
{
    const pv_axis *ax = &h->ca.ax[1];
    size_t n = 0;
    if (arg && *arg) {
        char *buf = pv_tool_strdup(&tool, arg), *save = NULL;
        for (char *t = strtok_r(buf, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
            int j = pv_axis_find_label(ax, t);
            if (j < 0) {
                char have[200];
                pv_axis_join(ax, have, sizeof have);
                pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no component '%s' (it has: %s)", h->where, t, have);
            }
            for (size_t i = 0; i < n; i++)
                if (idx[i] == (size_t)j)
                    pv_tool_fail(&tool, PV_ERR_USAGE, "component=: '%s' is named twice", t);
            idx[n++] = (size_t)j;
        }
        free(buf);
        if (n == 0)
            pv_tool_fail(&tool, PV_ERR_USAGE, "component=%s names no component", arg);
    } else if (measure == M_DEPTH || measure == M_SWEEP) {
        const char *want = measure == M_DEPTH ? "pf" : "vz";
        int j = pv_axis_find_label(ax, want);
        if (j < 0)
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no component '%s': name one with component=",
                         h->where, want);
        idx[n++] = (size_t)j;
    } else {
        for (size_t j = 0; j < ax->n; j++)
            if (!(measure == M_KBF || measure == M_BANDS || measure == M_PASSAGE) || is_velocity(ax->labels[j]))
                idx[n++] = j;
        if (n == 0)
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no velocity component (vx, vy, vz): run pvifft "
                                              "with components=vz", h->where);
    }
    return n;
}

static void need_velocity(const hist *h, const char *comp, const char *what)
{
    if (!is_velocity(comp))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s needs a velocity (vx, vy, vz); '%s' of %s is not one",
                     what, comp, h->where);
}

typedef struct {
    int vmode, bandleq;
    pv_kb_filter kbfilter;
    double tau, tavg;
} opts;

static double scalar_value(const hist *h, const double *x, const opts *o, pv_rfft *w, double *buf,
                           const char *comp)
{
    switch (o->vmode) {
    case V_PEAK:
        return fabs(x[pv_argmax_abs(x, h->N)]);
    case V_RMSMAX: {
        pv_running_rms(x, h->N, h->dt, o->tau, buf);
        return buf[pv_argmax_abs(buf, h->N)];
    }
    case V_KBFMAX:
        need_velocity(h, comp, "value=kbfmax");
        return pv_kbf(w, x, h->N, h->dt, o->kbfilter, buf);
    default:
        need_velocity(h, comp, "value=vdb");
        return pv_vdb(x, h->N, h->dt);
    }
}

static const char *value_name(int v)
{
    static const char *const n[] = {"peak", "rms_max", "KB_Fmax", "VdB"};
    return n[v];
}

static const char *value_unit(int v, const char *comp)
{
    return v == V_KBFMAX ? "1" : v == V_VDB ? "dB re 2.54e-8 m/s" : unit_of(comp);
}

static void base_meta(pv_frame *out, const hist *h, const char *measure)
{
    static const char *const drop[] = {"units", NULL};
    if (h && pv_meta_copy_case(&out->meta, &h->f.meta, drop, 1))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    pv_meta_set(&out->meta, "stat.measure", "%s", measure);
    pv_tool_history(&tool, out);
    pv_case_stamp(&out->meta);
}

static void set_series_axes(pv_frame *out, int first, const hist *h, const size_t *ci, size_t nci)
{
    const char **names = pv_tool_alloc(&tool, nci, sizeof *names);
    for (size_t i = 0; i < nci; i++)
        names[i] = h->ca.ax[1].labels[ci[i]];
    pv_frame_set_axis_labels(out, first, "component", nci, names);
    free(names);
    pv_frame_set_axis_labels(out, first + 1, "receiver", h->nr, (const char *const *)h->ca.ax[2].labels);
    pv_frame_set_axis_labels(out, first + 2, "hydraulic", h->nh, (const char *const *)h->ca.ax[3].labels);
}

static void frame_new(pv_frame *f, size_t count)
{
    pv_err err = {0};
    if (pv_frame_init(f, PV_KIND_STAT, PV_F64, count, &err))
        pv_tool_die(&tool, &err);
}

/* summary / peak: axes quantity x component x receiver x hydraulic */
static void table_quantities(const hist *h, const size_t *ci, size_t nci, int peak_only, const opts *o,
                             pv_rfft *w, double *buf, pv_frame *out)
{
    static const char *const qs[] = {"peak", "t_peak", "rms_max", "KB_Fmax", "VdB", "err"};
    size_t nq = peak_only ? 2 : 6;
    int silent = 0;
    frame_new(out, nq * nci * h->nr * h->nh);
    double *v = out->data;
    for (size_t k = 0; k < h->nh; k++)
        for (size_t r = 0; r < h->nr; r++)
            for (size_t i = 0; i < nci; i++) {
                const double *x = series(h, ci[i], r, k);
                const char *comp = h->ca.ax[1].labels[ci[i]];
                double *d = v + nq * (i + nci * (r + h->nr * k));
                size_t j = pv_argmax_abs(x, h->N);
                d[0] = fabs(x[j]);
                d[1] = h->t0 + (double)j * h->dt;
                if (peak_only)
                    continue;
                pv_running_rms(x, h->N, h->dt, o->tau, buf);
                d[2] = buf[pv_argmax_abs(buf, h->N)];
                d[3] = is_velocity(comp) ? pv_kbf(w, x, h->N, h->dt, o->kbfilter, buf) : NAN;
                d[4] = is_velocity(comp) ? pv_vdb(x, h->N, h->dt) : NAN;
                d[5] = h->err ? h->err[r] : NAN; /* the receiver's a-posteriori estimate, relative */
                for (int e = 0; e < (is_velocity(comp) ? 5 : 3); e++)
                    if (!isfinite(d[e]) && !(e == 4 && (silent = d[e] == -INFINITY))) /* VdB of silence */
                        pv_tool_fail(&tool, PV_ERR_RUNTIME, "%s: %s of %s at %s is not finite",
                                     h->where, qs[e], comp, h->ca.ax[2].labels[r]);
            }
    int nonvel = 0;
    for (size_t i = 0; i < nci; i++)
        nonvel |= !is_velocity(h->ca.ax[1].labels[ci[i]]);
    if ((nonvel || !h->err || silent) && !peak_only) /* the only NaNs a stat frame may hold, and what they mean */
        pv_meta_set(&out->meta, PV_META_NONFINITE, "NaN: KB_Fmax and VdB of a component that is not a velocity; "
                                                   "err of a history without error.estimate; -inf: VdB of a "
                                                   "series that is zero");
    pv_frame_set_axis_labels(out, 1, "quantity", nq, qs);
    set_series_axes(out, 2, h, ci, nci);
    pv_meta_set(&out->meta, "stat.units",
                "peak, rms_max: the component's unit; t_peak: s; KB_Fmax: 1 (per 1 mm/s); VdB: dB re 2.54e-8 m/s; "
                "err: the receiver's estimated relative error of the peak (pvifft error.estimate)");
}

/* rms / kbf series: axes t x component x receiver x hydraulic */
static void table_series(const hist *h, const size_t *ci, size_t nci, int kbf, const opts *o, pv_rfft *w,
                         pv_frame *out)
{
    frame_new(out, h->N * nci * h->nr * h->nh);
    double *v = out->data;
    for (size_t k = 0; k < h->nh; k++)
        for (size_t r = 0; r < h->nr; r++)
            for (size_t i = 0; i < nci; i++) {
                const char *comp = h->ca.ax[1].labels[ci[i]];
                double *d = v + h->N * (i + nci * (r + h->nr * k));
                const double *x = series(h, ci[i], r, k);
                if (kbf) {
                    need_velocity(h, comp, "measure=kbf");
                    pv_kbf(w, x, h->N, h->dt, o->kbfilter, d);
                } else {
                    pv_running_rms(x, h->N, h->dt, o->tau, d);
                }
            }
    pv_frame_set_axis(out, 1, "t", h->N, h->t0, h->dt, "s");
    set_series_axes(out, 2, h, ci, nci);
    pv_meta_set(&out->meta, "stat.tau", "%.17g", kbf ? PV_TAU_FAST : o->tau);
    pv_meta_set(&out->meta, "stat.units", "%s", kbf ? "KB_F: 1 (per 1 mm/s)" : "the component's unit");
}

static void table_bands(const hist *h, const size_t *ci, size_t nci, const opts *o, pv_rfft *w, double *buf,
                        pv_frame *out)
{
    frame_new(out, PV_NBANDS * nci * h->nr * h->nh);
    double *v = out->data, fc[PV_NBANDS];
    double tavg = o->tavg > 0 ? o->tavg : (double)h->N * h->dt;
    for (size_t k = 0; k < h->nh; k++)
        for (size_t r = 0; r < h->nr; r++)
            for (size_t i = 0; i < nci; i++) {
                need_velocity(h, h->ca.ax[1].labels[ci[i]], "measure=bands");
                double *L = v + PV_NBANDS * (i + nci * (r + h->nr * k));
                pv_band_levels(w, series(h, ci[i], r, k), h->N, h->dt, o->bandleq ? tavg : 0, o->tau, L, buf);
                /* NaN marks a band above the Nyquist frequency and -inf one without
                 * energy (docs/TOOLS-chain.md); a NaN below Nyquist is a failure */
                for (int bb = 0; bb < PV_NBANDS; bb++)
                    if (isnan(L[bb]) && pv_band_hi(bb) <= 0.5 / h->dt)
                        pv_tool_fail(&tool, PV_ERR_RUNTIME, "%s: the %s Hz band level of %s at %s is NaN",
                                     h->where, pv_band_nominal(bb), h->ca.ax[1].labels[ci[i]],
                                     h->ca.ax[2].labels[r]);
            }
    for (size_t e = 0; e < out->count; e++)
        if (!isfinite(v[e])) {
            pv_meta_set(&out->meta, PV_META_NONFINITE,
                        "NaN: band above the Nyquist frequency; -inf: no energy in the band");
            break;
        }
    for (int b = 0; b < PV_NBANDS; b++)
        fc[b] = pv_band_centre(b);
    pv_frame_set_axis_coords(out, 1, "f", PV_NBANDS, fc, "Hz");
    set_series_axes(out, 2, h, ci, nci);
    char nom[256] = "";
    for (int b = 0; b < PV_NBANDS; b++) {
        size_t l = strlen(nom);
        snprintf(nom + l, sizeof nom - l, "%s%s", b ? "," : "", pv_band_nominal(b));
    }
    pv_meta_set(&out->meta, "stat.bands.nominal", "%s", nom);
    pv_meta_set(&out->meta, "stat.units", "dB re 1e-9 m/s");
    if (o->bandleq)
        pv_meta_set(&out->meta, "stat.band", "leq over %.17g s", tavg);
    else
        pv_meta_set(&out->meta, "stat.band", "max running rms, tau = %.17g s", o->tau);
}

/* passage: axes quantity x component x receiver x hydraulic */
static void table_passage(const hist *h, const size_t *ci, size_t nci, pv_rfft *w, pv_frame *out)
{
    static const char *const qs[] = {"KB_Fmax", "KB_FT2", "cycles", "KB_FTm", "Veff_max", "vw_max", "VDV", "VdB"};
    enum { NQ = sizeof qs / sizeof qs[0] };
    frame_new(out, NQ * nci * h->nr * h->nh);
    double *scratch = pv_tool_alloc(&tool, 2 * h->N, sizeof *scratch);
    for (size_t k = 0; k < h->nh; k++)
        for (size_t r = 0; r < h->nr; r++)
            for (size_t i = 0; i < nci; i++) {
                const char *comp = h->ca.ax[1].labels[ci[i]];
                need_velocity(h, comp, "measure=passage");
                pv_passage m;
                pv_passage_measure(w, series(h, ci[i], r, k), h->N, h->dt, comp[1] != 'z', &m, scratch);
                double q[NQ] = {m.kbfmax, m.kbft2, (double)m.ncycles, sqrt(m.kbft2 / (PV_TAKT * (double)m.ncycles)),
                                 m.veffmax, m.vwmax, m.vdv, m.vdb};
                double *d = (double *)out->data + NQ * (i + nci * (r + h->nr * k));
                for (int e = 0; e < NQ; e++) {
                    if (!isfinite(q[e]) && !(e == NQ - 1 && q[e] == -INFINITY)) /* VdB of silence: -inf */
                        pv_tool_fail(&tool, PV_ERR_RUNTIME, "%s: %s of %s at %s is not finite", h->where, qs[e],
                                     comp, h->ca.ax[2].labels[r]);
                    d[e] = q[e];
                }
            }
    for (size_t e = 0; e < out->count; e++)
        if (((double *)out->data)[e] == -INFINITY) {
            pv_meta_set(&out->meta, PV_META_NONFINITE, "-inf: VdB of a series that is zero");
            break;
        }
    free(scratch);
    pv_frame_set_axis_labels(out, 1, "quantity", NQ, qs);
    set_series_axes(out, 2, h, ci, nci);
    pv_meta_set(&out->meta, "stat.units",
                "KB_Fmax: 1 (DIN 4150-2, band-limited KB, per 1 mm/s); KB_FT2: s (30 s times the sum of the "
                "passage's KB_FTi^2); cycles: 1; KB_FTm: 1 (over the passage's cycles); Veff_max (SBR-B), vw_max (NS 8176, W_v, tau 1 s): m/s; "
                "VDV: m/s^1.75 (BS 6472-1, W_b for vz, W_d for vx, vy); VdB: dB re 2.54e-8 m/s of the velocity in "
                "1-80 Hz (DIN 45669-1 band limitation)");
}

/* depth: axes z x hydraulic over the receivers at y = 0 */
static void table_depth(const hist *h, size_t c, const opts *o, pv_rfft *w, double *buf, pv_frame *out)
{
    size_t *sel = pv_tool_alloc(&tool, h->nr, sizeof *sel), ns = 0;
    for (size_t r = 0; r < h->nr; r++)
        if (h->y[r] == 0 && h->z[r] >= 0) /* the ground's; not the rail or the embankment top */
            sel[ns++] = r;
    if (ns == 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no receivers at y = 0 for measure=depth", h->where);
    for (size_t i = 1; i < ns; i++) /* insertion sort by z */
        for (size_t j = i; j > 0 && h->z[sel[j]] < h->z[sel[j - 1]]; j--) {
            size_t t = sel[j];
            sel[j] = sel[j - 1];
            sel[j - 1] = t;
        }
    for (size_t i = 1; i < ns; i++)
        if (h->z[sel[i]] == h->z[sel[i - 1]])
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s: two receivers at y = 0, z = %g", h->where, h->z[sel[i]]);
    frame_new(out, ns * h->nh);
    double *v = out->data, *zs = pv_tool_alloc(&tool, ns, sizeof *zs);
    const char *comp = h->ca.ax[1].labels[c];
    for (size_t i = 0; i < ns; i++) {
        zs[i] = h->z[sel[i]];
        for (size_t k = 0; k < h->nh; k++)
            v[i + ns * k] = scalar_value(h, series(h, c, sel[i], k), o, w, buf, comp);
    }
    pv_frame_set_axis_coords(out, 1, "z", ns, zs, "m");
    pv_frame_set_axis_labels(out, 2, "hydraulic", h->nh, (const char *const *)h->ca.ax[3].labels);
    pv_meta_set(&out->meta, "stat.value", "%s of %s", value_name(o->vmode), comp);
    pv_meta_set(&out->meta, "stat.units", "%s", value_unit(o->vmode, comp));
    pv_meta_set(&out->meta, "stat.component", "%s", comp);
    free(zs);
    free(sel);
}

/* ---- text output ---- */

/* Rows: series (component, receiver, hydraulic case); columns: quantities (axis 1). */
static void print_series_rows(const pv_frame *f, const pv_axis *ax, size_t n1, size_t rest)
{
    pv_err err = {0};
    const double *v = f->data;
    printf("# component receiver y[m] z[m] hydraulic unit");
    for (size_t q = 0; q < n1; q++)
        printf(" %s%s", ax[0].labels[q], strcmp(ax[0].labels[q], "t_peak") == 0 ? "[s]" : "");
    printf("\n");
    double *ys = NULL, *zs = NULL;
    size_t ny = 0, nz = 0;
    pv_meta_get_list(&f->meta, "receivers.y", &ys, &ny, &err);
    pv_meta_get_list(&f->meta, "receivers.z", &zs, &nz, &err);
    for (size_t s = 0; s < rest; s++) {
        size_t c = s % ax[1].n, r = (s / ax[1].n) % ax[2].n, k = s / (ax[1].n * ax[2].n);
        printf("%s %s %.6g %.6g %s %s", ax[1].labels[c], ax[2].labels[r], r < ny ? ys[r] : NAN,
               r < nz ? zs[r] : NAN, ax[3].labels[k], unit_of(ax[1].labels[c]));
        for (size_t q = 0; q < n1; q++)
            printf(" %.10g", v[q + n1 * s]);
        printf("\n");
    }
    free(ys);
    free(zs);
}

/* Rows: axis 1's coordinates; columns: the other axes flattened. */
static void print_axis_rows(const pv_frame *f, const pv_axis *ax, int na, const char *meas, size_t n1, size_t rest)
{
    const double *v = f->data;
    const char *vunit = pv_meta_get(&f->meta, "stat.units");
    int series_axes = na == 4, bands = strcmp(ax[0].label, "f") == 0 && pv_meta_get(&f->meta, "stat.bands.nominal");
    printf("# %s[%s]", ax[0].label, ax[0].unit);
    if (bands)
        printf(" f_nominal[Hz]");
    for (size_t s = 0; s < rest; s++) {
        if (series_axes) {
            size_t c = s % ax[1].n, r = (s / ax[1].n) % ax[2].n, k = s / (ax[1].n * ax[2].n);
            const char *u = meas && strcmp(meas, "bands") == 0 ? "dB" : meas && strcmp(meas, "kbf") == 0 ? "1"
                                                                    : unit_of(ax[1].labels[c]);
            printf(" %s@%s@%s[%s]", ax[1].labels[c], ax[2].labels[r], ax[3].labels[k], u);
        } else {
            printf(" %s[%s]", ax[1].labels[s], vunit ? vunit : "");
        }
    }
    printf("\n");
    for (size_t j = 0; j < n1; j++) {
        printf("%.10g", pv_axis_coord(&ax[0], j));
        if (bands && j < PV_NBANDS)
            printf(" %s", pv_band_nominal((int)j));
        for (size_t s = 0; s < rest; s++)
            printf(" %.10g", v[j + n1 * s]);
        printf("\n");
    }
}

static void print_text(const pv_frame *f, int first)
{
    pv_err err = {0};
    int na = pv_frame_naxes(f);
    pv_axis ax[PV_MAX_AXES];
    for (int i = 0; i < na; i++)
        if (pv_frame_axis(f, i + 1, &ax[i], &err))
            pv_tool_die(&tool, &err);
    const char *meas = pv_meta_get(&f->meta, "stat.measure");
    const char *units = pv_meta_get(&f->meta, "stat.units");
    if (!first)
        printf("\n\n");
    printf("# pvstat measure=%s%s%s\n", meas ? meas : "?", units ? "; units: " : "", units ? units : "");
    size_t n1 = ax[0].n, rest = n1 ? f->count / n1 : 0;
    if (ax[0].labels)
        print_series_rows(f, ax, n1, rest);
    else
        print_axis_rows(f, ax, na, meas, n1, rest);
    for (int i = 0; i < na; i++)
        pv_axis_free(&ax[i]);
}

/* ---- sweep across runs ---- */

typedef struct {
    double x;
    double *val; /* nh */
} sweep_row;

/* The rows of measure=sweep, one per run, and what every run must share. */
typedef struct {
    sweep_row *rows;
    double *speeds, *f0s;
    size_t n, nh;
    char **hyd;
    char *comp, *recv;
    double ry, rz;     /* the receiver's position in the first run */
    pv_meta site;      /* the first run's case: what every run must share */
    char first[300];   /* its name in messages */
} sweep;

/* What the runs of a sweep may differ in: the load (speed, frequency) and its
 * harmonics, what pvifft chose for each, and the receivers and cases each
 * holds (the receiver and the cases are found by name and checked). The
 * site, embankment, track and train are the first run's. */
static const char *const sweep_differ[] = {"load.", "harmonic.", "ifft.", PV_KEY_Q_HALF, PV_KEY_HYDRAULIC,
                                           PV_KEY_RECEIVERS_Y, PV_KEY_RECEIVERS_Z, NULL};

/* receiver= by name or index; the first receiver by default. */
static size_t sweep_receiver(const hist *h, const char *ra)
{
    if (!ra || !*ra)
        return 0;
    int j = pv_axis_find_label(&h->ca.ax[2], ra);
    long ix;
    if (j >= 0)
        return (size_t)j;
    if (pv_parse_integer(ra, &ix) == 0 && ix >= 0 && (size_t)ix < h->nr)
        return (size_t)ix;
    pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no receiver '%s'", h->where, ra);
}

/* The first run fixes the component, receiver and hydraulic cases; later runs repeat them. */
static void sweep_check_run(sweep *sw, const hist *h, const char *cname, size_t r)
{
    if (sw->n == 0) {
        sw->comp = pv_tool_strdup(&tool, cname);
        sw->recv = pv_tool_strdup(&tool, h->ca.ax[2].labels[r]);
        sw->nh = h->nh;
        sw->hyd = pv_tool_alloc(&tool, h->nh, sizeof *sw->hyd);
        for (size_t i = 0; i < h->nh; i++)
            sw->hyd[i] = pv_tool_strdup(&tool, h->ca.ax[3].labels[i]);
        sw->ry = h->y[r];
        sw->rz = h->z[r];
        if (pv_meta_copy_case(&sw->site, &h->f.meta, NULL, 0))
            pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
        snprintf(sw->first, sizeof sw->first, "%s", h->where);
        return;
    }
    pv_err err = {0};
    if (pv_case_check(&sw->site, sw->first, &h->f.meta, h->where, sweep_differ, &err))
        pv_tool_die(&tool, &err);
    if (h->nh != sw->nh)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: %zu hydraulic cases, the first run has %zu", h->where,
                     h->nh, sw->nh);
    for (size_t i = 0; i < h->nh; i++)
        if (strcmp(sw->hyd[i], h->ca.ax[3].labels[i]) != 0)
            pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: hydraulic case '%s' where the first run has '%s'",
                         h->where, h->ca.ax[3].labels[i], sw->hyd[i]);
    if (strcmp(sw->recv, h->ca.ax[2].labels[r]) != 0)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: receiver '%s' where the first run has '%s'", h->where,
                     h->ca.ax[2].labels[r], sw->recv);
    if (!pv_same_number(h->y[r] + 1, sw->ry + 1, 1e-9) || !pv_same_number(h->z[r] + 1, sw->rz + 1, 1e-9))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: receiver '%s' is at y = %g, z = %g; in %s at y = %g, z = %g",
                     h->where, sw->recv, h->y[r], h->z[r], sw->first, sw->ry, sw->rz);
}

/* One row: this run's value per hydraulic case at one receiver. */
static void sweep_add(sweep *sw, const hist *h, size_t c, const char *ra, const opts *o, pv_rfft *w,
                      double *buf)
{
    size_t r = sweep_receiver(h, ra);
    const char *cname = h->ca.ax[1].labels[c];
    sweep_check_run(sw, h, cname, r);
    double V, om;
    if (pv_meta_get_double(&h->f.meta, PV_KEY_LOAD_SPEED, &V) ||
        pv_meta_get_double(&h->f.meta, PV_KEY_LOAD_OMEGA, &om))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s lacks load.speed or load.omega", h->where);
    sw->rows = pv_tool_realloc(&tool, sw->rows, sw->n + 1, sizeof *sw->rows);
    sw->speeds = pv_tool_realloc(&tool, sw->speeds, sw->n + 1, sizeof *sw->speeds);
    sw->f0s = pv_tool_realloc(&tool, sw->f0s, sw->n + 1, sizeof *sw->f0s);
    sweep_row *row = &sw->rows[sw->n];
    row->val = pv_tool_alloc(&tool, h->nh, sizeof *row->val);
    sw->speeds[sw->n] = V;
    sw->f0s[sw->n] = om / (2 * M_PI);
    for (size_t kk = 0; kk < h->nh; kk++) {
        row->val[kk] = scalar_value(h, series(h, c, r, kk), o, w, buf, cname);
        if (!isfinite(row->val[kk]))
            pv_tool_fail(&tool, PV_ERR_RUNTIME, "%s: %s of %s at %s is not finite", h->where,
                         value_name(o->vmode), cname, sw->recv);
    }
    sw->n++;
}

/* Which quantity the runs vary (sweep=auto: the one that varies); rows sorted by it. */
static int sweep_axis(sweep *sw, int by)
{
    int vary_V = 0, vary_f = 0;
    for (size_t i = 1; i < sw->n; i++) {
        vary_V |= !pv_same_number(sw->speeds[i], sw->speeds[0], 1e-9);
        vary_f |= !(sw->f0s[i] == sw->f0s[0] || pv_same_number(sw->f0s[i], sw->f0s[0], 1e-9));
    }
    if (by == 0)
        by = vary_V ? 1 : vary_f ? 2 : 0;
    if (by == 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "measure=sweep: the %zu runs share one speed and one f0", sw->n);
    if (by == 1 && vary_f)
        pv_tool_fail(&tool, PV_ERR_USAGE, "measure=sweep: the runs differ in f0 as well as in speed");
    if (by == 2 && vary_V)
        pv_tool_fail(&tool, PV_ERR_USAGE, "measure=sweep: the runs differ in speed as well as in f0");
    const double *xs = by == 1 ? sw->speeds : sw->f0s;
    for (size_t i = 0; i < sw->n; i++)
        sw->rows[i].x = xs[i];
    for (size_t i = 1; i < sw->n; i++) /* insertion sort by x */
        for (size_t j = i; j > 0 && sw->rows[j].x < sw->rows[j - 1].x; j--) {
            sweep_row t = sw->rows[j];
            sw->rows[j] = sw->rows[j - 1];
            sw->rows[j - 1] = t;
        }
    for (size_t i = 1; i < sw->n; i++)
        if (pv_same_number(sw->rows[i].x, sw->rows[i - 1].x, 1e-9) || sw->rows[i].x == sw->rows[i - 1].x)
            pv_tool_fail(&tool, PV_ERR_USAGE, "measure=sweep: two runs at %s = %g", by == 1 ? "speed" : "f0",
                         sw->rows[i].x);
    return by;
}

/* The sweep's one frame: axes speed (or f0) x hydraulic. */
static void sweep_frame(sweep *sw, int by, const opts *o, pv_frame *out)
{
    by = sweep_axis(sw, by);
    frame_new(out, sw->n * sw->nh);
    double *v = out->data, *xc = pv_tool_alloc(&tool, sw->n, sizeof *xc);
    for (size_t i = 0; i < sw->n; i++) {
        xc[i] = sw->rows[i].x;
        for (size_t kk = 0; kk < sw->nh; kk++)
            v[i + sw->n * kk] = sw->rows[i].val[kk];
    }
    pv_frame_set_axis_coords(out, 1, by == 1 ? "speed" : "f0", sw->n, xc, by == 1 ? "m/s" : "Hz");
    pv_frame_set_axis_labels(out, 2, "hydraulic", sw->nh, (const char *const *)sw->hyd);
    pv_meta_set(&out->meta, "stat.measure", "sweep");
    pv_meta_set(&out->meta, "stat.value", "%s of %s at %s", value_name(o->vmode), sw->comp, sw->recv);
    pv_meta_set(&out->meta, "stat.units", "%s", value_unit(o->vmode, sw->comp));
    pv_meta_set(&out->meta, "stat.runs", "%zu", sw->n);
    pv_tool_history(&tool, out);
    free(xc);
}

static void sweep_free(sweep *sw)
{
    for (size_t i = 0; i < sw->n; i++)
        free(sw->rows[i].val);
    for (size_t i = 0; i < sw->nh; i++)
        free(sw->hyd[i]);
    free(sw->rows);
    free(sw->speeds);
    free(sw->f0s);
    free(sw->hyd);
    free(sw->comp);
    free(sw->recv);
    pv_meta_free(&sw->site);
}

/* ---- the run ---- */

typedef struct {
    int measure;
    opts o;
    const char *comp_arg, *receiver;
    pv_frame *outs; /* one table per input frame (sweep: one in all) */
    size_t nout, cap;
    sweep sw;
} run;

/* One history frame: its table, or its row of the sweep. */
static void process(run *R, hist *h)
{
    static const char *const mname[] = {"summary", "peak", "depth", "sweep", "rms", "kbf", "bands", "passage"};
    pv_err err = {0};
    load_hist(h);
    size_t *ci = pv_tool_alloc(&tool, h->nc, sizeof *ci);
    size_t nci = pick_components(h, R->comp_arg, R->measure, ci);
    pv_rfft *w = pv_rfft_new(h->N, &err);
    if (!w)
        pv_tool_die(&tool, &err);
    double *buf = pv_tool_alloc(&tool, h->N, sizeof *buf);
    if (R->measure == M_SWEEP) {
        sweep_add(&R->sw, h, ci[0], R->receiver, &R->o, w, buf);
    } else {
        if (R->nout == R->cap) {
            R->cap = R->cap ? 2 * R->cap : 8;
            R->outs = pv_tool_realloc(&tool, R->outs, R->cap, sizeof *R->outs);
        }
        pv_frame *out = &R->outs[R->nout++];
        if (R->measure == M_SUMMARY || R->measure == M_PEAK)
            table_quantities(h, ci, nci, R->measure == M_PEAK, &R->o, w, buf, out);
        else if (R->measure == M_RMS || R->measure == M_KBF)
            table_series(h, ci, nci, R->measure == M_KBF, &R->o, w, out);
        else if (R->measure == M_BANDS)
            table_bands(h, ci, nci, &R->o, w, buf, out);
        else if (R->measure == M_PASSAGE)
            table_passage(h, ci, nci, w, out);
        else
            table_depth(h, ci[0], &R->o, w, buf, out);
        base_meta(out, h, mname[R->measure]);
    }
    pv_rfft_free(w);
    free(buf);
    free(ci);
}

/* Every frame of one input file (or stdin). */
static void read_input(run *R, const char *path)
{
    pv_err err = {0};
    const char *name;
    FILE *fp = pv_tool_open_path(&tool, path, &name);
    pv_reader *rd = pv_reader_new(fp, name);
    if (!rd)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    hist h;
    memset(&h, 0, sizeof h);
    int rc;
    long k = 0;
    while ((rc = pv_read(rd, &h.f, &err)) == 1) {
        snprintf(h.where, sizeof h.where, "%s frame %ld", name, k++);
        process(R, &h);
        pv_history_clear(&h);
    }
    if (rc < 0)
        pv_tool_die(&tool, &err);
    if (k == 0)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: no frames (an empty stream)", name);
    pv_reader_free(rd);
    if (fp != stdin)
        fclose(fp);
}

/* Everything is computed before anything is written. */
static void write_outputs(const run *R, int text, int level)
{
    pv_err err = {0};
    if (text) {
        for (size_t i = 0; i < R->nout; i++)
            print_text(&R->outs[i], i == 0);
        return;
    }
    pv_writer *wr = pv_writer_new(stdout, "<stdout>", level);
    if (!wr)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    for (size_t i = 0; i < R->nout; i++)
        if (pv_write(wr, &R->outs[i], &err))
            pv_tool_die(&tool, &err);
    if (pv_writer_close(wr, &err))
        pv_tool_die(&tool, &err);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    run R;
    memset(&R, 0, sizeof R);
    R.measure = pv_get_choice(a, "measure");
    int kbtime = pv_get_choice(a, "kbfilter") == 1, kbband = pv_get_choice(a, "kbband") == 0;
    if (kbtime && kbband && pv_is_set(a, "kbband"))
        pv_tool_fail(&tool, PV_ERR_USAGE, "kbband=din needs kbfilter=fft (the band limitation is applied in the "
                                          "frequency domain)");
    R.o = (opts){pv_get_choice(a, "value"), pv_get_choice(a, "band") == 1,
                 kbtime ? PV_KB_TIME : kbband ? PV_KB_DIN : PV_KB_FFT, pv_get_double(a, "tau"),
                 pv_get_double(a, "tavg")};
    R.comp_arg = pv_get_string(a, "component");
    R.receiver = pv_get_string(a, "receiver");
    int text = pv_get_choice(a, "format") == 1;
    if (!text)
        pv_tool_refuse_terminal_output(&tool);
    size_t nfiles = pv_args_nfiles(a);
    for (size_t fi = 0; fi < (nfiles ? nfiles : 1); fi++)
        read_input(&R, nfiles ? pv_args_file(a, fi) : NULL);
    if (R.measure == M_SWEEP) {
        R.outs = pv_tool_alloc(&tool, 1, sizeof *R.outs);
        R.nout = 1;
        sweep_frame(&R.sw, pv_get_choice(a, "sweep"), &R.o, &R.outs[0]);
    }
    write_outputs(&R, text, (int)pv_get_int(a, "compress"));
    for (size_t i = 0; i < R.nout; i++)
        pv_frame_free(&R.outs[i]);
    free(R.outs);
    sweep_free(&R.sw);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
