/* Integration and differentiation of sampled records (convert.h). */
#include "convert.h"

#include <complex.h>
#include <math.h>
#include <string.h>

/* The bilinear image of s / (s^2 + sqrt(2) wc s + wc^2), s = K (1 - 1/z)/(1 + 1/z),
 * K = 2/T, wc prewarped so that the digital corner is at fc. */
static void integrator(double dt, double fc, double b[3], double a[3])
{
    double K = 2 / dt, wc = K * tan(M_PI * fc * dt);
    double a0 = K * K + M_SQRT2 * wc * K + wc * wc;
    b[0] = K / a0;
    b[1] = 0;
    b[2] = -K / a0;
    a[0] = 1;
    a[1] = (2 * wc * wc - 2 * K * K) / a0;
    a[2] = (K * K - M_SQRT2 * wc * K + wc * wc) / a0;
}

/* out = p * q (full convolution of centred odd-length stencils, into TAPS). */
static void convolve(const double *p, const double *q, double *out)
{
    double t[PV_CONV_TAPS] = {0};
    for (int i = 0; i < PV_CONV_TAPS; i++)
        for (int j = 0; j < PV_CONV_TAPS; j++) {
            int k = i + j - PV_CONV_LAG;
            if (p[i] != 0 && q[j] != 0 && k >= 0 && k < PV_CONV_TAPS)
                t[k] += p[i] * q[j];
        }
    memcpy(out, t, sizeof t);
}

int pv_conv_init(pv_conv *c, int steps, double rate, double fc, pv_err *err)
{
    memset(c, 0, sizeof *c);
    if (steps < -2 || steps > 2)
        return pv_fail(err, PV_ERR_USAGE, "a conversion of %d steps (at most 2 up or down)", steps);
    if (!(rate > 0) || !isfinite(rate))
        return pv_fail(err, PV_ERR_USAGE, "sample rate %g", rate);
    c->steps = steps;
    c->dt = 1 / rate;
    c->fc = fc;
    if (steps > 0 && !(fc > 0 && fc < rate / 4))
        return pv_fail(err, PV_ERR_USAGE, "highpass=%g Hz: integrating needs 0 < highpass < rate/4 = %g Hz", fc,
                       rate / 4);
    double one[PV_CONV_TAPS] = {0}, step[PV_CONV_TAPS] = {0};
    one[PV_CONV_LAG] = 1;
    memcpy(c->fir, one, sizeof one);
    if (steps > 0) {
        step[PV_CONV_LAG - 1] = step[PV_CONV_LAG + 1] = -1.0 / 12;
        step[PV_CONV_LAG] = 14.0 / 12;
        for (int k = 0; k < steps; k++)
            integrator(c->dt, fc, c->b[k], c->a[k]);
    } else if (steps < 0) {
        double h = 1 / (12 * c->dt);
        step[PV_CONV_LAG - 2] = h;
        step[PV_CONV_LAG - 1] = -8 * h;
        step[PV_CONV_LAG + 1] = 8 * h;
        step[PV_CONV_LAG + 2] = -h;
    }
    for (int k = 0; k < (steps < 0 ? -steps : steps); k++)
        convolve(c->fir, step, c->fir);
    return 0;
}

static double biquads(pv_conv *c, double x)
{
    for (int k = 0; k < c->steps; k++) {
        double y = c->b[k][0] * x + c->z[k][0];
        c->z[k][0] = c->b[k][1] * x - c->a[k][1] * y + c->z[k][1];
        c->z[k][1] = c->b[k][2] * x - c->a[k][2] * y;
        x = y;
    }
    return x;
}

static double stencil(const pv_conv *c)
{
    double s = 0;
    for (int k = 0; k < PV_CONV_TAPS; k++)
        s += c->fir[k] * c->y[k];
    return s;
}

static void push(pv_conv *c, double y)
{
    memmove(c->y, c->y + 1, (PV_CONV_TAPS - 1) * sizeof *c->y);
    c->y[PV_CONV_TAPS - 1] = y;
}

size_t pv_conv_run(pv_conv *c, const double *in, size_t n, size_t stride, double *out, size_t ostride)
{
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        double y = biquads(c, in[i * stride]);
        if (c->nin == 0) /* the start held: the past is the first value */
            for (int k = 0; k < PV_CONV_TAPS; k++)
                c->y[k] = y;
        else
            push(c, y);
        c->nin++;
        if (c->nin > PV_CONV_LAG) {
            out[m++ * ostride] = stencil(c);
            c->nout++;
        }
    }
    return m;
}

size_t pv_conv_flush(pv_conv *c, double *out, size_t ostride)
{
    size_t m = 0;
    if (c->nin == 0)
        return 0;
    /* the window's newest value is sample nin - 1 + held; output n needs it
     * at n + LAG (with fewer inputs than the lag, the start is held too) */
    uint64_t held = 0;
    while (c->nout < c->nin) {
        while (c->nin - 1 + held < c->nout + PV_CONV_LAG) {
            push(c, c->y[PV_CONV_TAPS - 1]);
            held++;
        }
        out[m++ * ostride] = stencil(c);
        c->nout++;
    }
    return m;
}

void pv_conv_response(const pv_conv *c, double f, double *re, double *im)
{
    double w = 2 * M_PI * f * c->dt;
    double complex z1 = cexp(-I * w), h = 1;
    for (int k = 0; k < c->steps; k++)
        h *= (c->b[k][0] + c->b[k][1] * z1 + c->b[k][2] * z1 * z1) / (1 + c->a[k][1] * z1 + c->a[k][2] * z1 * z1);
    double complex s = 0;
    for (int k = 0; k < PV_CONV_TAPS; k++)
        s += c->fir[k] * cexp(I * w * (k - PV_CONV_LAG));
    h *= s;
    *re = creal(h);
    *im = cimag(h);
}
