/* A rigid foundation at the surface of the ground that pvkernel computes
 * (half-space, Biot or elastic, or a layered site): its dynamic stiffness from
 * the same Green's functions, the kinematic averaging of the free field over
 * its footprint, and the inertial transfer of its mass. docs/BUILDING.md.
 *
 * Convention (docs/THEORY.md): fields ~ exp(-i w t), z down, the traction on
 * the ground t_z > 0 pushing down. The compliance is the displacement of the
 * foundation per unit force, C = u / P; a passive ground has Im C >= 0 and so
 * Im K <= 0 for K = 1/C (a dashpot c is K = k - i w c).
 *
 * The compliance is the traction-weighted mean displacement under a trial
 * traction t(x) of unit resultant, C = <t, G t> = (1/4 pi^2) int G(q,p) |T(q,p)|^2
 * dq dp, T the traction's transform. With the rigid disc's static traction
 * 1/(2 pi a sqrt(a^2 - r^2)), T = sin(ka)/(ka) and C is exact at w = 0
 * (4 G a/(1 - nu), 8 G a/(2 - nu)); at w > 0 it is the weighted-compliance
 * estimate, and statically any trial traction gives an upper bound of C
 * (the complementary energy). A rectangle 2a x 2b is taken as the disc of
 * its area (a_eq = sqrt(4 a b / pi)).
 *
 * Kinematic interaction (Iguchi's average, with the same trial traction): the
 * massless foundation follows u* = int t(x, y) u_ff(x, y) dx dy. Along the
 * track a moving constant load's free field is u(x - V t): the average over
 * x in [-a, a] with weight 1/(pi sqrt(a^2 - x^2)) is, per frequency, the
 * factor J0(w a / V); across it (y in [y0 - b, y0 + b]) the same weight is the
 * n-node Gauss-Chebyshev rule y_j = y0 + b cos((2j - 1) pi / (2n)), equal
 * weights, exact for polynomials of degree 2n - 1 in y. */
#ifndef PV_FOUNDATION_H
#define PV_FOUNDATION_H

#include <complex.h>

#include "halfspace.h"

typedef struct {
    double a; /* half-length along the track (x), m; a disc: its radius */
    double b; /* half-width across it (y), m; a disc: b = a */
    int disc; /* 1: a disc of radius a */
    double mass; /* kg */
} pv_foundation;

/* The disc radius the stiffness is computed for. */
double pv_foundation_radius(const pv_foundation *F);

/* Compliances at the frequency of hf (w = 0: static) for hydraulic case hyd:
 * C[0] = u_x / P_x, C[1] = u_y / P_y, C[2] = u_z / P_z (m/N). tol: the
 * quadrature's relative tolerance (1e-6 is plenty). Fails on a non-finite
 * result (an undamped ground puts the Rayleigh pole on the path). */
int pv_foundation_compliance(const pv_ground_freq *hf, pv_hydraulic hyd, const pv_foundation *F, double tol,
                             double complex C[3], pv_err *err);

/* The inertial transfer U / u* = K / (K - w^2 M) = 1 / (1 - w^2 M C). */
static inline double complex pv_foundation_inertial(double complex C, double omega, double mass)
{
    return 1.0 / (1.0 - omega * omega * mass * C);
}

/* The along-track kinematic factor J0(k a), k = w / V the free field's
 * wave number along the track. */
double pv_foundation_passage(double k, double a);

/* The n Gauss-Chebyshev nodes across a footprint of half-width b centred at y0. */
void pv_foundation_nodes(double y0, double b, int n, double *y);

#endif
