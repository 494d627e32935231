/* The functions on the embankment's footprint |y| < a, by which the ground
 * is projected (projection.h) and the mixed surface's pore pressure is
 * written (mixed.h), and their transforms in p: below both, so that neither
 * needs the other for them. */
#ifndef PV_FOOTPRINT_H
#define PV_FOOTPRINT_H

#include <complex.h>

/* f_m(p) and i g_m(p) (real) for m = 0 .. M-1 at once (one sin(p a)). */
void pv_mode_transforms(int M, double a, double p, double *f, double *ig);

/* Footprint transforms of the mode functions (for tests and pvcouple):
 * f_m(p) = int cos(p_m y) e^{-ipy} dy, g_m(p) = int sin(p_m y) e^{-ipy} dy over |y| < a. */
double pv_mode_f(int m, double a, double p);
double complex pv_mode_g(int m, double a, double p);

/* phi_k(y) (zero outside |y| < a). */
double pv_pressure_function(int k, double a, double y);

/* Transforms phi_k^(p) = int phi_k(y) e^{-ipy} dy = (-1)^k pi a (2k + 1) J_{2k+1}(pa) / (pa)
 * for k = 0 .. K-1 at once (real and even in p). */
void pv_pressure_transforms(int K, double a, double p, double *phi);

/* Gram matrix entry int phi_k phi_k' dy, in closed form. */
double pv_pressure_gram(int k, int k2, double a);

#endif
