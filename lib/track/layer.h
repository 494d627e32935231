/* Embankment layer: dynamic stiffness of a finite elastic layer, mode by mode.
 *
 * Convention (binding, docs/THEORY.md): fields ~ exp(i(q x - w t)), z positive
 * downward. The embankment occupies -d < z < 0 (top z = -d under the
 * sleepers, base z = 0 on the ground) and |y| < a_e. Hysteretic damping:
 * mu* = mu (1 - 2 i delta sgn w), lambda* likewise (sgn 0 = 0).
 *
 * Transverse mode m, p_m = m pi / a_e:
 *   u = U(z) cos(p_m y),  v = V(z) sin(p_m y),  w = W(z) cos(p_m y),
 * so v = 0, du/dy = 0, dw/dy = 0 at |y| = a_e hold for every mode. On
 * horizontal planes sigma_xz ~ cos, sigma_yz ~ sin, sigma_zz ~ cos; their
 * amplitudes are Sxz, Syz, Szz.
 *
 * K relates the modal tractions APPLIED TO THE LAYER at its faces to the face
 * displacements,  [t_top; t_bot] = K [u_top; u_bot]  with u = (U, V, W) at
 * z = -d (indices 0..2) and z = 0 (indices 3..5), t_top = -S(-d) (outward
 * normal -z: a downward push on the top is t_top,z > 0), t_bot = +S(0).
 *
 * Properties (derived in layer.c, checked in tests/unit/test_layer.c):
 *   - with s = (i, 1, 1, i, 1, 1), K_jl s_l / s_j is complex symmetric
 *     (reciprocity): K_xy = -K_yx, K_xz = -K_zx, all other pairs symmetric;
 *   - K(-q, -w) = conj K(q, w);  K(-q, w) = P K(q, w) P, P = diag(-1,1,1,-1,1,1);
 *   - for real q, w > 0: Im(u^H K u) <= 0 (dissipated power -w/2 Im(u^H K u)
 *     per unit area of each y-averaged mode is >= 0), = 0 without damping;
 *   - m = 0 (p_m = 0): the physical v vanishes; the V rows/columns are the
 *     plane-wave (SH) values for p = 0 and callers drop them.
 * K is finite at w = 0 for every k = |(q, p_m)|: the static layer, undamped
 * because sgn 0 = 0 (with delta > 0, K jumps at w = 0 by the factor
 * 1 - 2 i delta; w -> 0+ is the static layer with the damped moduli). At
 * k = 0, w = 0 it is (1/d) [[E, -E], [-E, E]], E = diag(mu, mu, lambda + 2 mu).
 * Its only poles are the clamped-layer resonances of an undamped layer (an
 * exact hit fails with PV_ERR_RUNTIME). Stable for any k d (no growing
 * exponentials) and down to w = 0; see layer.c for the formulation. */
#ifndef PV_LAYER_H
#define PV_LAYER_H

#include <complex.h>

#include "pv_common.h"

typedef struct {
    double lambda, mu; /* Lame moduli, Pa */
    double rho;        /* density, kg/m^3 */
    double delta;      /* hysteretic damping ratio, 0 <= delta <= 1 */
    double d;          /* height, m */
} pv_layer;

/* Refuses NaN/infinite values, mu <= 0, a non-positive bulk modulus
 * (3 lambda + 2 mu <= 0, i.e. nu outside (-1, 1/2)), rho <= 0, d <= 0,
 * delta outside [0, 1]. */
int pv_layer_check(const pv_layer *L, pv_err *err);

/* From the shear modulus (or Young's modulus) and Poisson's ratio:
 * lambda = 2 mu nu / (1 - 2 nu), mu = E / (2 (1 + nu)). nu in (-1, 1/2). */
int pv_layer_from_mu_nu(double mu, double nu, double rho, double delta, double d, pv_layer *L,
                        pv_err *err);
int pv_layer_from_E_nu(double E, double nu, double rho, double delta, double d, pv_layer *L,
                       pv_err *err);

/* The paper's Table 3 embankment: mu = 5.4 MPa, nu = 0.3, rho = 1800,
 * delta = 0.03, d = 0.5 m (lambda = 8.1 MPa). */
pv_layer pv_layer_table3(void);

/* Indices into K and the face vectors. */
enum { PV_LAYER_TOP = 0, PV_LAYER_BOT = 3 };

/* 6x6 modal dynamic stiffness for wave number q, transverse wave number pm
 * and frequency omega (rad/s). Any finite q, pm, omega; fails at an exact
 * resonance or on bad input. */
int pv_layer_stiffness(const pv_layer *L, double q, double pm, double omega,
                       double complex K[6][6], pv_err *err);

/* State (U, V, W, Sxz, Syz, Szz) at depth z in [-d, 0] for the face
 * displacements u_top (z = -d) and u_bot (z = 0). */
int pv_layer_field(const pv_layer *L, double q, double pm, double omega,
                   const double complex u_top[3], const double complex u_bot[3], double z,
                   double complex state[6], pv_err *err);

/* d^order/dz^order (order 0, 1 or 2) of that state, from the analytic
 * derivatives of the basis functions (residual checks, strain output). */
int pv_layer_field_deriv(const pv_layer *L, double q, double pm, double omega,
                         const double complex u_top[3], const double complex u_bot[3], double z,
                         int order, double complex state[6], pv_err *err);

#endif
