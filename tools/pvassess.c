/* pvassess: the national assessments of a timetable of train passages at the
 * receivers of their predicted histories: the table a consultant reports,
 * or a stat frame (docs/ASSESSMENT.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "assess.h"
#include "casecheck.h"
#include "casemeta.h"
#include "chainframe.h"
#include "chainkeys.h"
#include "history.h"
#include "tool.h"

#define PV_CHAIN_MAX_COMPONENTS 16 /* ux uy uz vx vy vz ax ay az pf: 10 */

static const pv_param params[] = {
    {"timetable", PV_P_FILE, NULL, PV_U_NONE, 1, 0, NULL, "the timetable file (docs/ASSESSMENT.md)"},
    {"component", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "velocities to assess, the worst counts (default: every velocity of the histories)"},
    {"receiver", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "receivers to assess, comma list of names (default: those in the ground, z >= 0)"},
    {"hydraulic", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "hydraulic case to assess (default: the first)"},
    {"building", PV_P_DOUBLE, "0", PV_U_NONE, -40, 40, NULL,
     "dB added to the free-field velocity for the building (transfer and floor amplification)"},
    {"area", PV_P_CHOICE, "residential", PV_U_NONE, 1, 0, "industrial|commercial|mixed|residential|special",
     "DIN 4150-2 Table 1 row"},
    {"railway", PV_P_CHOICE, "mainline", PV_U_NONE, 1, 0, "mainline|urban",
     "DIN 4150-2 6.5.3: a surface railway, or an urban one (OePNV: 1.5 Au, 1.5 Ar)"},
    {"sbr", PV_P_CHOICE, "dwelling", PV_U_NONE, 1, 0, "dwelling|office|care|assembly", "SBR-B building function"},
    {"fta", PV_P_INT, "2", PV_U_NONE, 1, 3, NULL,
     "FTA land-use category (1: vibration-sensitive, 2: residences, 3: institutional)"},
    {"fta_curve", PV_P_CHOICE, "residential-night", PV_U_NONE, 1, 0,
     "workshop|office|residential-day|residential-night|vc-a|vc-b|vc-c|vc-d|vc-e",
     "FTA detailed assessment: the one-third-octave criterion curve"},
    {"format", PV_P_CHOICE, "table", PV_U_NONE, 1, 0, "table|frames", "the report table or a stat frame"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the frame (0: store)"},
};

static const pv_tool tool = {
    .name = "pvassess",
    .purpose = "DIN 4150-2, NS 8176, SS 460 48 61, BS 6472-1, SBR-B and FTA assessments of a timetable",
    .synopsis = "pvassess timetable=FILE [key=value ...] > report.txt",
    .details =
        "Reads the timetable (one line per train type and speed: passages by day and by\n"
        "night and the predicted history of one passage, pvifft's frame) and, at every\n"
        "receiver of the histories, computes each passage's measures and combines them\n"
        "over the timetable: DIN 4150-2 KB_Fmax, KB_FTr and the verdict against Au/Ar by\n"
        "day and night; NS 8176 v_w,95 and the class; SS 460 48 61's largest weighted\n"
        "velocity; BS 6472-1 VDV of the day and night; SBR-B V_eff,max and V_per; FTA\n"
        "VdB against the land use's criterion and the one-third-octave levels against a\n"
        "detailed criterion curve. Free-field velocities unless building= adds the\n"
        "building's dB. Definitions, sources and what is unconfirmed: docs/ASSESSMENT.md.",
    .example = "pvassess timetable=line.tt area=residential fta=2 > report.txt\n"
               "    pvassess timetable=line.tt format=frames > assessment.pv",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 0,
    .reads_frames = 0,
};

/* 1 when the comma list holds word. */
static int has_word(const char *list, const char *word)
{
    size_t n = strlen(word);
    for (const char *p = list; *p;) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        if (len == n && !strncmp(p, word, n))
            return 1;
        p += len + (e != NULL);
    }
    return 0;
}

/* Every word of the comma list (if any) must name an entry of the axis. */
static void check_words(const char *list, const pv_axis *ax, const char *where, const char *what)
{
    for (const char *p = list; p && *p;) {
        const char *e = strchr(p, ',');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        char word[64];
        snprintf(word, sizeof word, "%.*s", (int)(len < 63 ? len : 63), p);
        if (pv_axis_find_label(ax, word) < 0) {
            char have[300];
            pv_axis_join(ax, have, sizeof have);
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no %s '%s' (it has: %s)", where, what, word, have);
        }
        p += len + (e != NULL);
    }
}

/* The receivers and hydraulic case the rows must share, from the first. */
typedef struct {
    size_t nr;
    char **names;
    double *y, *z;
    char hyd[64];
    pv_meta site;      /* the first predicted passage's case: the site every prediction must share */
    char first[300];   /* its name in messages; empty until a prediction is read */
    const char *timetable; /* the timetable's path, for messages */
} layout;

/* The hydraulic case's index in h (hydraulic=, else the first). */
static size_t pick_case(const pv_history *h, const char *hyd)
{
    if (!hyd || !*hyd)
        return 0;
    int j = pv_axis_find_label(&h->ca.ax[3], hyd);
    if (j < 0) {
        char have[200];
        pv_axis_join(&h->ca.ax[3], have, sizeof have);
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no hydraulic case '%s' (it has: %s)", h->where, hyd, have);
    }
    return (size_t)j;
}

/* The first row fixes the receivers (receiver= or those in the ground, z >= 0:
 * not the rail or the embankment's top) and the case it is assessed in. */
static void first_layout(const pv_history *h, const char *recv, size_t k, layout *L)
{
    L->names = pv_tool_alloc(&tool, h->nr, sizeof *L->names);
    L->y = pv_tool_alloc(&tool, h->nr, sizeof *L->y);
    L->z = pv_tool_alloc(&tool, h->nr, sizeof *L->z);
    for (size_t r = 0; r < h->nr; r++) {
        const char *lab = h->ca.ax[2].labels[r];
        if (recv && *recv ? !has_word(recv, lab) : !(h->z[r] >= 0))
            continue;
        L->names[L->nr] = pv_tool_strdup(&tool, lab);
        L->y[L->nr] = h->y[r];
        L->z[L->nr++] = h->z[r];
    }
    check_words(recv, &h->ca.ax[2], h->where, "receiver");
    if (L->nr == 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no receiver in the ground (z >= 0): name some with receiver=",
                     h->where);
    snprintf(L->hyd, sizeof L->hyd, "%s", h->ca.ax[3].labels[k]);
}

/* The first predicted row fixes the site and the hydraulic case (a measured
 * passage, read before it, stands in for whichever case it names). */
static void first_site(const pv_history *h, size_t k, layout *L)
{
    snprintf(L->hyd, sizeof L->hyd, "%s", h->ca.ax[3].labels[k]);
    if (pv_meta_copy_case(&L->site, &h->f.meta, NULL, 0))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    snprintf(L->first, sizeof L->first, "%s", h->where);
}

/* What the passages of a timetable may differ in besides the train and its
 * speed: the receivers and cases each history holds (found by name). */
static const char *const passage_differ[] = {"load.", "train.", "harmonic.", "ifft.", "rough.", PV_KEY_Q_HALF,
                                             PV_KEY_HYDRAULIC, PV_KEY_RECEIVERS_Y, PV_KEY_RECEIVERS_Z, NULL};

/* A later predicted row: the first prediction's case and site. */
static void check_site(const pv_history *h, size_t k, const layout *L)
{
    pv_err err = {0};
    if (strcmp(h->ca.ax[3].labels[k], L->hyd))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: hydraulic case '%s', the first passage's '%s' (name one with "
                     "hydraulic=)", h->where, h->ca.ax[3].labels[k], L->hyd);
    if (pv_case_check(&L->site, L->first, &h->f.meta, h->where, passage_differ, &err))
        pv_tool_die(&tool, &err);
}

/* A later row: the first row's receivers (checked before anything is
 * allocated: a refusal leaves nothing behind). */
static void check_layout(const pv_history *h, const layout *L)
{
    for (size_t i = 0; i < L->nr; i++) {
        int r = pv_axis_find_label(&h->ca.ax[2], L->names[i]);
        if (r < 0)
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no receiver '%s' (the first passage's history has)", h->where,
                         L->names[i]);
        if (!pv_same_number(h->y[r] + 1, L->y[i] + 1, 1e-9) || !pv_same_number(h->z[r] + 1, L->z[i] + 1, 1e-9))
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s: receiver '%s' is at y = %g, z = %g; in the first passage's "
                         "history at y = %g, z = %g", h->where, L->names[i], h->y[r], h->z[r], L->y[i], L->z[i]);
    }
}

/* The velocities to assess (component=, else every velocity); returns their number. */
static size_t pick_velocities(const pv_history *h, const char *comp, size_t ci[PV_CHAIN_MAX_COMPONENTS])
{
    size_t nci = 0;
    if (h->nc > PV_CHAIN_MAX_COMPONENTS)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s has %zu components; a history has at most %d", h->where, h->nc,
                     PV_CHAIN_MAX_COMPONENTS);
    for (size_t c = 0; c < h->nc; c++) {
        const char *lab = h->ca.ax[1].labels[c];
        int want = comp && *comp ? has_word(comp, lab) : lab[0] == 'v';
        if (!want)
            continue;
        if (lab[0] != 'v')
            pv_tool_fail(&tool, PV_ERR_USAGE, "component=: '%s' is not a velocity (vx, vy, vz)", lab);
        ci[nci++] = c;
    }
    check_words(comp, &h->ca.ax[1], h->where, "component");
    if (nci == 0) {
        char have[200];
        pv_axis_join(&h->ca.ax[1], have, sizeof have);
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no velocity (it has: %s; run pvifft with components=vz)",
                     h->where, have);
    }
    return nci;
}

/* Each receiver's passage measures, the worst over the velocities ci. */
static void measure_row(pv_history *h, const size_t *ci, size_t nci, size_t k, double gain, const layout *L,
                        pv_passage *m)
{
    pv_err err = {0};
    pv_rfft *w = pv_rfft_new(h->N, &err);
    if (!w)
        pv_tool_die(&tool, &err);
    double *v = pv_tool_alloc(&tool, 3 * h->N, sizeof *v), *scratch = v + h->N;
    for (size_t ri = 0; ri < L->nr; ri++)
        for (size_t i = 0; i < nci; i++) {
            size_t r = (size_t)pv_axis_find_label(&h->ca.ax[2], L->names[ri]);
            const double *x = pv_history_series(h, ci[i], r, k);
            for (size_t j = 0; j < h->N; j++)
                v[j] = gain * x[j];
            pv_passage p;
            const char *lab = h->ca.ax[1].labels[ci[i]];
            pv_passage_measure(w, v, h->N, h->dt, lab[1] != 'z', &p, scratch);
            if (isnan(p.kbfmax) || isnan(p.kbft2) || isnan(p.vwmax) || isnan(p.vdv) || isnan(p.vdb)) {
                char msg[400];
                snprintf(msg, sizeof msg, "%s: the measures of %s at %s are not finite", h->where, lab,
                         h->ca.ax[2].labels[r]);
                pv_rfft_free(w);
                free(v);
                pv_history_clear(h);
                pv_tool_fail(&tool, PV_ERR_RUNTIME, "%s", msg);
            }
            if (i == 0)
                m[ri] = p;
            else
                pv_passage_worst(&m[ri], &p);
        }
    pv_rfft_free(w);
    free(v);
}

/* One timetable row: its history, checked against its labels and the first
 * row's site, measured at every receiver into *m. */
static void read_row(const pv_timetable *t, size_t i, const char *comp, const char *recv, const char *hyd,
                     double gain, layout *L, pv_passage **m)
{
    pv_err err = {0};
    const pv_timetable_row *row = &t->row[i];
    pv_history h;
    memset(&h, 0, sizeof h);
    snprintf(h.where, sizeof h.where, "%s (passage %s)", row->history, row->name);
    pv_tool_read_one_frame(&tool, row->history, h.where, &h.f);
    if (pv_history_load(&h, tool.name, &err))
        pv_tool_die(&tool, &err);
    /* a measured passage (pvimport's frame: record.file, one hydraulic entry)
     * carries no model case, train or speed: it stands in for a prediction in
     * whichever case the predictions are assessed (docs/MEASURED.md), and its
     * labels are the timetable's word */
    int measured = pv_meta_get(&h.f.meta, "record.file") && h.nh == 1;
    char line[200];
    snprintf(line, sizeof line, "%s, passage %s", L->timetable, row->name);
    if (!measured && pv_case_check_labels(&h.f.meta, row->history, line, row->train, row->speed, &err))
        pv_tool_die(&tool, &err);
    size_t k = measured ? 0 : pick_case(&h, hyd);
    if (!L->names)
        first_layout(&h, recv, k, L);
    else
        check_layout(&h, L);
    if (!measured && !L->first[0])
        first_site(&h, k, L);
    else if (!measured)
        check_site(&h, k, L);
    size_t ci[PV_CHAIN_MAX_COMPONENTS], nci = pick_velocities(&h, comp, ci);
    *m = pv_tool_alloc(&tool, L->nr, sizeof **m);
    measure_row(&h, ci, nci, k, gain, L, *m);
    pv_history_clear(&h);
}

/* ---- the report ---- */

enum { Q_DIN_MAX_D, Q_DIN_TR_D, Q_DIN_OK_D, Q_DIN_MAX_N, Q_DIN_TR_N, Q_DIN_OK_N, Q_DIN_INV,
       Q_NS_MEAN, Q_NS_SIGMA, Q_NS_95, Q_NS_CLASS, Q_SS, Q_SS_LEVEL,
       Q_BS_D, Q_BS_RANGE_D, Q_BS_N, Q_BS_RANGE_N,
       Q_SBR_MAX_D, Q_SBR_PER_D, Q_SBR_OK_D, Q_SBR_MAX_N, Q_SBR_PER_N, Q_SBR_OK_N,
       Q_FTA_VDB, Q_FTA_CRIT, Q_FTA_OK, Q_FTA_BAND, Q_FTA_BAND_F, Q_FTA_CURVE, Q_FTA_DET_OK, NQ };

static const char *const qnames[NQ] = {
    "DIN_KB_Fmax_day", "DIN_KB_FTr_day", "DIN_met_day", "DIN_KB_Fmax_night", "DIN_KB_FTr_night", "DIN_met_night",
    "DIN_investigate_night", "NS_vw_mean", "NS_vw_sigma", "NS_vw95", "NS_class", "SS_vw_max", "SS_level",
    "BS_VDV_day", "BS_range_day", "BS_VDV_night", "BS_range_night", "SBR_Veff_max_day", "SBR_Vper_day",
    "SBR_met_day", "SBR_Veff_max_night", "SBR_Vper_night", "SBR_met_night", "FTA_VdB", "FTA_criterion",
    "FTA_met", "FTA_worst_band_VdB", "FTA_worst_band_f", "FTA_curve_VdB", "FTA_detailed_met"};

static int met(pv_verdict3 v) { return v == PV_MET_BELOW_AU || v == PV_MET_BY_AR; }

static void quantities(const pv_assessment *a, double *q)
{
    for (int p = 0; p < PV_PERIODS; p++) {
        q[Q_DIN_MAX_D + 3 * p] = a->din[p].kbfmax;
        q[Q_DIN_TR_D + 3 * p] = a->din[p].kbftr;
        q[Q_DIN_OK_D + 3 * p] = met(a->din[p].verdict);
        q[Q_BS_D + 2 * p] = a->bs[p].vdv;
        q[Q_BS_RANGE_D + 2 * p] = a->bs[p].range;
        q[Q_SBR_MAX_D + 3 * p] = a->sbr[p].veffmax;
        q[Q_SBR_PER_D + 3 * p] = a->sbr[p].vper;
        q[Q_SBR_OK_D + 3 * p] = met(a->sbr[p].verdict);
    }
    q[Q_DIN_INV] = a->din[PV_NIGHT].investigate;
    q[Q_NS_MEAN] = a->ns.mean;
    q[Q_NS_SIGMA] = a->ns.sigma;
    q[Q_NS_95] = a->ns.vw95;
    q[Q_NS_CLASS] = a->ns.cls == '>' ? 5 : a->ns.cls - 'A' + 1;
    q[Q_SS] = a->ss_max;
    q[Q_SS_LEVEL] = a->ss_level;
    q[Q_FTA_VDB] = a->fta.vdb;
    q[Q_FTA_CRIT] = a->fta.criterion;
    q[Q_FTA_OK] = a->fta.met;
    q[Q_FTA_BAND] = a->fta.worst_band >= 0 ? a->fta.bands[a->fta.worst_band] : NAN;
    q[Q_FTA_BAND_F] = a->fta.worst_band >= 0 ? pv_band_centre(a->fta.worst_band) : NAN;
    q[Q_FTA_CURVE] = a->fta.curve;
    q[Q_FTA_DET_OK] = a->fta.detailed_met;
}

static void row(const char *label, const char *guide, size_t nr, const pv_assessment *a,
                void (*cell)(const pv_assessment *, char *, size_t))
{
    printf("%-34s %-26s", label, guide);
    for (size_t r = 0; r < nr; r++) {
        char c[40];
        cell(&a[r], c, sizeof c);
        printf(" %14s", c);
    }
    printf("\n");
}

#define CELL(name, ...)                                                                                        \
    static void name(const pv_assessment *a, char *c, size_t n) { snprintf(c, n, __VA_ARGS__); }
CELL(c_din_max_d, "%.3f", a->din[PV_DAY].kbfmax)
CELL(c_din_tr_d, "%.3f", a->din[PV_DAY].kbftr)
CELL(c_din_ok_d, "%s", met(a->din[PV_DAY].verdict) ? "met" : "NOT MET")
CELL(c_din_max_n, "%.3f", a->din[PV_NIGHT].kbfmax)
CELL(c_din_tr_n, "%.3f", a->din[PV_NIGHT].kbftr)
CELL(c_din_ok_n, "%s", met(a->din[PV_NIGHT].verdict) ? "met" : "NOT MET")
CELL(c_din_inv, "%s", a->din[PV_NIGHT].investigate ? "yes" : "no")
CELL(c_ns_95, "%.3f", a->ns.vw95 * 1e3)
CELL(c_ns_cls, "%s", a->ns.cls == '>' ? "worse than D" : (char[2]){a->ns.cls, 0})
CELL(c_ss, "%.3f", a->ss_max * 1e3)
CELL(c_ss_lv, "%s", a->ss_level == 0 ? "below 0.4" : a->ss_level == 1 ? "moderate" : "probable")
CELL(c_bs_d, "%.4f", a->bs[PV_DAY].vdv)
CELL(c_bs_n, "%.4f", a->bs[PV_NIGHT].vdv)
CELL(c_bs_rd, "%d", a->bs[PV_DAY].range)
CELL(c_bs_rn, "%d", a->bs[PV_NIGHT].range)
CELL(c_sbr_d, "%.3f", a->sbr[PV_DAY].veffmax * 1e3)
CELL(c_sbr_pd, "%.3f", a->sbr[PV_DAY].vper * 1e3)
CELL(c_sbr_okd, "%s", met(a->sbr[PV_DAY].verdict) ? "met" : "NOT MET")
CELL(c_sbr_n, "%.3f", a->sbr[PV_NIGHT].veffmax * 1e3)
CELL(c_sbr_pn, "%.3f", a->sbr[PV_NIGHT].vper * 1e3)
CELL(c_sbr_okn, "%s", met(a->sbr[PV_NIGHT].verdict) ? "met" : "NOT MET")
CELL(c_fta, "%.1f", a->fta.vdb)
CELL(c_fta_ok, "%s", a->fta.met ? "met" : "NOT MET")
CELL(c_fta_band, "%.1f@%sHz", a->fta.worst_band >= 0 ? a->fta.bands[a->fta.worst_band] : NAN,
     a->fta.worst_band >= 0 ? pv_band_nominal(a->fta.worst_band) : "-")
CELL(c_fta_det, "%s", a->fta.detailed_met ? "met" : "NOT MET")

static void print_header(const pv_timetable *t, const char *path, const layout *L, double building)
{
    printf("# porovib assessment of timetable %s (docs/ASSESSMENT.md)\n", path);
    double day = 0, night = 0;
    for (size_t i = 0; i < t->n; i++) {
        day += t->row[i].day;
        night += t->row[i].night;
    }
    printf("# %zu train types, %g passages by day (16 h), %g by night (8 h); hydraulic case %s; "
           "building %+g dB on the free-field velocity\n", t->n, day, night, L->hyd, building);
    for (size_t i = 0; i < t->n; i++)
        printf("#   %-24s %-10s %6.1f km/h  day %6g  night %6g  spread %g  %s\n", t->row[i].name,
               t->row[i].train, t->row[i].speed * 3.6, t->row[i].day, t->row[i].night, t->row[i].spread,
               t->row[i].history);
    printf("%-34s %-26s", "measure", "guide value");
    for (size_t r = 0; r < L->nr; r++)
        printf(" %14s", L->names[r]);
    printf("\n%-34s %-26s", "", "");
    for (size_t r = 0; r < L->nr; r++) {
        char c[40];
        snprintf(c, sizeof c, "y=%gm z=%gm", L->y[r], L->z[r]);
        printf(" %14s", c);
    }
    printf("\n");
}

static void print_din(const pv_assess_opts *o, const layout *L, const pv_assessment *a)
{
    char g[80];
    const pv_din_result *dd = &a[0].din[PV_DAY], *dn = &a[0].din[PV_NIGHT];
    printf("## DIN 4150-2 (%s, %s railway)\n", o->din->name, o->urban ? "urban" : "surface");
    snprintf(g, sizeof g, "Au %.3g", dd->au);
    row("KB_Fmax day", g, L->nr, a, c_din_max_d);
    snprintf(g, sizeof g, "Ar %.3g", dd->ar);
    row("KB_FTr day", g, L->nr, a, c_din_tr_d);
    row("verdict day", "", L->nr, a, c_din_ok_d);
    snprintf(g, sizeof g, "Au %.3g", dn->au);
    row("KB_Fmax night", g, L->nr, a, c_din_max_n);
    snprintf(g, sizeof g, "Ar %.3g", dn->ar);
    row("KB_FTr night", g, L->nr, a, c_din_tr_n);
    row("verdict night", "", L->nr, a, c_din_ok_n);
    row("night KB_FTi > 0.6: investigate", "6.5.3.5", L->nr, a, c_din_inv);
}

static void print_ns_ss_bs(const layout *L, const pv_assessment *a)
{
    printf("## NS 8176 (v_w: W_m for velocity, 1 s; mm/s)\n");
    row("v_w,95 = mean + 1.8 sigma", "A .1 B .15 C .3 D .6", L->nr, a, c_ns_95);
    row("class", "C for new dwellings", L->nr, a, c_ns_cls);
    printf("## SS 460 48 61 (largest v_w, mm/s)\n");
    row("v_w,max", "0.4 moderate, 1.0 prob.", L->nr, a, c_ss);
    row("disturbance", "", L->nr, a, c_ss_lv);
    printf("## BS 6472-1 (VDV, m/s^1.75; range 1 low probability, 2 possible, 3 probable)\n");
    row("VDV day (16 h)", "0.2-0.4 / 0.4-0.8 / 0.8-1.6", L->nr, a, c_bs_d);
    row("range day", "", L->nr, a, c_bs_rd);
    row("VDV night (8 h)", "0.1-0.2 / 0.2-0.4 / 0.4-0.8", L->nr, a, c_bs_n);
    row("range night", "", L->nr, a, c_bs_rn);
}

static void print_sbr_fta(const pv_assess_opts *o, const layout *L, const pv_assessment *a)
{
    char g[80];
    const pv_guide3 *sd = &o->sbr->g[PV_DAY], *sn = &o->sbr->g[PV_NIGHT];
    printf("## SBR Richtlijn B (%s; mm/s)\n", o->sbr->name);
    snprintf(g, sizeof g, "A1 %.3g A2 %.3g", sd->au, sd->ao);
    row("V_eff,max day", g, L->nr, a, c_sbr_d);
    snprintf(g, sizeof g, "A3 %.3g", sd->ar);
    row("V_per day", g, L->nr, a, c_sbr_pd);
    row("verdict day", "", L->nr, a, c_sbr_okd);
    snprintf(g, sizeof g, "A1 %.3g A2 %.3g", sn->au, sn->ao);
    row("V_eff,max night", g, L->nr, a, c_sbr_n);
    snprintf(g, sizeof g, "A3 %.3g", sn->ar);
    row("V_per night", g, L->nr, a, c_sbr_pn);
    row("verdict night", "", L->nr, a, c_sbr_okn);
    printf("## FTA (category %d, %g events a day: %s)\n", o->fta_category, a[0].fta.events, a[0].fta.frequency);
    snprintf(g, sizeof g, "%.0f VdB", a[0].fta.criterion);
    row("VdB (1 s rms, re 1 uin/s)", g, L->nr, a, c_fta);
    row("verdict", "", L->nr, a, c_fta_ok);
    snprintf(g, sizeof g, "%s %.0f VdB", o->fta_curve, pv_fta_curve(o->fta_curve, 10));
    row("1/3 octave, least margin", g, L->nr, a, c_fta_band);
    row("detailed verdict", "", L->nr, a, c_fta_det);
}

static void print_table(const pv_timetable *t, const char *path, const pv_assess_opts *o, const layout *L,
                        const pv_assessment *a, double building)
{
    print_header(t, path, L, building);
    print_din(o, L, a);
    print_ns_ss_bs(L, a);
    print_sbr_fta(o, L, a);
}

/* The options of every standard from the command line. */
static pv_assess_opts assess_opts(const pv_args *a)
{
    static const char *const fta_curves[] = {"workshop", "office", "residential-day", "residential-night",
                                             "vc-a", "vc-b", "vc-c", "vc-d", "vc-e"};
    static const char *const areas[] = {"industrial", "commercial", "mixed", "residential", "special"};
    static const char *const sbrs[] = {"dwelling", "office", "care", "assembly"};
    pv_assess_opts o = {pv_din_area(areas[pv_get_choice(a, "area")]), pv_sbr_function(sbrs[pv_get_choice(a, "sbr")]),
                        pv_get_choice(a, "railway") == 1, (int)pv_get_int(a, "fta"),
                        fta_curves[pv_get_choice(a, "fta_curve")]};
    return o;
}

/* The assessment as a stat frame: quantity x receiver. */
static void write_frame(const layout *L, const pv_assessment *res, int compress)
{
    pv_err err = {0};
    pv_frame f;
    if (pv_frame_init(&f, PV_KIND_STAT, PV_F64, (size_t)NQ * L->nr, &err))
        pv_tool_die(&tool, &err);
    for (size_t r = 0; r < L->nr; r++)
        quantities(&res[r], (double *)f.data + NQ * r);
    pv_frame_set_axis_labels(&f, 1, "quantity", NQ, qnames);
    pv_frame_set_axis_labels(&f, 2, "receiver", L->nr, (const char *const *)L->names);
    if (pv_meta_put_list(&f.meta, "receivers.y", L->y, L->nr) || pv_meta_put_list(&f.meta, "receivers.z", L->z, L->nr))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    pv_meta_set(&f.meta, "stat.measure", "assessment");
    pv_meta_set(&f.meta, "stat.units",
                "KB: 1; NS, SS, SBR: m/s; VDV: m/s^1.75; FTA: VdB re 2.54e-8 m/s, f: Hz; met/investigate: 1 "
                "yes 0 no; NS_class 1-4 = A-D, 5 worse; SS_level 0 below 0.4 mm/s, 1 moderate, 2 probable; "
                "BS_range 0 below, 1 low probability, 2 possible, 3 probable, 4 above");
    pv_meta_set(&f.meta, "assess.hydraulic", "%s", L->hyd);
    pv_tool_history(&tool, &f);
    pv_tool_write_one_frame(&tool, &f, compress);
    pv_frame_free(&f);
}

static void free_layout(layout *L)
{
    for (size_t r = 0; r < L->nr; r++)
        free(L->names[r]);
    free(L->names);
    free(L->y);
    free(L->z);
    pv_meta_free(&L->site);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_err err = {0};
    const char *path = pv_get_string(a, "timetable");
    pv_timetable *t = pv_tool_alloc(&tool, 1, sizeof *t);
    if (pv_timetable_load(path, t, &err))
        pv_tool_die(&tool, &err);
    pv_assess_opts o = assess_opts(a);
    double building = pv_get_double(a, "building"), gain = pow(10, building / 20);
    int frames = pv_get_choice(a, "format") == 1;
    if (frames)
        pv_tool_refuse_terminal_output(&tool);
    layout L;
    memset(&L, 0, sizeof L);
    L.timetable = path;
    pv_passage **m = pv_tool_alloc(&tool, t->n, sizeof *m);
    for (size_t i = 0; i < t->n; i++)
        read_row(t, i, pv_get_string(a, "component"), pv_get_string(a, "receiver"), pv_get_string(a, "hydraulic"),
                 gain, &L, &m[i]);
    pv_assessment *res = pv_tool_alloc(&tool, L.nr, sizeof *res);
    pv_passage *col = pv_tool_alloc(&tool, t->n, sizeof *col);
    for (size_t r = 0; r < L.nr; r++) {
        for (size_t i = 0; i < t->n; i++)
            col[i] = m[i][r];
        pv_assess(t, col, &o, &res[r]);
    }
    if (frames)
        write_frame(&L, res, (int)pv_get_int(a, "compress"));
    else
        print_table(t, path, &o, &L, res, building);
    for (size_t i = 0; i < t->n; i++)
        free(m[i]);
    free_layout(&L);
    free(m);
    free(col);
    free(res);
    free(t);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
