/* The wave basis of one medium (medium.h), which every ground kind builds
 * its response from: the half-space (halfspace.c) solves its surface on
 * it, the layered site (layered.c) stacks it.
 *
 * For a wave vector of length k the down-going waves ~ exp(i k r - gamma z)
 * are the fast P, slow P and S waves; the basis {S, D1 = P1 - S, D2 = P2 - P1}
 * (a difference column only where its two waves are alike) keeps every
 * entry free of cancellation as k -> infinity or w -> 0 (waves.c). The
 * up-going waves ~ exp(+gamma z) are the mirror images z -> -z of the
 * down-going ones: u_z, sigma_rz and w_z change sign. */
#ifndef PV_WAVES_H
#define PV_WAVES_H

#include <complex.h>

#include "medium.h"

/* Entries of one basis column at its reference depth. */
typedef struct {
    double complex ur, uz, pf, trz, tzz, wz, dpdz;
} pv_wave_column;

typedef struct {
    double complex g[3];               /* gamma: fast P, slow P, S */
    pv_wave_column S, P1, P2, D1, D2;  /* the plain and difference columns */
    double complex dg13, dg21;         /* gamma1 - gamma3, gamma2 - gamma1 */
    double complex dL12;               /* L1^2 - L2^2 = gamma2^2 - gamma1^2 */
    double complex L1, L3;             /* squared wave numbers of fast P and S */
    int bd1, bd2;                      /* basis uses D1 (else P1), D2 (else P2) */
} pv_wave_basis;

/* The basis of medium m (w != 0) at wave number k. */
void pv_wave_basis_build(const pv_medium *m, double k, pv_wave_basis *b);

/* Number of P-SV basis columns: 3 (Biot) or 2 (elastic). */
static inline int pv_wave_count(const pv_medium *m) { return m->elastic ? 2 : 3; }

/* The columns the basis uses: S, then D1 or P1, then D2 or P2 (Biot). */
static inline void pv_wave_basis_columns(const pv_wave_basis *b, const pv_wave_column *col[3])
{
    col[0] = &b->S;
    col[1] = b->bd1 ? &b->D1 : &b->P1;
    col[2] = b->bd2 ? &b->D2 : &b->P2;
}

/* The state (u_r, u_z, p_f, sigma_rz, sigma_zz, w_z) at distance zeta >= 0
 * from the reference depth, along the decay, of every basis column of the
 * down-going set: out[j] for the unit coefficient of column j (n of them). */
void pv_wave_state_columns(const pv_wave_basis *b, int n, double zeta, double complex out[3][6]);

/* The first nrow state rows at distance zeta, differentiated `order` times
 * in zeta (0..2), for basis coefficients x = (x_S, x_D1, x_D2). */
void pv_wave_rows(const pv_wave_basis *b, int n, const double complex x[3], double zeta, int order, int nrow,
                  double complex *out);

#endif
