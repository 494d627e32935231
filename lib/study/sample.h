/* Random study axes: distributions, their quantile functions, counter-based
 * uniforms and Latin hypercube strata (docs/STUDIES.md, "Random axes").
 *
 * Sample k of an axis is computed from (seed, the axis's name, k) alone, by a
 * hash, never from a sequential generator's state: a Monte Carlo sample k is
 * the same number whatever the sample count N and whichever engine or task
 * computes it. A Latin hypercube sample's stratum is a permutation of 0..N-1,
 * so it depends on N (the same for one N everywhere). */
#ifndef PV_SAMPLE_H
#define PV_SAMPLE_H

#include <stddef.h>
#include <stdint.h>

#include "pv_common.h"

typedef enum { PV_DIST_NORMAL, PV_DIST_LOGNORMAL, PV_DIST_UNIFORM } pv_dist_kind;

/* normal: a = mean, b = standard deviation; lognormal: a = mean of X,
 * b = its coefficient of variation; uniform: [a, b]. lo < hi truncate the
 * distribution to [lo, hi] (-inf/inf when not truncated). */
typedef struct {
    pv_dist_kind kind;
    double a, b;
    double lo, hi;
} pv_dist;

/* Checks the parameters (sd, cov > 0; lognormal mean > 0; uniform a < b;
 * truncation interval with probability > 1e-12). */
int pv_dist_check(const pv_dist *d, pv_err *err);
/* The distribution's quantile at u in (0, 1) (truncation applied). */
double pv_dist_quantile(const pv_dist *d, double u);
/* Mean and standard deviation of the untruncated distribution. */
double pv_dist_mean(const pv_dist *d);
double pv_dist_sd(const pv_dist *d);

double pv_norm_cdf(double x);
double pv_norm_quantile(double p); /* p in (0, 1), to ~1e-15 */

/* The 64-bit stream of an axis: a hash of its name. */
uint64_t pv_stream_of(const char *name);
/* A uniform number in (0, 1) from (seed, stream, k): 53 bits of a mixing hash. */
double pv_counter_uniform(uint64_t seed, uint64_t stream, uint64_t k);

/* Latin hypercube strata of one axis: perm[k] = the stratum (0..n-1) of
 * sample k, the rank of hash(seed, stream, k) among the n samples. Each
 * stratum is hit exactly once. */
int pv_lhs_strata(uint64_t seed, uint64_t stream, size_t n, size_t *perm);

/* Lower Cholesky factor of the n x n symmetric matrix c (row-major), in
 * place (upper part zeroed); -1 when c is not positive definite. */
int pv_cholesky(double *c, size_t n);

#endif
