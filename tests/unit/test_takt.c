/* DIN 4150-2's 30 s cycles follow the passage (docs/ASSESSMENT.md, "The 30 s
 * cycles"): the same KB_F(t) passage in records of any length, at any place
 * in them (around the end of the periodic record too), gives the same sum
 * and cycle count; a passage shorter than 30 s is one cycle (Annex D). */
#include <string.h>

#include "harness.h"
#include "passage.h"

/* A passage at t0 in a record of n samples: a 0.05 background, a 5 s
 * stretch at 0.8 (peak 1.2 for 0.5 s in its middle) and, with two = 1, a
 * second stretch of 0.4 that starts 33 s later (the passage spans two
 * cycles: 38 s from its start to its end). */
static void passage(double *k, size_t n, double dt, double t0, int two)
{
    for (size_t j = 0; j < n; j++) {
        double t = (double)j * dt - t0;
        k[j] = 0.05;
        if (t >= 0 && t < 5) k[j] = (t > 2.25 && t < 2.75) ? 1.2 : 0.8;
        if (two && t >= 33 && t < 38) k[j] = 0.4;
    }
}

int main(void)
{
    PVT_SUITE("takt");
    const double dt = 0.01;
    static const double lengths[] = {8, 29.99, 30, 30.01, 31, 47.3, 64, 100, 300};
    static const double starts[] = {0.5, 1.2, 13.37, 24.99};
    double *k = malloc((size_t)(300 / dt + 10) * sizeof *k);
    /* one short passage: one cycle, 30 x 1.2^2, wherever it is */
    for (size_t i = 0; i < sizeof lengths / sizeof lengths[0]; i++)
        for (size_t s = 0; s < sizeof starts / sizeof starts[0]; s++) {
            size_t n = (size_t)llround(lengths[i] / dt), nc = 0;
            double t0 = fmod(starts[s], lengths[i] - 5);
            passage(k, n, dt, t0, 0);
            double sum = pv_taktmax_sum(k, n, dt, &nc);
            char name[64];
            snprintf(name, sizeof name, "short/%gs-at-%gs", lengths[i], starts[s]);
            CHECK(name, fabs(sum - 30 * 1.44) < 1e-12 && nc == 1, "sum %.6g (want %.6g), %zu cycles", sum, 30 * 1.44, nc);
        }
    /* a 38 s passage: two cycles, 30 (1.2^2 + 0.4^2), in records that hold it */
    for (size_t i = 4; i < sizeof lengths / sizeof lengths[0]; i++)
        for (size_t s = 0; s < sizeof starts / sizeof starts[0]; s++) {
            if (lengths[i] < 40 || starts[s] + 38 > lengths[i]) continue;
            size_t n = (size_t)llround(lengths[i] / dt), nc = 0;
            passage(k, n, dt, starts[s], 1);
            double sum = pv_taktmax_sum(k, n, dt, &nc), want = 30 * (1.44 + 0.16);
            char name[64];
            snprintf(name, sizeof name, "long/%gs-at-%gs", lengths[i], starts[s]);
            CHECK(name, fabs(sum - want) < 1e-12 && nc == 2, "sum %.6g (want %.6g), %zu cycles", sum, want, nc);
        }
    /* nothing above the floor: 0 over one cycle; a NaN is not dropped */
    {
        size_t n = 5000, nc = 0;
        for (size_t j = 0; j < n; j++) k[j] = 0.1;
        CHECK("quiet/zero", pv_taktmax_sum(k, n, dt, &nc) == 0 && nc == 1, "%zu cycles", nc);
        k[1234] = NAN;
        CHECK("quiet/nan-shows", isnan(pv_taktmax_sum(k, n, dt, NULL)), "a NaN sample was dropped");
    }
    free(k);
    PVT_END();
}
