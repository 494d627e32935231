/* The measures vibration engineers report for a train passage, computed from
 * a velocity history v(t) sampled at dt (docs/TOOLS-chain.md, pvstat):
 *
 * - running rms, exponential time weighting (ISO 8041 / DIN 45669 'F':
 *   tau = 0.125 s): v_tau(t)^2 = (1/tau) int_-inf^t v(s)^2 exp(-(t-s)/tau) ds,
 *   the history at rest before its first sample; exact for a v^2 that is
 *   piecewise linear between samples;
 * - KB_F(t) (DIN 4150-2, DIN 45669-1): v weighted by the first-order high
 *   pass H(f) = (i f/f0) / (1 + i f/f0), |H| = 1/sqrt(1 + (f0/f)^2),
 *   f0 = 5.6 Hz, then the running rms with tau = 0.125 s, divided by
 *   v0 = 1 mm/s; KB_Fmax is its maximum. The filter is applied in the
 *   frequency domain (exact for a periodic, band-limited history such as
 *   pvifft's) or, optionally, in the time domain (exact for a piecewise
 *   linear history);
 * - one-third-octave band velocity levels, bands 4 .. 315 Hz (base-10 centres
 *   10^(m/10), edges 10^(+-1/20) around them, ideal bands cut from the DFT),
 *   L = 20 lg(v_rms / 1e-9 m/s) (ISO 1683), v_rms either the maximum running
 *   rms (tau) of the band signal or the rms over an averaging time;
 * - VdB (FTA): 20 lg(v_rms,1s / 2.54e-8 m/s), v_rms,1s the largest rms over a
 *   sliding 1 s rectangular window. */
#ifndef PV_VIBMEASURE_H
#define PV_VIBMEASURE_H

#include <complex.h>
#include <stddef.h>

#include "pv_common.h"
#include "rfft.h"

#define PV_TAU_FAST 0.125 /* s */
#define PV_KB_F0 5.6      /* Hz */
#define PV_KB_V0 1e-3     /* m/s */
#define PV_LV_REF 1e-9    /* m/s, ISO 1683 */
#define PV_VDB_REF 2.54e-8 /* m/s (1 micro-inch/s), FTA */
#define PV_VDB_WINDOW 1.0  /* s */
#define PV_NBANDS 20       /* one-third octaves 4 .. 315 Hz */

/* Running rms with time constant tau (s); out may equal x. */
void pv_running_rms(const double *x, size_t n, double dt, double tau, double *out);

/* KB weighting (the high pass above, corner f0 Hz) of x into out (may equal x). */
void pv_kb_weight_fft(pv_rfft *w, const double *x, double dt, double f0, double *out);
void pv_kb_weight_time(const double *x, size_t n, double dt, double f0, double *out);

/* How KB_F weights: DIN 45669-1's band limitation and the KB high pass in
 * the frequency domain (the standard's KB, weighting.h "kb"), the high pass
 * alone in the frequency domain, or the high pass alone in the time domain. */
typedef enum { PV_KB_TIME, PV_KB_FFT, PV_KB_DIN } pv_kb_filter;

/* KB_F(t) of a velocity (m/s) into out. Returns KB_Fmax. */
double pv_kbf(pv_rfft *w, const double *v, size_t n, double dt, pv_kb_filter filter, double *out);

/* Band centres: exact (10^(m/10), m = 6..25) and nominal ("4" .. "315"). */
double pv_band_centre(int b);
double pv_band_lo(int b);
double pv_band_hi(int b);
const char *pv_band_nominal(int b);

/* Band levels (dB re 1e-9 m/s) of v into L[PV_NBANDS]. tavg > 0: rms over
 * tavg s (energy of the band / tavg); tavg <= 0: maximum running rms with
 * time constant tau of the band-passed signal. scratch: n doubles. A band
 * without energy gives -inf; a band above the Nyquist frequency NaN. */
void pv_band_levels(pv_rfft *w, const double *v, size_t n, double dt, double tavg, double tau,
                    double *L, double *scratch);

/* int v^2 dt of the band f_lo <= f < f_hi of the record (ends joined), from its DFT. */
double pv_band_energy(pv_rfft *w, const double *v, size_t n, double dt, double f_lo, double f_hi);

/* Largest rms over a sliding window of win seconds (zeros before the first sample). */
double pv_sliding_rms_max(const double *x, size_t n, double dt, double win);
double pv_vdb(const double *v, size_t n, double dt); /* dB re 2.54e-8 m/s */

/* Index of max |x| (0 for n = 0); the first NaN if there is one. */
size_t pv_argmax_abs(const double *x, size_t n);

#endif
