/* The mixed hydraulic surface: drained (p_f = 0) beside the embankment
 * footprint, and on it |y| < a an unknown surface pore pressure
 *   P_s(y) = sum_k c_k phi_k(y),  phi_k(y) = sqrt(1 - s^2) U_2k(s),  s = y / a,
 * (U: Chebyshev polynomials of the second kind; the square root is the edge
 * behaviour of a sealed strip on a drained surface, P_s ~ sqrt(a - |y|))
 * held by the leakage law iw w_z = chi P_s imposed in the Galerkin sense:
 *   int (F(y) - chi P_s(y)) phi_k(y) dy = 0,  k < K,
 * F = i w w_z(0) the upward relative flux velocity (chi = 0: a sealed
 * footprint; chi -> infinity: the drained surface). P_s enters the drained
 * half-space through its hydraulic input column. Since the pressure unknowns
 * act on the ground alone (the embankment sees total tractions), they are
 * condensed here, per q: the mixed case's compliance and receiver functions
 * have the shapes of every other case's, and pvcouple solves it unchanged.
 * docs/THEORY.md ("The mixed surface") derives every formula. */
#ifndef PV_MIXED_H
#define PV_MIXED_H

#include <complex.h>
#include <stddef.h>

#include "projection.h"

#define PV_PFUN_MAX 64 /* pressure functions: an upper bound on K */

/* The blocks of the extended ground system for one q, on the drained base:
 *   Ctp[(i,m') * K + k] = int u_i psi_m' dy per unit c_k        (N x K)
 *   Cft[k * N + (j,m)]  = int F phi_k dy per unit modal traction (K x N)
 *   Cfp[k * K + k']     = int F phi_k dy per unit c_k'          (K x K)
 *   Rp[(r * 4 + i) * K + k] = response i at receiver r per unit c_k (nr * 4 x K)
 * (N = 3M; Rp may be NULL when nr = 0). */
typedef struct {
    int K;
    size_t N, nr;
    double complex *Ctp, *Cft, *Cfp, *Rp;
} pv_mixed_blocks;

int pv_mixed_blocks_new(pv_mixed_blocks *B, int M, int K, size_t nr, pv_err *err);
void pv_mixed_blocks_free(pv_mixed_blocks *B);

/* The drained base's G and hydraulic-input flux at the footprint's nodes,
 * as pv_project_compliance_keep keeps them: node n at [n * stride + index]. */
typedef struct {
    const double complex (*G)[4][4];
    const double complex *Fh;
    int stride, index;
} pv_mixed_nodes;

/* Fills B's compliance blocks for one q; kept (may be NULL: evaluated
 * here) serves the footprint's nodes. B's receiver columns Rp come from
 * pv_project_receivers_pressure (projection.h) on the receivers' nodes. */
int pv_mixed_project(const pv_ground_freq *hf, double q, const pv_quad *Q, const pv_proj_opts *o,
                     const pv_mixed_nodes *kept, pv_mixed_blocks *B, pv_err *err);

/* On the surface the pore pressure is P_s itself (0 off the footprint): the
 * p_f rows of the surface receivers' Rp in closed form. */
void pv_mixed_surface_pressure(pv_mixed_blocks *B, double a, const pv_receiver *rc);

/* Condenses the pressure unknowns with the law's conductance chi:
 * c = -(Cfp - chi Gram)^-1 Cft T, so C <- C - Ctp X and R <- R - Rp X with
 * X = (Cfp - chi Gram)^-1 Cft. On entry C (N x N) and R (nr * 4 x N, or
 * NULL) hold the drained base's functions. B's Cft is overwritten. */
int pv_mixed_condense(pv_mixed_blocks *B, double a, double chi, double q, double complex *C,
                      double complex *R, pv_err *err);

#endif
