#include "resolution.h"

#include <math.h>

double pv_rayleigh_speed(const pv_soil *s)
{
    double cs = pv_soil_cs(s), cp = pv_soil_cp_undrained(s);
    double nu = (cp * cp - 2 * cs * cs) / (2 * (cp * cp - cs * cs));
    return 1.0 / creal(pv_rayleigh_from_s(1.0 / cs, nu)); /* slowness to slowness */
}

void pv_resolution_for(double tol, const pv_soil *s, double V, double Omega, double a, pv_resolution *r)
{
    tol = fmin(PV_TOL_MAX, fmax(PV_TOL_MIN, tol));
    /* decades of accuracy beyond 10 %: 1.5 at tol = 3e-3 */
    double dec = log10(0.1 / tol);
    /* measured on the paper's cases (docs/ACCURACY.md): the mortar form's
     * peak ground velocity converges like 1/M, 2.7e-3 from the limit at 16
     * modes; the modes may take up to 70 % of tol (a power of two, so that
     * the half-modes estimate compares like with like) */
    r->modes = 8;
    while (r->modes < 1024 && 0.7 * tol * r->modes < 16 * 2.7e-3) r->modes *= 2;
    r->accuracy = tol >= 1e-4 ? 1 : tol >= 1e-7 ? 2 : 3;
    /* the wake behind a train near the Rayleigh speed decays slowly: the
     * wrap-around estimate at 250 km/h is 1.7e-3 with 100 m of decay on each
     * side, 1e-4 with 370 m; the window gets a quarter of tol */
    r->length = 150.0 + 130.0 * pow(5.1e-3 / tol, 0.8);
    r->window = r->length / V + 0.25 * dec;
    /* the axle loads' spectrum: |q| < 9.6 1/m carries all but 1e-4 of the
     * Figure 5 peak; a harmonic load's response gathers where its Doppler
     * lines w = Omega + q V meet the Rayleigh wave, |q| = |Omega| / |V -+ c_R| */
    double cR = pv_rayleigh_speed(s);
    double kD = fabs(Omega) / fmax(fabs(V - cR), 0.1 * cR);
    r->qmax = fmax(6.0 + 3.0 * dec, 1.25 * kD);
    /* a harmonic load's response gathers at the Rayleigh wave number |q| = kD
     * of its Doppler band, and across the footprint too: the half-modes
     * solve must resolve it as well, p_{M/2} >= kD */
    if (Omega != 0)
        while (r->modes < 1024 && (r->modes / 2) * M_PI / a < kD) r->modes *= 2;
}

size_t pv_smooth_even(size_t n)
{
    if (n < 2) n = 2;
    for (size_t m = n + (n & 1);; m += 2) {
        size_t k = m;
        while (k % 2 == 0) k /= 2;
        while (k % 3 == 0) k /= 3;
        while (k % 5 == 0) k /= 5;
        if (k == 1) return m;
    }
}
