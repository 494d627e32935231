/* The ground at its media's own wave numbers (medium.h, issue 21 item 6):
 * with undamped media, k equal to a body-wave number of a medium makes its
 * gamma exactly 0. In a layer that is a removable singularity (its down- and
 * up-going waves coincide), evaluated by its limit; in a half-space a branch
 * point whose value the wave basis gives. Checked at the exact points, for
 * elastic and Biot layers and half-spaces, against the response one small
 * step away (the nearby-point limit) and against the damped response as the
 * damping goes to 0. The tools before this fix gave uz.tz = 0 or NaN there. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "ground.h"
#include "harness.h"

static pv_soil elastic_soil(double cs, double nu)
{
    pv_soil s = {0};
    s.rho = 2000;
    s.mu = s.rho * cs * cs;
    s.lambda = 2 * s.mu * nu / (1 - 2 * nu);
    s.elastic = 1;
    return s;
}

/* The paper's saturated soil, undamped and inviscid (b = 0): every wave number real. */
static pv_soil biot_soil(double mu)
{
    pv_soil s;
    pv_soil_preset("paper", &s);
    s.mu = mu;
    s.delta = 0;
    s.b = 0;
    return s;
}

/* The rotated response (P-SV, SH) of the permeable case as 10 numbers. */
static void response(const pv_site *site, double w, double k, double complex v[10])
{
    pv_layers_freq L;
    pv_ground_freq g;
    pv_err err;
    double complex A[3][3], sh;
    if (pv_layers_freq_init(&L, site, w, &g, &err)) {
        for (int i = 0; i < 10; i++) v[i] = NAN;
        return;
    }
    pv_green_rotated(&g, PV_HYD_PERMEABLE, k, 0.0, A, &sh);
    for (int i = 0; i < 9; i++) v[i] = A[i / 3][i % 3];
    v[9] = sh;
}

/* Largest difference over the scale of b, per block (the displacements
 * per traction, per h, the pressure row, whose traction columns vanish on a
 * drained surface, and SH); the first n of the 10. */
static double rel(const double complex a[10], const double complex b[10], int n)
{
    static const int blk[10] = {0, 0, 1, 0, 0, 1, 2, 2, 2, 3};
    double d[4] = {0}, s[4] = {0}, worst = 0;
    for (int i = 0; i < n; i++) {
        if (!pvt_cfinite(a[i]) || !pvt_cfinite(b[i])) return NAN;
        d[blk[i]] = pvt_max(d[blk[i]], cabs(a[i] - b[i]));
        s[blk[i]] = pvt_max(s[blk[i]], cabs(b[i]));
    }
    for (int j = 0; j < 4; j++)
        if (s[j] > 1e-300) worst = pvt_max(worst, d[j] / s[j]);
    return worst;
}

static pv_site damped(const pv_site *s, double delta)
{
    pv_site d = *s;
    for (int i = 0; i < d.nl; i++) d.layer[i].delta = delta;
    d.half.delta = delta;
    return d;
}

/* One site at the own wave numbers of medium im (its waves j), f = 5 Hz.
 * regular: the point is removable (a layer's); else a branch point of the
 * half-space, where the response moves like sqrt(dk) and the SH compliance
 * of a half-space alone is left out (infinite: 1 / (mu gamma_3)). */
/* A frequency near 5 Hz and a k at which medium im's wave j is exact
 * (k^2 - L_j^2 == 0 as the basis forms it): a few ulps of k about
 * sqrt(L_j^2), over a few frequencies until one lands. */
static int own_point(const pv_site *site, int im, int j, double *w, double *k)
{
    double wn = 2 * M_PI * 5.0;
    for (int t = 0; t < 200; t++, wn = nextafter(wn, 100)) {
        pv_layers_freq L;
        pv_ground_freq g;
        pv_err err;
        if (pv_layers_freq_init(&L, site, wn, &g, &err)) return 0;
        const pv_medium *m = pv_ground_medium(&g, im);
        double kk = sqrt(creal(m->L2[j]));
        for (int u = 0; u < 4; u++) kk = nextafter(kk, 0);
        for (int u = 0; u < 9; u++, kk = nextafter(kk, 1))
            if (pv_medium_own_wave(m, kk) && cimag(m->L2[j]) == 0) {
                *w = wn;
                *k = kk;
                return 1;
            }
    }
    return 0;
}

/* One site at the own wave numbers of medium im (its waves j), f near 5 Hz.
 * regular: the point is removable (a layer's); else a branch point of the
 * half-space, where the response moves like sqrt(dk) and the SH compliance
 * of a half-space alone is left out (infinite: 1 / (mu gamma_3)). */
static void check_site(const char *name, const pv_site *site, int im, int regular)
{
    const pv_soil *s = im < site->nl ? &site->layer[im] : &site->half;
    int n = regular || site->nl > 0 ? 10 : 9; /* a half-space alone: its SH is infinite at k_s */
    for (int j = 0; j < 3; j++) {
        if (j == 1 && s->elastic) continue;
        double w, k;
        char nm[96];
        snprintf(nm, sizeof nm, "%s/wave%d/exact-point", name, j + 1);
        int found = own_point(site, im, j, &w, &k);
        CHECK(nm, found, "no (w, k) near 5 Hz lands on the wave number exactly");
        if (!found) continue;
        double complex at[10], lo[10], hi[10], lo2[10], hi2[10], near[10], dd[10], d2[10];
        response(site, w, k, at);
        /* nearby points: where the response is regular, the means M of k (1 +- d)
         * at d = 1e-6 and 2e-6 extrapolated, (4 M(d) - M(2 d)) / 3 (O(d^4)); at a
         * branch point the nearer side 1e-12 away (its sqrt(dk) term no mean cancels) */
        double dk = regular ? 1e-6 : 1e-12;
        response(site, w, k * (1 - dk), lo);
        response(site, w, k * (1 + dk), hi);
        response(site, w, k * (1 - 2 * dk), lo2);
        response(site, w, k * (1 + 2 * dk), hi2);
        for (int i = 0; i < 10; i++)
            near[i] = regular ? (2.0 / 3.0) * (lo[i] + hi[i]) - (1.0 / 6.0) * (lo2[i] + hi2[i]) : lo[i];
        double enear = rel(at, near, n), tol = regular ? 1e-10 : 3e-5;
        snprintf(nm, sizeof nm, "%s/wave%d/nearby-limit", name, j + 1);
        CHECK(nm, enear <= tol, "%.3g off the nearby points' %s (tol %.0e)", enear, regular ? "mean" : "value", tol);
        /* damping 1e-6 and 1e-8: the difference falls with it (linearly where
         * regular, like its square root at a branch point) */
        pv_site s6 = damped(site, 1e-6), s8 = damped(site, 1e-8);
        response(&s6, w, k, dd);
        response(&s8, w, k, d2);
        double e6 = rel(dd, at, n), e8 = rel(d2, at, n);
        double want6 = regular ? 1e-4 : 3e-2, fall = regular ? 30 : 5;
        snprintf(nm, sizeof nm, "%s/wave%d/damped-to-undamped", name, j + 1);
        CHECK(nm, e6 <= want6 && e8 * fall <= e6, "damping 1e-6: %.3g (tol %.0e), 1e-8: %.3g (must fall %gx)",
              e6, want6, e8, fall);
    }
}

int main(void)
{
    PVT_SUITE("own_waves");
    /* an elastic layer over an elastic half-space (the issue's: q = 0.1256637 is the half-space's k_s) */
    pv_site two = {.nl = 1, .h = {2.0}};
    two.layer[0] = elastic_soil(150, 0.3);
    two.half = elastic_soil(250, 0.3);
    check_site("elastic-layer", &two, 0, 1);
    check_site("elastic-layer-over-its-half-space", &two, 1, 0);
    /* the layer with the half-space's own speeds: both singular at once */
    pv_site same = {.nl = 2, .h = {2.0, 3.0}};
    same.layer[0] = elastic_soil(250, 0.3);
    same.layer[1] = elastic_soil(150, 0.3);
    same.half = elastic_soil(250, 0.3);
    /* (the layer's removable point sits on the half-space's branch point) */
    check_site("elastic-layer-as-fast-as-the-half-space", &same, 0, 0);
    /* Biot layers: fast P, slow P and S */
    pv_site biot = {.nl = 1, .h = {3.0}};
    biot.layer[0] = biot_soil(6e6);
    biot.half = biot_soil(60e6);
    check_site("biot-layer", &biot, 0, 1);
    check_site("biot-layer-over-its-half-space", &biot, 1, 0);
    /* a dry crust over a Biot half-space */
    pv_site crust = {.nl = 1, .h = {1.5}};
    crust.layer[0] = elastic_soil(120, 0.3);
    crust.half = biot_soil(20e6);
    check_site("dry-crust-over-biot", &crust, 0, 1);
    /* the half-spaces alone (a site of no layers) */
    pv_site hs = {.nl = 0};
    hs.half = elastic_soil(250, 0.3);
    check_site("elastic-half-space", &hs, 0, 0);
    hs.half = biot_soil(20e6);
    check_site("biot-half-space", &hs, 0, 0);
    return pvt_failed ? 1 : 0;
}
