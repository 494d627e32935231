/* lib/record: the integration and differentiation of measured records
 * against their closed forms (the digital filters' own responses, and
 * 1/(iw) times the Butterworth high pass, iw, to the bounds convert.h
 * states), block independence, alignment of converted and unconverted
 * channels, and channel maps and units. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "chanmap.h"
#include "convert.h"
#include "harness.h"

/* x through c in blocks of `block`, flushed: n outputs. */
static double *convert(pv_conv *c, const double *x, size_t n, size_t block)
{
    double *y = calloc(n + PV_CONV_LAG, sizeof *y);
    size_t m = 0;
    for (size_t i = 0; i < n; i += block)
        m += pv_conv_run(c, x + i, i + block < n ? block : n - i, 1, y + m, 1);
    m += pv_conv_flush(c, y + m, 1);
    if (m != n) {
        free(y);
        return NULL;
    }
    return y;
}

/* The steady state of a sine through a conversion against its response:
 * amplitude and phase over the record's last half. */
static double steady_error(int steps, double rate, double fc, double f)
{
    pv_conv c;
    pv_err err;
    if (pv_conv_init(&c, steps, rate, fc, &err))
        return NAN;
    size_t n = (size_t)(rate * 40 / fc); /* 40 corner periods: transients gone */
    double *x = malloc(n * sizeof *x), dt = 1 / rate;
    for (size_t i = 0; i < n; i++)
        x[i] = sin(2 * M_PI * f * (double)i * dt);
    double *y = convert(&c, x, n, 1000);
    double re, im;
    pv_conv_response(&c, f, &re, &im);
    double worst = y ? 0 : NAN, amp = hypot(re, im), ph = atan2(im, re);
    for (size_t i = n / 2; y && i + PV_CONV_LAG < n; i++)
        worst = pvt_max(worst, fabs(y[i] - amp * sin(2 * M_PI * f * (double)i * dt + ph)) / amp);
    free(x);
    free(y);
    return worst;
}

static void test_against_own_response(void)
{
    double worst = 0;
    for (int steps = -2; steps <= 2; steps++)
        for (double f = 3; f <= 100; f *= 1.7)
            worst = pvt_max(worst, steady_error(steps, 1000, 0.5, f));
    CHECK("sine-equals-the-filters-response", worst < 1e-9, "worst relative error %.3g", worst);
}

/* The response against the exact operator the conversion stands for. */
static void test_against_calculus(void)
{
    double rate = 1000, fc = 1, wi = 0, wd = 0, wi2 = 0, whp = 0;
    pv_conv ci, cd, ci2;
    pv_err err;
    int rc = pv_conv_init(&ci, 1, rate, fc, &err) | pv_conv_init(&cd, -1, rate, fc, &err) |
             pv_conv_init(&ci2, 2, rate, fc, &err);
    CHECK("init", rc == 0, "%s", err.msg);
    for (double f = 5; f <= 100; f += 0.5) {
        double w = 2 * M_PI * f, r = f / fc, re, im;
        double complex hp = -r * r / (1 - r * r + I * M_SQRT2 * r); /* (s/wc)^2 / ((s/wc)^2 + sqrt2 s/wc + 1) */
        pv_conv_response(&ci, f, &re, &im);
        wi = pvt_max(wi, cabs((re + I * im) - hp / (I * w)) / cabs(hp / (I * w)));
        pv_conv_response(&ci2, f, &re, &im);
        wi2 = pvt_max(wi2, cabs((re + I * im) - hp * hp / (I * w * I * w)) / cabs(hp * hp / (w * w)));
        pv_conv_response(&cd, f, &re, &im);
        wd = pvt_max(wd, cabs((re + I * im) - I * w) / w);
        if (f >= 4.6 * fc)
            whp = pvt_max(whp, -20 * log10(cabs(hp)));
    }
    /* up to a tenth of the rate: integration 2.5e-3, differentiation 5e-3 (convert.h) */
    CHECK("integration-is-1/iw-times-high-pass", wi < 2.5e-3 && wi > 1e-4, "worst %.3g", wi);
    CHECK("double-integration", wi2 < 5e-3, "worst %.3g", wi2);
    CHECK("differentiation-is-iw", wd < 5e-3 && wd > 1e-3, "worst %.3g", wd);
    CHECK("high-pass-0.01dB-above-4.6fc", whp < 0.0101, "%.4f dB", whp);
    double re, im;
    pv_conv_response(&ci, fc, &re, &im);
    double corner = hypot(re, im) * 2 * M_PI * fc;
    CHECK("corner-is-3dB-down", fabs(corner - M_SQRT1_2) < 2e-4, "|H| w at fc: %.6f", corner);
    pv_conv_response(&ci, 0, &re, &im);
    CHECK("no-dc-through-the-integral", hypot(re, im) < 1e-12, "|H(0)| = %.3g", hypot(re, im));
}

static void test_blocks_and_alignment(void)
{
    enum { N = 5000 };
    double *x = malloc(N * sizeof *x);
    for (size_t i = 0; i < N; i++)
        x[i] = sin(0.01 * (double)i * (double)i) + 0.3 * cos(0.7 * (double)i);
    pv_conv a, b, p;
    pv_err err;
    pv_conv_init(&a, 1, 500, 2, &err);
    pv_conv_init(&b, 1, 500, 2, &err);
    pv_conv_init(&p, 0, 500, 2, &err);
    double *ya = convert(&a, x, N, 1), *yb = convert(&b, x, N, 4096), *yp = convert(&p, x, N, 3);
    CHECK("block-size-does-not-matter", ya && yb && !memcmp(ya, yb, N * sizeof *ya), "outputs differ");
    CHECK("pass-through-is-exact-and-aligned", yp && !memcmp(yp, x, N * sizeof *x), "outputs differ");
    /* fewer samples than the lag: still one output per input */
    pv_conv_init(&a, -1, 500, 2, &err);
    double *ys = convert(&a, x, 3, 2);
    CHECK("short-input-one-output-each", ys != NULL, "count differs");
    free(ys);
    free(x);
    free(ya);
    free(yb);
    free(yp);
    CHECK("refuses-highpass-above-rate/4", pv_conv_init(&a, 1, 500, 200, &err) == -1 && strstr(err.msg, "highpass"),
          "%s", err.msg);
}

/* A passage-like burst differentiated and integrated back keeps its energy
 * (the high pass's gain at 25 fc is 1 - 1e-6); sample by sample it is
 * shifted by the high pass's phase lead, sqrt(2) fc/f rad = 0.057 rad at
 * 25 fc, which the comparison against the burst shifted by it checks. */
static void test_round_trip(void)
{
    enum { N = 8000 };
    double rate = 1000, *v = malloc(N * sizeof *v);
    for (size_t i = 0; i < N; i++) {
        double t = (double)i / rate - 4;
        v[i] = exp(-t * t / 0.5) * sin(2 * M_PI * 25 * t);
    }
    pv_conv d, in;
    pv_err err;
    pv_conv_init(&d, -1, rate, 1, &err);
    pv_conv_init(&in, 1, rate, 1, &err);
    double *a = convert(&d, v, N, 700), *back = a ? convert(&in, a, N, 700) : NULL;
    double worst = back ? 0 : NAN, e0 = 0, e1 = 0, lead = atan2(M_SQRT2 * 25, 25 * 25 - 1);
    for (size_t i = 0; back && i < N; i++) {
        double t = (double)i / rate - 4;
        double shifted = exp(-t * t / 0.5) * sin(2 * M_PI * 25 * t + lead);
        worst = pvt_max(worst, fabs(back[i] - shifted));
        e0 += v[i] * v[i];
        e1 += back[i] * back[i];
    }
    CHECK("differentiate-then-integrate-returns-the-burst", worst < 3e-3 * pvt_maxabs(v, N), "worst %.3g", worst);
    CHECK("round-trip-keeps-the-energy", fabs(e1 / e0 - 1) < 2e-3, "energy ratio %.6f", e1 / e0);
    free(v);
    free(a);
    free(back);
}

static void test_maps(void)
{
    pv_map_entry e[PV_MAP_MAX];
    size_t n;
    pv_err err;
    int rc = pv_map_parse("HHZ:vz@y16:z0,HHN:ay@y16:z0,3:pf@y8.5:z2", NULL, e, &n, &err);
    CHECK("map-parses", rc == 0 && n == 3 && !strcmp(e[1].channel, "HHN") && !strcmp(e[1].comp, "ay") &&
          e[1].comp_order == 2 && e[2].y == 8.5 && e[2].z == 2 && e[2].comp_order == 3, "%s", err.msg);
    static const struct { const char *text, *why; } bad[] = {
        {"HHZ:vw@y1:z0", "not one of"}, {"HHZ:vz", "names no receiver"}, {"HHZ:vz@y1", "not y<Y>:z<Z>"},
        {"HHZ:vz@y1:z0,HHN:vz@y1.0:z0", "twice"}, {"HHZ:vz@y1:z0,HHZ:vy@y1:z0", "channel HHZ twice"},
        {":vz@y1:z0", "not channel"}, {"", "empty"}, {",,,", "names no channel"}, {"HHZ:vz@y1:z0x", "not y<Y>"},
        {"HHZ:vzz@y1:z0", "not one of"}, {"HHZ:vz@ynan:z0", "not y<Y>"},
    };
    int worst = 0;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err.msg[0] = '\0';
        if (pv_map_parse(bad[i].text, NULL, e, &n, &err) != -1 || !strstr(err.msg, bad[i].why)) {
            printf("# map '%s': %s\n", bad[i].text, err.msg);
            worst = 1;
        }
    }
    CHECK("map-refusals-say-why", worst == 0, "a bad map was accepted or said something else");
    int order;
    double si;
    CHECK("units", !pv_unit_lookup("g", &order, &si) && order == 2 && si == 9.80665 && !pv_unit_lookup("mm/s", &order,
          &si) && order == 1 && si == 1e-3 && pv_unit_lookup("furlong", &order, &si) == -1, "unit table");
}

int main(void)
{
    PVT_SUITE("record");
    test_against_own_response();
    test_against_calculus();
    test_blocks_and_alignment();
    test_round_trip();
    test_maps();
    PVT_END();
}
