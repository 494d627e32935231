/* Edge cases of the ground physics that an ordinary run rarely meets:
 * the static point w = 0, the mode transforms at and near their removable
 * singularities, the accuracy of the p quadrature as documented, and
 * reciprocity (which the paper's dp/dz = 0 condition breaks). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ground.h"
#include "harness.h"
#include "projection.h"

/* The paper's Table 4 soil, as pvkernel's preset has it (b = 1e6 N s/m^4). */
static pv_soil paper_soil(void)
{
    pv_soil s;
    pv_soil_preset("paper", &s);
    return s;
}

/* w = 0 is undamped: the static response is real and Boussinesq's. */
static void test_static_point(void)
{
    pv_soil s = paper_soil();
    pv_ground_freq hf;
    pv_err err;
    CHECK("static/init", pv_halfspace_init(&hf, &s, 0.0, &err) == 0, "%s", err.msg);
    double nu = s.lambda / (2 * (s.lambda + s.mu));
    for (int h = 0; h < 2; h++) {
        double complex G[4][4], Gm[4][4];
        pv_green(&hf, (pv_hydraulic)h, 1.0, 0.0, 0.0, G);
        char name[64];
        snprintf(name, sizeof name, "static/uz-tz-boussinesq/%s", pv_hydraulic_name(h));
        CHECK(name, fabs(creal(G[PV_UZ][PV_TZ]) - (1 - nu) / s.mu) <= 1e-14 * (1 - nu) / s.mu &&
                        cimag(G[PV_UZ][PV_TZ]) == 0,
              "uz.tz = %.15g%+.3gi, want the real (1 - nu)/(mu k) = %.15g", creal(G[PV_UZ][PV_TZ]),
              cimag(G[PV_UZ][PV_TZ]), (1 - nu) / s.mu);
        /* reality at w = 0: G(-q, -p, 0) = conj G(q, p, 0) */
        pv_green(&hf, (pv_hydraulic)h, 0.7, -0.4, 0.3, G);
        pv_green(&hf, (pv_hydraulic)h, -0.7, 0.4, 0.3, Gm);
        double worst = 0, scale = 0;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                worst = pvt_max(worst, cabs(Gm[i][j] - conj(G[i][j])));
                scale = pvt_max(scale, cabs(G[i][j]));
            }
        snprintf(name, sizeof name, "static/reality/%s", pv_hydraulic_name(h));
        CHECK(name, worst <= 1e-15 * scale, "|G(-k, 0) - conj G(k, 0)| = %.3g of %.3g", worst, scale);
    }
}

/* f_m, g_m against a Gauss-Legendre integral over |y| < a, at the points
 * where the closed form divides 0 by 0 or nearly so. */
static void test_mode_transforms_near_roots(void)
{
    const double a = 4;
    double worst = 0;
    for (int m = 0; m < 5; m++) {
        double pm = m * M_PI / a;
        double ps[] = {0, 1e-9, 1e-7, 1e-6, 2e-6, 1e-4, pm * (1 + 1e-13), pm * (1 - 1e-11),
                       pm * (1 + 1e-9), pm * (1 - 1e-7), pm * (1 + 1e-5), -pm * (1 + 1e-9)};
        for (size_t k = 0; k < sizeof ps / sizeof ps[0]; k++) {
            double p = ps[k];
            /* 64-point Gauss-Legendre on 64 panels: exact to round-off for these smooth integrands */
            long double fi = 0, gi = 0;
            const int np = 64;
            for (int c = 0; c < np; c++) {
                long double lo = -a + 2.0L * a * c / np, h = 2.0L * a / np;
                for (int g = 0; g < 3; g++) { /* 3-point Gauss on each of 64 panels */
                    static const long double x3[3] = {-0.774596669241483377035853079956L, 0.0L,
                                                      0.774596669241483377035853079956L};
                    static const long double w3[3] = {5.0L / 9, 8.0L / 9, 5.0L / 9};
                    long double y = lo + h * (x3[g] + 1) / 2, wt = w3[g] * h / 2;
                    fi += wt * cosl(m * M_PI / a * y) * cosl(p * y);
                    gi += wt * sinl(m * M_PI / a * y) * sinl(p * y);
                }
            }
            /* f = int cos(pm y) e^{-ipy} dy (real), g = -i int sin(pm y) sin(p y) dy */
            double ef = fabs(pv_mode_f(m, a, p) - (double)fi);
            double eg = cabs(pv_mode_g(m, a, p) - (-I * (double)gi));
            worst = pvt_max(worst, pvt_max(ef, eg) / a);
        }
    }
    /* 3-point Gauss on 64 panels of an integrand with |p| a <= 5: error ~1e-10 */
    CHECK("modes/near-removable-singularities", worst < 3e-9, "worst error %.3g of a", worst);
    /* the removable points themselves, exactly */
    CHECK_CLOSE("modes/f0-at-p0", pv_mode_f(0, a, 0.0), 2 * a, 1e-15, 0);
    CHECK_CLOSE("modes/f0-at-1e-7", pv_mode_f(0, a, 1e-7), 2 * a * sin(1e-7 * a) / (1e-7 * a), 1e-15, 0);
    CHECK_CLOSE("modes/f3-at-p3", pv_mode_f(3, a, 3 * M_PI / a), a, 1e-15, 0);
    CHECK_CLOSE("modes/f3-near-p3", pv_mode_f(3, a, 3 * M_PI / a * (1 + 1e-10)), a, 1e-9, 0);
}

/* The documented accuracy of accuracy=2 (docs/TOOLS-kernel.md): level 2
 * against level 4, relative to the largest entry of each output. */
static void test_quadrature_accuracy(void)
{
    pv_soil s = paper_soil();
    pv_receiver rc[] = {{0, 0}, {2, 0}, {4, 0}, {6, 0}, {10, 0}, {0, 1}, {0, 3}, {5, 2}};
    const size_t nr = sizeof rc / sizeof rc[0];
    double worst_c = 0, worst_s = 0, worst_e = 0, worst_d = 0;
    double qs[] = {0.05, 0.5, 2.0};
    for (size_t iq = 0; iq < 3; iq++) {
        pv_ground_case gc = {.soil = s, .V = 250 / 3.6, .Omega = 0, .nhyd = 2,
                             .hyd = {PV_HYD_PERMEABLE, PV_HYD_IMPERMEABLE}, .nr = nr, .rc = rc};
        gc.proj = (pv_proj_opts){.a = 4, .M = 8, .accuracy = 2};
        size_t lc = pv_ground_compliance_len(&gc), lr = pv_ground_receivers_len(&gc);
        double complex *C2 = malloc(lc * sizeof *C2), *C4 = malloc(lc * sizeof *C4);
        double complex *R2 = malloc(lr * sizeof *R2), *R4 = malloc(lr * sizeof *R4);
        pv_err err;
        int rc2 = pv_ground_at(&gc, qs[iq], C2, R2, NULL, &err);
        gc.proj.accuracy = 4;
        int rc4 = pv_ground_at(&gc, qs[iq], C4, R4, NULL, &err);
        CHECK("accuracy/computed", rc2 == 0 && rc4 == 0, "%s", err.msg);
        double mc = 0, dc = 0;
        for (size_t i = 0; i < lc; i++) {
            mc = pvt_max(mc, cabs(C4[i]));
            dc = pvt_max(dc, cabs(C2[i] - C4[i]));
        }
        worst_c = pvt_max(worst_c, dc / mc);
        /* receivers: [hyd][receiver][component 4][input 3M]; per receiver and component */
        size_t N = pv_proj_size(8);
        /* per receiver: the displacements together, the pore pressure apart
         * (uy vanishes on the centre line, pf on a drained surface) */
        for (size_t h = 0; h < 2; h++)
            for (size_t r = 0; r < nr; r++)
                for (int grp = 0; grp < 2; grp++) {
                    double m = 0, d = 0;
                    for (size_t i = grp ? 3 : 0; i < (grp ? 4u : 3u); i++) {
                        const double complex *a2 = R2 + ((h * nr + r) * 4 + i) * N, *a4 = R4 + ((h * nr + r) * 4 + i) * N;
                        for (size_t j = 0; j < N; j++) {
                            m = pvt_max(m, cabs(a4[j]));
                            d = pvt_max(d, cabs(a2[j] - a4[j]));
                        }
                    }
                    if (getenv("PVT_VERBOSE"))
                        printf("# q=%g h=%zu y=%g z=%g %s: max %.3g diff %.3g\n", qs[iq], h, rc[r].y, rc[r].z,
                               grp ? "pf" : "u", m, d);
                    if (!(m > 1e-30) || (grp && rc[r].z == 0 && h == 0))
                        continue; /* pf = 0 on the drained surface: nothing to compare */
                    if (rc[r].z == 0 && fabs(rc[r].y) == gc.proj.a)
                        worst_e = pvt_max(worst_e, d / m);
                    else if (rc[r].z == 0)
                        worst_s = pvt_max(worst_s, d / m);
                    else
                        worst_d = pvt_max(worst_d, d / m);
                }
        free(C2);
        free(C4);
        free(R2);
        free(R4);
    }
    printf("# accuracy=2 vs 4: compliance %.2g, surface receivers %.2g (at the footprint edge %.2g), "
           "depth receivers %.2g\n", worst_c, worst_s, worst_e, worst_d);
    /* the bounds docs/TOOLS-kernel.md states: a surface receiver's p integral
     * has an algebraic tail beyond the cutoff that the quadrature omits */
    CHECK("accuracy/compliance", worst_c < 1e-8, "%.3g (docs: 2e-9)", worst_c);
    CHECK("accuracy/depth-receivers", worst_d < 1e-10, "%.3g (docs: 1e-11)", worst_d);
    CHECK("accuracy/surface-receivers", worst_s < 3e-4, "%.3g (docs: 1.3e-4)", worst_s);
    CHECK("accuracy/surface-receivers-at-edge", worst_e < 3e-3, "%.3g (docs: 1.2e-3)", worst_e);
}

/* Reciprocity of the surface tractions: G_ij(q, p) = G_ji(-q, -p), for the
 * permeable and the w_z = 0 surfaces; the dp/dz = 0 surface is not reciprocal
 * (docs/THEORY.md): the test pins how far it is from it. */
static void test_reciprocity(void)
{
    pv_soil s = paper_soil();
    double fs[] = {5, 30, 60};
    for (int h = 0; h < 3; h++) {
        double worst = 0;
        for (int f = 0; f < 3; f++) {
            pv_ground_freq hf;
            pv_err err;
            pv_halfspace_init(&hf, &s, 2 * M_PI * fs[f], &err);
            double ks = 2 * M_PI * fs[f] / sqrt(s.mu / s.rho);
            double kk[][2] = {{0.3, 0.2}, {0.9, -0.5}, {0.2, 1.3}, {1.6, 0.1}};
            for (int k = 0; k < 4; k++) {
                double q = kk[k][0] * ks, p = kk[k][1] * ks;
                double complex G[4][4], Gm[4][4];
                pv_green(&hf, (pv_hydraulic)h, q, p, 0.0, G);
                pv_green(&hf, (pv_hydraulic)h, -q, -p, 0.0, Gm);
                double scale = 0, d = 0;
                for (int i = 0; i < 3; i++)
                    for (int j = 0; j < 3; j++) {
                        scale = pvt_max(scale, cabs(G[i][j]));
                        d = pvt_max(d, cabs(G[i][j] - Gm[j][i]));
                    }
                worst = pvt_max(worst, d / scale);
            }
        }
        char name[64];
        snprintf(name, sizeof name, "reciprocity/%s", pv_hydraulic_name(h));
        printf("# reciprocity defect of the %s surface: %.3g\n", pv_hydraulic_name(h), worst);
        if (h == PV_HYD_DPDZ)
            CHECK(name, worst > 1e-2, "defect %.3g: the dp/dz = 0 surface came out reciprocal", worst);
        else
            CHECK(name, worst < 1e-12, "defect %.3g", worst);
    }
}

int main(void)
{
    PVT_SUITE("physics_edges");
    test_static_point();
    test_mode_transforms_near_roots();
    test_quadrature_accuracy();
    test_reciprocity();
    PVT_END();
}
