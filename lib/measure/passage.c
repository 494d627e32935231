/* Per-passage measures of the national standards (passage.h). */
#include "passage.h"

#include <math.h>
#include <string.h>

#include "weighting.h"

static double max_of(const double *x, size_t n)
{
    double mx = 0;
    for (size_t j = 0; j < n; j++)
        if (x[j] > mx || isnan(x[j]))
            mx = x[j];
    return mx;
}

/* A cycle's share of the sum: 30 s KB_FTi^2, a KB_FTi at or below the floor
 * counted as 0 (and a NaN passed on, never dropped). */
static double takt_share(double kbfti)
{
    return isnan(kbfti) ? NAN : kbfti > PV_TAKT_FLOOR ? PV_TAKT * kbfti * kbfti : 0;
}

static int loud(double x) { return !(x <= PV_TAKT_FLOOR); } /* NaN is loud: it must show */

/* Where the passage is in the record: from its first loud sample to its
 * last, as a measurement that starts before the train and ends after it
 * sees it (pvifft's window holds the passage and its quiet ends; its
 * error.window says when it does not); *span = 0 when nothing is loud. */
static void passage_extent(const double *kbf, size_t n, size_t *start, size_t *span)
{
    size_t first = 0, last = n;
    while (first < n && !loud(kbf[first]))
        first++;
    while (last > first && !loud(kbf[last - 1]))
        last--;
    *start = first;
    *span = last - first;
}

double pv_taktmax_sum(const double *kbf, size_t n, double dt, size_t *ncycles)
{
    size_t m = (size_t)llround(PV_TAKT / dt);
    if (m < 1)
        m = 1;
    /* DIN 4150-2's cycles follow the passage, not the record (docs/ASSESSMENT.md,
     * "The 30 s cycles"): the first starts where the passage starts, whole 30 s
     * cycles follow to its end. Quiet samples never change a cycle's share, so
     * neither the record's length nor where pvifft put the passage in it does. */
    size_t start, span, cycles = 0;
    passage_extent(kbf, n, &start, &span);
    double sum = 0;
    for (size_t lo = 0; lo < span; lo += m) {
        size_t hi = lo + m < span ? lo + m : span;
        double mx = 0;
        for (size_t j = lo; j < hi; j++) {
            double x = kbf[start + j];
            if (x > mx || isnan(x))
                mx = x;
        }
        sum += takt_share(mx);
        cycles++;
    }
    if (ncycles)
        *ncycles = cycles ? cycles : 1; /* a passage below the floor: one cycle of 0 */
    return sum;
}

double pv_vdv(const double *aw, size_t n, double dt)
{
    double s = 0;
    for (size_t j = 0; j < n; j++) {
        double a2 = aw[j] * aw[j];
        s += a2 * a2;
    }
    return pow(s * dt, 0.25);
}

static double weighted_rms_max(pv_rfft *fft, const char *weighting, const double *v, size_t n, double dt,
                               double tau, double *buf)
{
    pv_weight_velocity(fft, pv_weighting_named(weighting), v, dt, buf);
    pv_running_rms(buf, n, dt, tau, buf);
    return max_of(buf, n);
}

void pv_passage_measure(pv_rfft *fft, const double *v, size_t n, double dt, int horizontal, pv_passage *m,
                        double *scratch)
{
    double *buf = scratch, *band_scratch = scratch + n;
    memset(m, 0, sizeof *m);
    m->veffmax = weighted_rms_max(fft, "kb", v, n, dt, PV_TAU_FAST, buf);
    m->kbfmax = m->veffmax / PV_KB_V0;
    for (size_t j = 0; j < n; j++)
        buf[j] /= PV_KB_V0;
    m->kbft2 = pv_taktmax_sum(buf, n, dt, &m->ncycles);
    m->vwmax = weighted_rms_max(fft, "wv", v, n, dt, PV_TAU_SLOW, buf);
    pv_weight_velocity(fft, pv_weighting_named(horizontal ? "wd" : "wb"), v, dt, buf);
    m->vdv = pv_vdv(buf, n, dt);
    pv_weight_velocity(fft, pv_weighting_named("band"), v, dt, buf); /* 1-80 Hz: what an instrument sees */
    m->vdb = pv_vdb(buf, n, dt);
    pv_band_levels(fft, v, n, dt, 0, PV_TAU_SLOW, m->bands, band_scratch);
    for (int b = 0; b < PV_NBANDS; b++)
        m->bands[b] += 20 * log10(PV_LV_REF / PV_VDB_REF);
}

static void worst(double *a, double b)
{
    if (b > *a || isnan(b))
        *a = b;
}

void pv_passage_worst(pv_passage *acc, const pv_passage *m)
{
    worst(&acc->kbfmax, m->kbfmax);
    if (m->kbft2 > acc->kbft2 || isnan(m->kbft2)) {
        acc->kbft2 = m->kbft2;
        acc->ncycles = m->ncycles;
    }
    worst(&acc->veffmax, m->veffmax);
    worst(&acc->vwmax, m->vwmax);
    worst(&acc->vdv, m->vdv);
    worst(&acc->vdb, m->vdb);
    for (int b = 0; b < PV_NBANDS; b++)
        worst(&acc->bands[b], m->bands[b]);
}
