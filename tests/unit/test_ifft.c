/* The wave-number to time transform (timeseries.h) against closed forms:
 * Gaussian H (exact to round-off), exp(-|q| L) (convergence as dq shrinks),
 * reality of constant-load histories, velocities, a harmonic load, padding
 * and the quasi-static symmetry. Measured numbers are printed as INFO lines. */
#include <stdlib.h>

#include "harness.h"
#include "timeseries.h"

static double grid_q(size_t nq, double dq, size_t n) { return ((double)n - 0.5 * (double)nq + 0.5) * dq; }

/* max |c(t_j) - want(t_j)| / max |want| over the window */
typedef double complex (*closed)(double t, const double *par);

static double complex gauss_t(double t, const double *p)
{
    /* H = exp(-(q - qc)^2 s^2/2): u = exp(-i (Omega + qc V) t) exp(-V^2 t^2/(2 s^2)) / (s sqrt(2 pi)) */
    double V = p[0], s = p[1], qc = p[2], Om = p[3];
    return cexp(-I * (Om + qc * V) * t) * exp(-V * V * t * t / (2 * s * s)) / (s * sqrt(2 * M_PI));
}

static double complex gauss_v(double t, const double *p)
{
    double V = p[0], s = p[1];
    return -V * V * t / (s * s) * gauss_t(t, p);
}

static double complex lorentz_t(double t, const double *p)
{
    double V = p[0], L = p[1];
    return (L / M_PI) / (L * L + V * V * t * t);
}

static double run(size_t nq, size_t pad, double dq, double V, double Om, int k, double complex (*H)(double, const double *),
                  const double *hp, closed want, const double *wp, double *imag_resid)
{
    double complex *L = malloc(nq * sizeof *L), *out = malloc(nq * pad * sizeof *out);
    for (size_t n = 0; n < nq; n++)
        L[n] = H(grid_q(nq, dq, n), hp);
    pv_err err;
    double T = 2 * M_PI / (dq * V);
    pv_ifft *p = pv_ifft_new(nq, pad, grid_q(nq, dq, 0), dq, V, -T / 2, &err);
    pv_ifft_apply(p, L, 1, Om, k, out);
    double e = 0, mx = 0, im = 0, ab = 0;
    for (size_t j = 0; j < pv_ifft_len(p); j++) {
        double complex w = want(pv_ifft_t(p, j), wp);
        e = pvt_max(e, cabs(out[j] - w));
        mx = pvt_max(mx, cabs(w));
        im = pvt_max(im, fabs(cimag(out[j])));
        ab = pvt_max(ab, cabs(out[j]));
    }
    if (imag_resid)
        *imag_resid = im / ab;
    pv_ifft_free(p);
    free(L);
    free(out);
    return e / mx;
}

static double complex H_gauss(double q, const double *p)
{
    double d = (q - p[0]) * p[1];
    return exp(-0.5 * d * d);
}

static double complex H_lorentz(double q, const double *p) { return exp(-fabs(q) * p[0]); }

int main(void)
{
    PVT_SUITE("ifft");
    double V = 50, T = 8, dq = 2 * M_PI / (V * T), s = 2;
    size_t nq = 512; /* |q| <= 4 1/m: exp(-32) at the ends */
    double hp[2] = {0, s}, wp[4] = {V, s, 0, 0}, im;
    double e = run(nq, 1, dq, V, 0, 0, H_gauss, hp, gauss_t, wp, &im);
    CHECK("gauss-closed-form", e < 1e-12, "rel err %.3g", e);
    printf("INFO ifft/gauss: rel err %.3g, imag residue %.3g\n", e, im);
    CHECK("constant-load-real", im < 1e-14, "imag residue %.3g", im);
    e = run(nq, 4, dq, V, 0, 0, H_gauss, hp, gauss_t, wp, &im);
    CHECK("gauss-padded", e < 1e-12 && im < 1e-14, "rel err %.3g, imag %.3g", e, im);
    e = run(nq, 2, dq, V, 0, 1, H_gauss, hp, gauss_v, wp, &im);
    CHECK("gauss-velocity", e < 1e-12 && im < 1e-13, "rel err %.3g, imag %.3g", e, im);
    printf("INFO ifft/gauss-velocity: rel err %.3g, imag residue %.3g\n", e, im);

    /* a harmonic load on a narrow band around qc: the closed form is complex */
    double qc = 1.1, Om = 2 * M_PI * 7;
    double hp2[2] = {qc, s}, wp2[4] = {V, s, qc, Om};
    e = run(1024, 1, dq, V, Om, 0, H_gauss, hp2, gauss_t, wp2, NULL);
    CHECK("harmonic-closed-form", e < 1e-12, "rel err %.3g", e);

    /* exp(-|q| L): u = (L/pi) / (L^2 + V^2 t^2); errors from the wrap-around and
     * the midpoint rule at the kink are O(dq^2): halving dq divides them by 4 */
    double Lh = 1.0, hl[1] = {Lh}, wl[2] = {V, Lh}, prev = 0, ratio[3] = {0};
    double errs[4];
    for (int i = 0; i < 4; i++) {
        double Ti = 4.0 * (1 << i), dqi = 2 * M_PI / (V * Ti);
        size_t nqi = (size_t)(2 * 40 / dqi); /* |q| <= 40: exp(-40) */
        nqi += nqi & 1;
        errs[i] = run(nqi, 1, dqi, V, 0, 0, H_lorentz, hl, lorentz_t, wl, &im);
        if (i)
            ratio[i - 1] = prev / errs[i];
        prev = errs[i];
        printf("INFO ifft/lorentz: T=%g s dq=%.4g nq=%zu rel err %.3e imag %.2g\n", Ti, dqi, nqi, errs[i], im);
    }
    CHECK("lorentz-converges", errs[3] < 1e-4 && ratio[0] > 3.5 && ratio[1] > 3.5 && ratio[2] > 3.5 &&
                                   ratio[0] < 4.5 && ratio[1] < 4.5 && ratio[2] < 4.5,
          "errors %.3g %.3g %.3g %.3g", errs[0], errs[1], errs[2], errs[3]);

    /* quasi-static symmetry: an even real H gives u(t) = u(-t), and t_{N-j} = -t_j */
    {
        size_t n = 256, N = 512;
        double complex *L = malloc(n * sizeof *L), *out = malloc(N * sizeof *out);
        for (size_t i = 0; i < n; i++)
            L[i] = 1 / (1 + pow(grid_q(n, dq, i), 2));
        pv_err err;
        pv_ifft *p = pv_ifft_new(n, 2, grid_q(n, dq, 0), dq, V, -T / 2, &err);
        pv_ifft_apply(p, L, 1, 0, 0, out);
        double asym = 0, mx = 0;
        for (size_t j = 1; j < N; j++) {
            asym = pvt_max(asym, fabs(creal(out[j]) - creal(out[N - j])));
            mx = pvt_max(mx, fabs(creal(out[j])));
        }
        CHECK("even-H-symmetric", asym < 1e-13 * mx, "asymmetry %.3g of %.3g", asym, mx);
        CHECK_CLOSE("t-axis", pv_ifft_t(p, N / 2), 0.0, 0, 1e-15);
        CHECK_CLOSE("dt", pv_ifft_dt(p), T / (double)N, 1e-15, 0);
        CHECK_CLOSE("window", pv_ifft_window(p), T, 1e-15, 0);
        /* the half-shifted grid makes the periodic extension anti-periodic */
        pv_ifft_free(p);
        p = pv_ifft_new(n, 1, grid_q(n, dq, 0), dq, V, 0.0, &err);
        double complex *o2 = malloc(n * sizeof *o2);
        pv_ifft_apply(p, L, 1, 0, 0, o2);
        pv_ifft_free(p);
        p = pv_ifft_new(n, 1, grid_q(n, dq, 0), dq, V, T, &err);
        double complex *o3 = malloc(n * sizeof *o3);
        pv_ifft_apply(p, L, 1, 0, 0, o3);
        double anti = 0;
        for (size_t j = 0; j < n; j++)
            anti = pvt_max(anti, cabs(o3[j] + o2[j]));
        CHECK("anti-periodic", anti < 1e-12 * cabs(o2[0]), "|c(t+T) + c(t)| = %.3g", anti);
        pv_ifft_free(p);
        free(o2);
        free(o3);
        free(L);
        free(out);
    }
    pv_err err;
    CHECK("bad-grid", pv_ifft_new(8, 1, 0, 0, V, 0, &err) == NULL && err.cls == PV_ERR_USAGE, "%s", err.msg);
    double x[10] = {0, 0, 1, 5, 1, 0, 0, 0, 0, 0.5};
    CHECK_CLOSE("edge-ratio", pv_edge_ratio(x, 10, 0.1), 0.1, 1e-15, 0);
    PVT_END();
}
