/* Benchmark of the ground kernel (pvkernel's hot loops), for `make bench`.
 * Reports medians of repeated runs: kernel evaluations per second on one
 * core, the time per q of the projected compliance for 16/32/64 modes split
 * into kernel evaluation and projection, and the projection's floating-point
 * rate against this core's peak (taken from /proc/cpuinfo: MHz x 32 double
 * flops per cycle with AVX-512 and two FMA pipes, x 16 with AVX2 + FMA).
 * BENCH_ONLY=evals stops after the evaluations per second (tests/bench/ab.sh). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cblas.h>

#include "benchutil.h"
#include "ground.h"

/* Median time per point of G(q, p) at the surface, one case, over n points
 * p = 0.001 + i dp; acc collects a checksum so the loop is not removed. */
static double time_points(const pv_ground_freq *hf, double q, int n, double dp, int reps, double complex *acc)
{
    double t[16];
    double complex G[4][4];
    for (int r = 0; r < reps; r++) {
        double t0 = bench_now();
        for (int i = 0; i < n; i++) {
            pv_green(hf, PV_HYD_IMPERMEABLE, q, 0.001 + dp * i, 0.0, G);
            *acc += G[2][2];
        }
        t[r] = bench_now() - t0;
    }
    return bench_median(t, reps) / n;
}

int main(void)
{
    openblas_set_num_threads(1); /* one core: the tools thread over q */
    pv_soil s;
    pv_soil_preset("paper", &s);
    double V = 250 / 3.6;
    pv_err e;
    const int reps = 5;

    /* 1. kernel evaluations per second: G(q, p) at the surface, one case */
    pv_ground_freq hf;
    double q = 0.5;
    pv_halfspace_init(&hf, &s, q * V, &e);
    int nev = 200000;
    double complex acc = 0;
    double tk = time_points(&hf, q, nev, 1e-4, reps, &acc);
    printf("kernel: %.3g evaluations/s on one core (%.0f ns each; checksum %.3g)\n", 1 / tk, 1e9 * tk,
           cabs(acc));
    if (getenv("BENCH_ONLY") && strcmp(getenv("BENCH_ONLY"), "evals") == 0) return 0; /* ab.sh's pairs */

    /* 1b. the layered site per point against the half-space (issue 12's
     * goal: five layers at most 3x), the paper soil split into 1 and 5
     * layers (the same numbers, the layered code path) */
    for (int nl = 1; nl <= 5; nl += 4) {
        pv_site site = {.nl = nl, .half = s};
        for (int i = 0; i < nl; i++) {
            site.h[i] = 1.0;
            site.layer[i] = s;
        }
        pv_layers_freq L;
        pv_ground_freq hl;
        pv_layers_freq_init(&L, &site, q * V, &hl, &e);
        double tl = time_points(&hl, q, nev / 10, 1e-3, reps, &acc);
        printf("layered kernel, %d layer%s: %.2f us per point, %.1f times the half-space (goal for 5 layers: 3)\n", nl,
               nl > 1 ? "s" : "", 1e6 * tl, tl / tk);
    }

    /* 2. projected compliance per q, default accuracy, both hydraulic cases */
    double peak = bench_peak_gflops();
    int Ms[3] = {16, 32, 64};
    for (int im = 0; im < 3; im++) {
        pv_ground_case gc = {0};
        gc.soil = s;
        gc.V = V;
        gc.proj.a = 4;
        gc.proj.M = Ms[im];
        gc.proj.accuracy = 2;
        gc.nhyd = 2;
        gc.hyd[0] = PV_HYD_PERMEABLE;
        gc.hyd[1] = PV_HYD_IMPERMEABLE;
        double complex *C = malloc(pv_ground_compliance_len(&gc) * sizeof *C);
        size_t nodes = 0;
        /* total and kernel-only times measured back to back, 9 times: the
         * medians of each and of their ratio resist the machine's noise */
        double q1 = 0.5, tt[9], tkk[9], fr[9];
        pv_ground_freq hq;
        pv_halfspace_init(&hq, &s, q1 * V, &e);
        pv_quad Q;
        pv_quad_build(&Q, &hq, q1, 0.0, &gc.proj, &e);
        double complex Gc[2][4][4];
        for (int r = 0; r < 9; r++) {
            double t0 = bench_now();
            pv_ground_stats gs;
            pv_ground_at(&gc, q1, C, NULL, &gs, &e);
            nodes = gs.nodes;
            double t1 = bench_now();
            for (size_t n = 0; n < Q.n; n++) pv_green_cases(&hq, 2, gc.hyd, q1, Q.p[n], 0.0, Gc);
            double t2 = bench_now();
            tt[r] = t1 - t0;
            tkk[r] = t2 - t1;
            fr[r] = tkk[r] / tt[r];
        }
        pv_quad_free(&Q);
        double tq = bench_median(tt, 9), tkern = bench_median(tkk, 9), kfrac = bench_median(fr, 9);
        double N = (double)nodes, M = Ms[im];
        /* per node and mode: 8 components x 2 sums x (real x complex MAC = 4 flops) */
        double flops = 2.0 * N * M * 8 * 2 * 4;
        double tproj = tq * (1 - kfrac);
        (void)tkern;
        printf("projection M=%d: %.1f ms per q, both hydraulic cases (%zu nodes; kernel %.0f%%, "
               "projection %.0f%%); projection %.1f GFLOP/s = %.0f%% of %.0f GFLOP/s peak\n",
               Ms[im], 1e3 * tq, nodes, 100 * kfrac, 100 * (1 - kfrac), flops / tproj * 1e-9,
               100 * flops / tproj * 1e-9 / peak, peak);
        free(C);
    }

    /* 3. the layered kernel where pvkernel uses it: one q of the projection
     * (compliance and receivers, both cases) on five saturated layers
     * against the half-space, exact and tabulated (interp=1e-12): the
     * issue's 3x goal, per node as the projection pays it */
    {
        pv_site site = {.nl = 5, .half = s};
        for (int i = 0; i < 5; i++) {
            site.h[i] = 1.0;
            site.layer[i] = s;
        }
        static const char *what[2] = {"footprint alone (y=0)", "receivers at 8-64 m"};
        pv_receiver far[4] = {{8, 0}, {16, 0}, {32, 0}, {64, 0}}, near[1] = {{0, 0}};
        for (int set = 0; set < 2; set++) {
            double tv[4][5];
            for (int v = 0; v < 4; v++) { /* half-space exact, tabulated; layered exact, tabulated */
                pv_ground_case gc = {0};
                gc.soil = s;
                gc.site = v >= 2 ? &site : NULL;
                gc.interp = (v & 1) ? 1e-12 : 0;
                gc.V = V;
                gc.Omega = 2 * M_PI * 20;
                gc.proj.a = 4;
                gc.proj.M = 16;
                gc.proj.accuracy = 1;
                gc.nhyd = 2;
                gc.hyd[0] = PV_HYD_PERMEABLE;
                gc.hyd[1] = PV_HYD_IMPERMEABLE;
                gc.nr = set ? 4 : 1;
                gc.rc = set ? far : near;
                double complex *C = malloc(pv_ground_compliance_len(&gc) * sizeof *C);
                double complex *R = malloc(pv_ground_receivers_len(&gc) * sizeof *R);
                for (int r = 0; r < 5; r++) {
                    double t0 = bench_now();
                    pv_ground_at(&gc, 0.7, C, R, NULL, &e);
                    tv[v][r] = bench_now() - t0;
                }
                free(C);
                free(R);
            }
            double he = bench_median(tv[0], 5), ht = bench_median(tv[1], 5);
            double le = bench_median(tv[2], 5), lt = bench_median(tv[3], 5);
            printf("projection per q, 5 layers against the half-space, %s: exact %.1f / %.1f ms (%.1fx), "
                   "tabulated %.1f / %.1f ms (%.1fx; goal 3)\n",
                   what[set], 1e3 * le, 1e3 * he, le / he, 1e3 * lt, 1e3 * ht, lt / ht);
        }
    }
    return 0;
}
