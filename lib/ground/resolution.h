/* The resolution a relative accuracy tol asks for (docs/ACCURACY.md): the
 * transverse modes, the p quadrature level, the window and the q extent of
 * pvkernel's grid. The rules are a priori and deliberately simple; the
 * a-posteriori estimates (pvkernel's error.quadrature, pvcouple's .half
 * components, pvifft's error.*) say what a run achieved. */
#ifndef PV_RESOLUTION_H
#define PV_RESOLUTION_H

#include <stddef.h>

#include "soil.h"

#define PV_TOL_MIN 1e-6
#define PV_TOL_MAX 0.1

typedef struct {
    int modes;      /* a power of two >= 0.062 / tol, at least 8 (16 at tol = 5e-3), and for a harmonic load p_{M/2} >= k_Doppler */
    int accuracy;   /* 1 (tol >= 1e-4), 2 (>= 1e-7), 3 */
    double length;  /* metres of track in the window: a 150 m train and the decay on both sides */
    double window;  /* s: length / V plus a decay time for slow (consolidation) tails */
    double qmax;    /* 1/m: the axle layout's spectrum, and a harmonic load's Doppler band */
} pv_resolution;

/* Rayleigh speed of the soil, undrained (Viktorov's approximation), m/s. */
double pv_rayleigh_speed(const pv_soil *s);

/* For tol in [PV_TOL_MIN, PV_TOL_MAX], speed V > 0, load circular frequency
 * Omega and footprint half-width a. */
void pv_resolution_for(double tol, const pv_soil *s, double V, double Omega, double a, pv_resolution *r);

/* The next even grid size >= n whose factors are 2, 3 and 5 only (fast FFTs). */
size_t pv_smooth_even(size_t n);

#endif
