/* The ground seen through the embankment footprint |y| < a: the half-space
 * transfer functions projected onto the transverse Fourier modes
 * cos(p_m y) (x and z tractions) and sin(p_m y) (y traction), p_m = m pi / a,
 * and the responses at receivers per unit modal traction. docs/THEORY.md
 * ("Projection onto the footprint modes") derives every formula here. */
#ifndef PV_PROJECTION_H
#define PV_PROJECTION_H

#include <complex.h>
#include <math.h>
#include <stddef.h>

#include "footprint.h"
#include "green.h"

typedef struct {
    double a;          /* footprint half-width a_e, m */
    int M;             /* modes m = 0 .. M-1 per component */
    int accuracy;      /* quadrature level: 1 (coarse) .. 4; default 2 */
    double pmax;       /* truncation of the p integrals, 1/m; 0: automatic */
    int pfun;          /* pressure functions of the mixed surface (lib/ground/mixed.h) */
} pv_proj_opts;

/* Quadrature nodes and weights on [0, P] for one (q, w). */
typedef struct {
    size_t n, cap;
    double *p, *w;
    double P;
} pv_quad;

/* Builds Gauss-Legendre panels on [0, P]: widths set by the footprint and
 * receiver oscillations and graded towards the wave numbers where the kernel
 * varies fast (Rayleigh pole, branch points). ymax: largest receiver offset. */
int pv_quad_build(pv_quad *Q, const pv_ground_freq *hf, double q, double ymax,
                  const pv_proj_opts *o, pv_err *err);
void pv_quad_free(pv_quad *Q);

/* Receivers: points (y, z) with z >= 0 below the ground surface. */
typedef struct {
    double y, z;
} pv_receiver;

/* A surface receiver on the footprint (z = 0, |y| <= a) integrates on the
 * footprint's own nodes, where the compliance's G serves it as well. */
static inline int pv_receiver_on_footprint(const pv_receiver *r, double a)
{
    return r->z == 0.0 && fabs(r->y) <= a;
}

/* Number of modal unknowns: 3 M, ordered X_0..X_{M-1}, Y_0..Y_{M-1}, Z_0..Z_{M-1}
 * (Y_0 is identically zero: sin(0 y) = 0). */
static inline size_t pv_proj_size(int M) { return 3 * (size_t)M; }

/* Compliance C[(i,m') * N + (j,m)], N = 3M: the displacement u_i projected on
 * mode m' over the footprint, int_{-a}^{a} u_i(y) psi_{m'}(y) dy, per unit
 * modal traction amplitude T_{jm}. Tails beyond Q->P are added from the
 * kernel's 1/k asymptote. For nhyd hydraulic cases at once (the waves are
 * shared), C holds nhyd blocks of N*N values. */
int pv_project_compliance(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                          const pv_quad *Q, const pv_proj_opts *o, double complex *C, pv_err *err);

/* The same, keeping G(q, p_n, z = 0) of every node n and case h in
 * Gkeep[n * nhyd + h] (Q->n * nhyd entries) for the surface receivers and,
 * if Fhkeep is not NULL, the surface flux of the hydraulic input in
 * Fhkeep[n * nhyd + h] (for the mixed surface). */
int pv_project_compliance_keep(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                               const pv_quad *Q, const pv_proj_opts *o, double complex *C,
                               double complex (*Gkeep)[4][4], double complex *Fhkeep, pv_err *err);

/* Receiver functions R[((r * 4 + i) * N) + (j,m)]: response i in {ux, uy, uz, pf}
 * at receiver r per unit modal traction T_{jm}. */
int pv_project_receivers(const pv_ground_freq *hf, pv_hydraulic hyd, double q, const pv_quad *Q,
                         const pv_proj_opts *o, size_t nr, const pv_receiver *rc,
                         double complex *R, pv_err *err);

/* The same for nhyd cases at once (R holds nhyd blocks of nr * 4 * N values;
 * the waves are shared), reading G at surface receivers that share the
 * footprint nodes from Gkeep as pv_project_compliance_keep left it (NULL:
 * evaluate it). */
int pv_project_receivers_cases(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                               const pv_quad *Q, const pv_proj_opts *o, size_t nr,
                               const pv_receiver *rc, const double complex (*Gkeep)[4][4],
                               double complex *R, pv_err *err);

/* The mixed surface's pressure-function columns on the same nodes (the
 * waves are shared): from case `base` (its drained base), the response i at
 * receiver r per unit coefficient c_k of lib/ground/mixed.h,
 * Rp[(r * 4 + i) * K + k], is accumulated alongside R (NULL: none). */
typedef struct {
    int K, base;
    double complex *Rp;
} pv_receivers_pressure;

/* rq (may be NULL) gives receiver r's nodes as pv_receiver_quad would (Q
 * itself where the footprint's serve); where it or rq[r] is NULL they are
 * built here. */
int pv_project_receivers_pressure(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                                  const pv_quad *Q, const pv_quad *const *rq, const pv_proj_opts *o, size_t nr,
                                  const pv_receiver *rc, const double complex (*Gkeep)[4][4],
                                  const pv_receivers_pressure *rp, double complex *R, pv_err *err);

/* The nodes a receiver integrates on: 1 if the footprint's Q serves it (a
 * surface receiver on the footprint), else 0 with its own panels in Qr (to
 * be freed), -1 on error. */
int pv_receiver_quad(const pv_ground_freq *hf, double q, const pv_quad *Q, const pv_proj_opts *o,
                     const pv_receiver *r, pv_quad *Qr, pv_err *err);

#endif
