/* The track's dispersion as beams on a foundation (lib/track/trackdisp.c):
 * a beam on a Winkler foundation against its closed form, the ballasted and
 * slab tracks against their own equations of motion solved independently,
 * their limits, and the crossing with a ground curve: exact where it is
 * known, converging in the frequency step, moving with track stiffness. */
#include <math.h>
#include <string.h>

#include "harness.h"
#include "trackdisp.h"

static pv_track_beams winkler(double EI, double m, double kf)
{
    pv_track_beams t;
    memset(&t, 0, sizeof t);
    t.EI_r = EI, t.m_r = m, t.kf = kf;
    return t;
}

/* omega^2 m = EI k^4 + kf, and c_min = (4 EI kf / m^2)^(1/4) at k^4 = kf / EI */
static void beam_on_winkler(void)
{
    double EI = 1.2831e7, m = 493.5, kf = 8e7;
    pv_track_beams t = winkler(EI, m, kf);
    double wc = sqrt(kf / m), worst = 0;
    for (int i = 1; i <= 200; i++) {
        double w = wc * (1 + 0.05 * i), k = pv_track_wavenumber(&t, w);
        worst = pvt_max(worst, fabs(m * w * w - EI * pow(k, 4) - kf) / (m * w * w));
    }
    CHECK("winkler/closed-form", worst < 1e-13, "worst residual %.3g", worst);
    CHECK("winkler/cut-off", isnan(pv_track_wavenumber(&t, 0.999 * wc)) && isnan(pv_track_phase_speed(&t, 0.5 * wc)),
          "a wave below sqrt(kf/m) = %g rad/s", wc);
    double cmin = pow(4 * EI * kf / (m * m), 0.25), ws = sqrt(2 * kf / m);
    double at = pv_track_phase_speed(&t, ws);
    CHECK("winkler/c-min-at-its-omega", fabs(at / cmin - 1) < 1e-13, "c(%g) = %.15g, c_min %.15g", ws, at, cmin);
    /* a fine scan's least speed: c_min, and no speed below it */
    double least = INFINITY;
    for (int i = 1; i <= 200000; i++) least = pvt_min(least, pv_track_phase_speed(&t, wc * (1 + 1e-5 * i)));
    CHECK("winkler/scan-minimum", fabs(least / cmin - 1) < 1e-8 && least >= cmin * (1 - 1e-14),
          "scan %.15g, c_min %.15g", least, cmin);
}

/* The ballast column on kf, directly: S11 - S12^2 / (S22 + kf) */
static double column_direct(const pv_track_beams *t, double w)
{
    double EA = t->E_b * t->w_b, kap = w * sqrt(t->rho_b / t->E_b), x = kap * t->h_b;
    double S11 = EA * kap / tan(x), S12 = -EA * kap / sin(x);
    return S11 - S12 * S12 / (S11 + t->kf);
}

static void ballasted(void)
{
    pv_track_beams t;
    pv_err err = {0};
    CHECK("ballasted/preset", pv_track_beams_preset("ballasted", &t) == 0 && pv_track_beams_check(&t, &err) == 0 &&
                                   pv_track_beams_preset("nosuch", &t) < 0, "%s", err.msg);
    pv_track_beams_preset("ballasted", &t);
    t.kf = 3e7;
    /* the column: the two-node form where it is well conditioned; static: EA/h in series with kf */
    double worst = 0;
    for (int i = 1; i <= 100; i++) {
        double w = 2 * M_PI * i, a = pv_track_ballast_stiffness(&t, w), b = column_direct(&t, w);
        worst = pvt_max(worst, fabs(a - b) / fabs(b));
    }
    double s = t.E_b * t.w_b / t.h_b, st = pv_track_ballast_stiffness(&t, 1e-9);
    CHECK("ballast/column", worst < 1e-9, "worst %.3g", worst);
    CHECK("ballast/static", fabs(st / (s * t.kf / (s + t.kf)) - 1) < 1e-12, "%.15g", st);
    /* the 2x2 equations of motion at the (k, omega) found */
    worst = 0;
    for (int i = 1; i <= 100; i++) {
        double w = 2 * M_PI * i, k = pv_track_wavenumber(&t, w), Kb = column_direct(&t, w);
        if (isnan(k)) continue;
        double r11 = t.EI_r * pow(k, 4) - t.m_r * w * w + t.k_pad, r22 = t.k_pad + Kb - t.m_s * w * w;
        double det = r11 * r22 - t.k_pad * t.k_pad;
        worst = pvt_max(worst, fabs(det) / (t.k_pad * t.k_pad));
    }
    CHECK("ballasted/equations-of-motion", worst < 1e-8, "worst |det| / k_pad^2 %.3g", worst);
    /* stiff pads and ballast: one beam of every mass on kf (the column moves with it) */
    pv_track_beams stiff = t;
    stiff.k_pad = 1e16, stiff.E_b = 1e16;
    pv_track_beams one = winkler(t.EI_r, t.m_r + t.m_s + t.rho_b * t.h_b * t.w_b, t.kf);
    worst = 0; /* above the cut-off sqrt(kf / m), 24.8 Hz */
    for (int i = 26; i <= 90; i++) {
        double w = 2 * M_PI * i;
        worst = pvt_max(worst, fabs(pv_track_phase_speed(&stiff, w) / pv_track_phase_speed(&one, w) - 1));
    }
    CHECK("ballasted/rigid-limit-is-winkler", worst < 1e-6, "worst %.3g", worst);
}

static void slab(void)
{
    pv_track_beams t;
    pv_track_beams_preset("slab", &t);
    t.kf = 1e8;
    double worst = 0;
    int found = 0;
    for (int i = 1; i <= 100; i++) {
        double w = 2 * M_PI * i, k = pv_track_wavenumber(&t, w);
        if (isnan(k)) continue;
        found++;
        double X = pow(k, 4), r11 = t.EI_r * X - t.m_r * w * w + t.k_pad;
        double r22 = t.EI_s * X + t.k_pad + t.kf - t.m_s * w * w;
        worst = pvt_max(worst, fabs(r11 * r22 - t.k_pad * t.k_pad) / (t.k_pad * t.k_pad));
        /* the slower branch: no larger k^4 solves it (the quadratic's other root) */
        double A = t.EI_r * t.EI_s, B = t.EI_r * (t.k_pad + t.kf - t.m_s * w * w) + t.EI_s * (t.k_pad - t.m_r * w * w);
        double other = -B / A - X;
        worst = pvt_max(worst, other > X * (1 + 1e-9) ? 1.0 : 0.0);
    }
    CHECK("slab/equations-of-motion", found > 50 && worst < 1e-8, "%d found, worst %.3g", found, worst);
}

/* a free beam (kf = 0) has c = sqrt(w) (EI/m)^(1/4); on the ground line cg = c0 - g f the crossing solves
 * sqrt(2 pi f) (EI/m)^(1/4) = c0 - g f, a quadratic in sqrt(f) */
static double exact_crossing(double EI, double m, double c0, double g)
{
    double a = sqrt(2 * M_PI) * pow(EI / m, 0.25), s = (-a + sqrt(a * a + 4 * g * c0)) / (2 * g);
    return s * s;
}

static double crossing_on(int n, double EI, double m, double c0, double g, double *fc)
{
    pv_track_beams t = winkler(EI, m, 0);
    double f[4096], cg[4096], ct[4096], cc;
    for (int i = 0; i < n; i++) {
        f[i] = 1 + 59.0 * i / (n - 1);
        cg[i] = c0 - g * f[i];
        ct[i] = pv_track_phase_speed(&t, 2 * M_PI * f[i]);
    }
    if (pv_track_crossing(f, cg, ct, n, fc, &cc)) return NAN;
    return cc;
}

static void crossing(void)
{
    double EI = 1.2831e7, m = 493.5, c0 = 150, g = 2, fx = exact_crossing(EI, m, c0, g), cx = c0 - g * fx;
    double e[3], fc;
    int n[3] = {16, 160, 1600};
    for (int i = 0; i < 3; i++) e[i] = fabs(crossing_on(n[i], EI, m, c0, g, &fc) / cx - 1);
    CHECK("crossing/converges", e[2] < 1e-6 && e[1] < e[0] / 50 && e[2] < e[1] / 50,
          "errors %.3g %.3g %.3g at %d %d %d frequencies (exact %.9g m/s at %.9g Hz)", e[0], e[1], e[2], n[0], n[1],
          n[2], cx, fx);
    /* stiffer track: the curve rises, the crossing with a falling ground curve is faster */
    double c1 = crossing_on(1600, EI, m, c0, g, &fc), c2 = crossing_on(1600, 4 * EI, m, c0, g, &fc);
    CHECK("crossing/stiffer-is-faster", c2 > c1, "%g then %g m/s", c1, c2);
    /* none: the track below the ground everywhere */
    double f[2] = {1, 2}, cg[2] = {100, 100}, ct[2] = {10, 20}, cc;
    CHECK("crossing/none", pv_track_crossing(f, cg, ct, 2, &fc, &cc) < 0 && isnan(cc), "%g", cc);
}

int main(void)
{
    PVT_SUITE("trackdisp");
    beam_on_winkler();
    ballasted();
    slab();
    crossing();
    PVT_END();
}
