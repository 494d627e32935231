/* Statistics of a random study's measure (docs/STUDIES.md, "Statistics"):
 * mean and standard deviation (two passes), percentiles (linear between
 * order statistics, Hyndman and Fan's type 7), and their sampling errors
 * from the sample count alone. */
#ifndef PV_STATS_H
#define PV_STATS_H

#include <stddef.h>

#define PV_STATS_Z95 1.959963984540054 /* the normal's 97.5 % point */

typedef struct {
    size_t n;
    double mean, sd;          /* sd with n - 1 */
    double mean_lo, mean_hi;  /* mean -+ z sd / sqrt(n) */
    double p, pval;           /* the percentile asked for and its value */
    double p_lo, p_hi;        /* its distribution-free interval (order statistics) */
    double k, mksd;           /* mean + k sd */
    double mksd_lo, mksd_hi;  /* -+ z sd sqrt(1/n + k^2 / (2 (n - 1))) (normal theory) */
} pv_stats;

/* x (n values) is sorted in place. p in (0, 1). */
void pv_stats_compute(double *x, size_t n, double p, double k, pv_stats *st);
/* The percentile p of sorted x. */
double pv_percentile(const double *sorted, size_t n, double p);
/* Ranks (1-based) of the order statistics bounding the p quantile with
 * about 95 % confidence: n p -+ z sqrt(n p (1 - p)), clamped to 1..n. */
void pv_percentile_ranks(size_t n, double p, size_t *lo, size_t *hi);

#endif
