/* The closed-form half-space transfer functions (lib/halfspace.c,
 * pv_green) against the independent numerical oracle
 * (tests/oracle/biot_ode.h: first-order ODE in depth, eigen-solution).
 *
 * Grid: the paper's soil (Table 4, whole-soil density reading) with
 * b = 1e6 and 1e9 N s/m^4, the physics notes' test soil (undamped) and the
 * paper's soil as a single-phase elastic medium (damped and undamped); all
 * three hydraulic cases (for the elastic soils in one check per frequency);
 * w/2pi in {0.5, 2, 10, 50, 200, -0.5, -10, -200} Hz; horizontal wave
 * vectors (q, p) in units of k_S = |w|/c_S covering k = 0, q = 0 and p = 0
 * separately, negative components, k < k_S (propagating) and k up to 13 k_S,
 * plus a few fixed wave numbers in 1/m; depths z in {0, 0.5, 3, 10} m.
 *
 * Measure: G is made dimensionless with the oracle's natural scales
 * (displacements times khat = max(k, k_S), pressures divided by |mu|, the
 * inputs by |mu| or the hydraulic input's own scale; oracle_scales), and
 * the error of each entry is taken relative to the largest entry of its
 * column at that depth. Tolerance 1e-8, with an absolute floor of 1e-12 of
 * the column's surface scale carried to depth by the slowest-decaying mode
 * (see colscale). The oracle itself is good to about 5e-11 relative in this
 * range (test_biot_oracle_self). One check per (soil,
 * hydraulic case, frequency) reports the worst error and where it occurs. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../oracle/biot_ode.h"
#include "halfspace.h"
#include "harness.h"
#include "soil.h"

#define TWO_PI 6.283185307179586
#define TOL 1e-8

typedef struct {
    const char *name;
    pv_soil s;
} soil_case;

static const soil_case soils[] = {
    {"paper-b1e6", {.lambda = 14e6, .mu = 6e6, .rho = 1816, .rho_f = 1000, .m = 2500, .alpha = 0.97, .M = 5e9,
                    .b = 1e6, .delta = 0.05, .elastic = 0, .chi = 3e-7}},
    {"paper-b1e9", {.lambda = 14e6, .mu = 6e6, .rho = 1816, .rho_f = 1000, .m = 2500, .alpha = 0.97, .M = 5e9,
                    .b = 1e9, .delta = 0.05, .elastic = 0, .chi = 3e-10}},
    {"notes", {.lambda = 20e6, .mu = 10e6, .rho = 1990, .rho_f = 1000, .m = 2500, .alpha = 1.0, .M = 5.625e9,
               .b = 9.81e7, .delta = 0.0, .elastic = 0, .chi = 1e-8}},
    {"elastic", {.lambda = 14e6, .mu = 6e6, .rho = 1816, .rho_f = 1000, .m = 2500, .alpha = 0.97, .M = 5e9,
                 .b = 1e6, .delta = 0.05, .elastic = 1}},
    /* undamped: k < k_S propagates, Re gamma = 0, the radiation condition picks the sign */
    {"elastic-undamped", {.lambda = 14e6, .mu = 6e6, .rho = 1816, .rho_f = 1000, .m = 2500, .alpha = 0.97,
                          .M = 5e9, .b = 1e6, .delta = 0.0, .elastic = 1}},
};
#define NSOIL ((int)(sizeof soils / sizeof soils[0]))

static const double freqs[] = {0.5, 2, 10, 50, 200, -0.5, -10, -200}; /* Hz */
#define NFREQ ((int)(sizeof freqs / sizeof freqs[0]))
/* (q, p) in units of k_S */
static const double kq_rel[][2] = {{0, 0},       {0.5, 0},   {0, 0.8},  {-0.6, 0.9}, {1.2, -0.7}, {-1.5, 0},
                                   {-2.5, -1.5}, {4.0, 0.5}, {0, -6.0}, {-12, 5},    {0.03, 0}};
#define NKR ((int)(sizeof kq_rel / sizeof kq_rel[0]))
/* (q, p) in 1/m */
static const double kq_abs[][2] = {{0.3, 0}, {0, -0.2}, {-0.15, 0.4}, {2.0, 1.0}};
#define NKA ((int)(sizeof kq_abs / sizeof kq_abs[0]))
static const double depths[] = {0, 0.5, 3, 10};
#define NZ ((int)(sizeof depths / sizeof depths[0]))

static const char *hname(int h) { return h == 0 ? "permeable" : h == 1 ? "impermeable" : h == 2 ? "dpdz" : "leaky"; }
static const char *comp[4] = {"ux", "uy", "uz", "pf"};
static const char *input[4] = {"tx", "ty", "tz", "h"};

static oracle_soil to_oracle(const pv_soil *s)
{
    oracle_soil o = {s->lambda, s->mu, s->rho, s->rho_f, s->m, s->alpha, s->M, s->b, s->delta, s->elastic, s->chi};
    return o;
}

/* Column scale of the dimensionless state at depth z. Nominally the largest
 * entry of column j at z (relative tolerance TOL). But roundoff of either
 * method, ~ATOL of the column's surface scale, is carried to depth by the
 * slowest-decaying mode (factor |exp(lam z)|), while the column's own waves
 * may decay much faster: S waves at k = 0, z = 10 m, 200 Hz leave 3e-8 of the
 * surface value while the fast P wave carries residues of 1e-16 almost
 * undamped. So the error is accepted when below
 *   TOL * colmax(z) + ATOL * colmax(0) * max_m |exp(lam_m z)|,
 * i.e. the scale is floored at (ATOL / TOL) colmax(0) max_m |exp(lam_m z)|. */
#define ATOL 1e-12
static double colscale(const oracle_sol *o, double z, double complex S[8][4], int j, const int *rows, int n)
{
    double rs[8], cs[4], cm = 0, c0 = 0, dec = 0;
    double complex S0[8][4];
    oracle_scales(o, rs, cs);
    oracle_state(o, 0, S0, 0);
    for (int c = 0; c < o->nm; c++) dec = pvt_max(dec, exp(creal(o->lam[c]) * z));
    for (int i = 0; i < n; i++) {
        int r = rows[i];
        cm = pvt_max(cm, cabs(S[r][j]) * rs[r] * cs[j]);
        c0 = pvt_max(c0, cabs(S0[r][j]) * rs[r] * cs[j]);
    }
    return pvt_max(pvt_max(cm, ATOL / TOL * c0 * dec), 1e-300);
}

/* worst dimensionless error of G against the oracle state S (depth z) over
 * the n x n block (n = 4 Biot, 3 elastic), relative to each column's scale */
static double compare(const oracle_sol *o, double z, double complex S[8][4], double complex G[4][4], int n, int *wi,
                      int *wj)
{
    static const int rows[4] = {0, 1, 2, 3};
    double rs[8], cs[4], worst = 0;
    oracle_scales(o, rs, cs);
    for (int j = 0; j < n; j++) {
        double cm = colscale(o, z, S, j, rows, n);
        for (int i = 0; i < n; i++) {
            double e = cabs(G[i][j] - S[i][j]) * rs[i] * cs[j] / cm;
            if (pvt_worse(e, worst)) worst = e, *wi = i, *wj = j;
        }
    }
    return worst;
}

static void test_green(void)
{
    for (int si = 0; si < NSOIL; si++) {
        const pv_soil *ps = &soils[si].s;
        oracle_soil os = to_oracle(ps);
        const int el = ps->elastic, n = el ? 3 : 4;
        /* elastic soils: the hydraulic case must not matter, one check covers all three */
        for (int hc = 0; hc < (el ? 1 : PV_HYD_SURFACE_COUNT); hc++)
            for (int fi = 0; fi < NFREQ; fi++) {
                double w = TWO_PI * freqs[fi], ks = fabs(w) / sqrt(ps->mu / ps->rho);
                char name[128], where[320] = "";
                snprintf(name, sizeof name, "green/%s/%s/f=%gHz", soils[si].name, el ? "any-hydraulic" : hname(hc),
                         freqs[fi]);
                pv_ground_freq hf;
                pv_err err = {0};
                if (pv_halfspace_init(&hf, ps, w, &err)) {
                    CHECK(name, 0, "pv_halfspace_init failed: %s", err.msg);
                    continue;
                }
                double worst = 0, fluid = 0;
                int fails = 0;
                for (int hyd = hc; hyd < (el ? PV_HYD_SURFACE_COUNT : hc + 1); hyd++)
                    for (int ki = 0; ki < NKR + NKA; ki++) {
                        double q = ki < NKR ? kq_rel[ki][0] * ks : kq_abs[ki - NKR][0];
                        double p = ki < NKR ? kq_rel[ki][1] * ks : kq_abs[ki - NKR][1];
                        oracle_sol o;
                        if (oracle_solve(&os, hyd, q, p, w, &o)) {
                            fails++;
                            continue;
                        }
                        for (int zi = 0; zi < NZ; zi++) {
                            double complex S[8][4], G[4][4];
                            oracle_state(&o, depths[zi], S, 0);
                            memset(G, 0, sizeof G);
                            pv_green(&hf, (pv_hydraulic)hyd, q, p, depths[zi], G);
                            int wi = 0, wj = 0;
                            double e = compare(&o, depths[zi], S, G, n, &wi, &wj);
                            if (pvt_worse(e, worst)) {
                                worst = e;
                                snprintf(where, sizeof where,
                                         "%s(q,p)=(%.4g,%.4g)/m z=%g G[%s][%s]: closed %.10g%+.10gi, oracle %.10g%+.10gi",
                                         el ? hname(hyd) : "", q, p, depths[zi], comp[wi], input[wj], creal(G[wi][wj]),
                                         cimag(G[wi][wj]), creal(S[wi][wj]), cimag(S[wi][wj]));
                            }
                            if (el) /* no fluid: the p_f row and the h column must vanish */
                                for (int t = 0; t < 4; t++) {
                                    fluid = pvt_max(fluid, cabs(G[3][t]));
                                    fluid = pvt_max(fluid, cabs(G[t][3]));
                                }
                        }
                    }
                if (el)
                    CHECK(name, fails == 0 && worst < TOL && fluid == 0,
                          "worst rel err %.3g at %s; max |p_f row, h column| %.3g; %d oracle failures", worst, where, fluid,
                          fails);
                else
                    CHECK(name, fails == 0 && worst < TOL, "worst rel err %.3g at %s; %d oracle failures", worst, where,
                          fails);
            }
    }
}

/* pv_green_rotated: the wave vector along x, A[{ur,uz,pf}][{tr,tz,h}] and
 * the SH compliance against the oracle at (k, 0); one check per soil and case */
static void test_rotated(void)
{
    static const int idx[3] = {0, 2, 3};
    for (int si = 0; si < NSOIL; si++) {
        const pv_soil *ps = &soils[si].s;
        oracle_soil os = to_oracle(ps);
        int n = ps->elastic ? 2 : 3;
        for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++) {
            char name[128], where[256] = "";
            snprintf(name, sizeof name, "green-rotated/%s/%s", soils[si].name, hname(hyd));
            double worst = 0;
            int fails = 0;
            for (int fi = 0; fi < NFREQ; fi++) {
                double w = TWO_PI * freqs[fi], ks = fabs(w) / sqrt(ps->mu / ps->rho);
                pv_ground_freq hf;
                pv_err err = {0};
                if (pv_halfspace_init(&hf, ps, w, &err)) {
                    fails++;
                    continue;
                }
                static const double kr[] = {0, 0.5, 1.5, 4, 12};
                for (int ki = 0; ki < (int)(sizeof kr / sizeof kr[0]); ki++) {
                    double k = kr[ki] * ks;
                    oracle_sol o;
                    if (oracle_solve(&os, hyd, k, 0, w, &o)) {
                        fails++;
                        continue;
                    }
                    double rs[8], cs[4];
                    oracle_scales(&o, rs, cs);
                    for (int zi = 0; zi < NZ; zi++) {
                        double complex S[8][4], A[3][3], sh = 0;
                        memset(A, 0, sizeof A);
                        oracle_state(&o, depths[zi], S, 0);
                        pv_green_rotated(&hf, (pv_hydraulic)hyd, k, depths[zi], A, &sh);
                        for (int j = 0; j < n; j++) {
                            double cm = colscale(&o, depths[zi], S, idx[j], idx, n);
                            for (int i = 0; i < n; i++) {
                                double e = cabs(A[i][j] - S[idx[i]][idx[j]]) * rs[idx[i]] * cs[idx[j]] / cm;
                                if (pvt_worse(e, worst))
                                    worst = e, snprintf(where, sizeof where, "f=%g k=%gk_S z=%g A[%d][%d]", freqs[fi],
                                                        kr[ki], depths[zi], i, j);
                            }
                        }
                        double e = cabs(sh - S[1][1]) / pvt_max(cabs(S[1][1]), 1e-290);
                        if (pvt_worse(e, worst))
                            worst = e, snprintf(where, sizeof where, "f=%g k=%gk_S z=%g SH", freqs[fi], kr[ki], depths[zi]);
                    }
                }
            }
            CHECK(name, fails == 0 && worst < TOL, "worst rel err %.3g at %s; %d failures", worst, where, fails);
        }
    }
}

/* real time signals: G(-q,-p,-w) = conj G(q,p,w), on the closed form itself */
static void test_conjugate(void)
{
    for (int si = 0; si < NSOIL; si++) {
        const pv_soil *ps = &soils[si].s;
        oracle_soil os = to_oracle(ps);
        char name[128], where[256] = "";
        snprintf(name, sizeof name, "green-conjugate-symmetry/%s", soils[si].name);
        double worst = 0;
        int fails = 0;
        for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++)
            for (int fi = 0; fi < 5; fi++) {
                double w = TWO_PI * freqs[fi], ks = fabs(w) / sqrt(ps->mu / ps->rho);
                pv_ground_freq hp, hm;
                pv_err err = {0};
                if (pv_halfspace_init(&hp, ps, w, &err) || pv_halfspace_init(&hm, ps, -w, &err)) {
                    fails++;
                    continue;
                }
                for (int ki = 0; ki < NKR; ki++) {
                    double q = kq_rel[ki][0] * ks, p = kq_rel[ki][1] * ks;
                    oracle_sol o;
                    if (oracle_solve(&os, hyd, q, p, w, &o)) {
                        fails++;
                        continue;
                    }
                    double complex G[4][4], Gm[4][4], S[8][4];
                    memset(G, 0, sizeof G);
                    memset(Gm, 0, sizeof Gm);
                    pv_green(&hp, (pv_hydraulic)hyd, q, p, 0.5, G);
                    pv_green(&hm, (pv_hydraulic)hyd, -q, -p, 0.5, Gm);
                    for (int i = 0; i < 4; i++)
                        for (int j = 0; j < 4; j++) S[i][j] = conj(Gm[i][j]);
                    int wi = 0, wj = 0;
                    double e = compare(&o, 0.5, S, G, ps->elastic ? 3 : 4, &wi, &wj);
                    if (pvt_worse(e, worst))
                        worst = e, snprintf(where, sizeof where, "%s f=%g k=(%g,%g)k_S G[%s][%s]", hname(hyd), freqs[fi],
                                            kq_rel[ki][0], kq_rel[ki][1], comp[wi], input[wj]);
                }
            }
        CHECK(name, fails == 0 && worst < 1e-12, "worst rel %.3g at %s; %d failures", worst, where, fails);
    }
}

int main(void)
{
    PVT_SUITE("halfspace_oracle");
    test_green();
    test_rotated();
    test_conjugate();
    PVT_END();
}
