/* From wave-number samples of a moving load's response to time histories at
 * a fixed receiver (x = 0), with one FFTW plan reused for every series.
 *
 * For samples L(q_n) on the uniform grid q_n = q0 + n dq (n < nq) of a load
 * with time factor exp(-i Omega t) moving at V, the receiver sees
 *   c(t) = exp(-i Omega t) (1 / 2 pi) sum_n L(q_n) (-i w_n)^k exp(-i q_n V t) dq,
 * w_n = Omega + q_n V, k = 0 (displacement), 1 (velocity), 2 (acceleration).
 * Times t_j = t0 + j dt, j < N, with N = nq * pad and dt = 2 pi / (N dq V):
 * the window is T = N dt = 2 pi / (dq V) whatever the padding (zeros in q
 * refine dt only). With q_n V t_j = q0 V t_j + n dq V t0 + 2 pi n j / N the
 * sum is one forward DFT of L_n exp(-i n dq V t0) times exp(-i q0 V t_j).
 * On the half-shifted grid q0 = -(nq - 1) dq / 2 the result is
 * anti-periodic: c(t + T) = -c(t) (docs/TOOLS-chain.md). */
#ifndef PV_TIMESERIES_H
#define PV_TIMESERIES_H

#include <complex.h>
#include <stddef.h>

#include "pv_common.h"

typedef struct pv_ifft pv_ifft;

/* nq >= 1 samples, pad >= 1, dq > 0, V > 0; t0: the first time. */
pv_ifft *pv_ifft_new(size_t nq, size_t pad, double q0, double dq, double V, double t0,
                     pv_err *err);
void pv_ifft_free(pv_ifft *p);
size_t pv_ifft_len(const pv_ifft *p); /* N */
double pv_ifft_dt(const pv_ifft *p);
double pv_ifft_window(const pv_ifft *p); /* T */
double pv_ifft_t(const pv_ifft *p, size_t j);

/* One series: L[n * stride] for n < nq, derivative order k (0..2), load
 * frequency Omega. Writes N complex values to out. */
void pv_ifft_apply(pv_ifft *p, const double complex *L, size_t stride, double Omega, int k,
                   double complex *out);

/* max |x| over the first and last frac of the samples, divided by max |x|
 * over all (0 for an all-zero series). */
double pv_edge_ratio(const double *x, size_t n, double frac);

#endif
