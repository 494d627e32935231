/* Timing helpers shared by the benchmark programs: a monotonic clock and the
 * median, since these machines are noisy. */
#ifndef PV_BENCHUTIL_H
#define PV_BENCHUTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static inline double bench_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static inline int bench_cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Sorts v in place and returns its median. */
static inline double bench_median(double *v, int n)
{
    qsort(v, n, sizeof *v, bench_cmpd);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* This core's peak double GFLOP/s from /proc/cpuinfo: MHz x 32 flops per cycle
 * with AVX-512 and two FMA pipes, x 16 with AVX2 + FMA, else x 4. */
static inline double bench_peak_gflops(void)
{
    FILE *f = fopen("/proc/cpuinfo", "r");
    if (!f) return 0;
    char line[4096];
    double mhz = 0;
    int avx512 = 0, avx2 = 0, fma = 0;
    while (fgets(line, sizeof line, f)) {
        if (!mhz && strncmp(line, "cpu MHz", 7) == 0) mhz = atof(strchr(line, ':') + 1);
        if (strncmp(line, "flags", 5) == 0) {
            avx512 = strstr(line, " avx512f") != NULL;
            avx2 = strstr(line, " avx2") != NULL;
            fma = strstr(line, " fma") != NULL;
            break;
        }
    }
    fclose(f);
    int per_cycle = avx512 && fma ? 32 : avx2 && fma ? 16 : 4;
    return mhz * 1e-3 * per_cycle;
}

#endif
