/* The standards' frequency weightings (weighting.h); the parameters and their
 * sources are tabulated in docs/ASSESSMENT.md. */
#include "weighting.h"

#include <math.h>
#include <string.h>

static const pv_weighting table[] = {
    /* DIN 4150-2 / DIN 45669-1:2010 5.2.3.2: the KB high pass of velocity,
     * f0 = 5.6 Hz, inside the band limitation of the 1-80 Hz working range:
     * second-order Butterworth pairs at 0.8 f_u = 0.8 Hz and f_o / 0.8 = 100 Hz */
    {"kb", "DIN 4150-2:1999 / DIN 45669-1:2010", PV_WEIGHT_OF_VELOCITY, 0.8, 100.0, 2, 2, 0, 0, 0, 0, 0, 0, 0,
     5.6, 1.0},
    /* DIN 45669-1's band limitation alone: the 1-80 Hz band of a measuring
     * instrument (porovib's choice for the FTA's VdB, docs/ASSESSMENT.md) */
    {"band", "DIN 45669-1:2010 band limitation 1-80 Hz", PV_WEIGHT_OF_VELOCITY, 0.8, 100.0, 2, 2, 0, 0, 0, 0, 0,
     0, 0, 0, 1.0},
    /* the same without band limitation (pvstat before the band limits) */
    {"kb-unlimited", "DIN 4150-2:1999 without band limitation", PV_WEIGHT_OF_VELOCITY, 0, 0, 0, 0, 0, 0, 0, 0,
     0, 0, 0, 5.6, 1.0},
    /* ISO 2631-2:2003 / ISO 8041: W_m, combined axes in buildings, of acceleration */
    {"wm", "ISO 2631-2:2003, ISO 8041:2005 Table", PV_WEIGHT_OF_ACCELERATION, 0.7943, 100.0, 2, 2, 5.684, 5.684,
     0.5, 0, 0, 0, 0, 0, 1.0},
    /* W_m as a weighting of velocity (NS 8176: W_m times s / (2 pi 5.684 Hz),
     * 1 above the a-v transition): the KB form with f0 = 5.684 Hz */
    {"wv", "NS 8176:2017 (W_m converted to velocity)", PV_WEIGHT_OF_VELOCITY, 0.7943, 100.0, 2, 2, 0, 0, 0, 0, 0,
     0, 0, 5.684, 1.0},
    /* BS 6841:1987 / BS 6472-1:2008 / ISO 8041: W_b, vertical, of acceleration */
    {"wb", "BS 6841:1987, BS 6472-1:2008, ISO 8041:2005", PV_WEIGHT_OF_ACCELERATION, 0.4, 100.0, 2, 2, 16.0, 16.0,
     0.55, 2.5, 0.9, 4.0, 0.95, 0, 1.024},
    /* ISO 2631-1:1997 / BS 6472-1:2008: W_d, horizontal, of acceleration */
    {"wd", "ISO 2631-1:1997, BS 6472-1:2008", PV_WEIGHT_OF_ACCELERATION, 0.4, 100.0, 2, 2, 2.0, 2.0, 0.63, 0, 0, 0,
     0, 0, 1.0},
    /* ISO 2631-1:1997: W_k, vertical (seated), of acceleration */
    {"wk", "ISO 2631-1:1997, ISO 8041:2005", PV_WEIGHT_OF_ACCELERATION, 0.4, 100.0, 2, 2, 12.5, 12.5, 0.63, 2.37,
     0.91, 3.35, 0.91, 0, 1.0},
};
#define NW (sizeof table / sizeof table[0])

const pv_weighting *pv_weighting_named(const char *name)
{
    for (size_t i = 0; i < NW; i++)
        if (name && !strcmp(name, table[i].name))
            return &table[i];
    return NULL;
}

const char *pv_weighting_names(void) { return "kb, band, kb-unlimited, wm, wv, wb, wd, wk"; }

/* Butterworth of order n at unit cut-off: 1 / prod_k (x - p_k), poles
 * p_k = exp(i pi (2k + n - 1) / (2n)), x = s/w for the low pass, w/s for the
 * high pass. */
static double complex butterworth(double complex x, int n)
{
    double complex d = 1;
    for (int k = 1; k <= n; k++)
        d *= x - cexp(I * M_PI * (2.0 * k + n - 1) / (2.0 * n));
    return 1 / d;
}

double complex pv_weighting_response(const pv_weighting *w, double f)
{
    if (f == 0)
        return w->n1 > 0 || w->fv > 0 ? 0 : w->K;
    double complex s = I * 2 * M_PI * f, H = w->K;
    if (w->n1 > 0)
        H *= butterworth(2 * M_PI * w->f1 / s, w->n1);
    if (w->n2 > 0)
        H *= butterworth(s / (2 * M_PI * w->f2), w->n2);
    if (w->f3 > 0) {
        double w3 = 2 * M_PI * w->f3, w4 = 2 * M_PI * w->f4;
        H *= (1 + s / w3) / (1 + s / (w->q4 * w4) + (s / w4) * (s / w4));
    }
    if (w->f5 > 0) {
        double w5 = 2 * M_PI * w->f5, w6 = 2 * M_PI * w->f6;
        H *= (s * s + s * w5 / w->q5 + w5 * w5) / (s * s + s * w6 / w->q6 + w6 * w6); /* (w5/w6)^2 at 0, 1 at inf */
    }
    if (w->fv > 0) {
        double complex x = s / (2 * M_PI * w->fv);
        H *= x / (1 + x);
    }
    return H;
}

static double complex of_velocity(double f, const void *ctx)
{
    const pv_weighting *w = ctx;
    double complex H = pv_weighting_response(w, f);
    return w->what == PV_WEIGHT_OF_ACCELERATION ? H * (I * 2 * M_PI * f) : H;
}

void pv_weight_velocity(pv_rfft *fft, const pv_weighting *w, const double *v, double dt, double *out)
{
    pv_rfft_filter_joined(fft, v, dt, of_velocity, w, out);
}
