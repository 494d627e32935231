/* The a-posteriori estimators of lib/signal/errest.c on series whose errors
 * are known in closed form: a geometric spectrum's tail beyond the band, an
 * exponential decay's wrap-around, a sampled kink's peak, and the mode
 * resolution table of lib/ground/resolution.c. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "errest.h"
#include "harness.h"
#include "resolution.h"

/* |X(q_n)| = exp(-alpha |q_n|) on q_n = (n - nq/2 + 1/2) dq: the bands beyond
 * the grid are an exact geometric continuation, so the estimate is the tail. */
static void test_qmax_geometric(void)
{
    enum { NQ = 256 };
    double complex X[NQ];
    double dq = 0.05, alpha = 0.9, worst = 0;
    for (int n = 0; n < NQ; n++) X[n] = exp(-alpha * fabs((n - NQ / 2 + 0.5) * dq)) * cexp(I * 0.3 * n);
    double qmax = NQ / 2 * dq, peak = 1.7;
    /* exact: (1/2pi) dq sum over |q| > qmax, both sides */
    double tail = 0;
    for (int n = NQ / 2; n < 1000000; n++) tail += 2 * exp(-alpha * (n + 0.5) * dq);
    tail *= dq / (2 * M_PI) / peak;
    double est = pv_err_qmax(X, NQ, dq, peak);
    worst = fabs(est - tail) / tail;
    CHECK("qmax-geometric-tail-exact", worst < 1e-9, "estimate %.6g, tail %.6g", est, tail);
    (void)qmax;
    /* a spectrum flat to the band's edge: no decay seen, the outer band itself */
    for (int n = 0; n < NQ; n++) X[n] = 1;
    est = pv_err_qmax(X, NQ, dq, peak);
    double outer = 2 * (NQ / 16) * dq / (2 * M_PI) / peak;
    CHECK("qmax-no-decay-outer-band", fabs(est - outer) < 1e-12 * outer, "estimate %.6g, want %.6g", est, outer);
}

/* x = exp(-|t - tc| / tau) centred: the estimate is the decay continued from
 * a tenth of the window in to its edge, edge^2 / mid. */
static void test_window_exponential(void)
{
    enum { N = 2000 };
    static double x[N];
    double tau = 0.08, worst = 0;
    for (int n = 0; n < N; n++) x[n] = exp(-fabs(n - (N - 1) / 2.0) / N / tau);
    double edge = x[(int)ceil(0.025 * N) - 1], mid = x[N / 10 + (int)ceil(0.025 * N) - 1];
    double pk = x[N / 2], want = edge * edge / mid / pk, est = pv_err_window(x, N);
    worst = fabs(est - want) / want;
    CHECK("window-exponential-continued", worst < 1e-12, "estimate %.6g, want %.6g", est, want);
    /* slower decay, larger estimate; a series that does not decay: its edge */
    for (int n = 0; n < N; n++) x[n] = exp(-fabs(n - (N - 1) / 2.0) / N / (2 * tau));
    CHECK("window-slower-decay-larger", pv_err_window(x, N) > est, "%.3g <= %.3g", pv_err_window(x, N), est);
    for (int n = 0; n < N; n++) x[n] = 1 + 0.5 * sin(0.01 * n);
    double flat = pv_err_window(x, N), e0 = 0;
    for (int n = 0; n < (int)ceil(0.025 * N); n++) e0 = fmax(e0, fmax(fabs(x[n]), fabs(x[N - 1 - n])));
    CHECK("window-no-decay-edge", fabs(flat - e0 / 1.5) < 1e-3, "estimate %.4g, edge over peak %.4g", flat, e0 / 1.5);
}

/* A kink 1 - |t - t0| / w sampled at dt = 1: the largest sample misses the
 * peak by f / w (f <= 1/2 the distance to the nearest sample), the estimate
 * is half the steeper drop, 1 / (2 w): a bound, tight when f = 1/2. */
static void test_sampling_kink(void)
{
    enum { N = 400 };
    static double x[N];
    double worst_ratio = 1e9;
    for (int k = 0; k < 7; k++) {
        double t0 = 200.13 + 0.11 * k, w = 30;
        for (int n = 0; n < N; n++) x[n] = fmax(0, 1 - fabs(n - t0) / w);
        double pk = 0;
        for (int n = 0; n < N; n++) pk = fmax(pk, x[n]);
        double err = 1 - pk, est = pv_err_sampling(x, N);
        if (err > 0) worst_ratio = fmin(worst_ratio, est / err);
        CHECK("sampling-kink-estimate", fabs(est - 1 / (2 * w * pk)) < 1e-12, "%.17g", est);
    }
    CHECK("sampling-kink-bounds-the-error", worst_ratio >= 1, "estimate / error down to %.3g", worst_ratio);
    for (int n = 0; n < N; n++) x[n] = n == 123 ? 2.0 : 0.5;
    CHECK("sampling-isolated-peak", fabs(pv_err_sampling(x, N) - 0.375) < 1e-15, "%.17g", pv_err_sampling(x, N));
}

static void test_resolution_table(void)
{
    pv_soil s;
    pv_soil_preset("paper", &s);
    pv_resolution a, b, c;
    double V = 250 / 3.6;
    pv_resolution_for(1e-2, &s, V, 0, 4, &a);
    pv_resolution_for(5e-3, &s, V, 0, 4, &b);
    pv_resolution_for(1e-4, &s, V, 0, 4, &c);
    CHECK("tol-finer-is-finer", a.modes <= b.modes && b.modes <= c.modes && a.accuracy <= c.accuracy &&
              a.window < b.window && b.window < c.window && a.qmax < b.qmax && b.qmax < c.qmax,
          "modes %d %d %d, window %g %g %g, qmax %g %g %g", a.modes, b.modes, c.modes, a.window, b.window,
          c.window, a.qmax, b.qmax, c.qmax);
    double cR = pv_rayleigh_speed(&s), cs = pv_soil_cs(&s);
    /* the paper soil: c_R = 0.955 V_s undrained (docs/PAPER.md) */
    CHECK("rayleigh-speed-paper-soil", fabs(cR / cs - 0.955) < 0.005, "c_R / V_s = %.4f", cR / cs);
    /* a 30 Hz load at 70 km/h: the Doppler band reaches Omega / (c_R - V) */
    pv_resolution h;
    pv_resolution_for(5e-3, &s, 70 / 3.6, 2 * M_PI * 30, 4, &h);
    double qD = 2 * M_PI * 30 / (cR - 70 / 3.6);
    CHECK("harmonic-q-extent-covers-doppler", h.qmax >= 1.2 * qD, "qmax %.3g, Doppler q %.3g", h.qmax, qD);
    CHECK("harmonic-half-modes-resolve-doppler", (h.modes / 2) * M_PI / 4 >= qD && h.modes >= b.modes,
          "%d modes for Doppler q %.3g", h.modes, qD);
    size_t bad = 0;
    for (size_t n = 1; n < 5000; n++) {
        size_t m = pv_smooth_even(n), k = m;
        while (k % 2 == 0) k /= 2;
        while (k % 3 == 0) k /= 3;
        while (k % 5 == 0) k /= 5;
        bad += m < n || m % 2 || k != 1 || m > n + n / 4 + 2;
    }
    CHECK("smooth-even-sizes", bad == 0, "%zu sizes wrong", bad);
}

int main(void)
{
    PVT_SUITE("errest");
    test_qmax_geometric();
    test_window_exponential();
    test_sampling_kink();
    test_resolution_table();
    PVT_END();
}
