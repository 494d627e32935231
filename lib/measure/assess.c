/* National assessments over a timetable (assess.h; docs/ASSESSMENT.md). */
#include "assess.h"

#include <math.h>
#include <string.h>

#define T_DAY (16 * 3600.0)  /* s: DIN 4150-2 06-22 h, BS 6472-1 07-23 h */
#define T_NIGHT (8 * 3600.0) /* s */
#define NS_K 1.8             /* NS 8176: v_w,95 = mean + 1.8 sigma */

/* DIN 4150-2:1999 Table 1: A_u, A_o, A_r by day and by night. A railway is
 * judged on A_u and A_r alone (6.5.3), without the rest-period surcharge. */
static const pv_area din_areas[] = {
    {"industrial", "DIN 4150-2 Table 1 row 1 (industrial areas)", {{0.4, 6, 0.2}, {0.3, 0.6, 0.15}}},
    {"commercial", "DIN 4150-2 Table 1 row 2 (commercial areas)", {{0.3, 6, 0.15}, {0.2, 0.4, 0.1}}},
    {"mixed", "DIN 4150-2 Table 1 row 3 (core, village and mixed areas)", {{0.2, 5, 0.1}, {0.15, 0.3, 0.07}}},
    {"residential", "DIN 4150-2 Table 1 row 4 (general and pure residential areas)",
     {{0.15, 3, 0.07}, {0.1, 0.2, 0.05}}},
    {"special", "DIN 4150-2 Table 1 row 5 (especially sensitive areas: hospitals, spas)",
     {{0.1, 3, 0.05}, {0.1, 0.15, 0.05}}},
};

/* SBR Richtlijn B (2002) Table 1, continuous vibration: A1, A2, A3 for the
 * day and evening (07-23 h) and the night, in mm/s (V_eff,max against A1
 * and A2, V_per against A3). */
static const pv_area sbr_functions[] = {
    {"dwelling", "SBR-B, dwellings (wonen)", {{0.1, 0.4, 0.05}, {0.1, 0.2, 0.05}}},
    {"office", "SBR-B, offices and education (kantoor, onderwijs)", {{0.15, 0.6, 0.07}, {0.15, 0.6, 0.07}}},
    {"care", "SBR-B, health care (gezondheidszorg)", {{0.1, 0.4, 0.05}, {0.1, 0.2, 0.05}}},
    {"assembly", "SBR-B, assembly (bijeenkomst)", {{0.15, 0.6, 0.07}, {0.15, 0.6, 0.07}}},
};

#define COUNT(a) (sizeof(a) / sizeof(a)[0])

static const pv_area *area_named(const pv_area *t, size_t n, const char *name)
{
    for (size_t i = 0; i < n; i++)
        if (name && !strcmp(t[i].name, name))
            return &t[i];
    return NULL;
}

const pv_area *pv_din_area(const char *name) { return area_named(din_areas, COUNT(din_areas), name); }
const char *pv_din_area_names(void) { return "industrial, commercial, mixed, residential, special"; }
const pv_area *pv_sbr_function(const char *name) { return area_named(sbr_functions, COUNT(sbr_functions), name); }
const char *pv_sbr_function_names(void) { return "dwelling, office, care, assembly"; }

static int within(double x, double limit, int strict) { return strict ? x < limit : x <= limit; }

pv_verdict3 pv_verdict3_of(double max, double rated, const pv_guide3 *g, int upper_decides, int strict)
{
    if (within(max, g->au, strict))
        return PV_MET_BELOW_AU;
    if (upper_decides && !within(max, g->ao, strict))
        return PV_NOT_MET_AO;
    return within(rated, g->ar, strict) ? PV_MET_BY_AR : PV_NOT_MET_AR;
}

const char *pv_verdict3_text(pv_verdict3 v)
{
    static const char *const t[] = {"met (max within the lower value)", "met (rated value within its guide value)",
                                    "NOT met (rated value above its guide value)",
                                    "NOT met (max above the upper value)"};
    return t[v];
}

char pv_ns8176_class(double vw95)
{
    static const double lim[4] = {0.1e-3, 0.15e-3, 0.3e-3, 0.6e-3}; /* m/s, classes A-D */
    for (int c = 0; c < 4; c++)
        if (vw95 <= lim[c])
            return (char)('A' + c);
    return '>';
}

int pv_bs6472_range(double vdv, int period)
{
    /* Table 1, residential: the low-probability range starts at 0.2 (day)
     * and 0.1 (night) m/s^1.75 and each range doubles */
    double lo = period == PV_DAY ? 0.2 : 0.1;
    int r = 0;
    while (r < 4 && vdv >= lo) {
        r++;
        lo *= 2;
    }
    return r;
}

const char *pv_bs6472_range_text(int range)
{
    static const char *const t[] = {"below the low-probability range", "low probability of adverse comment",
                                    "adverse comment possible", "adverse comment probable",
                                    "above the probable range"};
    return t[range];
}

double pv_fta_criterion(int category, double events, const char **frequency)
{
    /* FTA (2018) Table 6-3: frequent > 70 events a day, occasional 30-70,
     * infrequent < 30 */
    static const double crit[3][3] = {{65, 65, 65}, {72, 75, 80}, {75, 78, 83}};
    int f = events > 70 ? 0 : events >= 30 ? 1 : 2;
    if (frequency)
        *frequency = f == 0 ? "frequent" : f == 1 ? "occasional" : "infrequent";
    return category >= 1 && category <= 3 ? crit[category - 1][f] : NAN;
}

static const struct {
    const char *name;
    double level; /* VdB, flat 8-80 Hz */
} fta_curves[] = {{"workshop", 90}, {"office", 84}, {"residential-day", 78}, {"residential-night", 72},
                  {"vc-a", 66},     {"vc-b", 60},   {"vc-c", 54},          {"vc-d", 48},
                  {"vc-e", 42}};

double pv_fta_curve(const char *name, double f)
{
    for (size_t i = 0; i < COUNT(fta_curves); i++)
        if (name && !strcmp(name, fta_curves[i].name))
            /* flat in velocity from 8 Hz up, constant acceleration below */
            return fta_curves[i].level + (f < 8 ? 20 * log10(8 / f) : 0);
    return NAN;
}

const char *pv_fta_curve_names(void)
{
    return "workshop, office, residential-day, residential-night, vc-a, vc-b, vc-c, vc-d, vc-e";
}

/* DIN 4150-2 Annex A: KB_FTr^2 = (1/N_r) sum_j M_j KB_FTm,j^2 with N_r =
 * T_r / 30 s; M_j KB_FTm,j^2 is the number of passages times the passage's
 * sum of KB_FTi^2, so KB_FTr^2 = sum_j n_j kbft2_j / T_r. */
static void din_period(const pv_timetable *t, const pv_passage *m, const pv_assess_opts *o, int period,
                       pv_din_result *r)
{
    double max = 0, e = 0, Tr = period == PV_DAY ? T_DAY : T_NIGHT;
    for (size_t i = 0; i < t->n; i++) {
        double n = period == PV_DAY ? t->row[i].day : t->row[i].night;
        if (!(n > 0))
            continue;
        if (m[i].kbfmax > max || isnan(m[i].kbfmax))
            max = m[i].kbfmax;
        e += n * m[i].kbft2;
    }
    r->kbfmax = max;
    r->kbftr = sqrt(e / Tr);
    pv_guide3 g = o->din->g[period];
    if (o->urban) { /* 6.5.3.3 */
        g.au *= 1.5;
        g.ar *= 1.5;
    }
    r->au = g.au;
    r->ar = g.ar;
    r->verdict = pv_verdict3_of(r->kbfmax, r->kbftr, &g, 0, 0);
    r->investigate = period == PV_NIGHT && !o->urban && r->kbfmax > PV_DIN_RAIL_INVESTIGATE;
}

static void ns8176(const pv_timetable *t, const pv_passage *m, pv_ns_result *r)
{
    /* all the day's passages as one population: each type a group of N_i
     * passages of mean v_i and spread c_i v_i. Two passes on v_i - v_0:
     * no cancellation (E[v^2] - E[v]^2 lost 1e-8 of sigma), and types alike
     * give sigma = 0 and the mean v_0 exactly. */
    double N = 0, s1 = 0, v0 = t->n ? m[0].vwmax : 0;
    for (size_t i = 0; i < t->n; i++) {
        double n = t->row[i].day + t->row[i].night;
        N += n;
        s1 += n * (m[i].vwmax - v0);
    }
    double md = s1 / N, s2 = 0;
    for (size_t i = 0; i < t->n; i++) {
        double n = t->row[i].day + t->row[i].night, v = m[i].vwmax, sd = t->row[i].spread * v, d = v - v0 - md;
        s2 += n * (sd * sd + d * d);
    }
    r->mean = v0 + md;
    r->sigma = sqrt(s2 / N);
    r->vw95 = r->mean + NS_K * r->sigma;
    r->cls = pv_ns8176_class(r->vw95);
}

static void bs6472(const pv_timetable *t, const pv_passage *m, int period, pv_bs_result *r)
{
    double s = 0;
    for (size_t i = 0; i < t->n; i++) {
        double n = period == PV_DAY ? t->row[i].day : t->row[i].night, v2 = m[i].vdv * m[i].vdv;
        s += n * v2 * v2;
    }
    r->vdv = pow(s, 0.25);
    r->range = pv_bs6472_range(r->vdv, period);
}

/* SBR-B: V_eff,max is DIN 4150-2's KB_Fmax in m/s, and V_per its KB_FTr (the
 * 30 s periods' maxima combined as an energy mean over the assessment
 * period, without rest surcharge); guide values in mm/s */
static void sbr(const pv_din_result *din, const pv_area *fn, int period, pv_sbr_result *r)
{
    r->veffmax = din->kbfmax * PV_KB_V0;
    r->vper = din->kbftr * PV_KB_V0;
    pv_guide3 g = fn->g[period];
    g.au *= 1e-3;
    g.ao *= 1e-3;
    g.ar *= 1e-3;
    r->verdict = pv_verdict3_of(r->veffmax, r->vper, &g, 1, 1);
}

static void fta(const pv_timetable *t, const pv_passage *m, const pv_assess_opts *o, pv_fta_result *r)
{
    r->events = 0;
    r->vdb = -INFINITY;
    for (int b = 0; b < PV_NBANDS; b++)
        r->bands[b] = -INFINITY;
    for (size_t i = 0; i < t->n; i++) {
        double n = t->row[i].day + t->row[i].night;
        if (!(n > 0))
            continue;
        r->events += n;
        if (m[i].vdb > r->vdb || isnan(m[i].vdb))
            r->vdb = m[i].vdb;
        for (int b = 0; b < PV_NBANDS; b++)
            if (m[i].bands[b] > r->bands[b] || isnan(m[i].bands[b]))
                r->bands[b] = m[i].bands[b];
    }
    r->criterion = pv_fta_criterion(o->fta_category, r->events, &r->frequency);
    r->met = r->vdb <= r->criterion;
    /* detailed: the band with the least margin below its curve, 4-80 Hz */
    r->worst_band = -1;
    double margin = INFINITY;
    for (int b = 0; b < PV_NBANDS && pv_band_centre(b) < 90; b++) {
        double c = pv_fta_curve(o->fta_curve, pv_band_centre(b)), d = c - r->bands[b];
        if (d < margin || isnan(d)) {
            margin = d;
            r->worst_band = b;
            r->curve = c;
        }
    }
    r->detailed_met = margin >= 0;
}

void pv_assess(const pv_timetable *t, const pv_passage *m, const pv_assess_opts *o, pv_assessment *a)
{
    memset(a, 0, sizeof *a);
    for (int p = 0; p < PV_PERIODS; p++) {
        din_period(t, m, o, p, &a->din[p]);
        bs6472(t, m, p, &a->bs[p]);
        sbr(&a->din[p], o->sbr, p, &a->sbr[p]);
    }
    ns8176(t, m, &a->ns);
    a->ss_max = 0;
    for (size_t i = 0; i < t->n; i++)
        if ((t->row[i].day + t->row[i].night > 0) && (m[i].vwmax > a->ss_max || isnan(m[i].vwmax)))
            a->ss_max = m[i].vwmax;
    a->ss_level = a->ss_max <= 0.4e-3 ? 0 : a->ss_max <= 1.0e-3 ? 1 : 2;
    fta(t, m, o, &a->fta);
}
