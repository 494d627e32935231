/* The mixed hydraulic surface (lib/ground/mixed.h): drained beside the
 * footprint, a leakage law on it. Checks its pieces against independent
 * routes (quadrature of the pressure functions, the flux from the field's
 * derivative, the leaky and impermeable laws), its limits (chi -> infinity is
 * the drained surface; a wide sealed footprint is the sealed surface near the
 * centre line), convergence in the number of pressure functions, reality,
 * reciprocity, passivity and the surface pressure's continuity at |y| = a. */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ground.h"
#include "harness.h"
#include "mixed.h"

static pv_soil paper_soil(void)
{
    pv_soil s;
    pv_soil_preset("paper", &s);
    return s;
}

/* int phi_k(y) g(y) dy by the midpoint rule in y = a cos t (smooth in t). */
static double theta_integral(int k, int k2, double a, double p)
{
    const int n = 4000;
    double sum = 0;
    for (int i = 0; i < n; i++) {
        double t = (i + 0.5) * M_PI / n, y = a * cos(t);
        double g = k2 < 0 ? cos(p * y) : pv_pressure_function(k2, a, y);
        sum += pv_pressure_function(k, a, y) * g * a * sin(t) * M_PI / n;
    }
    return sum;
}

static void test_pressure_functions(void)
{
    const double a = 3.8;
    const int K = 24;
    double phi[24], worst = 0, scale = 0;
    const double ps[] = {0, 1e-9, 0.01, 0.7, 3, 20, 90};
    for (size_t ip = 0; ip < sizeof ps / sizeof ps[0]; ip++) {
        pv_pressure_transforms(K, a, ps[ip], phi);
        for (int k = 0; k < K; k++) {
            worst = pvt_max(worst, fabs(phi[k] - theta_integral(k, -1, a, ps[ip])));
            scale = pvt_max(scale, fabs(phi[k]));
        }
    }
    CHECK("transforms-match-quadrature", worst < 1e-12 * scale, "worst %.3g of %.3g", worst, scale);
    /* the Bessel recurrences (Miller's below the orders, upward above) against libm's jn */
    double phi64[PV_PFUN_MAX], wj = 0;
    for (double x = 1e-3; x < 400; x *= 1.37) {
        pv_pressure_transforms(PV_PFUN_MAX, 1.0, x, phi64);
        for (int k = 0; k < PV_PFUN_MAX; k++) {
            double want = ((k & 1) ? -1.0 : 1.0) * M_PI * (2 * k + 1) * jn(2 * k + 1, x) / x;
            wj = pvt_max(wj, fabs(phi64[k] - want) / (fabs(want) + 1e-14 * (2 * k + 1)));
        }
    }
    CHECK("transforms-match-jn", wj < 1e-11, "worst relative error %.3g", wj);
    double wg = 0;
    for (int k = 0; k < 8; k++)
        for (int k2 = 0; k2 < 8; k2++) wg = pvt_max(wg, fabs(pv_pressure_gram(k, k2, a) - theta_integral(k, k2, a, 0)));
    CHECK("gram-matches-quadrature", wg < 1e-10 * a, "worst %.3g", wg);
    /* the edge: sqrt(1 - s^2) makes P_s vanish at |y| = a, and it is 0 outside */
    double edge = 0;
    for (int k = 0; k < K; k++)
        edge = pvt_max(edge, fabs(pv_pressure_function(k, a, a * (1 - 1e-12))) +
                                 fabs(pv_pressure_function(k, a, -a * (1 + 1e-12))) + fabs(pv_pressure_function(k, a, 2 * a)));
    CHECK("pressure-functions-vanish-at-the-edge", edge < 1e-4, "max |phi_k| at |y| = a: %.3g", edge);
}

/* The flux F = i w w_z(0) of pv_green_surface_flux. */
static void test_surface_flux(void)
{
    pv_soil s = paper_soil();
    const double pts[][2] = {{0.3, 0.0}, {0.5, 1.7}, {-2.0, 0.4}, {0.05, 30.0}};
    const double ws[] = {2 * M_PI * 3, 2 * M_PI * 40, -2 * M_PI * 10, 1e-3};
    double wl = 0, wi = 0, wd = 0, wr = 0, wc = 0;
    for (size_t iw = 0; iw < 4; iw++)
        for (size_t ip = 0; ip < 4; ip++) {
            double q = pts[ip][0], p = pts[ip][1], k = hypot(q, p);
            double complex G[4][4], F[4];
            pv_err err;
            /* the leaky law itself: F - chi p_f = the hydraulic input */
            pv_soil sl = s;
            sl.chi = 3e-7;
            pv_ground_freq hl;
            pv_halfspace_init(&hl, &sl, ws[iw], &err);
            pv_green_surface_flux(&hl, PV_HYD_LEAKY, q, p, G, F);
            for (int j = 0; j < 4; j++) wl = pvt_max(wl, cabs(F[j] - sl.chi * G[PV_PF][j] - (j == PV_TH)));
            /* impermeable: w_z = h, so F = i w h */
            pv_ground_freq hf;
            pv_halfspace_init(&hf, &s, ws[iw], &err);
            pv_green_surface_flux(&hf, PV_HYD_IMPERMEABLE, q, p, G, F);
            for (int j = 0; j < 4; j++) wi = pvt_max(wi, cabs(F[j] - (j == PV_TH ? I * ws[iw] : 0)) / fabs(ws[iw]));
            /* drained: against Darcy's law from the field's own z-derivative,
             * i w w_z = i w (dp/dz - rho_f w^2 u_z) / beta */
            pv_green_surface_flux(&hf, PV_HYD_PERMEABLE, q, p, G, F);
            double complex A[3][3], D[3][3], sh;
            pv_green_rotated_deriv(&hf, PV_HYD_PERMEABLE, k, 0.0, 0, A, &sh);
            pv_green_rotated_deriv(&hf, PV_HYD_PERMEABLE, k, 0.0, 1, D, &sh);
            double complex fac = I * ws[iw] / hf.top.beta, Fr[3];
            for (int j = 0; j < 3; j++) Fr[j] = fac * (D[2][j] - hf.top.rho_f * ws[iw] * ws[iw] * A[1][j]);
            double complex want[4] = {q / k * Fr[0], p / k * Fr[0], Fr[1], Fr[2]};
            double sc = 0;
            for (int j = 0; j < 4; j++) sc = pvt_max(sc, cabs(want[j]));
            for (int j = 0; j < 4; j++) wd = pvt_max(wd, cabs(F[j] - want[j]) / sc);
            /* poroelastic reciprocity, which the mixed blocks rely on: the flux
             * per unit traction is i w times the displacement per unit surface
             * pressure (signed by the x and y reflections) */
            const double sgn[3] = {-1, -1, 1};
            double gs = 0;
            for (int j = 0; j < 3; j++) gs = pvt_max(gs, cabs(ws[iw] * G[j][PV_TH]));
            for (int j = 0; j < 3; j++) wr = pvt_max(wr, cabs(F[j] - I * ws[iw] * sgn[j] * G[j][PV_TH]) / gs);
            pv_hydraulic cs[2] = {PV_HYD_IMPERMEABLE, PV_HYD_PERMEABLE};
            double complex Gc[2][4][4], Fc[2];
            pv_green_cases_flux(&hf, 2, cs, q, p, Gc, Fc);
            wc = pvt_max(wc, cabs(Fc[1] - F[PV_TH]));
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) wc = pvt_max(wc, cabs(Gc[1][i][j] - G[i][j]));
        }
    CHECK("flux-satisfies-the-leaky-law", wl < 1e-9, "worst |F - chi p_f - h| = %.3g", wl);
    CHECK("flux-reciprocity", wr < 1e-8,
          "worst |F_j - i w s_j G_jh| / max |i w G_h| = %.3g (s = -1, -1, +1 for x, y, z)", wr);
    CHECK("cases-flux-is-the-flux", wc == 0, "pv_green_cases_flux differs by %.3g", wc);
    CHECK("flux-vanishes-on-the-impermeable-surface", wi < 1e-9, "worst %.3g", wi);
    CHECK("flux-matches-darcy-from-dpdz", wd < 1e-9, "worst %.3g of the largest entry", wd);
    /* w = 0: steady seepage F = (1/b) dp/dz = -k / b for a unit surface
     * pressure, the limit of the dynamic flux */
    pv_ground_freq h0, hs;
    pv_err err;
    pv_halfspace_init(&h0, &s, 0.0, &err);
    pv_halfspace_init(&hs, &s, 1e-7, &err);
    double complex G[4][4], F0[4], Fs[4];
    pv_green_surface_flux(&h0, PV_HYD_PERMEABLE, 0.4, 0.3, G, F0);
    pv_green_surface_flux(&hs, PV_HYD_PERMEABLE, 0.4, 0.3, G, Fs);
    CHECK_CLOSE("static-flux-is-darcy", F0[PV_TH], -0.5 / s.b, 1e-14, 0);
    CHECK_CLOSE("static-flux-is-the-dynamic-limit", Fs[PV_TH], F0[PV_TH], 1e-5, 0);
    CHECK("static-traction-flux-vanishes", cabs(F0[PV_TZ]) == 0 && cabs(F0[PV_TX]) == 0, "%.3g", cabs(F0[PV_TZ]));
}

typedef struct {
    pv_ground_case gc;
    size_t lc, lr;
    double complex *C, *R;
} run;

static int run_at(run *r, double q, pv_err *err)
{
    r->lc = pv_ground_compliance_len(&r->gc);
    r->lr = pv_ground_receivers_len(&r->gc);
    free(r->C);
    free(r->R);
    r->C = malloc(r->lc * sizeof *r->C);
    r->R = malloc((r->lr + 1) * sizeof *r->R);
    return pv_ground_at(&r->gc, q, r->C, r->R, NULL, err);
}

static double maxabs(const double complex *a, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++) m = pvt_max(m, cabs(a[i]));
    return m;
}

static double maxdiff(const double complex *a, const double complex *b, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++) m = pvt_max(m, cabs(a[i] - b[i]));
    return m;
}

static const pv_receiver rcv[] = {{0, 0}, {2, 0}, {5, 0}, {0, 1}, {0, 3}, {3, 2}, {8, 0}};
#define NRCV (sizeof rcv / sizeof rcv[0])

static run mixed_run(int M, int K, double chi)
{
    run r = {0};
    r.gc = (pv_ground_case){.soil = paper_soil(), .V = 250 / 3.6, .nhyd = 2,
                            .hyd = {PV_HYD_PERMEABLE, PV_HYD_MIXED}, .nr = NRCV, .rc = rcv};
    r.gc.soil.chi = chi;
    r.gc.proj = (pv_proj_opts){.a = 3.8, .M = M, .accuracy = 2, .pfun = K};
    return r;
}

/* chi -> infinity: the footprint drains, the mixed case is the permeable one. */
static void test_drained_limit(void)
{
    run r = mixed_run(16, 16, 1e14);
    pv_err err;
    double worst_c = 0, worst_r = 0;
    const double qs[] = {0.05, 0.5, 2.0};
    for (int iq = 0; iq < 3; iq++) {
        CHECK("drained-limit/computed", run_at(&r, qs[iq], &err) == 0, "%s", err.msg);
        size_t nc = r.lc / 2, nrr = r.lr / 2;
        worst_c = pvt_max(worst_c, maxdiff(r.C + nc, r.C, nc) / maxabs(r.C, nc));
        /* displacements and pore pressure on their own scales */
        size_t N = pv_proj_size(16);
        for (size_t i = 0; i < NRCV * 4; i++) {
            const double complex *a = r.R + nrr + i * N, *b = r.R + i * N;
            size_t comp = i % 4;
            double sc = 0;
            for (size_t j = comp == PV_PF ? 3 : 0; j < (comp == PV_PF ? 4u : 3u); j++)
                sc = pvt_max(sc, maxabs(r.R + (i - comp + j) * N, N));
            /* a drained surface's p_f is round-off: measure it against the depth receivers' */
            if (comp == PV_PF && rcv[i / 4].z == 0) sc = maxabs(r.R + (3 * 4 + PV_PF) * N, N);
            double e = maxdiff(a, b, N) / sc;
            worst_r = pvt_max(worst_r, e);
        }
    }
    CHECK("chi-infinite-is-permeable/compliance", worst_c < 1e-8, "worst %.3g", worst_c);
    CHECK("chi-infinite-is-permeable/receivers", worst_r < 1e-8, "worst %.3g", worst_r);
    free(r.C);
    free(r.R);
}

/* Changes of the compliance and the receivers as K doubles. */
static void test_convergence_in_K(void)
{
    const int Ks[] = {2, 4, 8, 16, 32};
    double dC[5] = {0}, dR[5] = {0};
    run prev = {0};
    pv_err err;
    for (int i = 0; i < 5; i++) {
        run r = mixed_run(16, Ks[i], 0.0);
        r.gc.nhyd = 1;
        r.gc.hyd[0] = PV_HYD_MIXED;
        CHECK("convergence/computed", run_at(&r, 0.5, &err) == 0, "%s", err.msg);
        if (i) {
            dC[i] = maxdiff(r.C, prev.C, r.lc) / maxabs(r.C, r.lc);
            /* the displacements under the centre line and at depth */
            size_t N = pv_proj_size(16);
            double m = 0, d = 0;
            for (size_t rr = 0; rr < NRCV; rr++)
                for (int c = 0; c < 3; c++) {
                    const double complex *a = r.R + (rr * 4 + c) * N, *b = prev.R + (rr * 4 + c) * N;
                    m = pvt_max(m, maxabs(a, N));
                    d = pvt_max(d, maxdiff(a, b, N));
                }
            dR[i] = d / m;
        }
        free(prev.C);
        free(prev.R);
        prev = r;
    }
    free(prev.C);
    free(prev.R);
    printf("# mixed K 4..32: compliance changes %.2g %.2g %.2g %.2g, receivers %.2g %.2g %.2g %.2g\n", dC[1],
           dC[2], dC[3], dC[4], dR[1], dR[2], dR[3], dR[4]);
    CHECK("convergence/compliance-changes-shrink", dC[2] < dC[1] && dC[3] < dC[2] && dC[4] < dC[3],
          "%.3g %.3g %.3g %.3g", dC[1], dC[2], dC[3], dC[4]);
    CHECK("convergence/compliance-16-to-32", dC[4] < 2e-4, "%.3g", dC[4]);
    CHECK("convergence/receivers-changes-shrink", dR[3] < dR[2] && dR[4] < dR[3], "%.3g %.3g %.3g", dR[2], dR[3], dR[4]);
    CHECK("convergence/receivers-16-to-32", dR[4] < 1e-3, "%.3g", dR[4]);
}

/* Reality: with w = q V, C(-q) = conj C(q) and R(-q) = conj R(q). */
static void test_reality(void)
{
    run a = mixed_run(8, 8, 2e-7), b = mixed_run(8, 8, 2e-7);
    pv_err err;
    double wc = 0, wr = 0;
    const double qs[] = {0.07, 0.9};
    for (int iq = 0; iq < 2; iq++) {
        int ok = run_at(&a, qs[iq], &err) == 0 && run_at(&b, -qs[iq], &err) == 0;
        CHECK("reality/computed", ok, "%s", err.msg);
        for (size_t i = 0; i < a.lc; i++) wc = pvt_max(wc, cabs(b.C[i] - conj(a.C[i])));
        for (size_t i = 0; i < a.lr; i++) wr = pvt_max(wr, cabs(b.R[i] - conj(a.R[i])) / (1e-6 + cabs(a.R[i])));
        wc /= maxabs(a.C, a.lc);
    }
    CHECK("reality/compliance", wc < 1e-12, "worst %.3g", wc);
    CHECK("reality/receivers", wr < 1e-9, "worst %.3g", wr);
    free(a.C); free(a.R); free(b.C); free(b.R);
}

/* The mixed compliance at one frequency, built from the library's pieces. */
static void mixed_compliance_at(const pv_ground_freq *hf, double q, const pv_proj_opts *o, double chi,
                                double complex *C, pv_err *err)
{
    pv_quad Q;
    pv_hydraulic perm = PV_HYD_PERMEABLE;
    pv_quad_build(&Q, hf, q, 0.0, o, err);
    pv_project_compliance(hf, 1, &perm, q, &Q, o, C, err);
    pv_mixed_blocks B;
    pv_mixed_blocks_new(&B, o->M, o->pfun, 0, err);
    pv_mixed_project(hf, q, &Q, o, NULL, &B, err);
    pv_mixed_condense(&B, o->a, chi, q, C, NULL, err);
    pv_mixed_blocks_free(&B);
    pv_quad_free(&Q);
}

/* Reciprocity, C(q) = C(-q)^T at one w: the extended system's
 * displacement-per-pressure and flux-per-traction blocks are independent
 * integrals, so a sign or a factor wrong in either breaks it. Passivity:
 * (C - C^H)/2i >= 0, the ground with its membrane absorbs power. */
static void test_reciprocity_and_passivity(void)
{
    pv_soil s = paper_soil();
    const int M = 8;
    const size_t N = pv_proj_size(M), NN = N * N;
    pv_proj_opts o = {.a = 3.8, .M = M, .accuracy = 2, .pfun = 8};
    double complex *Cp = malloc(NN * sizeof *Cp), *Cm = malloc(NN * sizeof *Cm), *D = malloc(NN * sizeof *D);
    double *ev = malloc(N * sizeof *ev);
    double wrec = 0, wpass = 1;
    const double chis[] = {0, 3e-7};
    pv_err err;
    for (int ic = 0; ic < 2; ic++)
        for (int iw = 0; iw < 2; iw++) {
            pv_ground_freq hf;
            pv_halfspace_init(&hf, &s, 2 * M_PI * (iw ? 25.0 : 4.0), &err);
            double q = iw ? 1.3 : 0.4;
            mixed_compliance_at(&hf, q, &o, chis[ic], Cp, &err);
            mixed_compliance_at(&hf, -q, &o, chis[ic], Cm, &err);
            double sc = maxabs(Cp, NN), d = 0;
            for (size_t i = 0; i < N; i++)
                for (size_t j = 0; j < N; j++) d = pvt_max(d, cabs(Cp[i * N + j] - Cm[j * N + i]));
            wrec = pvt_max(wrec, d / sc);
            for (size_t i = 0; i < N; i++)
                for (size_t j = 0; j < N; j++) D[i * N + j] = (Cp[i * N + j] - conj(Cp[j * N + i])) / (2 * I);
            LAPACKE_zheev(LAPACK_ROW_MAJOR, 'N', 'U', (lapack_int)N, D, (lapack_int)N, ev);
            wpass = pvt_min(wpass, ev[0] / sc);
        }
    CHECK("reciprocity", wrec < 1e-8, "max |C(q) - C(-q)^T| = %.3g of max |C|", wrec);
    CHECK("passivity", wpass > -1e-10, "smallest eigenvalue of (C - C^H)/2i: %.3g of max |C|", wpass);
    free(Cp); free(Cm); free(D); free(ev);
}

/* Responses to the uniform vertical traction (mode Z0) of a footprint of
 * half-width a at receivers rc, cases hyd (M = 4 modes). */
static int z0_responses(double a, int accuracy, int nhyd, const pv_hydraulic *hyd, size_t nr,
                        const pv_receiver *rc, double complex *out /* [h][r][4] */, pv_err *err)
{
    pv_ground_case gc = {.soil = paper_soil(), .V = 250 / 3.6, .nhyd = nhyd, .nr = nr, .rc = rc};
    for (int h = 0; h < nhyd; h++) gc.hyd[h] = hyd[h];
    gc.proj = (pv_proj_opts){.a = a, .M = 4, .accuracy = accuracy, .pfun = 16};
    size_t lr = pv_ground_receivers_len(&gc), N = pv_proj_size(4);
    double complex *R = malloc(lr * sizeof *R);
    int rc_ = pv_ground_at(&gc, 0.5, NULL, R, NULL, err);
    for (size_t i = 0; i < (size_t)nhyd * nr * 4; i++) out[i] = R[i * N + 2 * 4];
    free(R);
    return rc_;
}

/* The surface pore pressure is continuous: depth receivers approach P_s on
 * the footprint as z -> 0; at the edge the pressure falls like sqrt(z) to
 * the drained surface's 0 (a sealed strip's edge), and beside it p_f = 0. */
static void test_edge_continuity(void)
{
    const double a = 4, ys[] = {0, 0.5 * a, 0.9 * a, a}, zs[] = {0, 0.04, 0.01, 0.0025};
    pv_receiver rc[18];
    size_t nr = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) rc[nr++] = (pv_receiver){ys[i], zs[j]};
    rc[nr++] = (pv_receiver){a * (1 - 1e-9), 0};
    rc[nr++] = (pv_receiver){a * (1 + 1e-9), 0};
    pv_hydraulic mixed = PV_HYD_MIXED;
    double complex out[18 * 4];
    pv_err err;
    CHECK("edge/computed", z0_responses(a, 4, 1, &mixed, nr, rc, out, &err) == 0, "%s", err.msg);
#define PF(i, j) out[((i) * 4 + (j)) * 4 + PV_PF]
    double top = cabs(PF(0, 0)), inner = 0;
    for (int i = 0; i < 3; i++) inner = pvt_max(inner, cabs(PF(i, 3) - PF(i, 0)));
    CHECK("edge/depth-receivers-approach-P_s", inner < 3e-3 * top, "max |p(z = 2.5 mm) - P_s| = %.3g of %.3g", inner, top);
    double r1 = cabs(PF(3, 1)) / cabs(PF(3, 2)), r2 = cabs(PF(3, 2)) / cabs(PF(3, 3));
    CHECK("edge/pressure-falls-like-sqrt-z", r1 > 1.4 && r1 < 2.6 && r2 > 1.3 && r2 < 2.6,
          "p(a, z) for z = 40, 10, 2.5 mm: %.3g %.3g %.3g (ratios %.3g %.3g, sqrt(4) = 2)", cabs(PF(3, 1)),
          cabs(PF(3, 2)), cabs(PF(3, 3)), r1, r2);
    CHECK("edge/P_s-vanishes-inside-the-edge", cabs(out[16 * 4 + PV_PF]) < 1e-4 * top, "%.3g", cabs(out[16 * 4 + PV_PF]));
    CHECK("edge/drained-beside", cabs(out[17 * 4 + PV_PF]) < 1e-12 * top, "%.3g", cabs(out[17 * 4 + PV_PF]));
#undef PF
}

/* A sealed footprint much wider than the wavelengths is the sealed surface
 * near the centre line: the difference shrinks as the footprint widens. */
static void test_wide_footprint(void)
{
    const double as[] = {0.5, 2, 8, 32};
    const pv_receiver rc[] = {{0, 1}};
    const pv_hydraulic hyd[] = {PV_HYD_IMPERMEABLE, PV_HYD_MIXED};
    double du[4], dp[4];
    pv_err err;
    for (int i = 0; i < 4; i++) {
        double complex out[8];
        CHECK("wide/computed", z0_responses(as[i], 2, 2, hyd, 1, rc, out, &err) == 0, "%s", err.msg);
        du[i] = cabs(out[4 + PV_UZ] - out[PV_UZ]) / cabs(out[PV_UZ]);
        dp[i] = cabs(out[4 + PV_PF] - out[PV_PF]) / cabs(out[PV_PF]);
    }
    printf("# sealed footprint against the sealed surface at (0, 1 m), a = 0.5, 2, 8, 32 m: u_z %.2g %.2g %.2g %.2g, "
           "p_f %.2g %.2g %.2g %.2g\n", du[0], du[1], du[2], du[3], dp[0], dp[1], dp[2], dp[3]);
    CHECK("wide/approaches-sealed", du[3] < du[1] && du[1] < du[0] && dp[3] < dp[2] && dp[2] < dp[1] && dp[1] < dp[0],
          "u_z %.3g %.3g %.3g %.3g, p_f %.3g %.3g %.3g %.3g", du[0], du[1], du[2], du[3], dp[0], dp[1], dp[2], dp[3]);
    CHECK("wide/sealed-at-32m", du[3] < 1e-3 && dp[3] < 1e-3, "u_z %.3g p_f %.3g", du[3], dp[3]);
    CHECK("wide/not-sealed-at-0.5m", du[0] > 1e-2 && dp[0] > 0.1, "u_z %.3g p_f %.3g", du[0], dp[0]);
}

int main(void)
{
    PVT_SUITE("mixed");
    test_pressure_functions();
    test_surface_flux();
    test_drained_limit();
    test_convergence_in_K();
    test_reality();
    test_reciprocity_and_passivity();
    test_edge_continuity();
    test_wide_footprint();
    PVT_END();
}
