/* Benchmark of pvcouple's solve per q and hydraulic case for 16/32/64 modes
 * (the default mortar form and sleeper=weak), against the kernel's time for
 * the same q (make bench; medians): with one plan reused over the q values,
 * as pvcouple does, and as a fresh pv_couple_solve (plan, solve, free); for
 * the forms that condense (mortar) the condensed solve against the whole
 * system's in alternated pairs. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <cblas.h>
#include <lapacke.h>

#include "couple.h"
#include "benchutil.h"
#include "ground.h"

enum { NRUN = 9 };

/* Median seconds of NRUN solves at q with a plan kept (plan != NULL) or fresh. */
static double time_solves(const pv_embankment *E, pv_couple_plan *plan, double q, double V,
                          const double complex *C, int Mk, pv_couple_out *o, pv_err *e)
{
    double t[NRUN];
    for (int r = 0; r < NRUN; r++) {
        double t0 = bench_now();
        int rc = plan ? pv_couple_solve_plan(plan, q, q * V, C, o, e) : pv_couple_solve(E, q, q * V, C, Mk, o, e);
        t[r] = bench_now() - t0;
        if (rc) return -1;
    }
    return bench_median(t, NRUN);
}

static int bench_form(const char *form, const pv_embankment *E, double q, double V, const double complex *C,
                      double mk)
{
    size_t n3 = 3 * (size_t)E->M;
    double complex *ut = malloc(n3 * sizeof *ut), *ub = malloc(n3 * sizeof *ub), *Tg = malloc(n3 * sizeof *Tg);
    pv_couple_out o = {.u_top = ut, .u_bot = ub, .Tg = Tg};
    pv_err e = {0};
    pv_couple_plan *plan = pv_couple_plan_new(E, E->M, &e);
    double mp = plan ? time_solves(E, plan, q, V, C, E->M, &o, &e) : -1;
    double mf = mp >= 0 ? time_solves(E, NULL, q, V, C, E->M, &o, &e) : -1;
    size_t n = plan ? pv_couple_plan_unknowns(plan) : 0;
    if (plan && n < pv_couple_plan_size(plan)) { /* the condensed solve against the whole system's, alternated */
        double tc[NRUN], tw[NRUN], r[NRUN];
        for (int i = 0; i < NRUN && mp >= 0; i++) {
            pv_couple_plan_condense(plan, 0);
            tw[i] = time_solves(E, plan, q, V, C, E->M, &o, &e);
            pv_couple_plan_condense(plan, 1);
            tc[i] = time_solves(E, plan, q, V, C, E->M, &o, &e);
            r[i] = tc[i] / tw[i];
        }
        printf("coupling M=%d %-6s: condensed %.2f ms, whole system %.2f ms per solve: condensed/whole = %.2f "
               "(median of %d alternated pairs; LU %zu x %zu against %zu x %zu)\n", E->M, form,
               1e3 * bench_median(tc, NRUN), 1e3 * bench_median(tw, NRUN), bench_median(r, NRUN), NRUN, n, n,
               pv_couple_plan_size(plan), pv_couple_plan_size(plan));
    }
    pv_couple_plan_free(plan);
    /* the LU alone on a system of the same size: its share and its rate */
    double complex *A = malloc(n * n * sizeof *A), *B = malloc(n * n * sizeof *B);
    lapack_int *ip = malloc((n + 1) * sizeof *ip);
    double tl[NRUN];
    srand(1);
    for (size_t i = 0; i < n * n; i++) A[i] = (double)rand() / RAND_MAX + I * ((double)rand() / RAND_MAX) + (i % (n + 1) == 0 ? n : 0);
    for (int r = 0; r < NRUN; r++) {
        for (size_t i = 0; i < n * n; i++) B[i] = A[i];
        double t0 = bench_now();
        LAPACKE_zgetrf_work(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, B, (lapack_int)n, ip);
        tl[r] = bench_now() - t0;
    }
    double tlu = bench_median(tl, NRUN), lu_flops = 8.0 / 3.0 * (double)n * n * n, peak = bench_peak_gflops();
    free(A);
    free(B);
    free(ip);
    free(ut);
    free(ub);
    free(Tg);
    if (mp < 0 || mf < 0) {
        fprintf(stderr, "%s\n", e.msg);
        return -1;
    }
    printf("coupling M=%d %-6s: %.2f ms per q and case with a plan, %.2f ms fresh (plan/fresh = %.2f); "
           "the kernel for the same q and case %.1f ms: coupling/kernel = %.2f\n",
           E->M, form, 1e3 * mp, 1e3 * mf, mp / mf, 1e3 * mk, mp / mk);
    printf("  its %zu x %zu LU: %.3f ms = %.0f%% of the solve, %.1f GFLOP/s = %.0f%% of %.0f GFLOP/s peak; "
           "the rest (layer modes, mortar tail, assembly) %.2f ms\n", n, n, 1e3 * tlu, 100 * tlu / mp,
           lu_flops / tlu * 1e-9, 100 * lu_flops / tlu * 1e-9 / peak, peak, 1e3 * (mp - tlu));
    return 0;
}

int main(void)
{
    openblas_set_num_threads(1);
    int Ms[3] = {16, 32, 64};
    for (int im = 0; im < 3; im++) {
        int M = Ms[im];
        pv_ground_case gc = {0};
        pv_soil_preset("paper", &gc.soil);
        gc.V = 250 / 3.6;
        gc.proj.a = 4;
        gc.proj.M = M;
        gc.proj.accuracy = 2;
        gc.nhyd = 1;
        gc.hyd[0] = PV_HYD_IMPERMEABLE;
        size_t N = pv_proj_size(M);
        double complex *C = malloc(N * N * sizeof *C);
        pv_err e;
        double q = 0.5, tk[5];
        for (int r = 0; r < 5; r++) {
            double t0 = bench_now();
            pv_ground_at(&gc, q, C, NULL, NULL, &e);
            tk[r] = bench_now() - t0;
        }
        double mk = bench_median(tk, 5);
        pv_embankment E = {0};
        E.layer = pv_layer_table3();
        pv_track_paper(&E.track);
        E.a = 4;
        E.M = M;
        if (bench_form("mortar", &E, q, gc.V, C, mk)) return 1;
        E.track.sleeper = PV_SLEEPER_WEAK;
        if (bench_form("weak", &E, q, gc.V, C, mk)) return 1;
        free(C);
    }
    return 0;
}
