/* The national assessments of a timetable of passages at one receiver
 * (docs/ASSESSMENT.md gives each definition with its source):
 *
 * - DIN 4150-2:1999: KB_Fmax and KB_FTr per period (day 06-22 h, night
 *   22-06 h), against A_u and A_r of the area category (6.5.3: a railway is
 *   judged on A_u and A_r; at night a KB_FTi above 0.6 calls for an
 *   investigation, 6.5.3.5; urban railways (OePNV) take 1.5 A_u, 1.5 A_r);
 * - NS 8176:2017: v_w,95 = mean + 1.8 sigma of the passages' v_w,max (all
 *   passages of the day, each type weighted by its number), class A-D;
 * - SS 460 48 61: the largest v_w,max against 0.4 and 1.0 mm/s;
 * - BS 6472-1:2008: VDV of the day (16 h) and night (8 h) from the passages'
 *   VDVs (sum of fourth powers), against Table 1's ranges;
 * - SBR Richtlijn B: V_eff,max and V_per per period against A1, A2, A3;
 * - FTA (2018): the largest VdB against the land-use category's criterion
 *   for the day's number of events; one-third-octave levels against the
 *   detailed assessment's criterion curves. */
#ifndef PV_ASSESS_H
#define PV_ASSESS_H

#include "passage.h"
#include "timetable.h"

enum { PV_DAY, PV_NIGHT, PV_PERIODS };

typedef struct {
    double au, ao, ar;
} pv_guide3;

/* DIN 4150-2 Table 1 rows (1-5) and SBR-B's building functions. */
typedef struct {
    const char *name, *label;
    pv_guide3 g[PV_PERIODS];
} pv_area;

const pv_area *pv_din_area(const char *name);
const char *pv_din_area_names(void);
const pv_area *pv_sbr_function(const char *name);
const char *pv_sbr_function_names(void);

/* The verdict of DIN 4150-2 and SBR-B from a maximum and a rated value:
 * met when max <= au; otherwise, if upper decides, not met when max > ao;
 * otherwise met when rated <= ar. strict: '<' for '<=' (SBR-B). */
typedef enum { PV_MET_BELOW_AU, PV_MET_BY_AR, PV_NOT_MET_AR, PV_NOT_MET_AO } pv_verdict3;
pv_verdict3 pv_verdict3_of(double max, double rated, const pv_guide3 *g, int upper_decides, int strict);
const char *pv_verdict3_text(pv_verdict3 v);

#define PV_DIN_RAIL_INVESTIGATE 0.6 /* 6.5.3.5: a night KB_FTi above it, surface railways */

typedef struct {
    double kbfmax, kbftr, au, ar;
    pv_verdict3 verdict;
    int investigate; /* night: KB_FTi > 0.6 */
} pv_din_result;

typedef struct {
    double mean, sigma, vw95; /* m/s */
    char cls;                 /* 'A' .. 'D', or '>' when worse than D */
} pv_ns_result;

typedef struct {
    double vdv;     /* m/s^1.75 */
    int range;      /* 0: below low probability, 1 low probability, 2 possible, 3 probable, 4 above */
} pv_bs_result;

typedef struct {
    double vdb, events, criterion;
    const char *frequency; /* frequent, occasional, infrequent */
    int met;
    double bands[PV_NBANDS], curve; /* the worst band level and the detailed criterion (VdB) */
    int worst_band, detailed_met;
} pv_fta_result;

typedef struct {
    double veffmax, vper;
    pv_verdict3 verdict;
} pv_sbr_result;

typedef struct {
    pv_din_result din[PV_PERIODS];
    pv_ns_result ns;
    double ss_max; /* m/s */
    int ss_level;  /* 0: <= 0.4 mm/s, 1: <= 1.0 mm/s, 2: above */
    pv_bs_result bs[PV_PERIODS];
    pv_sbr_result sbr[PV_PERIODS];
    pv_fta_result fta;
} pv_assessment;

typedef struct {
    const pv_area *din, *sbr;
    int urban;          /* DIN 4150-2 6.5.3.3: an urban railway (OePNV) */
    int fta_category;   /* 1, 2 or 3 */
    const char *fta_curve; /* detailed criterion curve: see pv_fta_curve */
} pv_assess_opts;

/* The assessment at one receiver from the per-passage measures m[i] of the
 * timetable's rows. */
void pv_assess(const pv_timetable *t, const pv_passage *m, const pv_assess_opts *o, pv_assessment *a);

/* NS 8176's class of a v_w,95 (m/s). */
char pv_ns8176_class(double vw95);
/* BS 6472-1 Table 1: the range (as in pv_bs_result) of a VDV in a period. */
int pv_bs6472_range(double vdv, int period);
const char *pv_bs6472_range_text(int range);
/* FTA: the impact criterion (VdB) for a land-use category and events per day. */
double pv_fta_criterion(int category, double events, const char **frequency);
/* FTA detailed assessment: the criterion curve's level (VdB) at f (Hz); NAN
 * if the name is unknown. pv_fta_curve_names lists them. */
double pv_fta_curve(const char *name, double f);
const char *pv_fta_curve_names(void);

#endif
