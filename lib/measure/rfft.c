/* The FFT workspace and its filters (rfft.h). */
#include "rfft_priv.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

pv_rfft *pv_rfft_new(size_t n, pv_err *err)
{
    if (n < 2 || n > ((size_t)1 << 28)) {
        pv_fail(err, PV_ERR_USAGE, "series of %zu samples cannot be transformed", n);
        return NULL;
    }
    pv_rfft *w = calloc(1, sizeof *w);
    if (!w) {
        pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        return NULL;
    }
    w->n = n;
    w->nc = n / 2 + 1;
    w->x = fftw_malloc(n * sizeof *w->x);
    w->X = fftw_malloc(w->nc * sizeof *w->X);
    w->keep = fftw_malloc(w->nc * sizeof *w->keep);
    if (w->x && w->X && w->keep) {
        w->fwd = fftw_plan_dft_r2c_1d((int)n, w->x, w->X, FFTW_ESTIMATE);
        w->inv = fftw_plan_dft_c2r_1d((int)n, w->X, w->x, FFTW_ESTIMATE);
    }
    if (!w->fwd || !w->inv) {
        pv_rfft_free(w);
        pv_fail(err, PV_ERR_RUNTIME, "out of memory for FFTs of %zu samples", n);
        return NULL;
    }
    return w;
}

void pv_rfft_free(pv_rfft *w)
{
    if (!w)
        return;
    if (w->fwd)
        fftw_destroy_plan(w->fwd);
    if (w->inv)
        fftw_destroy_plan(w->inv);
    fftw_free(w->x);
    fftw_free(w->X);
    fftw_free(w->keep);
    free(w);
}

void pv_ends_joined(const double *x, size_t n, double *out)
{
    memmove(out, x, n * sizeof *x);
    if (n < 3)
        return;
    /* a continuous record's wrap is a step like the others; only a jump
     * larger than twice every step inside is a cut tail, and is removed
     * (beyond the ends' mean slope) */
    double wrap = x[0] - x[n - 1], big = 0;
    for (size_t j = 1; j < n; j++)
        big = fmax(big, fabs(x[j] - x[j - 1]));
    if (!(fabs(wrap) > 2 * big))
        return;
    double D = wrap - 0.5 * ((x[1] - x[0]) + (x[n - 1] - x[n - 2]));
    for (size_t j = 0; j < n; j++)
        out[j] += D * ((double)j / (double)(n - 1) - 0.5);
}

static void filter_spectrum(pv_rfft *w, double dt, pv_response_fn H, const void *ctx, double *out)
{
    size_t n = w->n;
    fftw_execute(w->fwd);
    for (size_t k = 0; k < w->nc; k++) {
        double f = (double)k / ((double)n * dt);
        double complex h = H(f, ctx); /* exp(+i w t) in FFTW's inverse */
        if (2 * k == n)
            h = cabs(h); /* the Nyquist bin of a real signal stays real */
        w->X[k] *= h;
    }
    fftw_execute(w->inv);
    for (size_t j = 0; j < n; j++)
        out[j] = w->x[j] / (double)n;
}

void pv_rfft_filter(pv_rfft *w, const double *x, double dt, pv_response_fn H, const void *ctx, double *out)
{
    memcpy(w->x, x, w->n * sizeof *x);
    filter_spectrum(w, dt, H, ctx, out);
}

void pv_rfft_filter_joined(pv_rfft *w, const double *x, double dt, pv_response_fn H, const void *ctx, double *out)
{
    pv_ends_joined(x, w->n, w->x);
    filter_spectrum(w, dt, H, ctx, out);
}
