/* The tabulated layered kernel (lib/ground/greentable.h): the interpolant
 * against exact evaluation between its points, its error following the
 * tolerance asked, the budget rule (no nodes: nothing tabulated, exact to
 * the bit), what it serves, and pvkernel's projection through it against
 * the exact one, on layered sites and on the half-space. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "greentable.h"
#include "ground.h"
#include "harness.h"
#include "layered.h"
#include "sitefile.h"

/* Every value the table holds (A of each case, sh, the flux) at p. */
typedef struct {
    double complex A[PV_HYD_COUNT][3][3], sh, Fr[PV_HYD_COUNT][3];
} vals;

/* Largest |table - exact| over n points strictly inside [0, P], relative
 * to the largest |exact| of the same block (per case: displacement or
 * pressure rows by traction or h columns), SH and the flux likewise; where
 * a block is zero but for round-off (p_f per traction on a drained surface,
 * the flux per traction on a sealed one) against 1e-2 and w times the
 * displacements, as the table's own test. */
static double worst_error(const pv_green_table *T, const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd,
                          double q, double P, int n, int flux)
{
    vals *ex = malloc((size_t)n * sizeof *ex), *tb = malloc((size_t)n * sizeof *tb);
    double scale[PV_HYD_COUNT][4] = {{0}}, sscale = 0, fscale[PV_HYD_COUNT][2] = {{0}};
    for (int i = 0; i < n; i++) {
        double p = P * (i + 0.37) / n; /* off the Chebyshev points */
        memset(&ex[i], 0, sizeof ex[i]);
        memset(&tb[i], 0, sizeof tb[i]);
        pv_green_rotated_cases(hf, nhyd, hyd, hypot(q, p), 0.0, ex[i].A, &ex[i].sh, flux ? ex[i].Fr : NULL);
        pv_green_table_cases(T, nhyd, hyd, p, tb[i].A, &tb[i].sh, flux ? tb[i].Fr : NULL);
        for (int h = 0; h < nhyd; h++) {
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++) {
                    int g = 2 * (r == 2) + (c == 2);
                    scale[h][g] = fmax(scale[h][g], cabs(ex[i].A[h][r][c]));
                }
            for (int c = 0; c < 3; c++) fscale[h][c == 2] = fmax(fscale[h][c == 2], cabs(ex[i].Fr[h][c]));
        }
        sscale = fmax(sscale, cabs(ex[i].sh));
    }
    for (int h = 0; h < nhyd; h++) {
        scale[h][2] = fmax(scale[h][2], 1e-2);
        fscale[h][0] = fmax(fscale[h][0], fabs(hf->top.omega) * scale[h][0]);
    }
    double w = 0;
    for (int i = 0; i < n; i++) {
        for (int h = 0; h < nhyd; h++) {
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++) {
                    double s = scale[h][2 * (r == 2) + (c == 2)];
                    if (s > 0) w = fmax(w, cabs(tb[i].A[h][r][c] - ex[i].A[h][r][c]) / s);
                }
            for (int c = 0; c < 3; c++) {
                double s = fscale[h][c == 2];
                if (s > 0) w = fmax(w, cabs(tb[i].Fr[h][c] - ex[i].Fr[h][c]) / s);
            }
        }
        w = fmax(w, cabs(tb[i].sh - ex[i].sh) / sscale);
    }
    free(ex);
    free(tb);
    return w;
}

/* The largest change from R0 to R1 of a receiver's displacement (ux, uy,
 * uz: its p_f is round-off on a drained surface), each over its N modal
 * inputs, per case and receiver: relative to its own size, or where a
 * yardstick Rq is given (the quadrature's own change) and the change
 * exceeds 1e-8 of the size, relative to the yardstick's. */
static double displacement_change(const double complex *R0, const double complex *R1, const double complex *Rq,
                                  size_t nhyd, size_t nr, size_t N)
{
    double w = 0;
    for (size_t h = 0; h < nhyd; h++)
        for (size_t r = 0; r < nr; r++)
            for (size_t i = 0; i < 3; i++) {
                size_t o = ((h * nr + r) * 4 + i) * N;
                double m = 0, d = 0, dq = 0;
                for (size_t k = 0; k < N; k++) {
                    m = fmax(m, cabs(R0[o + k]));
                    d = fmax(d, cabs(R1[o + k] - R0[o + k]));
                    if (Rq) dq = fmax(dq, cabs(Rq[o + k] - R0[o + k]));
                }
                if (!(m > 0)) continue;
                if (!Rq) w = fmax(w, d / m);
                else if (d > 1e-8 * m) w = fmax(w, d / dq);
            }
    return w;
}

/* max |B - A| over max |A| of n values. */
static double rel_change(const double complex *A, const double complex *B, size_t n)
{
    double m = 0, d = 0;
    for (size_t i = 0; i < n; i++) {
        m = fmax(m, cabs(A[i]));
        d = fmax(d, cabs(B[i] - A[i]));
    }
    return d / m;
}

/* One q of pv_ground_at exact (interp = 0, index 0) and tabulated (1e-12,
 * index 1): the compliance and receivers of each (allocated on the first
 * call), the tabulated run's cost, and whether both ran. */
typedef struct {
    double complex *C[2], *R[2];
    size_t nc, nr;
    pv_ground_stats st;
    int ok;
} exact_and_tabulated;

static void run_both(pv_ground_case gc, double q, exact_and_tabulated *x, pv_err *err)
{
    if (!x->C[0]) {
        x->nc = pv_ground_compliance_len(&gc);
        x->nr = pv_ground_receivers_len(&gc);
        for (int k = 0; k < 2; k++) {
            x->C[k] = malloc(x->nc * sizeof *x->C[k]);
            x->R[k] = malloc(x->nr * sizeof *x->R[k]);
        }
        x->ok = 1;
    }
    gc.interp = 0;
    x->ok &= pv_ground_at(&gc, q, x->C[0], x->R[0], NULL, err) == 0;
    gc.interp = 1e-12;
    x->ok &= pv_ground_at(&gc, q, x->C[1], x->R[1], &x->st, err) == 0;
}

static void both_free(exact_and_tabulated *x)
{
    for (int k = 0; k < 2; k++) {
        free(x->C[k]);
        free(x->R[k]);
    }
}

/* A quad of uniform nodes on [0, P]: what the budget counts. */
static pv_quad uniform_nodes(double P, size_t n)
{
    pv_quad Q = {0};
    Q.n = n;
    Q.p = malloc(n * sizeof *Q.p);
    Q.w = malloc(n * sizeof *Q.w);
    for (size_t i = 0; i < n; i++) {
        Q.p[i] = P * (i + 0.5) / n;
        Q.w[i] = P / n;
    }
    Q.P = P;
    return Q;
}

int main(void)
{
    PVT_SUITE("greentable");
    pv_err err;
    static const char *sites[] = {"mezher2016", "crust", "site-paper", "paper"}; /* the last: the half-space */
    pv_hydraulic two[2] = {PV_HYD_PERMEABLE, PV_HYD_IMPERMEABLE};
    double P = 60.0;
    pv_quad dense = uniform_nodes(P, 200000);
    const pv_quad *qs[1] = {&dense};

    /* 1. between its points the table is the exact kernel to its tolerance,
     * for dry, crusted and saturated sites, at and away from q = 0 */
    double worst12 = 0, worst9 = 0, worst6 = 0;
    size_t evals12 = 0, evals6 = 0;
    int built = 0, all = 0;
    for (int s = 0; s < 4; s++) {
        pv_site site;
        pv_soil hs;
        if (s < 3 ? pv_site_preset(sites[s], &site) : pv_soil_preset(sites[s], &hs)) continue;
        double qv[3] = {0.0, 0.8, -3.1}, fv[3] = {4.0, 31.5, 80.0};
        for (int iq = 0; iq < 3; iq++)
            for (int f = 0; f < 3; f++) {
                pv_layers_freq L;
                pv_ground_freq hf;
                all++;
                if (s < 3 ? pv_layers_freq_init(&L, &site, 2 * M_PI * fv[f], &hf, &err)
                          : pv_halfspace_init(&hf, &hs, 2 * M_PI * fv[f], &err))
                    continue;
                int flux = !hf.top.elastic; /* the mixed surface's flux, on saturated tops */
                double tols[3] = {1e-12, 1e-9, 1e-6}, *w[3] = {&worst12, &worst9, &worst6};
                for (int t = 0; t < 3; t++) {
                    pv_green_table *T = pv_green_table_build(&hf, 2, two, qv[iq], 0.0, flux, P, tols[t], qs, 1, &err);
                    if (!T) continue;
                    pv_green_table_stats st;
                    pv_green_table_get_stats(T, &st);
                    if (t == 0) built++;
                    if (t == 0) evals12 += st.evals;
                    if (t == 2) evals6 += st.evals;
                    *w[t] = fmax(*w[t], worst_error(T, &hf, 2, two, qv[iq], P, 3001, flux));
                    pv_green_table_free(T);
                }
            }
    }
    CHECK("built", built == all && all == 36, "%d of %d tables built", built, all);
    CHECK("interpolant-within-1e-12-tolerance", worst12 < 1e-11, "worst %.3g of its block at tol 1e-12", worst12);
    CHECK("interpolant-within-1e-9-tolerance", worst9 < 1e-8, "worst %.3g at tol 1e-9", worst9);
    CHECK("interpolant-within-1e-6-tolerance", worst6 < 1e-5, "worst %.3g at tol 1e-6", worst6);
    CHECK("error-follows-tolerance", worst12 < worst9 && worst9 < worst6,
          "worst %.3g, %.3g, %.3g at 1e-12, 1e-9, 1e-6", worst12, worst9, worst6);
    CHECK("looser-is-cheaper", evals6 < evals12, "%zu exact evaluations at 1e-6, %zu at 1e-12", evals6, evals12);
    /* the table pays: far fewer exact evaluations than the 200000 nodes */
    CHECK("cheaper-than-the-nodes", evals12 < (size_t)all * 200000 / 20, "%zu evaluations for %d x 200000 nodes",
          evals12, all);

    /* 2. no nodes to pay for it: nothing tabulated, every value exact to the bit */
    {
        pv_site site;
        pv_site_preset("mezher2016", &site);
        pv_layers_freq L;
        pv_ground_freq hf;
        pv_layers_freq_init(&L, &site, 2 * M_PI * 20, &hf, &err);
        pv_quad few = uniform_nodes(P, 30);
        const pv_quad *fq[1] = {&few};
        pv_green_table *T = pv_green_table_build(&hf, 2, two, 0.5, 0.0, 0, P, 1e-12, fq, 1, &err);
        pv_green_table_stats st;
        pv_green_table_get_stats(T, &st);
        int same = 1;
        for (int i = 0; i < 200; i++) {
            double p = P * i / 199.0;
            vals a, b;
            pv_layers_green_cases(&L, 2, two, hypot(0.5, p), 0.0, a.A, &a.sh, NULL);
            pv_green_table_cases(T, 2, two, p, b.A, &b.sh, NULL);
            same &= memcmp(a.A, b.A, 2 * sizeof a.A[0]) == 0 && a.sh == b.sh;
        }
        CHECK("sparse-nodes-stay-exact", st.intervals == 0 && st.evals == 0 && same,
              "%zu intervals, %zu evaluations, exact to the bit: %d", st.intervals, st.evals, same);
        /* 3. what it serves: its q, depth and cases, the flux only if built with it */
        pv_hydraulic perm = PV_HYD_PERMEABLE, leaky = PV_HYD_LEAKY;
        CHECK("serves-its-own", pv_green_table_serves(T, 1, &perm, 0.5, 0.0, 0), "refused its own case");
        CHECK("refuses-other-q", !pv_green_table_serves(T, 1, &perm, 0.6, 0.0, 0), "served another q");
        CHECK("refuses-other-depth", !pv_green_table_serves(T, 1, &perm, 0.5, 1.0, 0), "served another depth");
        CHECK("refuses-other-case", !pv_green_table_serves(T, 1, &leaky, 0.5, 0.0, 0), "served a case it lacks");
        CHECK("refuses-missing-flux", !pv_green_table_serves(T, 1, &perm, 0.5, 0.0, 1), "served a flux it lacks");
        CHECK("refuses-null", !pv_green_table_serves(NULL, 1, &perm, 0.5, 0.0, 0), "NULL served");
        pv_green_table_free(T);
        free(few.p);
        free(few.w);
    }

    /* 4. pvkernel's per-q computation through the table against exact:
     * compliance and every receiver (near and far) to 1e-8 of their own size */
    {
        pv_site site;
        pv_site_preset("mezher2016", &site);
        pv_receiver rc[4] = {{2.0, 0.0}, {8.0, 0.0}, {64.0, 0.0}, {8.0, 3.0}};
        pv_ground_case gc = {0};
        gc.site = &site;
        gc.soil = site.layer[0];
        gc.V = 200 / 3.6;
        gc.Omega = 2 * M_PI * 31.5;
        gc.proj.a = 4;
        gc.proj.M = 8;
        gc.proj.accuracy = 1;
        gc.nhyd = 1;
        gc.hyd[0] = PV_HYD_PERMEABLE;
        gc.nr = 4;
        gc.rc = rc;
        size_t N = 3 * 8;
        exact_and_tabulated x = {0};
        double wc = 0, wr = 0;
        double qv[3] = {-2.5, 0.3, 1.7};
        for (int iq = 0; iq < 3; iq++) {
            run_both(gc, qv[iq], &x, &err);
            wc = fmax(wc, rel_change(x.C[0], x.C[1], x.nc));
            for (size_t r = 0; r < gc.nr; r++)
                wr = fmax(wr, rel_change(x.R[0] + r * 4 * N, x.R[1] + r * 4 * N, 4 * N));
        }
        int ok = x.ok;
        both_free(&x);
        CHECK("projection/computed", ok, "pv_ground_at failed: %s", err.msg);
        CHECK("projection/compliance-as-exact", wc < 1e-10, "worst %.3g of max |C|", wc);
        CHECK("projection/receivers-as-exact", wr < 1e-8, "worst %.3g of each receiver's max", wr);

        /* 4b. the mixed surface through the table (its flux interpolated): a
         * saturated-top site, a finite chi, receivers near and far */
        pv_site sp;
        pv_site_preset("site-paper", &sp);
        sp.half.chi = 1e-7;
        pv_receiver rm[3] = {{0.0, 0.0}, {16.0, 0.0}, {48.0, 0.0}};
        pv_ground_case gm = {.soil = sp.half, .site = &sp, .V = 100 / 3.6, .nhyd = 2,
                             .hyd = {PV_HYD_PERMEABLE, PV_HYD_MIXED}, .nr = 3, .rc = rm};
        gm.proj = (pv_proj_opts){.a = 4, .M = 8, .accuracy = 1, .pfun = 8};
        exact_and_tabulated m = {0};
        run_both(gm, 0.4, &m, &err);
        double wm = rel_change(m.C[0] + m.nc / 2, m.C[1] + m.nc / 2, m.nc / 2); /* the mixed slot */
        double ww = displacement_change(m.R[0], m.R[1], NULL, 2, 3, N);
        int mok = m.ok;
        pv_ground_stats gs = m.st;
        both_free(&m);
        CHECK("mixed/computed", mok && gs.table_intervals > 0, "%s (%zu intervals)", err.msg, gs.table_intervals);
        CHECK("mixed/compliance-as-exact", wm < 1e-10, "worst %.3g of the mixed slot's max |C|", wm);
        CHECK("mixed/receivers-as-exact", ww < 1e-8, "worst %.3g of each displacement's max", ww);

        /* 5. the half-space through its table: both cases, receivers near and far */
        pv_ground_case hs = gc;
        hs.site = NULL;
        pv_soil_preset("paper", &hs.soil);
        hs.nhyd = 2;
        hs.hyd[1] = PV_HYD_IMPERMEABLE;
        exact_and_tabulated h = {0};
        run_both(hs, 0.3, &h, &err);
        int hok = h.ok;
        pv_ground_stats hst = h.st;
        /* the quadrature's own change (accuracy 1 -> 2, exact kernel) as the
         * yardstick where a receiver's field has decayed by 1e6 (64 m on the
         * paper's soil at 31.5 Hz, where that change is 75 %) */
        pv_ground_case h2 = hs;
        h2.interp = 0;
        h2.proj.accuracy = 2;
        double complex *H2 = malloc(h.nc * sizeof *H2), *S2 = malloc(h.nr * sizeof *S2);
        hok &= pv_ground_at(&h2, 0.3, H2, S2, NULL, &err) == 0;
        double hrel = rel_change(h.C[0], h.C[1], h.nc);
        double hw = displacement_change(h.R[0], h.R[1], S2, 2, gc.nr, N);
        double hq = displacement_change(h.R[0], h.R[1], NULL, 2, gc.nr, N);
        CHECK("half-space-tabulated", hok && hst.table_intervals > 0, "%zu intervals", hst.table_intervals);
        CHECK("half-space-compliance-as-exact", hrel < 1e-10, "worst %.3g of max |C|", hrel);
        CHECK("half-space-receivers-below-quadrature", hw < 1e-4,
              "a receiver moved by %.3g of the quadrature's own change (largest relative change %.3g)", hw, hq);
        free(H2);
        free(S2);
        both_free(&h);
    }
    free(dense.p);
    free(dense.w);
    PVT_END();
}
