/* The floor resonator and the storeys (bldfloor.h). */
#include "bldfloor.h"

#include <math.h>

double complex pv_floor_transfer(double f0, double zeta, double f)
{
    double w0 = 2 * M_PI * f0, w = 2 * M_PI * f;
    double complex d = 2.0 * I * zeta * w0 * w;
    return (w0 * w0 - d) / (w0 * w0 - w * w - d);
}

double pv_floor_band_db(double f0, double zeta, double lo, double hi)
{
    /* midpoint rule in ln f, fine enough to resolve a peak of relative
     * width 2 zeta inside a band of relative width 0.23 */
    int n = 256;
    double s = 0, r = log(hi / lo);
    for (int i = 0; i < n; i++) {
        double f = lo * exp(r * (i + 0.5) / n), h = cabs(pv_floor_transfer(f0, zeta, f));
        s += h * h * f; /* |H|^2 df, df = f d ln f */
    }
    return 10 * log10(s * r / n / (hi - lo));
}

double pv_storey_db(int k, double db_low, double db_high)
{
    int low = k < 5 ? k : 5;
    return low * db_low + (k > 5 ? (k - 5) * db_high : 0);
}
