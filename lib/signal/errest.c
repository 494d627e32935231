#include "errest.h"

#include <math.h>

static double peak_abs(const double *x, size_t n, size_t step)
{
    double m = 0;
    for (size_t i = 0; i < n; i += step) m = fmax(m, fabs(x[i]));
    return m;
}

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

static double maxabs_range(const double *x, size_t i0, size_t i1)
{
    double m = 0;
    for (size_t i = i0; i < i1; i++) m = fmax(m, fabs(x[i]));
    return m;
}

double pv_err_window(const double *x, size_t n)
{
    double pk = peak_abs(x, n, 1);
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
    double all = peak_abs(x, n, 1);
    if (!(all > 0) || n < 4) return 0;
    /* both phases of every other sample: the worse one */
    double half = fmin(peak_abs(x, n, 2), peak_abs(x + 1, n - 1, 2));
    return (all - half) / all;
}

double pv_err_weighted(const double complex *X, size_t nq, const double *e, size_t stride)
{
    double num = 0, den = 0;
    for (size_t n = 0; n < nq; n++) {
        double w = cabs(X[n]);
        num += w * e[n * stride];
        den += w;
    }
    return den > 0 ? num / den : 0;
}
