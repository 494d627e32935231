/* The mode count of a layered elastic site (lib/ground/dispersion.c): its
 * stiffness matrices are symmetric and exact (a layer cut in two and its
 * middle node condensed is the whole layer), a homogeneous ground has one
 * mode, the root of Rayleigh's equation, and the fundamental mode of two
 * published profiles agrees with an independent dispersion code (the Fast
 * Delta Matrix values that tests/cli/test_pvdisp.sh quotes). */
#include <string.h>

#include "dispersion.h"
#include "harness.h"
#include "sitefile.h"

static pv_soil elastic(double vs, double vp, double rho)
{
    double mu = rho * vs * vs;
    return (pv_soil){.mu = mu, .lambda = rho * vp * vp - 2 * mu, .rho = rho, .elastic = 1};
}

/* Rayleigh's root c/c_s by bisection of (2 - x^2)^2 - 4 sqrt(1 - x^2 cs^2/cp^2) sqrt(1 - x^2) */
static double rayleigh(double cs, double cp)
{
    double lo = 0.5, hi = 1 - 1e-15;
    for (int i = 0; i < 200; i++) {
        double x = 0.5 * (lo + hi), f = pow(2 - x * x, 2) - 4 * sqrt(1 - x * x * cs * cs / (cp * cp)) * sqrt(1 - x * x);
        if (f < 0) lo = x; /* f < 0 at 0.5 for any c_s/c_p < 0.7, f(1) = 1 */
        else hi = x;
    }
    return cs * 0.5 * (lo + hi);
}

static void stiffness(void)
{
    pv_soil m = elastic(100, 250, 1900);
    double w = 2 * M_PI * 12, k = w / 80, K[4][4], A[4][4], B[4][4], H[4][4];
    int ok = pv_disp_stiffness(&m, w, k, 1.3, K) == 0;
    double asym = 0, scale = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            asym = pvt_max(asym, fabs(K[i][j] - K[j][i]));
            scale = pvt_max(scale, fabs(K[i][j]));
        }
    CHECK("layer-symmetric", ok && asym < 1e-12 * scale, "asymmetry %.3g of %.3g", asym, scale);
    /* two halves, the middle node condensed: K_tt = A_tt - A_tm (A_mm + B_mm)^-1 A_mt etc. */
    ok = pv_disp_stiffness(&m, w, k, 0.65, A) == 0 && pv_disp_stiffness(&m, w, k, 0.65, B) == 0;
    double M[2][2] = {{A[2][2] + B[0][0], A[2][3] + B[0][1]}, {A[3][2] + B[1][0], A[3][3] + B[1][1]}};
    double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    double Mi[2][2] = {{M[1][1] / det, -M[0][1] / det}, {-M[1][0] / det, M[0][0] / det}};
    /* outer nodes: 0,1 (A's top) and 2,3 (B's bottom); coupling to the middle: A[.][2..3], B[2..3 + .][0..1] */
    double C[4][2], worst = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 2; j++) C[i][j] = i < 2 ? A[i][j + 2] : B[i][j];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double direct = (i < 2 && j < 2) ? A[i][j] : (i >= 2 && j >= 2) ? B[i][j] : 0, cond = 0;
            for (int a = 0; a < 2; a++)
                for (int b = 0; b < 2; b++) cond += C[i][a] * Mi[a][b] * C[j][b];
            H[i][j] = direct - cond;
            worst = pvt_max(worst, fabs(H[i][j] - K[i][j]));
        }
    CHECK("layer-halves-condense-to-the-whole", ok && worst < 1e-10 * scale, "worst %.3g of %.3g", worst, scale);
    ok = pv_disp_stiffness(&m, w, w / 90, 0, K) == 0;
    CHECK("halfspace-symmetric", ok && fabs(K[0][1] - K[1][0]) < 1e-12 * fabs(K[0][0]), "%g %g", K[0][1], K[1][0]);
    CHECK("halfspace-radiating-refused", pv_disp_stiffness(&m, w, w / 120, 0, K) != 0, "above c_s");
}

static void homogeneous(void)
{
    pv_site s;
    memset(&s, 0, sizeof s);
    s.half = elastic(100, 250, 1900);
    double cr = rayleigh(100, 250), w = 2 * M_PI * 7;
    CHECK("homogeneous-count-below", pv_disp_count(&s, w, 0.999 * cr) == 0, "%ld", pv_disp_count(&s, w, 0.999 * cr));
    CHECK("homogeneous-count-above", pv_disp_count(&s, w, 1.001 * cr) == 1, "%ld", pv_disp_count(&s, w, 1.001 * cr));
    double c1 = pv_disp_mode_speed(&s, w, 1, 50, 100);
    CHECK("homogeneous-is-rayleigh", fabs(c1 / cr - 1) < 1e-11, "c1 %.15g, c_R %.15g", c1, cr);
    CHECK("homogeneous-one-mode", isnan(pv_disp_mode_speed(&s, w, 2, 50, 100)), "a second mode");
    /* the half-space's own medium as layers changes nothing */
    s.nl = 2;
    s.h[0] = 3.7;
    s.h[1] = 11;
    s.layer[0] = s.layer[1] = s.half;
    double c1l = pv_disp_mode_speed(&s, w, 1, 50, 100);
    CHECK("homogeneous-as-layers", fabs(c1l / cr - 1) < 1e-11, "c1 %.15g, c_R %.15g", c1l, cr);
    CHECK("limit-refused", pv_disp_count(&s, w, 100) == -1, "c = c_s counted");
}

/* reference: omega, c1 of the Fast Delta Matrix code, as test_pvdisp.sh quotes it */
static void against(const char *name, const pv_site *s, const double (*ref)[2], int n, double tol)
{
    double worst = 0;
    for (int i = 0; i < n; i++) {
        double c = pv_disp_mode_speed(s, ref[i][0], 1, 10, 1e4);
        worst = pvt_max(worst, fabs(c / ref[i][1] - 1));
    }
    CHECK(name, worst < tol, "worst relative difference %.3g", worst);
}

static void published(void)
{
    pv_site f;
    memset(&f, 0, sizeof f);
    f.nl = 3;
    const double vs[4] = {100, 200, 300, 400}, h[3] = {5, 10, 15};
    for (int i = 0; i < 4; i++) {
        pv_soil m = elastic(vs[i], 2 * vs[i], 1900);
        if (i < 3) f.layer[i] = m, f.h[i] = h[i];
        else f.half = m;
    }
    static const double foti[][2] = {{4.163224902615953, 357.7022193173076}, {16.816124513079764, 301.63714185489897},
                                     {29.469024123543573, 210.80589336859376}, {61.101273149703104, 111.92549580137607},
                                     {130.69222100725406, 93.79804555451683}, {307.8328155537474, 93.25310843276209}};
    against("foti-2014-against-fast-delta-matrix", &f, foti, 6, 1e-6);
    pv_site z;
    pv_err err = {0};
    pv_site_preset("mezher2016", &z);
    static const double mez[][2] = {{1.0, 108.5219907779952}, {29.469024123543573, 94.96459110833364},
                                    {61.101273149703104, 78.62415257506807}, {130.69222100725406, 71.78577094176539},
                                    {314.1592653589793, 69.73421571848284}};
    CHECK("mezher-preset", pv_site_check(&z, &err) == 0, "%s", err.msg);
    against("mezher-2016-against-fast-delta-matrix", &z, mez, 5, 1e-6);
    char why[80];
    pv_site p;
    pv_site_preset("site-paper", &p);
    CHECK("saturated-not-countable", !pv_disp_countable(&p, why, sizeof why) && strstr(why, "saturated"), "%s", why);
}

int main(void)
{
    PVT_SUITE("dispersion");
    stiffness();
    homogeneous();
    published();
    PVT_END();
}
