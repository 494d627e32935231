#include "track.h"

#include <math.h>
#include <string.h>

void pv_track_paper(pv_track *t)
{
    memset(t, 0, sizeof *t);
    t->kind = PV_TRACK_FULL;
    t->sleeper = PV_SLEEPER_MORTAR;
    t->A_R = 76.87e-4;
    t->E_R = 210e9;
    t->rho_R = 7850;
    t->I_yR = 3055e-8;
    t->I_zR = 516.4e-8;
    t->b_R = 0.75;
    t->c = 0.15;
    t->E_Sk = 38450e6;
    t->rho_S = 635;
    t->b_s = 1.26;
    t->h_s = 0.233;
    t->strip_b = 0.75;
}

int pv_track_check(const pv_track *t, double a, pv_err *err)
{
    const double v[] = {t->A_R, t->E_R, t->rho_R, t->I_yR, t->I_zR, t->b_R, t->c, t->E_Sk, t->rho_S, t->b_s, t->h_s};
    const char *nm[] = {"A_R", "E_R", "rho_R", "I_yR", "I_zR", "b_R", "c", "E_Sk", "rho_S", "b_s", "h_s"};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!(isfinite(v[i]) && v[i] > 0))
            return pv_fail(err, PV_ERR_USAGE, "track parameter %s=%g must be a positive number", nm[i], v[i]);
    if (t->sleeper < PV_SLEEPER_WEAK || t->sleeper > PV_SLEEPER_MORTAR)
        return pv_fail(err, PV_ERR_USAGE, "unknown sleeper form %d", (int)t->sleeper);
    if (t->plate_n < 0 || t->plate_n > PV_PLATE_MAX)
        return pv_fail(err, PV_ERR_USAGE, "plate functions plate_n=%d must be in [0, %d] (0: automatic)",
                       t->plate_n, PV_PLATE_MAX);
    if (t->rail_n < 0 || t->rail_n > PV_RAIL_MAX)
        return pv_fail(err, PV_ERR_USAGE, "rail-foot functions rail_n=%d must be in [0, %d] (0: automatic)",
                       t->rail_n, PV_RAIL_MAX);
    if (t->tail < PV_TAIL_GROUND || t->tail > PV_TAIL_RIGID)
        return pv_fail(err, PV_ERR_USAGE, "unknown mortar tail %d", (int)t->tail);
    if (t->kind == PV_TRACK_STRIP) {
        if (!(t->strip_b > 0 && t->strip_b <= a))
            return pv_fail(err, PV_ERR_USAGE, "loaded strip half-width %g must be in (0, a_e=%g]", t->strip_b, a);
        return 0;
    }
    if (t->b_R - t->c / 2 <= 0)
        return pv_fail(err, PV_ERR_USAGE, "rail strips overlap: b_R=%g with contact width c=%g", t->b_R, t->c);
    if (t->kind == PV_TRACK_FULL && t->b_s > a)
        return pv_fail(err, PV_ERR_USAGE, "sleepers (b_s=%g) reach beyond the embankment top (a_e=%g)", t->b_s, a);
    if (t->b_R + t->c / 2 > (t->kind == PV_TRACK_FULL ? t->b_s : a))
        return pv_fail(err, PV_ERR_USAGE, "rails (b_R=%g, c=%g) outside the %s (%g)", t->b_R, t->c,
                       t->kind == PV_TRACK_FULL ? "sleepers, b_s" : "embankment top, a_e",
                       t->kind == PV_TRACK_FULL ? t->b_s : a);
    return 0;
}

/* int_lo^hi cos(a y) cos(b y) dy and sin sin, from the sum and difference angles. */
static double cc(double ka, double kb, double lo, double hi)
{
    double s = 0;
    double d = ka - kb, su = ka + kb;
    s += fabs(d) < 1e-14 ? 0.5 * (hi - lo) : (sin(d * hi) - sin(d * lo)) / (2 * d);
    s += fabs(su) < 1e-14 ? 0.5 * (hi - lo) : (sin(su * hi) - sin(su * lo)) / (2 * su);
    return s;
}

static double ss(double ka, double kb, double lo, double hi)
{
    double s = 0;
    double d = ka - kb, su = ka + kb;
    s += fabs(d) < 1e-14 ? 0.5 * (hi - lo) : (sin(d * hi) - sin(d * lo)) / (2 * d);
    s -= fabs(su) < 1e-14 ? 0.5 * (hi - lo) : (sin(su * hi) - sin(su * lo)) / (2 * su);
    return s;
}

double pv_interval_cc(int m, int n, double a, double lo, double hi)
{
    return cc(m * M_PI / a, n * M_PI / a, lo, hi);
}

double pv_interval_c(int m, double a, double lo, double hi)
{
    double k = m * M_PI / a;
    return m == 0 ? hi - lo : (sin(k * hi) - sin(k * lo)) / k;
}

/* Both strips |y| in [centre - width/2, centre + width/2]: twice one strip (even integrands). */
double pv_strip_cc(int m, int n, double a, double centre, double width)
{
    return 2 * cc(m * M_PI / a, n * M_PI / a, centre - width / 2, centre + width / 2);
}

double pv_strip_ss(int m, int n, double a, double centre, double width)
{
    return 2 * ss(m * M_PI / a, n * M_PI / a, centre - width / 2, centre + width / 2);
}

void pv_track_operator(const pv_track *t, double a, int M, double q, double omega,
                       double complex *KT, double complex *f)
{
    size_t N = 3 * (size_t)M;
    memset(KT, 0, N * N * sizeof *KT);
    memset(f, 0, N * sizeof *f);
    double w2 = omega * omega, q2 = q * q;
    if (t->kind == PV_TRACK_STRIP) {
        /* unit axle load spread over |y| < strip_b: traction 1 / (2 b) */
        for (int m = 0; m < M; m++)
            f[2 * M + m] = pv_interval_c(m, a, -t->strip_b, t->strip_b) / (2 * t->strip_b);
        return;
    }
    /* each rail strip carries the wheel load, half the axle load: traction 1 / (2 c) */
    for (int m = 0; m < M; m++)
        f[2 * M + m] = 2 * pv_interval_c(m, a, t->b_R - t->c / 2, t->b_R + t->c / 2) / (2 * t->c);
    if (t->kind == PV_TRACK_NONE) return;
    if (t->sleeper == PV_SLEEPER_MORTAR) { /* the track acts through its contact tractions */
        memset(f, 0, N * sizeof *f);
        return;
    }
    /* rails smeared over their strips (the paper's (61)) */
    double KzR = (-t->rho_R * t->A_R * w2 + t->E_R * t->I_yR * q2 * q2) / t->c;
    double KyR = (-t->rho_R * t->A_R * w2 + t->E_R * t->I_zR * q2 * q2) / t->c;
    double KxR = (-t->rho_R * t->A_R * w2 + t->E_R * t->A_R * q2) / t->c;
    /* sleeper plate: mass J1 = rho_S h per area, bending stiffness across the track */
    double J1 = t->rho_S * t->h_s, Dy = t->E_Sk * t->h_s * t->h_s * t->h_s / 12.0;
    for (int mo = 0; mo < M; mo++)
        for (int mi = 0; mi < M; mi++) {
            double G = pv_strip_cc(mi, mo, a, t->b_R, t->c);
            double Om = pv_strip_ss(mi, mo, a, t->b_R, t->c);
            double Dl = pv_interval_cc(mi, mo, a, -t->b_s, t->b_s);
            double pi_ = mi * M_PI / a, po = mo * M_PI / a;
            double bend = t->sleeper == PV_SLEEPER_WEAK ? Dy * pi_ * pi_ * po * po : Dy * pi_ * pi_ * pi_ * pi_;
            KT[(size_t)(0 * M + mo) * N + 0 * M + mi] = KxR * G;
            if (mo > 0 && mi > 0) KT[(size_t)(1 * M + mo) * N + 1 * M + mi] = KyR * Om;
            KT[(size_t)(2 * M + mo) * N + 2 * M + mi] = KzR * G + (-J1 * w2 + bend) * Dl;
        }
}

void pv_track_rail_weights(const pv_track *t, double a, int M, double *w)
{
    double c = t->kind == PV_TRACK_STRIP ? 2 * t->strip_b : t->c;
    double ctr = t->kind == PV_TRACK_STRIP ? 0.0 : t->b_R;
    for (int m = 0; m < M; m++) w[m] = pv_interval_c(m, a, ctr - c / 2, ctr + c / 2) / c;
}
