/* Projection of the half-space onto the footprint modes: algebra, consistency
 * between the compliance and the receiver functions, symmetry, convergence. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "halfspace.h"
#include "harness.h"
#include "projection.h"

static pv_soil paper_soil(double b)
{
    pv_soil s = {.lambda = 14e6, .mu = 6e6, .rho = 1816, .rho_f = 1000, .m = 2500,
                 .alpha = 0.97, .M = 5e9, .b = b, .delta = 0.05, .elastic = 0};
    return s;
}

static double maxabs(const double complex *v, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++) m = pvt_max(m, cabs(v[i]));
    return m;
}

static void test_mode_transforms(void)
{
    /* f_m, g_m against direct Gauss integration over |y| < a */
    double a = 4, worst = 0;
    for (int m = 0; m < 6; m++)
        for (double p = 0.03; p < 12; p += 0.77) {
            double complex fi = 0, gi = 0;
            int n = 4000;
            for (int k = 0; k < n; k++) {
                double y = -a + (k + 0.5) * 2 * a / n, h = 2 * a / n;
                fi += cos(m * M_PI * y / a) * cexp(-I * p * y) * h;
                gi += sin(m * M_PI * y / a) * cexp(-I * p * y) * h;
            }
            worst = pvt_max(worst, cabs(fi - pv_mode_f(m, a, p)));
            worst = pvt_max(worst, cabs(gi - pv_mode_g(m, a, p)));
        }
    CHECK("mode-transforms-closed-form", worst < 1e-5, "worst abs err %.3g", worst);
    CHECK_CLOSE("mode-f-at-pm", pv_mode_f(3, a, 3 * M_PI / a), a, 1e-12, 0);
}

/* The compliance is the receiver response projected on the modes: integrate
 * the surface receiver functions over the footprint with cos / sin weights. */
static void test_consistency(void)
{
    pv_soil s = paper_soil(1e6);
    pv_proj_opts o = {.a = 4, .M = 6, .accuracy = 2};
    double q = 0.4, w = 2 * M_PI * 12;
    pv_ground_freq hf;
    pv_err e;
    pv_halfspace_init(&hf, &s, w, &e);
    int ny = 48;
    pv_receiver *rc = malloc(ny * sizeof *rc);
    double *wy = malloc(ny * sizeof *wy);
    /* Gauss-Legendre in y would be nicer; a fine midpoint rule is enough here */
    for (int k = 0; k < ny; k++) {
        rc[k].y = -o.a + (k + 0.5) * 2 * o.a / ny;
        rc[k].z = 0;
        wy[k] = 2 * o.a / ny;
    }
    pv_quad Q;
    pv_quad_build(&Q, &hf, q, o.a, &o, &e);
    size_t N = pv_proj_size(o.M);
    double complex *C = malloc(N * N * sizeof *C), *R = malloc(ny * 4 * N * sizeof *R);
    double complex *Cr = calloc(N * N, sizeof *Cr);
    for (int hyd = 0; hyd < 2; hyd++) {
        pv_project_compliance(&hf, 1, (pv_hydraulic[]){hyd}, q, &Q, &o, C, &e);
        pv_project_receivers(&hf, hyd, q, &Q, &o, ny, rc, R, &e);
        memset(Cr, 0, N * N * sizeof *Cr);
        for (int k = 0; k < ny; k++)
            for (int ci = 0; ci < 3; ci++)
                for (int mo = 0; mo < o.M; mo++) {
                    double py = mo * M_PI / o.a * rc[k].y;
                    double psi = ci == 1 ? sin(py) : cos(py);
                    for (size_t j = 0; j < N; j++) Cr[(ci * o.M + mo) * N + j] += wy[k] * psi * R[(k * 4 + ci) * N + j];
                }
        double scale = maxabs(C, N * N), d = 0;
        for (size_t i = 0; i < N * N; i++) d = pvt_max(d, cabs(C[i] - Cr[i]));
        char name[64];
        snprintf(name, sizeof name, "compliance-equals-projected-receivers-%s", pv_hydraulic_name(hyd));
        /* the midpoint rule in y limits this to ~1e-3 */
        CHECK(name, d < 3e-3 * scale, "max diff %.3g of max %.3g", d, scale);
        printf("# %s: relative difference %.2g\n", name, d / scale);
    }
    pv_quad_free(&Q);
    free(C); free(R); free(Cr); free(rc); free(wy);
}

static void test_symmetry_and_convergence(void)
{
    pv_soil s = paper_soil(1e6);
    pv_err e;
    int M = 16;
    size_t N = pv_proj_size(M);
    double complex *Cp = malloc(N * N * sizeof *Cp), *Cm = malloc(N * N * sizeof *Cm),
                   *Cf = malloc(N * N * sizeof *Cf);
    double V = 250 / 3.6, worst_sym = 0, worst_conv = 0, worst_tail = 0;
    double qs[] = {0.05, 0.35, 1.2, 4.0};
    for (int iq = 0; iq < 4; iq++) {
        double q = qs[iq], w = q * V;
        pv_proj_opts o = {.a = 4, .M = M, .accuracy = 2};
        pv_ground_freq hp, hm;
        pv_halfspace_init(&hp, &s, w, &e);
        pv_halfspace_init(&hm, &s, -w, &e);
        pv_quad Q, Qm;
        pv_quad_build(&Q, &hp, q, o.a, &o, &e);
        pv_quad_build(&Qm, &hm, -q, o.a, &o, &e);
        pv_project_compliance(&hp, 1, (pv_hydraulic[]){PV_HYD_IMPERMEABLE}, q, &Q, &o, Cp, &e);
        pv_project_compliance(&hm, 1, (pv_hydraulic[]){PV_HYD_IMPERMEABLE}, -q, &Qm, &o, Cm, &e);
        double sc = maxabs(Cp, N * N);
        for (size_t i = 0; i < N * N; i++) worst_sym = pvt_max(worst_sym, cabs(Cm[i] - conj(Cp[i])) / sc);
        /* refined quadrature: finer panels and a 4x longer range */
        pv_proj_opts of = o;
        of.accuracy = 4;
        pv_quad Qf;
        pv_quad_build(&Qf, &hp, q, o.a, &of, &e);
        pv_project_compliance(&hp, 1, (pv_hydraulic[]){PV_HYD_IMPERMEABLE}, q, &Qf, &of, Cf, &e);
        for (size_t i = 0; i < N * N; i++) worst_conv = pvt_max(worst_conv, cabs(Cf[i] - Cp[i]) / sc);
        /* the tail correction against a much longer integration */
        pv_proj_opts ot = o;
        ot.pmax = Q.P * 16;
        pv_quad Qt;
        pv_quad_build(&Qt, &hp, q, o.a, &ot, &e);
        pv_project_compliance(&hp, 1, (pv_hydraulic[]){PV_HYD_IMPERMEABLE}, q, &Qt, &ot, Cf, &e);
        for (size_t i = 0; i < N * N; i++) worst_tail = pvt_max(worst_tail, cabs(Cf[i] - Cp[i]) / sc);
        pv_quad_free(&Q); pv_quad_free(&Qm); pv_quad_free(&Qf); pv_quad_free(&Qt);
    }
    CHECK("compliance-reality-symmetry", worst_sym < 1e-12, "worst %.3g", worst_sym);
    CHECK("compliance-quadrature-converged", worst_conv < 1e-6, "level 2 vs 4: %.3g of max entry", worst_conv);
    CHECK("compliance-tail-vs-long-integration", worst_tail < 1e-6, "P vs 16 P: %.3g of max entry", worst_tail);
    printf("# projection: symmetry %.2g, level-2 vs level-4 %.2g, tail %.2g (relative to max |C|)\n",
           worst_sym, worst_conv, worst_tail);
    free(Cp); free(Cm); free(Cf);
}

/* Power into the ground through the footprint, (omega/2) T^H (C - C^H)/(2i) T,
 * is >= 0 for every modal traction T when omega > 0. */
static void test_passivity(void)
{
    pv_err e;
    int M = 8;
    size_t N = pv_proj_size(M);
    double complex *C = malloc(N * N * sizeof *C), *D = malloc(N * N * sizeof *D);
    double *ev = malloc(N * sizeof *ev);
    double worst = 0;
    double qs[] = {0.1, 0.6, 2.5};
    for (int ib = 0; ib < 2; ib++)
        for (int hyd = 0; hyd < 3; hyd++)
            for (int iq = 0; iq < 3; iq++) {
                pv_soil s = paper_soil(ib ? 1e9 : 1e6);
                pv_proj_opts o = {.a = 4, .M = M, .accuracy = 1};
                double q = qs[iq], w = q * 250 / 3.6;
                pv_ground_freq hf;
                pv_halfspace_init(&hf, &s, w, &e);
                pv_quad Q;
                pv_quad_build(&Q, &hf, q, o.a, &o, &e);
                pv_project_compliance(&hf, 1, (pv_hydraulic[]){hyd}, q, &Q, &o, C, &e);
                for (size_t i = 0; i < N; i++)
                    for (size_t j = 0; j < N; j++) D[i * N + j] = (C[i * N + j] - conj(C[j * N + i])) / (2 * I);
                LAPACKE_zheev(LAPACK_ROW_MAJOR, 'N', 'U', (lapack_int)N, D, (lapack_int)N, ev);
                double sc = maxabs(C, N * N);
                worst = pvt_min(worst, ev[0] / sc);
                pv_quad_free(&Q);
            }
    CHECK("compliance-passive", worst > -1e-9, "smallest eigenvalue of (C - C^H)/2i: %.3g of max |C|", worst);
    free(C); free(D); free(ev);
}

/* Depth receivers (own quadrature, cut where e^{-p z} has decayed) against a
 * brute-force midpoint integration to a large p. */
static void test_depth_receivers(void)
{
    pv_soil s = paper_soil(1e6);
    pv_err e;
    pv_proj_opts o = {.a = 4, .M = 4, .accuracy = 2};
    double q = 0.3, w = 2 * M_PI * 9;
    pv_ground_freq hf;
    pv_halfspace_init(&hf, &s, w, &e);
    pv_quad Q;
    pv_quad_build(&Q, &hf, q, o.a, &o, &e);
    pv_receiver rc[2] = {{0.0, 2.5}, {3.0, 6.0}};
    size_t N = pv_proj_size(o.M);
    double complex *R = malloc(2 * 4 * N * sizeof *R);
    pv_project_receivers(&hf, PV_HYD_PERMEABLE, q, &Q, &o, 2, rc, R, &e);
    double worst = 0;
    for (int r = 0; r < 2; r++) {
        /* uz and pf from the Z_1 mode: (1/2pi) int G_iz f_1 e^{ipy} dp over the real line */
        double complex bz = 0, bp = 0;
        double h = 2e-4, P = 40 / rc[r].z;
        for (double p = -P + h / 2; p < P; p += h) {
            double complex G[4][4];
            pv_green(&hf, PV_HYD_PERMEABLE, q, p, rc[r].z, G);
            double f = pv_mode_f(1, o.a, p);
            bz += G[PV_UZ][PV_TZ] * f * cexp(I * p * rc[r].y) * h / (2 * M_PI);
            bp += G[PV_PF][PV_TZ] * f * cexp(I * p * rc[r].y) * h / (2 * M_PI);
        }
        worst = pvt_max(worst, cabs(R[(r * 4 + PV_UZ) * N + 2 * o.M + 1] - bz) / cabs(bz));
        worst = pvt_max(worst, cabs(R[(r * 4 + PV_PF) * N + 2 * o.M + 1] - bp) / cabs(bp));
    }
    CHECK("depth-receivers-vs-brute-force", worst < 1e-6, "worst rel err %.3g", worst);
    free(R);
    pv_quad_free(&Q);
}

int main(void)
{
    PVT_SUITE("projection");
    test_mode_transforms();
    test_consistency();
    test_symmetry_and_convergence();
    test_passivity();
    test_depth_receivers();
    PVT_END();
}
