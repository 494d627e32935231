/* Acceleration, velocity and displacement from one another, sample by
 * sample in bounded memory (docs/MEASURED.md, "Integration").
 *
 * Integrating once is the bilinear (trapezoid) image of
 *     H(s) = s / (s^2 + sqrt(2) w_c s + w_c^2) = (1/s) HP(s),
 * 1/s times a second-order Butterworth high pass at f_c (w_c prewarped, so
 * the corner is exact), followed by the zero-phase correction
 * C = (-1, 14, -1)/12, which cancels the trapezoid's (wT/2)/tan(wT/2) to
 * second order: the gain against 1/(iw) HP(iw) is off by less than 2e-3
 * up to a tenth of the rate (1e-3 at 0.08). The high pass keeps an offset or a drift of
 * the sensor out of the integral; it is the only change of the signal
 * besides 1/(iw) (-3 dB at f_c, -0.1 dB at 2.6 f_c, -0.01 dB at 4.6 f_c).
 * Differentiating is the five-point stencil
 *     (x[n-2] - 8 x[n-1] + 8 x[n+1] - x[n+2]) / (12 T),
 * gain (8 sin wT - sin 2wT)/(6 T) against w: off by less than 2.1e-3 up to
 * 0.08 of the rate (5e-3 at a tenth). Two steps (acceleration to displacement and back)
 * cascade them.
 *
 * Every channel, converted or not, passes PV_CONV_LAG samples late (the
 * stencils look ahead), so channels stay aligned; the ends are held: the
 * first PV_CONV_LAG/2 and last samples of a differentiated channel see a
 * constant continuation. */
#ifndef PV_CONVERT_H
#define PV_CONVERT_H

#include <stddef.h>
#include <stdint.h>

#include "pv_common.h"

#define PV_CONV_LAG 4
#define PV_CONV_TAPS (2 * PV_CONV_LAG + 1)

typedef struct {
    int steps;                    /* +1, +2: integrate; -1, -2: differentiate; 0: pass */
    double dt, fc;
    double b[2][3], a[2][3];      /* the integrating biquads (a[.][0] = 1) */
    double z[2][2];               /* their states (transposed direct form II) */
    double fir[PV_CONV_TAPS];     /* applied as sum_k fir[k] y[n + k - LAG] */
    double y[PV_CONV_TAPS];       /* the last TAPS values after the biquads, oldest first */
    uint64_t nin, nout;
} pv_conv;

/* steps as above; rate in Hz; fc the high pass corner (integration only),
 * 0 < fc < rate/4. */
int pv_conv_init(pv_conv *c, int steps, double rate, double fc, pv_err *err);
/* Feeds n samples (in[i * stride]); writes the outputs that are complete
 * (out[j * ostride]) and returns their count (n less the lag at first). */
size_t pv_conv_run(pv_conv *c, const double *in, size_t n, size_t stride, double *out, size_t ostride);
/* The last outputs (the lag's), the record's end held; returns their count. */
size_t pv_conv_flush(pv_conv *c, double *out, size_t ostride);

/* The conversion's exact gain at f (Hz) as a complex number (re, im), for
 * the tests and the docs: the biquads' and the stencil's responses. */
void pv_conv_response(const pv_conv *c, double f, double *re, double *im);

#endif
