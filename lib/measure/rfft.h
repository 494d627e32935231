/* A real-signal FFT workspace for periodic series of one length, and the
 * filters the measures (vibmeasure.h) and the standards' weightings
 * (weighting.h) apply with it: the machinery both use, below both. */
#ifndef PV_RFFT_H
#define PV_RFFT_H

#include <complex.h>
#include <stddef.h>

#include "pv_common.h"

/* A real-signal FFT workspace for series of one length (state in a struct,
 * plans made once). */
typedef struct pv_rfft pv_rfft;
pv_rfft *pv_rfft_new(size_t n, pv_err *err);
void pv_rfft_free(pv_rfft *w);

/* out = the periodic series x filtered by H(f) (Hz; H for exp(+i 2 pi f t),
 * a causal filter's H(s) at s = i 2 pi f); out may equal x. */
typedef double complex (*pv_response_fn)(double f, const void *ctx);
void pv_rfft_filter(pv_rfft *w, const double *x, double dt, pv_response_fn H, const void *ctx, double *out);

/* A record's ends joined: the periodic extension of a window that cuts a
 * slowly decaying tail (the quasi-static bowl under hysteretic damping
 * decays as 1/x) jumps at the wrap, and the jump's 1/f spectrum would fill
 * every band. A wrap step larger than twice every step inside the record is
 * such a jump: out = x plus the ramp that removes it (beyond the ends' mean
 * slope); any other record is copied unchanged. out may equal x. */
void pv_ends_joined(const double *x, size_t n, double *out);
/* pv_rfft_filter of the record with its ends joined: the standards'
 * weightings (weighting.h) and the band levels filter this way. */
void pv_rfft_filter_joined(pv_rfft *w, const double *x, double dt, pv_response_fn H, const void *ctx, double *out);

#endif
