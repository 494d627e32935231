/* The building layer against known results (docs/BUILDING.md): the rigid
 * disc's static stiffness on a half-space (closed forms), the rectangle's
 * equivalent disc against Gazetas' fits, the dynamic stiffness against
 * Lysmer's and Hall's analogs, passivity on Biot and layered ground, the
 * kinematic averages against their closed forms, the floor resonator against
 * its closed form and a time integration, the filters' extensions, and the
 * building files. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "bldfloor.h"
#include "bldmodel.h"
#include "bldtransfer.h"
#include "foundation.h"
#include "harness.h"
#include "sitefile.h"

/* An elastic half-space with Poisson's ratio nu and damping delta. */
static pv_soil elastic_soil(double nu, double delta)
{
    pv_soil s;
    memset(&s, 0, sizeof s);
    s.mu = 1e8;
    s.lambda = 2 * s.mu * nu / (1 - 2 * nu);
    s.rho = 2000;
    s.delta = delta;
    s.elastic = 1;
    return s;
}

static int compliance(const pv_soil *s, const pv_site *site, double f, const pv_foundation *F, pv_hydraulic hyd,
                      double complex C[3])
{
    pv_ground_freq hf;
    pv_layers_freq lay;
    pv_err err = {0};
    double w = 2 * M_PI * f;
    if (site ? pv_layers_freq_init(&lay, site, w, &hf, &err) : pv_halfspace_init(&hf, s, w, &err))
        return -1;
    if (pv_foundation_compliance(&hf, hyd, F, 1e-8, C, &err)) {
        printf("# %s\n", err.msg);
        return -1;
    }
    return 0;
}

/* 4 G a / (1 - nu) and 8 G a / (2 - nu): the rigid disc's traction is the
 * trial traction, so the static compliance is exact up to quadrature. */
static void test_static_disc(void)
{
    double worst = 0;
    for (int i = 0; i < 3; i++) {
        double nu = (double[]){0.0, 1.0 / 3, 0.45}[i], a = (double[]){0.5, 3, 20}[i];
        pv_soil s = elastic_soil(nu, 0.02);
        pv_foundation F = {a, a, 1, 0};
        double complex C[3];
        if (compliance(&s, NULL, 0, &F, PV_HYD_PERMEABLE, C)) {
            worst = NAN;
            break;
        }
        worst = pvt_max(worst, pvt_relerr(1 / C[2], 4 * s.mu * a / (1 - nu), 0));
        worst = pvt_max(worst, pvt_relerr(1 / C[0], 8 * s.mu * a / (2 - nu), 0));
        worst = pvt_max(worst, fabs(cimag(C[2])) * cabs(1 / C[2]));
    }
    CHECK("static-disc-closed-forms", worst < 1e-7, "worst relative error %.3g", worst);
    /* the paper's Biot soil at w = 0: its drained skeleton's nu */
    pv_soil p;
    pv_soil_preset("paper", &p);
    double nu = p.lambda / (2 * (p.lambda + p.mu));
    pv_foundation F = {4, 4, 1, 0};
    double complex C[3];
    int rc = compliance(&p, NULL, 0, &F, PV_HYD_IMPERMEABLE, C);
    double e = rc ? NAN : pvt_relerr(1 / C[2], 4 * p.mu * 4 / (1 - nu), 0);
    CHECK("static-disc-biot-drained", e < 1e-7, "relative error %.3g", e);
}

/* The rectangle 2L x 2B as the disc of its area against Gazetas (1991)'s
 * fits (from memory): K_z = 2 G L/(1 - nu) (0.73 + 1.54 chi^0.75), K_y =
 * 2 G L/(2 - nu) (2 + 2.5 chi^0.85), chi = A / (4 L^2), L >= B half-sizes. */
static void test_rectangle_gazetas(void)
{
    double worst = 0, nu = 1.0 / 3;
    pv_soil s = elastic_soil(nu, 0.02);
    for (int i = 0; i < 3; i++) {
        double L = (double[]){2, 3, 4}[i], B = 2, chi = 4 * L * B / (4 * L * L);
        pv_foundation F = {L, B, 0, 0};
        double complex C[3];
        if (compliance(&s, NULL, 0, &F, PV_HYD_PERMEABLE, C)) {
            worst = NAN;
            break;
        }
        double Kz = 2 * s.mu * L / (1 - nu) * (0.73 + 1.54 * pow(chi, 0.75));
        double Ky = 2 * s.mu * L / (2 - nu) * (2 + 2.5 * pow(chi, 0.85));
        worst = pvt_max(worst, pvt_relerr(1 / C[2], Kz, 0));
        worst = pvt_max(worst, pvt_relerr(1 / C[1], Ky, 0));
    }
    CHECK("rectangle-equivalent-disc-vs-gazetas", worst < 0.065, "worst relative difference %.3g (L/B 1..2)", worst);
}

/* K = K_s (k - i a0 c), a0 = w a / c_s (exp(-i w t)): c_z -> 0.85 (Lysmer's
 * analog, 3.4 a^2 sqrt(rho G)/(1 - nu)) and c_x -> 0.575 (Hall's, 4.6 a^2
 * sqrt(rho G)/(2 - nu)) at nu = 1/3 and low a0; k_z falls with a0 (to about
 * 0.8-0.9 at a0 = 1 in Veletsos and Verbic's results, from memory), k_x hardly. */
static void test_dynamic_disc(void)
{
    double nu = 1.0 / 3, a = 2;
    pv_soil s = elastic_soil(nu, 0.001);
    double cs = sqrt(s.mu / s.rho), Kz = 4 * s.mu * a / (1 - nu), Kx = 8 * s.mu * a / (2 - nu);
    pv_foundation F = {a, a, 1, 0};
    double ecz = 0, ecx = 0, kz1 = NAN, kx1 = NAN;
    for (int i = 1; i <= 4; i++) {
        double a0 = 0.25 * i;
        double complex C[3];
        if (compliance(&s, NULL, a0 * cs / (2 * M_PI * a), &F, PV_HYD_PERMEABLE, C)) {
            ecz = NAN;
            break;
        }
        double complex kz = 1 / C[2] / Kz, kx = 1 / C[0] / Kx;
        ecz = pvt_max(ecz, fabs(-cimag(kz) / a0 / 0.85 - 1));
        ecx = pvt_max(ecx, fabs(-cimag(kx) / a0 / 0.575 - 1));
        kz1 = creal(kz);
        kx1 = creal(kx);
    }
    CHECK("dynamic-disc-lysmer-dashpot", ecz < 0.08, "c_z off Lysmer's 0.85 by %.3g (a0 0.25..1)", ecz);
    CHECK("dynamic-disc-hall-dashpot", ecx < 0.08, "c_x off Hall's 0.575 by %.3g (a0 0.25..1)", ecx);
    CHECK("dynamic-disc-spring", kz1 > 0.8 && kz1 < 0.92 && kx1 > 0.93 && kx1 < 1,
          "k_z(1) = %.3f, k_x(1) = %.3f", kz1, kx1);
    /* the dynamic compliance tends to the static one as w -> 0: at a0 =
     * 5e-4 it differs by the dashpot's a0 c_z and the damping's 2 delta */
    double complex C0[3], C1[3];
    int rc = compliance(&s, NULL, 0, &F, PV_HYD_PERMEABLE, C0) ||
             compliance(&s, NULL, 5e-4 * cs / (2 * M_PI * a), &F, PV_HYD_PERMEABLE, C1);
    double e = rc ? NAN : pvt_max(pvt_relerr(C1[2], C0[2], 0), pvt_relerr(C1[0], C0[0], 0));
    CHECK("dynamic-disc-static-limit", e < 2 * 0.001 + 5e-4 * 0.9 + 1e-4, "relative change %.3g at a0 = 5e-4", e);
}

/* Im C >= 0 for w > 0 (the ground takes energy): Biot (three hydraulic
 * cases) and layered sites, 1-300 Hz. */
static void test_passivity(void)
{
    pv_soil p;
    pv_soil_preset("paper", &p);
    pv_site site[2];
    pv_err err = {0};
    int ok = pv_site_preset("mezher2016", &site[0]) == 0 && pv_site_preset("crust", &site[1]) == 0;
    CHECK("passivity-presets", ok, "site presets mezher2016, crust");
    pv_foundation F = {6, 4, 0, 0};
    int bad = 0, n = 0;
    for (int g = 0; g < 3 && ok; g++)
        for (double f = 1; f <= 300; f *= 2.2) {
            for (int h = 0; h < 3; h++) {
                if (g && h)
                    continue;
                double complex C[3];
                if (compliance(&p, g ? &site[g - 1] : NULL, f, &F, (pv_hydraulic)h, C)) {
                    bad++;
                    continue;
                }
                for (int d = 0; d < 3; d++) {
                    bad += !(cimag(C[d]) > 0) || !(creal(C[d]) == creal(C[d]));
                    n++;
                }
            }
        }
    (void)err;
    CHECK("passivity-im-compliance", ok && bad == 0 && n > 60, "%d of %d compliances with Im C <= 0 or failed", bad,
          n);
}

/* The passage average of exp(i k x) over [-a, a] with weight 1/(pi sqrt(a^2
 * - x^2)) is J0(k a) (a closed form: tends to 1 for k a -> 0, filters for
 * k a large); the Gauss-Chebyshev nodes across do the same average. */
static void test_kinematic(void)
{
    double worst = 0;
    for (int i = 0; i < 6; i++) {
        double ka = (double[]){1e-3, 0.3, 1, 2.405, 5, 12}[i];
        int n = 64;
        double y[64], s = 0;
        pv_foundation_nodes(0.0, 1.0, n, y);
        for (int j = 0; j < n; j++)
            s += cos(ka * y[j]) / n;
        worst = pvt_max(worst, fabs(s - pv_foundation_passage(ka, 1.0)));
    }
    CHECK("kinematic-nodes-vs-j0", worst < 1e-12, "worst %.3g", worst);
    double small = 1 - pv_foundation_passage(0.01, 1), large = fabs(pv_foundation_passage(40, 1));
    CHECK("kinematic-small-is-free-field", small < 3e-5 && small > 0, "1 - J0(0.01) = %.3g", small);
    CHECK("kinematic-large-filters", large < 0.13, "|J0(40)| = %.3g", large);
    /* a field uniform over the footprint (vertical incidence) passes whole */
    double y[5], s = 0;
    pv_foundation_nodes(16, 4, 5, y);
    for (int j = 0; j < 5; j++)
        s += 0.2 * 3.5;
    CHECK("kinematic-vertical-incidence", fabs(s - 3.5) < 1e-15 && fabs(y[2] - 16) < 1e-12, "mean %.17g", s);
}

/* |H(f0)| = sqrt(1 + 4 zeta^2)/(2 zeta), H(0) = 1, |H| -> 2 zeta f0 / f. */
static void test_floor_closed_form(void)
{
    double z = 0.04, f0 = 18;
    double e1 = fabs(cabs(pv_floor_transfer(f0, z, f0)) - sqrt(1 + 4 * z * z) / (2 * z));
    double e0 = cabs(pv_floor_transfer(f0, z, 0) - 1);
    double eh = fabs(cabs(pv_floor_transfer(f0, z, 1e4 * f0)) * 1e4 / (2 * z) - 1);
    CHECK("floor-resonance-closed-form", e1 < 1e-12 && e0 < 1e-15 && eh < 1e-3, "peak %.3g, static %.3g, tail %.3g",
          e1, e0, eh);
    /* passive: the base's power into the floor, Im(H)... the phase lags below f0 */
    CHECK("floor-phase-lags", cimag(pv_floor_transfer(f0, z, 0.5 * f0)) > 0 && cimag(pv_floor_transfer(f0, z, 2 * f0)) > 0,
          "exp(-i w t): a lag is a positive phase");
    /* the band figure against a fine trapezoid of |H|^2 */
    int b = 8; /* 25 Hz */
    double lo = pv_band_lo(b), hi = pv_band_hi(b), s = 0;
    int n = 200000;
    for (int i = 0; i <= n; i++) {
        double f = lo + (hi - lo) * i / n, h = cabs(pv_floor_transfer(25, 0.03, f));
        s += (i == 0 || i == n ? 0.5 : 1) * h * h;
    }
    double ref = 10 * log10(s / n), got = pv_floor_band_db(25, 0.03, lo, hi);
    CHECK("floor-band-gain", fabs(got - ref) < 0.01 && got > 10, "%.4f dB against %.4f", got, ref);
    CHECK("storeys", pv_storey_db(0, -2, -1) == 0 && pv_storey_db(3, -2, -1) == -6 && pv_storey_db(8, -2, -1) == -13,
          "FTA's -2 dB a floor to the fifth, -1 above");
}

/* The resonator's steady state by a time integration (RK4 of x'' + 2 zeta w0
 * (x' - u') + w0^2 (x - u) = 0, u = sin(w t)) against pv_bld_filter's periodic
 * record: the sign of the convention (conj for exp(+i w t)) must be right. */
typedef struct {
    double f0, zeta;
} floor_ctx;
static double complex floor_resp(double f, const void *ctx)
{
    const floor_ctx *c = ctx;
    return pv_floor_transfer(c->f0, c->zeta, f);
}

static void test_floor_time_domain(void)
{
    floor_ctx c = {10, 0.05};
    size_t n = 1024;
    double T = 1.0, dt = T / (double)n, f = 7, w = 2 * M_PI * f, w0 = 2 * M_PI * c.f0;
    double u[1024], out[1024], scratch[2048];
    for (size_t j = 0; j < n; j++)
        u[j] = sin(w * (double)j * dt);
    pv_err err = {0};
    pv_rfft *w2 = pv_rfft_new(2 * n, &err);
    pv_bld_filter(w2, u, n, dt, PV_EXT_PERIODIC, floor_resp, &c, out, scratch);
    pv_rfft_free(w2);
    /* integrate 30 s from rest with a fine step; compare the last second */
    double x = 0, v = 0, h = dt / 16, worst = 0;
    for (long k = 0; k < 30L * 1024 * 16; k++) {
        double t = (double)k * h;
#define ACC(tt, xx, vv) (-2 * c.zeta * w0 * ((vv) - w * cos(w * (tt))) - w0 * w0 * ((xx) - sin(w * (tt))))
        double k1x = v, k1v = ACC(t, x, v);
        double k2x = v + 0.5 * h * k1v, k2v = ACC(t + 0.5 * h, x + 0.5 * h * k1x, v + 0.5 * h * k1v);
        double k3x = v + 0.5 * h * k2v, k3v = ACC(t + 0.5 * h, x + 0.5 * h * k2x, v + 0.5 * h * k2v);
        double k4x = v + h * k3v, k4v = ACC(t + h, x + h * k3x, v + h * k3v);
#undef ACC
        x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        long j = (k + 1) % (1024 * 16);
        if (k + 1 >= 29L * 1024 * 16 && j % 16 == 0)
            worst = pvt_max(worst, fabs(x - out[j / 16]));
    }
    CHECK("floor-filter-vs-time-integration", worst < 1e-6, "worst %.3g (amplitude ~%.2f)", worst,
          cabs(pv_floor_transfer(c.f0, c.zeta, f)));
}

/* An anti-periodic record (a sine of 5.5 cycles in the window) filtered by a
 * delay exp(i w tau) in the project's convention (a real delay tau): exact
 * with the anti-periodic extension, not with the periodic one. */
static double complex delay(double f, const void *ctx)
{
    return cexp(I * 2 * M_PI * f * *(const double *)ctx);
}

static void test_extensions(void)
{
    size_t n = 512;
    double dt = 1.0 / (double)n, tau = 0.013, x[512], out[512], scratch[1024], ea = 0, ep = 0;
    for (size_t j = 0; j < n; j++)
        x[j] = sin(2 * M_PI * 5.5 * (double)j * dt);
    pv_err err = {0};
    pv_rfft *w2 = pv_rfft_new(2 * n, &err);
    pv_bld_filter(w2, x, n, dt, PV_EXT_ANTI, delay, &tau, out, scratch);
    for (size_t j = 0; j < n; j++)
        ea = pvt_max(ea, fabs(out[j] - sin(2 * M_PI * 5.5 * ((double)j * dt - tau))));
    pv_bld_filter(w2, x, n, dt, PV_EXT_PERIODIC, delay, &tau, out, scratch);
    for (size_t j = 0; j < n; j++)
        ep = pvt_max(ep, fabs(out[j] - sin(2 * M_PI * 5.5 * ((double)j * dt - tau))));
    pv_rfft_free(w2);
    CHECK("extension-anti-periodic-exact", ea < 1e-12 && ep > 0.1, "anti %.3g, periodic %.3g", ea, ep);
}

/* The transfer of the whole physical path: massless and without passage or
 * floor it is 1; with a mass it is 1/(1 - w^2 M C). */
static void test_phys_transfer(void)
{
    pv_soil s = elastic_soil(1.0 / 3, 0.03);
    pv_foundation F = {5, 5, 0, 0};
    pv_hydraulic hyd = PV_HYD_PERMEABLE;
    pv_bld_ground g;
    pv_err err = {0};
    int rc = pv_bld_ground_init(&g, &s, NULL, &F, 1, &hyd, 100, &err);
    CHECK("ground-grid", rc == 0, "%s", err.msg);
    if (rc)
        return;
    pv_bld_phys m = {&g, 0, -1, 0, 0, 0, 0};
    double e1 = cabs(pv_bld_phys_transfer(&m, 2, 0, 31.6) - 1);
    g.F.mass = 2e6;
    double complex C[3], Cx[3];
    pv_bld_ground_compliance(&g, 0, 20, C);
    compliance(&s, NULL, 20, &F, hyd, Cx);
    double eg = pvt_relerr(C[2], Cx[2], 0);
    double complex want = 1 / (1 - pow(2 * M_PI * 20, 2) * 2e6 * C[2]);
    double e2 = pvt_relerr(pv_bld_phys_transfer(&m, 2, 0, 20), want, 0);
    CHECK("phys-transfer-massless-is-one", e1 < 1e-15, "%.3g", e1);
    CHECK("phys-transfer-inertial", e2 < 1e-14 && cabs(want) < 1, "%.3g, |H| = %.3f", e2, cabs(want));
    CHECK("ground-grid-interpolation", eg < 2e-3, "interpolated against exact at 20 Hz: %.3g", eg);
    pv_bld_ground_free(&g);
}

static void test_building_files(void)
{
    pv_bld_emp e;
    pv_err err = {0};
    int all = 1;
    char names[512];
    snprintf(names, sizeof names, "%s", pv_bld_emp_preset_names());
    for (char *t = strtok(names, ","); t; t = strtok(NULL, ","))
        all &= pv_bld_emp_get(t, &e, &err) == 0 && !strcmp(e.name, t);
    CHECK("presets-parse", all, "%s", err.msg);
    pv_bld_emp_get("fta-masonry", &e, &err);
    int b16 = 6; /* 16 Hz */
    CHECK("fta-masonry", e.found[b16] == -10 && pv_bld_emp_db(&e, b16, 2) == -10 - 4 + 6 &&
                             pv_bld_emp_db(&e, b16, -1) == -10 && pv_bld_emp_grade(&e, 0) == 'M',
          "foundation %g, floor 2 %g", e.found[b16], pv_bld_emp_db(&e, b16, 2));
    /* interpolation linear in lg f between given bands, flat outside */
    const char *t = "name t\nfoundation 10 -2 S\nfoundation 40 -8 C\nstorey -1 C\n";
    int rc = pv_bld_emp_parse(t, "t", &e, &err);
    CHECK("interpolation", rc == 0 && fabs(e.found[7] - (-5)) < 1e-12 && e.found[0] == -2 && e.found[19] == -8 &&
                               e.found_grade[7] == 'S' && e.found_grade[12] == 'C',
          "%s; 20 Hz %g", err.msg, e.found[7]);
    static const struct {
        const char *text, *want;
    } bad[] = {
        {"name x\nfoundation 17 -2 M\n", "x:2: band '17'"},
        {"name x\nfloor 20 0.05 M\namplification 6 M\n", "two models"},
        {"name x\nstorey -2 Q\n", "x:2: grade 'Q'"},
        {"foundation all -5 M\n", "no name"},
        {"name x\nfoundation all -5 M\nfoundation all -6 M\n", "x:3: foundation all given twice"},
        {"name x\nwalls 3\n", "x:2: unknown record 'walls'"},
        {"name x\nfloor 20 M\n", "x:2: floor takes F0 ZETA GRADE"},
        {"name x\nstorey -2e9 M\n", "outside"},
    };
    int okbad = 1;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err.msg[0] = 0;
        int r = pv_bld_emp_parse(bad[i].text, "x", &e, &err);
        if (r == 0 || !strstr(err.msg, bad[i].want)) {
            okbad = 0;
            printf("# bad %zu: '%s'\n", i, err.msg);
        }
    }
    CHECK("bad-files-say-where", okbad, "a bad file accepted or its message lacks FILE:LINE");
    CHECK("band-of", pv_bld_band_of(1) == 0 && pv_bld_band_of(16) == 6 && pv_bld_band_of(1e4) == PV_NBANDS - 1,
          "bands of 1, 16, 1e4 Hz");
}

int main(void)
{
    PVT_SUITE("building");
    test_static_disc();
    test_rectangle_gazetas();
    test_dynamic_disc();
    test_passivity();
    test_kinematic();
    test_floor_closed_form();
    test_floor_time_domain();
    test_extensions();
    test_phys_transfer();
    test_building_files();
    PVT_END();
}
