/* Distributions, counter-based uniforms, Latin hypercube strata, Cholesky
 * (sample.h). */
#include "sample.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* SplitMix64's finaliser: a bijective mix of 64 bits. */
static uint64_t mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

uint64_t pv_stream_of(const char *name)
{
    uint64_t h = 0xcbf29ce484222325ULL;
    for (const unsigned char *p = (const unsigned char *)name; *p; p++)
        h = (h ^ *p) * 0x100000001b3ULL;
    return mix64(h);
}

static uint64_t counter_bits(uint64_t seed, uint64_t stream, uint64_t k)
{
    return mix64(mix64(mix64(seed + 0x9e3779b97f4a7c15ULL) ^ stream) + k * 0x9e3779b97f4a7c15ULL);
}

double pv_counter_uniform(uint64_t seed, uint64_t stream, uint64_t k)
{
    return ((double)(counter_bits(seed, stream, k) >> 11) + 0.5) * 0x1p-53;
}

typedef struct {
    uint64_t key;
    size_t k;
} keyed;

static int by_key(const void *a, const void *b)
{
    const keyed *x = a, *y = b;
    return x->key < y->key ? -1 : x->key > y->key ? 1 : (x->k > y->k) - (x->k < y->k);
}

int pv_lhs_strata(uint64_t seed, uint64_t stream, size_t n, size_t *perm)
{
    keyed *v = malloc(n ? n * sizeof *v : 1);
    if (!v)
        return -1;
    for (size_t k = 0; k < n; k++)
        v[k] = (keyed){counter_bits(seed, stream ^ 0x5bd1e9955bd1e995ULL, k), k};
    qsort(v, n, sizeof *v, by_key);
    for (size_t r = 0; r < n; r++)
        perm[v[r].k] = r;
    free(v);
    return 0;
}

double pv_norm_cdf(double x) { return 0.5 * erfc(-x / sqrt(2.0)); }

/* Acklam's rational approximation (relative error 1.2e-9), then one
 * Halley step on erfc, which takes it to round-off. */
double pv_norm_quantile(double p)
{
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01, -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                               3.754408661907416e+00};
    if (!(p > 0 && p < 1))
        return p == 0 ? -INFINITY : p == 1 ? INFINITY : NAN;
    double x, q = fmin(p, 1 - p);
    if (q < 0.02425) {
        double t = sqrt(-2 * log(q));
        x = (((((c[0] * t + c[1]) * t + c[2]) * t + c[3]) * t + c[4]) * t + c[5]) /
            ((((d[0] * t + d[1]) * t + d[2]) * t + d[3]) * t + 1);
        if (p > 0.5)
            x = -x;
    } else {
        double s = p - 0.5, r = s * s;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * s /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    }
    double e = pv_norm_cdf(x) - p, u = e * sqrt(2 * M_PI) * exp(x * x / 2);
    return x - u / (1 + x * u / 2);
}

/* lognormal: the underlying normal's mu and sigma from the mean and cov */
static void lognormal_params(const pv_dist *d, double *mu, double *s)
{
    double s2 = log1p(d->b * d->b);
    *s = sqrt(s2);
    *mu = log(d->a) - s2 / 2;
}

static double cdf(const pv_dist *d, double x)
{
    double mu, s;
    switch (d->kind) {
    case PV_DIST_NORMAL: return pv_norm_cdf((x - d->a) / d->b);
    case PV_DIST_LOGNORMAL:
        if (!(x > 0))
            return 0;
        lognormal_params(d, &mu, &s);
        return pv_norm_cdf((log(x) - mu) / s);
    case PV_DIST_UNIFORM: return x <= d->a ? 0 : x >= d->b ? 1 : (x - d->a) / (d->b - d->a);
    }
    return NAN;
}

static double quantile_untruncated(const pv_dist *d, double u)
{
    double mu, s;
    switch (d->kind) {
    case PV_DIST_NORMAL: return d->a + d->b * pv_norm_quantile(u);
    case PV_DIST_LOGNORMAL: lognormal_params(d, &mu, &s); return exp(mu + s * pv_norm_quantile(u));
    case PV_DIST_UNIFORM: return d->a + u * (d->b - d->a);
    }
    return NAN;
}

double pv_dist_quantile(const pv_dist *d, double u)
{
    if (!isinf(d->lo) || !isinf(d->hi)) {
        double fl = cdf(d, d->lo), fh = cdf(d, d->hi);
        double x = quantile_untruncated(d, fl + u * (fh - fl));
        return fmin(fmax(x, d->lo), d->hi); /* round-off at the edges */
    }
    return quantile_untruncated(d, u);
}

double pv_dist_mean(const pv_dist *d) { return d->kind == PV_DIST_UNIFORM ? (d->a + d->b) / 2 : d->a; }

double pv_dist_sd(const pv_dist *d)
{
    switch (d->kind) {
    case PV_DIST_NORMAL: return d->b;
    case PV_DIST_LOGNORMAL: return d->a * d->b;
    case PV_DIST_UNIFORM: return (d->b - d->a) / sqrt(12.0);
    }
    return NAN;
}

int pv_dist_check(const pv_dist *d, pv_err *err)
{
    if (!isfinite(d->a) || !isfinite(d->b))
        return pv_fail(err, PV_ERR_USAGE, "the distribution's parameters must be finite numbers");
    if (d->kind == PV_DIST_UNIFORM && !(d->a < d->b))
        return pv_fail(err, PV_ERR_USAGE, "uniform needs LO < HI");
    if (d->kind != PV_DIST_UNIFORM && !(d->b > 0))
        return pv_fail(err, PV_ERR_USAGE, "the %s must be > 0",
                       d->kind == PV_DIST_NORMAL ? "standard deviation" : "coefficient of variation");
    if (d->kind == PV_DIST_LOGNORMAL && !(d->a > 0))
        return pv_fail(err, PV_ERR_USAGE, "a lognormal mean must be > 0");
    if (isnan(d->lo) || isnan(d->hi) || !(d->lo < d->hi))
        return pv_fail(err, PV_ERR_USAGE, "truncate needs LO < HI");
    if (!(cdf(d, d->hi) - cdf(d, d->lo) > 1e-12))
        return pv_fail(err, PV_ERR_USAGE, "the truncation interval [%g, %g] has no probability", d->lo, d->hi);
    return 0;
}

int pv_cholesky(double *c, size_t n)
{
    for (size_t j = 0; j < n; j++) {
        double s = c[j * n + j];
        for (size_t k = 0; k < j; k++)
            s -= c[j * n + k] * c[j * n + k];
        if (!(s > 1e-12))
            return -1;
        c[j * n + j] = sqrt(s);
        for (size_t i = j + 1; i < n; i++) {
            double t = c[i * n + j];
            for (size_t k = 0; k < j; k++)
                t -= c[i * n + k] * c[j * n + k];
            c[i * n + j] = t / c[j * n + j];
        }
        for (size_t i = 0; i < j; i++)
            c[i * n + j] = 0;
    }
    return 0;
}
