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

static double takt_share(double kbfti) { return kbfti > PV_TAKT_FLOOR ? PV_TAKT * kbfti * kbfti : 0; }

double pv_taktmax_sum(const double *kbf, size_t n, double dt, size_t *ncycles)
{
    size_t m = (size_t)llround(PV_TAKT / dt);
    if (m < 1)
        m = 1;
    if (n <= m) { /* the passage fits in one cycle */
        if (ncycles)
            *ncycles = 1;
        return takt_share(max_of(kbf, n));
    }
    /* a measurement's cycles fall where the clock puts them: take the
     * placement (1 s steps) that gives the largest sum, the conservative one */
    size_t step = (size_t)llround(1.0 / dt), best_cycles = 0;
    if (step < 1)
        step = 1;
    double best = -1;
    for (size_t phase = 0; phase < m; phase += step) {
        double sum = 0;
        size_t cycles = 0;
        for (size_t lo = 0, hi = phase ? phase : m; lo < n; lo = hi, hi += m) {
            sum += takt_share(max_of(kbf + lo, (hi < n ? hi : n) - lo));
            cycles++;
        }
        if (sum > best) {
            best = sum;
            best_cycles = cycles;
        }
    }
    if (ncycles)
        *ncycles = best_cycles;
    return best;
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
