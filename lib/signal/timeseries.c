/* Wave-number samples to receiver time histories with FFTW (timeseries.h). */
#include "timeseries.h"

#include <complex.h>
#include <fftw3.h>
#include <math.h>
#include <stdlib.h>

/* exp(2 pi i c), with c reduced to [-1/2, 1/2] first */
static double complex cis_cycles(double c)
{
    c -= nearbyint(c);
    double ph = 2 * M_PI * c;
    return cos(ph) + I * sin(ph);
}

struct pv_ifft {
    size_t nq, N;
    double q0, dq, V, t0, dt;
    double a; /* q0 / dq, snapped to the half-integer of pvkernel's grid */
    fftw_complex *buf;
    double complex *shift; /* exp(-i n dq V t0), n < nq */
    double complex *rot;   /* exp(-i q0 V t_j), j < N */
    fftw_plan plan;
};

pv_ifft *pv_ifft_new(size_t nq, size_t pad, double q0, double dq, double V, double t0,
                     pv_err *err)
{
    if (nq < 1 || pad < 1 || !(dq > 0) || !(V > 0) || !isfinite(q0) || !isfinite(t0) ||
        !isfinite(dq) || !isfinite(V)) {
        pv_fail(err, PV_ERR_USAGE, "bad transform size or grid (nq=%zu pad=%zu dq=%g V=%g)", nq,
                pad, dq, V);
        return NULL;
    }
    if (nq > ((size_t)1 << 28) / pad) {
        pv_fail(err, PV_ERR_USAGE, "transform of %zu x %zu samples is too long", nq, pad);
        return NULL;
    }
    pv_ifft *p = calloc(1, sizeof *p);
    if (!p) {
        pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        return NULL;
    }
    p->nq = nq;
    p->N = nq * pad;
    p->q0 = q0;
    p->dq = dq;
    p->V = V;
    p->t0 = t0;
    p->dt = 2 * M_PI / ((double)p->N * dq * V);
    p->buf = fftw_malloc(p->N * sizeof *p->buf);
    p->shift = malloc(nq * sizeof *p->shift);
    p->rot = malloc(p->N * sizeof *p->rot);
    if (!p->buf || !p->shift || !p->rot) {
        pv_ifft_free(p);
        pv_fail(err, PV_ERR_RUNTIME, "out of memory for a transform of %zu samples", nq * pad);
        return NULL;
    }
    /* Phases in cycles, reduced before they become radians: with r = t0 / T
     * and a = q0 / dq, n dq V t0 = 2 pi n r and q0 V t_j = 2 pi a (r + j / N).
     * On pvkernel's grid (2a an integer) and for t0 = -T/2 (r = -1/2) every
     * phase is then exact, so a constant load's history is real to round-off. */
    double T = 2 * M_PI / (dq * V), r = t0 / T, a = q0 / dq, m2 = 2 * a;
    for (size_t n = 0; n < nq; n++)
        p->shift[n] = cis_cycles(-(double)n * r);
    int exact = fabs(m2 - nearbyint(m2)) < 1e-9 && fabs(m2) < 1e15;
    long long m = exact ? llround(m2) : 0, twoN = 2 * (long long)p->N;
    if (exact)
        p->a = 0.5 * (double)m; /* q_n = (n + a) dq: exactly symmetric about 0 */
    else
        p->a = a;
    double ar = p->a * r;
    for (size_t j = 0; j < p->N; j++) {
        double c;
        if (exact) {
            long long k = (m % twoN) * (long long)(j % (size_t)twoN) % twoN;
            c = ar - floor(ar) + (double)k / (double)twoN;
        } else {
            c = a * ((double)j / (double)p->N);
            c = c - floor(c) + ar - floor(ar);
        }
        p->rot[j] = cis_cycles(-c);
    }
    p->plan = fftw_plan_dft_1d((int)p->N, p->buf, p->buf, FFTW_FORWARD, FFTW_ESTIMATE);
    if (!p->plan) {
        pv_ifft_free(p);
        pv_fail(err, PV_ERR_RUNTIME, "FFTW could not plan a transform of %zu samples", nq * pad);
        return NULL;
    }
    return p;
}

void pv_ifft_free(pv_ifft *p)
{
    if (!p)
        return;
    if (p->plan)
        fftw_destroy_plan(p->plan);
    fftw_free(p->buf);
    free(p->shift);
    free(p->rot);
    free(p);
}

size_t pv_ifft_len(const pv_ifft *p) { return p->N; }
double pv_ifft_dt(const pv_ifft *p) { return p->dt; }
double pv_ifft_window(const pv_ifft *p) { return 2 * M_PI / (p->dq * p->V); }
double pv_ifft_t(const pv_ifft *p, size_t j) { return p->t0 + (double)j * p->dt; }

void pv_ifft_apply(pv_ifft *p, const double complex *L, size_t stride, double Omega, int k,
                   double complex *out)
{
    for (size_t n = 0; n < p->nq; n++) {
        double complex v = L[n * stride] * p->shift[n];
        if (k > 0) {
            double w = Omega + ((double)n + p->a) * p->dq * p->V;
            double complex m = -I * w;
            v *= k == 1 ? m : m * m;
        }
        p->buf[n] = v;
    }
    for (size_t n = p->nq; n < p->N; n++)
        p->buf[n] = 0;
    fftw_execute(p->plan);
    double scale = p->dq / (2 * M_PI);
    for (size_t j = 0; j < p->N; j++) {
        double complex v = scale * p->buf[j] * p->rot[j];
        if (Omega != 0)
            v *= cis_cycles(-Omega * pv_ifft_t(p, j) / (2 * M_PI));
        out[j] = v;
    }
}

double pv_edge_ratio(const double *x, size_t n, double frac)
{
    double all = 0, edge = 0;
    size_t m = (size_t)ceil(frac * (double)n);
    if (m < 1)
        m = 1;
    for (size_t j = 0; j < n; j++) {
        double a = fabs(x[j]);
        if (a > all)
            all = a;
        if ((j < m || j + m >= n) && a > edge)
            edge = a;
    }
    return all > 0 ? edge / all : 0.0;
}
