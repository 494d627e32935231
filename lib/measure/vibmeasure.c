/* Vibration measures of velocity histories (vibmeasure.h). */
#include "vibmeasure.h"
#include "rfft_priv.h"
#include "weighting.h"
#include "cnum.h"

#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void pv_running_rms(const double *x, size_t n, double dt, double tau, double *out)
{
    /* m_j = E m_{j-1} + a x_{j-1}^2 + b x_j^2: the exact exponential average
     * of a v^2 that is linear between samples (derivation in TOOLS-chain.md) */
    double h = dt / tau, E = exp(-h);
    double g = -expm1(-h) / h; /* (1 - E) / h, accurate for small h */
    double b = 1 - g, a = g - E;
    double m = 0, prev = 0;
    for (size_t j = 0; j < n; j++) {
        double s = x[j] * x[j];
        if (j > 0)
            m = E * m + a * prev + b * s;
        prev = s;
        out[j] = sqrt(m > 0 ? m : 0);
    }
}

static double complex kb_highpass(double f, const void *ctx)
{
    double f0 = *(const double *)ctx;
    return (I * f / f0) / (1 + I * f / f0);
}

void pv_kb_weight_fft(pv_rfft *w, const double *x, double dt, double f0, double *out)
{
    pv_rfft_filter(w, x, dt, kb_highpass, &f0, out);
}

void pv_kb_weight_time(const double *x, size_t n, double dt, double f0, double *out)
{
    /* y' + w0 y = x' for x linear between samples (ramp invariant), at rest before */
    double w0 = 2 * M_PI * f0, E = exp(-w0 * dt), g = -expm1(-w0 * dt) / (w0 * dt);
    double y = 0, xp = 0;
    for (size_t j = 0; j < n; j++) {
        double xj = x[j];
        y = j == 0 ? xj : E * y + (xj - xp) * g;
        xp = xj;
        out[j] = y;
    }
}

double pv_kbf(pv_rfft *w, const double *v, size_t n, double dt, pv_kb_filter filter, double *out)
{
    if (filter == PV_KB_DIN)
        pv_weight_velocity(w, pv_weighting_named("kb"), v, dt, out);
    else if (filter == PV_KB_FFT)
        pv_kb_weight_fft(w, v, dt, PV_KB_F0, out);
    else
        pv_kb_weight_time(v, n, dt, PV_KB_F0, out);
    pv_running_rms(out, n, dt, PV_TAU_FAST, out);
    double mx = 0;
    for (size_t j = 0; j < n; j++) {
        out[j] /= PV_KB_V0;
        if (out[j] > mx)
            mx = out[j];
    }
    return mx;
}

static const char *const nominal[PV_NBANDS] = {"4",  "5",   "6.3", "8",   "10",  "12.5", "16",
                                               "20", "25",  "31.5", "40",  "50",  "63",   "80",
                                               "100", "125", "160", "200", "250", "315"};

double pv_band_centre(int b) { return pow(10.0, (b + 6) / 10.0); }
double pv_band_lo(int b) { return pow(10.0, (b + 6) / 10.0 - 0.05); }
double pv_band_hi(int b) { return pow(10.0, (b + 6) / 10.0 + 0.05); }
const char *pv_band_nominal(int b) { return b >= 0 && b < PV_NBANDS ? nominal[b] : "?"; }

/* The DFT bins k (>= 1, < nc) of lo <= k df < hi. */
static void band_bins(const pv_rfft *w, double df, double lo, double hi, size_t *k0, size_t *k1)
{
    *k0 = (size_t)ceil(lo / df);
    *k1 = (size_t)ceil(hi / df);
    if (*k0 < 1)
        *k0 = 1;
    if (*k1 > w->nc)
        *k1 = w->nc;
}

/* int x^2 dt of the bins [k0, k1) of X: Parseval, (dt/n) sum |X|^2 over both sides. */
static double bins_energy(const fftw_complex *X, size_t n, double dt, size_t k0, size_t k1)
{
    double e = 0;
    for (size_t k = k0; k < k1; k++)
        e += (2 * k == n ? 1.0 : 2.0) * pv_cabs2(X[k]);
    return e * dt / (double)n;
}

void pv_band_levels(pv_rfft *w, const double *v, size_t n, double dt, double tavg, double tau,
                    double *L, double *scratch)
{
    pv_ends_joined(v, n, w->x);
    fftw_execute(w->fwd);
    memcpy(w->keep, w->X, w->nc * sizeof *w->X);
    double df = 1.0 / ((double)n * dt), fnyq = 0.5 / dt;
    for (int b = 0; b < PV_NBANDS; b++) {
        double lo = pv_band_lo(b), hi = pv_band_hi(b);
        if (hi > fnyq) {
            L[b] = NAN;
            continue;
        }
        size_t k0, k1;
        band_bins(w, df, lo, hi, &k0, &k1);
        double ms;
        if (tavg > 0) {
            ms = bins_energy(w->keep, n, dt, k0, k1) / tavg;
        } else {
            for (size_t k = 0; k < w->nc; k++)
                w->X[k] = k >= k0 && k < k1 ? w->keep[k] : 0;
            fftw_execute(w->inv);
            for (size_t j = 0; j < n; j++)
                scratch[j] = w->x[j] / (double)n;
            pv_running_rms(scratch, n, dt, tau, scratch);
            double mx = 0;
            for (size_t j = 0; j < n; j++)
                if (scratch[j] > mx)
                    mx = scratch[j];
            ms = mx * mx;
        }
        L[b] = ms > 0 ? 10 * log10(ms / (PV_LV_REF * PV_LV_REF)) : -INFINITY;
    }
}

double pv_band_energy(pv_rfft *w, const double *v, size_t n, double dt, double f_lo, double f_hi)
{
    pv_ends_joined(v, n, w->x);
    fftw_execute(w->fwd);
    size_t k0, k1;
    band_bins(w, 1.0 / ((double)n * dt), f_lo, f_hi, &k0, &k1);
    return bins_energy(w->X, n, dt, k0, k1);
}

double pv_sliding_rms_max(const double *x, size_t n, double dt, double win)
{
    size_t m = (size_t)llround(win / dt);
    if (m < 1)
        m = 1;
    /* running sum with compensation against drift over long series */
    double s = 0, c = 0, mx = 0;
    for (size_t j = 0; j < n; j++) {
        double add = x[j] * x[j], y = add - c, t = s + y;
        c = (t - s) - y;
        s = t;
        if (j >= m) {
            double sub = -x[j - m] * x[j - m];
            y = sub - c;
            t = s + y;
            c = (t - s) - y;
            s = t;
        }
        if (s > mx)
            mx = s;
    }
    return sqrt(mx / (double)m);
}

double pv_vdb(const double *v, size_t n, double dt)
{
    double r = pv_sliding_rms_max(v, n, dt, PV_VDB_WINDOW);
    return r > 0 ? 20 * log10(r / PV_VDB_REF) : -INFINITY;
}

size_t pv_argmax_abs(const double *x, size_t n)
{
    /* a NaN wins: a peak must never hide one */
    size_t best = 0;
    for (size_t j = 1; j < n && !isnan(x[best]); j++)
        if (isnan(x[j]) || fabs(x[j]) > fabs(x[best]))
            best = j;
    return best;
}
