#include "errest.h"

#include <math.h>

#include "vibmeasure.h"

/* sum |X| over [i0, i1) of both ends */
static double band(const double complex *X, size_t nq, size_t i0, size_t i1)
{
    double s = 0;
    for (size_t i = i0; i < i1; i++) s += cabs(X[i]) + cabs(X[nq - 1 - i]);
    return s;
}

double pv_err_qmax(const double complex *X, size_t nq, double dq, double peak)
{
    if (!(peak > 0) || nq < 16) return 0;
    size_t b = nq / 16;
    double outer = band(X, nq, 0, b), inner = band(X, nq, b, 2 * b);
    /* the bands beyond continue the decay from the inner band to the outer one */
    double r = inner > 0 ? outer / inner : 1, tail = r < 0.5 ? outer * r / (1 - r) : outer;
    return tail * dq / (2 * M_PI) / peak;
}

/* max |x| over [i0, i1) */
static double maxabs_range(const double *x, size_t i0, size_t i1)
{
    double m = 0;
    for (size_t i = i0; i < i1; i++) m = fmax(m, fabs(x[i]));
    return m;
}

double pv_err_window(const double *x, size_t n)
{
    double pk = maxabs_range(x, 0, n);
    if (!(pk > 0) || n < 40) return 0;
    size_t w = (size_t)ceil(0.025 * (double)n), m = n / 10;
    double edge = fmax(maxabs_range(x, 0, w), maxabs_range(x, n - w, n));
    double mid = fmax(maxabs_range(x, m, m + w), maxabs_range(x, n - m - w, n - m));
    /* what wraps onto the train comes from about a window away: the decay
     * from a tenth of the window to its edge, continued once more */
    double r = mid > 0 ? fmin(1.0, edge / mid) : 1.0;
    return edge * r / pk;
}

double pv_err_sampling(const double *x, size_t n)
{
    if (n < 3) return 0;
    size_t j = pv_argmax_abs(x, n);
    double pk = fabs(x[j]), d = 0;
    if (!(pk > 0)) return 0;
    /* the steeper side: at a kink of slope s the peak lies within dt/2 of a
     * sample, so it is missed by at most s dt / 2 */
    if (j > 0) d = fmax(d, pk - fabs(x[j - 1]));
    if (j + 1 < n) d = fmax(d, pk - fabs(x[j + 1]));
    return d / (2 * pk);
}
