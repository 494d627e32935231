/* The coupled system condensed on the layer's base (couple.c, docs/THEORY.md
 * 6.5): where the track operator KT is zero (sleeper=mortar, track=none,
 * strip) the top rows of mode m involve only u_top and u_bot of that mode
 * and the contact tractions, so u_top is eliminated mode by mode, 3 x 3 at a
 * time, and the LU works on the rest: u_bot and the mortar's block, n - 3M
 * unknowns instead of n (a third of the flops at M = 64 and less).
 *
 * The layout is couple.c's: n unknowns, column-major A (leading dimension
 * n); u_top of component c, mode m at c M + m (n3 = 3M), u_bot at
 * n3 + c M + m, then the mortar's block whose first nc columns (the contact
 * tractions) are the only others the top rows reach. The top rows' entries
 * in any other column must be zero (the caller's promise: KT = 0). */
#ifndef PV_CONDENSE_H
#define PV_CONDENSE_H

#include <complex.h>
#include <stddef.h>

typedef struct {
    int M;
    size_t n, n3, nR, nc; /* unknowns; 3M; n - 3M; contact columns (from 2 n3) */
    double complex *Z;    /* per mode m: T_m^-1 times its u_bot columns, 3 x 3 at Z + 9 m */
    double complex *Zc;   /* T^-1 times the contact columns (n3 x nc, column-major) */
    double complex *z;    /* T^-1 b_T (n3) */
} pv_condense;

/* Buffers for M modes, n unknowns, nc contact columns; -1 when out of memory. */
int pv_condense_init(pv_condense *cd, int M, size_t n, size_t nc);
void pv_condense_free(pv_condense *cd);

/* S (nR x nR, column-major) and bS: the Schur complement of the top rows,
 * S = A_RR - A_RT T^-1 A_TR, bS = b_R - A_RT T^-1 b_T. Returns 0, or 1 when
 * a mode's 3 x 3 block T_m is singular (then solve the whole system). */
int pv_condense_system(pv_condense *cd, const double complex *A, const double complex *b, double complex *S,
                       double complex *bS);

/* x (n): from the condensed solution xR (nR), u_top = T^-1 (b_T - A_TR xR). */
void pv_condense_back(const pv_condense *cd, const double complex *xR, double complex *x);

/* The componentwise backward error of x for A x = b (n x n, column-major):
 * max_i |r_i| / (sum_j |a_ij| |x_j| + |b_i|) with |.| = |re| + |im|; r and
 * den are work of n each. NaN when a row is zero with its residual. */
double pv_backward_error(const double complex *A, size_t n, const double complex *x, const double complex *b,
                         double complex *r, double *den);

#endif
