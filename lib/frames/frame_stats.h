/* Summary statistics of a frame's payload, for inspection (pvinfo). */
#ifndef PV_FRAME_STATS_H
#define PV_FRAME_STATS_H

#include "frame.h"

typedef struct {
    uint64_t n;       /* elements */
    uint64_t nan;     /* elements with a NaN (either part for complex) */
    uint64_t inf;     /* elements with an infinity and no NaN */
    uint64_t finite;  /* the rest: the statistics below are over these */
    double min, max;  /* of the value, or of |z| for complex */
    double rms;       /* sqrt(mean of value^2 or |z|^2) */
    double re_min, re_max, im_min, im_max; /* complex only */
} pv_stats;

void pv_frame_stats(const pv_frame *f, pv_stats *s);

#endif
