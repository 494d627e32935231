/* Frequency weightings of the vibration standards (docs/ASSESSMENT.md), as
 * the analogue transfer functions those standards define, H(s) with
 * s = i 2 pi f, applied to a velocity history in the frequency domain (exact
 * for pvifft's periodic, band-limited histories).
 *
 * One form covers them all (ISO 2631-1 Annex A, ISO 8041):
 *   H = K Hh Hl Ht Hs [Hv]
 *   Hh, Hl: band limitation, Butterworth high pass at f1 and low pass at f2
 *           of orders n1, n2 (0: none);
 *   Ht: the a-v transition (1 + s/w3) / (1 + s/(Q4 w4) + (s/w4)^2) (f3 = 0: none);
 *   Hs: the upward step (s^2 + s w5/Q5 + w5^2) / (s^2 + s w6/Q6 + w6^2),
 *       (w5/w6)^2 at low frequencies, 1 at high (f5 = 0: none);
 *   Hv: for a velocity weighting (DIN 4150-2's KB, NS 8176's W_v), the high
 *       pass (s/wv) / (1 + s/wv) (fv = 0: none).
 * A weighting is of acceleration or of velocity (what): the weighted signal
 * of a velocity history v is W(s) s V (m/s^2) or W(s) V (m/s). */
#ifndef PV_WEIGHTING_H
#define PV_WEIGHTING_H

#include <complex.h>

#include "rfft.h"

typedef enum { PV_WEIGHT_OF_VELOCITY, PV_WEIGHT_OF_ACCELERATION } pv_weight_of;

typedef struct {
    const char *name, *source;
    pv_weight_of what;
    double f1, f2;
    int n1, n2;
    double f3, f4, q4;
    double f5, q5, f6, q6;
    double fv;
    double K;
} pv_weighting;

/* The standards' weightings by name (kb, band, kb-unlimited, wm, wv, wb, wd, wk);
 * NULL if unknown. pv_weighting_names lists them. */
const pv_weighting *pv_weighting_named(const char *name);
const char *pv_weighting_names(void);

/* W at frequency f (Hz) of the quantity the weighting is defined on. */
double complex pv_weighting_response(const pv_weighting *w, double f);

/* Weighted signal of a velocity history v (n samples at dt, periodic): W(s) V
 * or W(s) s V, into out (may equal v). */
void pv_weight_velocity(pv_rfft *fft, const pv_weighting *w, const double *v, double dt, double *out);

#endif
