/* A study's results gathered from its case folders, and what people read
 * of them (docs/STUDIES.md, "Collect"): the table (CSV), the statistics of
 * a random study per combination of the other axes, their convergence in
 * the sample count, and a gnuplot picture of one measure. */
#ifndef PV_COLLECT_H
#define PV_COLLECT_H

#include <stddef.h>

#include "plan.h"

typedef struct {
    size_t ncases, nmeasures, npresent;
    char **text;            /* ncases x nmeasures: the value as the case printed it; NULL when missing */
    double *value;          /* ncases x nmeasures */
    unsigned char *present; /* per case */
} pv_results;

/* Reads out/cases/ID/result.txt of every case. A result that names another
 * case, or other measures, is refused (a format error naming the file). */
int pv_results_read(const pv_plan *p, const char *out, pv_results *r, pv_err *err);
void pv_results_free(pv_results *r);

/* case, the axes (and sample, the random axes), the measures: one row per present case. */
int pv_results_table(const pv_plan *p, const pv_results *r, const char *path, pv_err *err);
/* Per measure its smallest and largest value and their cases (the worst
 * case of a study whose measures grow with the nuisance: levels, KB, VdB). */
int pv_results_extremes(const pv_plan *p, const pv_results *r, const char *path, pv_err *err);
/* stats.csv and convergence.csv of a random study (pth percentile, mean + k sd). */
int pv_results_stats(const pv_plan *p, const pv_results *r, double pth, double k, const char *stats_path,
                     const char *conv_path, pv_err *err);
/* out/plot-MEASURE.{dat,gp,png}: the measure against axis x (a numeric
 * axis; NULL: the first), with the 5 %..pth percentile band of a random
 * study, or (a random study without such an axis) its convergence. */
int pv_results_plot(const pv_plan *p, const pv_results *r, const char *measure, const char *x, double pth,
                    const char *out, pv_err *err);

#endif
