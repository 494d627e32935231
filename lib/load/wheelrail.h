/* Dynamic wheel-rail forces from roughness (docs/ROUGHNESS.md).
 *
 * Convention: time factor exp(-i Omega t) (pvifft's), displacements positive
 * downward, a contact force F_k positive in compression (down on the rail,
 * up on the wheel). Per axle k (both wheels together):
 *   rail under axle k:  u_k = sum_l A_kl F_l, A_kl the track's moving
 *                       receptance from axle l to axle k;
 *   wheel:              w_k = -a_w F_k, a_w = 1 / (K_s(Omega) - M_u Omega^2),
 *                       K_s the primary suspension to the bogie's share:
 *                       (k1 - i Omega c1) (-M_b Omega^2) / (k1 - i Omega c1 - M_b Omega^2);
 *   contact:            F_k / k_H = w_k - u_k + r_k (r: the roughness, a
 *                       bump up positive, under wheel k);
 * so that (A + (a_w + 1/k_H) I) F = r. A harmonic roughness r(x) = R
 * exp(-i kappa x), kappa = Omega / V, is r_k = R exp(i Omega pos_k / V)
 * under axle k (pos_k behind the first axle). */
#ifndef PV_WHEELRAIL_H
#define PV_WHEELRAIL_H

#include <complex.h>
#include <stddef.h>

#include "pv_common.h"

typedef struct {
    double unsprung; /* M_u, kg per axle */
    double k1, c1;   /* primary suspension per axle, N/m and N s/m (k1 = 0: none) */
    double bogie;    /* M_b, kg: the bogie's share per axle above it */
    double kH;       /* contact stiffness per axle, N/m (0: rigid contact) */
} pv_vehicle;

/* The vehicle of a train preset by the train's name (ice3, thalys, tgv,
 * x2000, paper5, single; docs/TRAINS.md gives the sources and which values
 * are estimates): unsprung mass, primary suspension and the bogie's share
 * per axle, the contact stiffness left 0 (Hertz). *source says where the
 * numbers come from. -1 for a name without one. */
int pv_vehicle_preset(const char *train, pv_vehicle *v, const char **source);

/* a_w(Omega) (m/N); Omega != 0. */
double complex pv_wheel_receptance(const pv_vehicle *v, double Omega);

/* The linearised Hertz stiffness of one wheel on the rail under the static
 * wheel load P (N): k = 3 P^(1/3) / (2 G), G = 4.57e-8 R^-0.149 m/N^(2/3)
 * (R the wheel radius, m; Jenkins et al. 1974, Thompson 2009). */
double pv_hertz_stiffness(double P, double R);

/* F (n complex) from (A + (a_w + 1/k_H) I) F = r, A n x n column-major
 * (A[k + n l] = A_kl); A is not changed. A singular system is an error. */
int pv_wheelrail_forces(size_t n, const double complex *A, const pv_vehicle *v, double Omega,
                        const double complex *r, double complex *F, pv_err *err);

/* The track's moving receptances between n axles at pos (m behind the
 * first), from the rail's u_z per unit axle load H_i on the uniform grid
 * q_i = q0 + i dq, i < nq: A_kl = A(pos_k - pos_l) into A[k + n l],
 * A(xi) = (dq / 2pi) sum_i H_i exp(-i q_i xi) (cross = 0: A_kk alone, the
 * others 0). A depends on the distance alone, and a train repeats its
 * distances (equal cars): each distinct |xi| (within PV_RECEPTANCE_XI_TOL,
 * a phase of 1e-9 q_max) is summed once, for +xi and -xi together. The
 * phase factors come from the recurrence exp(-i q_i xi) = exp(-i q_(i-1) xi)
 * exp(-i dq xi), restarted from cexp every 64 steps (each term within about
 * 1e-14 of the direct one). progress(done, total, ctx) (may be NULL) after
 * each distance. -1 on out of memory. */
#define PV_RECEPTANCE_XI_TOL 1e-9 /* m */
typedef void (*pv_progress_fn)(size_t done, size_t total, void *ctx);
int pv_receptances(size_t n, const double *pos, int cross, long nq, double q0, double dq, const double complex *H,
                   double complex *A, pv_progress_fn progress, void *ctx, pv_err *err);
/* The number of distinct distances |pos_k - pos_l| that pv_receptances sums (0 included). */
size_t pv_receptance_distances(size_t n, const double *pos, int cross);

/* x = M^-1 b for an n x n column-major complex matrix M (overwritten by its
 * LU factors; partial pivoting); b becomes x. -1 if M is singular. */
int pv_csolve(size_t n, double complex *M, double complex *b);

#endif
