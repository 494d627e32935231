/* Sample statistics and their sampling errors (stats.h). */
#include "stats.h"

#include <math.h>
#include <stdlib.h>

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double pv_percentile(const double *x, size_t n, double p)
{
    if (n == 0)
        return NAN;
    double h = (double)(n - 1) * p;
    size_t i = (size_t)floor(h);
    if (i + 1 >= n)
        return x[n - 1];
    return x[i] + (h - (double)i) * (x[i + 1] - x[i]);
}

void pv_percentile_ranks(size_t n, double p, size_t *lo, size_t *hi)
{
    double m = (double)n * p, w = PV_STATS_Z95 * sqrt((double)n * p * (1 - p));
    double l = floor(m - w), h = ceil(m + w) + 1;
    *lo = l < 1 ? 1 : (size_t)l;
    *hi = h > (double)n ? n : (size_t)h;
}

void pv_stats_compute(double *x, size_t n, double p, double k, pv_stats *st)
{
    qsort(x, n, sizeof *x, cmp_double);
    double s = 0, v = 0;
    for (size_t i = 0; i < n; i++)
        s += x[i];
    st->n = n;
    st->mean = n ? s / (double)n : NAN;
    for (size_t i = 0; i < n; i++)
        v += (x[i] - st->mean) * (x[i] - st->mean);
    st->sd = n > 1 ? sqrt(v / (double)(n - 1)) : NAN;
    double se = st->sd / sqrt((double)n);
    st->mean_lo = st->mean - PV_STATS_Z95 * se;
    st->mean_hi = st->mean + PV_STATS_Z95 * se;
    st->p = p;
    st->pval = pv_percentile(x, n, p);
    size_t lo, hi;
    pv_percentile_ranks(n, p, &lo, &hi);
    st->p_lo = n ? x[lo - 1] : NAN;
    st->p_hi = n ? x[hi - 1] : NAN;
    st->k = k;
    st->mksd = st->mean + k * st->sd;
    double sek = n > 1 ? st->sd * sqrt(1.0 / (double)n + k * k / (2.0 * (double)(n - 1))) : NAN;
    st->mksd_lo = st->mksd - PV_STATS_Z95 * sek;
    st->mksd_hi = st->mksd + PV_STATS_Z95 * sek;
}
