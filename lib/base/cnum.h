/* Small complex helpers shared by the half-space and the layer solutions. */
#ifndef PV_CNUM_H
#define PV_CNUM_H

#include <complex.h>
#include <math.h>

/* Vertical decay exponent sqrt(x) with Re >= 0. On the negative real axis (no
 * damping) the limiting-absorption branch, which gives an outgoing wave for
 * the sign of omega (and the same branch for P and S, so gp + gs never cancels). */
static inline double complex pv_decay_root(double complex x, double omega)
{
    if (cimag(x) == 0.0 && creal(x) < 0.0) return -I * copysign(sqrt(-creal(x)), omega);
    return csqrt(x);
}

/* exp(z) - 1 without cancellation for small |z|. */
static inline double complex pv_cexpm1(double complex z)
{
    double x = creal(z), y = cimag(z);
    double s = sin(0.5 * y);
    return (expm1(x) * cos(y) - 2.0 * s * s) + I * (exp(x) * sin(y));
}

#endif
