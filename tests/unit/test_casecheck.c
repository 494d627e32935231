/* Issue 21's shared checks in the library: the case check of combined inputs
 * (every key of either side compared, an explicit list of what may differ,
 * prefixes, a key that one side lacks), the labels a timetable line declares
 * against its history, the q-grid validator (spacing, q.dq against the
 * values, uniformity, the half grid's start), and pvrough's receptance rows
 * (the phase recurrence against the direct sum) and elimination (residual). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "casecheck.h"
#include "dynrun.h"
#include "harness.h"
#include "qstream.h"
#include "wheelrail.h"

static void put(pv_meta *m, const char *k, const char *v) { pv_meta_set(m, k, "%s", v); }

static void test_case_check(void)
{
    PVT_SUITE("casecheck");
    pv_err err = {0};
    pv_meta a = {0}, b = {0};
    put(&a, "soil.mu", "6000000");
    put(&a, "load.omega", "100");
    put(&a, "error.quadrature", "1e-4");
    put(&a, "q", "0.5"); /* per q: never compared */
    put(&b, "soil.mu", "6000000");
    put(&b, "load.omega", "125");
    put(&b, "error.quadrature", "3e-4");
    put(&b, "q", "0.7");
    CHECK("grid-may-differ-in-omega", pv_case_check(&a, "a", &b, "b", PV_CASE_GRID_DIFFER, &err) == 0, "%s", err.msg);
    CHECK("omega-compared-without-list", pv_case_check(&a, "a", &b, "b", NULL, &err) != 0 &&
          strstr(err.msg, "load.omega=125 in b, 100 in a"), "%s", err.msg);
    put(&b, "soil.mu", "7000000");
    CHECK("site-differs", pv_case_check(&a, "a", &b, "b", PV_CASE_GRID_DIFFER, &err) != 0 &&
          strstr(err.msg, "b: not the case of a: soil.mu=7000000 in b, 6000000 in a"), "%s", err.msg);
    put(&b, "soil.mu", "6000000");
    put(&b, "embankment.d", "0.5"); /* a key the first lacks */
    CHECK("extra-key-differs", pv_case_check(&a, "a", &b, "b", PV_CASE_GRID_DIFFER, &err) != 0 &&
          strstr(err.msg, "embankment.d=0.5 there, a has no embankment.d"), "%s", err.msg);
    CHECK("missing-key-differs", pv_case_check(&b, "b", &a, "a", PV_CASE_GRID_DIFFER, &err) != 0 &&
          strstr(err.msg, "a: not the case of b: embankment.d=0.5 there, a has no embankment.d"), "%s", err.msg);
    static const char *const emb[] = {"embankment.", NULL};
    CHECK("prefix-may-differ", pv_case_check(&a, "a", &b, "b", emb, &err) != 0 &&
          strstr(err.msg, "load.omega"), "%s", err.msg);
    static const char *const both[] = {"embankment.", "load.omega", NULL};
    CHECK("prefix-and-key", pv_case_check(&a, "a", &b, "b", both, &err) == 0, "%s", err.msg);
    static const char *const notprefix[] = {"embankment", "load.omega", NULL};
    CHECK("a-name-without-dot-is-one-key", pv_case_check(&a, "a", &b, "b", notprefix, &err) != 0, "accepted");
    pv_meta_free(&a);
    pv_meta_free(&b);
}

static void test_labels(void)
{
    PVT_SUITE("casecheck-labels");
    pv_err err = {0};
    pv_meta m = {0};
    put(&m, "train.name", "freight: locomotive and four wagons");
    put(&m, "load.speed", "22.222222222222221");
    double V = 80 / 3.6;
    CHECK("first-word", pv_case_check_labels(&m, "h.pv", "tt", "freight", V, &err) == 0, "%s", err.msg);
    CHECK("case-aside", pv_case_check_labels(&m, "h.pv", "tt", "Freight", V, &err) == 0, "%s", err.msg);
    CHECK("whole-name", pv_case_check_labels(&m, "h.pv", "tt", "freight: locomotive and four wagons", V, &err) == 0,
          "%s", err.msg);
    CHECK("prefix-is-not-a-word", pv_case_check_labels(&m, "h.pv", "tt", "fre", V, &err) != 0, "accepted");
    CHECK("other-train", pv_case_check_labels(&m, "h.pv", "tt", "ice3", V, &err) != 0 &&
          strstr(err.msg, "tt: train=ice3, but h.pv is the train 'freight"), "%s", err.msg);
    CHECK("other-speed", pv_case_check_labels(&m, "h.pv", "tt", "freight", V * (1 + 1e-5), &err) != 0 &&
          strstr(err.msg, "h.pv is at 80 km/h"), "%s", err.msg);
    CHECK("speed-to-1e-6", pv_case_check_labels(&m, "h.pv", "tt", "freight", V * (1 + 1e-7), &err) == 0, "%s",
          err.msg);
    pv_meta none = {0};
    CHECK("no-labels-in-history", pv_case_check_labels(&none, "h.pv", "tt", "freight", V, &err) != 0, "accepted");
    pv_meta_free(&m);
}

static void test_q_grid(void)
{
    PVT_SUITE("qgrid");
    pv_err err = {0};
    enum { N = 64 };
    double q[N], dq = 0.015707963267948967, got;
    for (int n = 0; n < N; n++)
        q[n] = (n - (N - 1) / 2.0) * dq;
    CHECK("whole-grid", pv_q_grid_check(q, N, dq, 0, "s", &got, &err) == 0 && fabs(got - dq) < 1e-15, "%s",
          err.msg);
    CHECK("no-q.dq", pv_q_grid_check(q, N, 0, 0, "s", &got, &err) == 0 && fabs(got - dq) < 1e-15, "%s", err.msg);
    CHECK("q.dq-1e-30", pv_q_grid_check(q, N, 1e-30, 0, "s", &got, &err) != 0 && strstr(err.msg, "disagrees"),
          "%s", err.msg);
    CHECK("q.dq-1e-8", pv_q_grid_check(q, N, 1e-8, 0, "s", &got, &err) != 0, "accepted");
    CHECK("q.dq-off-by-1e-5", pv_q_grid_check(q, N, dq * (1 + 1e-5), 0, "s", &got, &err) != 0, "accepted");
    CHECK("q.dq-off-by-1e-9", pv_q_grid_check(q, N, dq * (1 + 1e-9), 0, "s", &got, &err) == 0, "%s", err.msg);
    CHECK("one-q-takes-q.dq", pv_q_grid_check(q, 1, dq, 0, "s", &got, &err) == 0 && got == dq, "%s", err.msg);
    CHECK("one-q-without-q.dq", pv_q_grid_check(q, 1, 0, 0, "s", &got, &err) != 0, "accepted");
    CHECK("half-needs-dq/2", pv_q_grid_check(q, N, dq, 1, "s", &got, &err) != 0 && strstr(err.msg, "dq/2"), "%s",
          err.msg);
    double h[N];
    for (int n = 0; n < N; n++)
        h[n] = (n + 0.5) * dq;
    CHECK("half-grid", pv_q_grid_check(h, N, dq, 1, "s", &got, &err) == 0, "%s", err.msg);
    q[17] += 1e-3 * dq;
    CHECK("bent", pv_q_grid_check(q, N, dq, 0, "s", &got, &err) != 0 && strstr(err.msg, "q[17]"), "%s", err.msg);
    q[17] = NAN;
    CHECK("nan-q", pv_q_grid_check(q, N, dq, 0, "s", &got, &err) != 0, "accepted");
    for (int n = 0; n < N; n++)
        q[n] = -n * dq;
    CHECK("decreasing", pv_q_grid_check(q, N, 0, 0, "s", &got, &err) != 0 && strstr(err.msg, "does not increase"),
          "%s", err.msg);
}

/* The receptance rows against the direct sum with cexp per term, on a long
 * grid (the recurrence's error would grow with it unrestarted), and the
 * elimination's residual on the system they make. */
static void test_receptance(void)
{
    PVT_SUITE("receptance-row");
    enum { NQ = 4096, NA = 12 };
    double dq = 2 * M_PI / 3000, q0 = -(NQ - 1) / 2.0 * dq, pos[NA];
    double complex *H = malloc(NQ * sizeof *H), A[NA * NA], A0[NA * NA];
    for (long i = 0; i < NQ; i++) {
        double q = q0 + (double)i * dq;
        H[i] = 1e-9 / (1 + q * q - 0.3 * I * q + 0.1 * I);
    }
    for (int k = 0; k < NA; k++)
        pos[k] = 2.5 * k + 17.375 * (k / 2) + 0.001 * k * k;
    pv_err err = {0};
    CHECK("receptances", pv_receptances(NA, pos, 1, NQ, q0, dq, H, A, NULL, NULL, &err) == 0, "%s", err.msg);
    double worst = 0, scale = 0;
    for (int k = 0; k < NA; k++)
        for (int l = 0; l < NA; l++) {
            double complex s = 0;
            for (long i = 0; i < NQ; i++)
                s += H[i] * cexp(-I * (q0 + (double)i * dq) * (pos[k] - pos[l]));
            s *= dq / (2 * M_PI);
            worst = pvt_max(worst, cabs(A[k + NA * l] - s));
            scale = pvt_max(scale, cabs(s));
        }
    CHECK("recurrence-against-direct", !pvt_bad(worst, 1e-12 * scale), "max |diff| %g of %g", worst, scale);
    pv_receptances(NA, pos, 0, NQ, q0, dq, H, A0, NULL, NULL, &err);
    int zeros = 1;
    for (size_t k = 0; k < NA; k++)
        for (size_t l = 0; l < NA; l++)
            zeros &= l == k ? A0[k + NA * l] == A[k + NA * l] : A0[k + NA * l] == 0;
    CHECK("no-cross-only-the-diagonal", zeros, "off-diagonal entries or another A_kk");
    /* a train of equal cars repeats its distances: 4 cars of 4 axles (0, 2.5, 17.5, 20 in 25 m; one axle 1e-12 m
     * off) have 32 distinct ones of the 136 pairs (5 within a car, 9 per car spacing), and pairs of equal
     * distance get the same value */
    double cars[16];
    for (int k = 0; k < 16; k++)
        cars[k] = 25.0 * (k / 4) + (double[]){0, 2.5, 17.5, 20}[k % 4] + (k == 5 ? 1e-12 : 0);
    size_t nd = pv_receptance_distances(16, cars, 1);
    CHECK("distances-of-equal-cars", nd == 32, "%zu distinct distances", nd);
    double complex B[16 * 16];
    pv_receptances(16, cars, 1, NQ, q0, dq, H, B, NULL, NULL, &err);
    CHECK("equal-distance-equal-value", B[4 + 16 * 0] == B[8 + 16 * 4] && B[0 + 16 * 4] == B[4 + 16 * 8] &&
          B[1 + 16 * 0] != B[0 + 16 * 1], "A(25 m) or A(-25 m) differ between pairs, or A(2.5) = A(-2.5)");
    /* the system (A + d I) x = b by elimination: residual to round-off */
    double complex M[NA * NA], x[NA], b[NA], d = 2e-9 + 1e-10 * I;
    for (int e = 0; e < NA * NA; e++)
        M[e] = A[e];
    for (int k = 0; k < NA; k++) {
        M[k + NA * k] += d;
        b[k] = x[k] = cexp(I * 0.7 * k);
    }
    CHECK("solve", pv_csolve(NA, M, x) == 0, "singular");
    double res = 0, bs = 0;
    for (int k = 0; k < NA; k++) {
        double complex s = d * x[k];
        for (int l = 0; l < NA; l++)
            s += A[k + NA * l] * x[l];
        res = pvt_max(res, cabs(s - b[k]));
        bs = pvt_max(bs, cabs(b[k]));
    }
    CHECK("solve-residual", !pvt_bad(res, 1e-12 * bs), "residual %g", res);
    free(H);
}

/* pvrlevels' band energies: a value whose receiver frequency lies in a band
 * counts |w L|^2 dq / (2 pi V) there; one at w = 0 exactly, one above 80 Hz
 * and the other component count nowhere. */
static void test_band_energies(void)
{
    PVT_SUITE("band-energies");
    enum { NQ = 5 };
    pv_dyn_run R;
    memset(&R, 0, sizeof R);
    R.ca.ax[0].n = 2; /* components */
    R.ca.ax[1].n = 1; /* receivers */
    R.ca.ax[2].n = 1; /* cases */
    R.nval = 2;
    R.nq = NQ;
    R.V = 25;
    R.dq = 0.01;
    R.omega = 2 * M_PI * 10; /* f = |10 + q V / 2 pi| */
    double q[NQ] = {0, -2 * M_PI * 10 / 25, 2 * M_PI * 90 / 25, 2 * M_PI * 2.5 / 25, 2 * M_PI * 2.6 / 25};
    double complex L[2 * NQ] = {0};
    for (int n = 0; n < NQ; n++)
        L[2 * n + 1] = 1e-6 * (n + 1) + 2e-6 * I; /* component 1 */
    L[0] = 5; /* component 0: not asked */
    R.q = q;
    R.L = L;
    double E[20] = {0};
    pv_dyn_run_band_energies(&R, 1, 20, E);
    double w0 = 2 * M_PI * 10, w3 = 2 * M_PI * 12.5, w4 = 2 * M_PI * 12.6, k = R.dq / (2 * M_PI * R.V);
    double e10 = w0 * w0 * (1e-12 + 4e-12) * k; /* q = 0: 10 Hz, band 10 */
    double e12 = (w3 * w3 * (16e-12 + 4e-12) + w4 * w4 * (25e-12 + 4e-12)) * k; /* 12.5 and 12.6 Hz: band 11 */
    CHECK_CLOSE("band-10Hz", E[10], e10, 1e-14, 0);
    CHECK_CLOSE("band-12.5Hz", E[11], e12, 1e-14, 0);
    double rest = 0;
    for (int b = 0; b < 20; b++)
        rest += b == 10 || b == 11 ? 0 : fabs(E[b]);
    CHECK("nothing-elsewhere", rest == 0, "%g outside bands 10 and 11 (w = 0 or 100 Hz counted)", rest);
    CHECK("band-edges", fabs(pv_third_octave_lo(10) - 8.912509381337455) < 1e-12 &&
          fabs(pv_third_octave_hi(19) - 89.12509381337456) < 1e-11, "%.16g %.16g", pv_third_octave_lo(10),
          pv_third_octave_hi(19));
}

int main(void)
{
    test_band_energies();
    test_case_check();
    test_labels();
    test_q_grid();
    test_receptance();
    PVT_END();
}
