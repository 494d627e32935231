/* Payload statistics over the finite elements; NaN and Inf are counted, not
 * mixed into the numbers, so that a single bad value stays visible. */
#include "frame_stats.h"

#include <math.h>
#include <string.h>

void pv_frame_stats(const pv_frame *f, pv_stats *s)
{
    memset(s, 0, sizeof *s);
    s->n = f->count;
    s->min = s->re_min = s->im_min = INFINITY;
    s->max = s->re_max = s->im_max = -INFINITY;
    const double *v = f->data;
    int cplx = f->dtype == PV_C128;
    double sum2 = 0;
    for (uint64_t j = 0; j < f->count; j++) {
        double re = cplx ? v[2 * j] : v[j], im = cplx ? v[2 * j + 1] : 0;
        if (isnan(re) || isnan(im)) {
            s->nan++;
            continue;
        }
        if (isinf(re) || isinf(im)) {
            s->inf++;
            continue;
        }
        double a = cplx ? hypot(re, im) : re;
        s->finite++;
        s->min = fmin(s->min, a);
        s->max = fmax(s->max, a);
        sum2 += a * a;
        s->re_min = fmin(s->re_min, re);
        s->re_max = fmax(s->re_max, re);
        s->im_min = fmin(s->im_min, im);
        s->im_max = fmax(s->im_max, im);
    }
    if (s->finite)
        s->rms = sqrt(sum2 / (double)s->finite);
    else
        s->min = s->max = s->re_min = s->re_max = s->im_min = s->im_max = NAN;
}
