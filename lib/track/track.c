/* The track's parameters and what every sleeper form shares (track.h): the
 * rails' (61) and the plate's constants, the strip and sleeper integrals
 * (62)-(64), the load, and the operator that puts the rails and the plate on
 * the layer's modes for the weak and literal forms (with its q-independent
 * tables, pv_track_tab). One job: the track as the modes see it. The mortar
 * form, whose bodies have their own unknowns, is lib/mortar.c; the coupled
 * system that uses both is lib/couple.c. */
#include "track.h"

#include <math.h>
#include <stdlib.h>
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

void pv_track_k_at(const pv_track *t, double q, double omega, pv_track_k *k)
{
    double w2 = omega * omega, q2 = q * q;
    k->w2 = w2;
    k->KzR = (-t->rho_R * t->A_R * w2 + t->E_R * t->I_yR * q2 * q2) / t->c;
    k->KyR = (-t->rho_R * t->A_R * w2 + t->E_R * t->I_zR * q2 * q2) / t->c;
    k->KxR = (-t->rho_R * t->A_R * w2 + t->E_R * t->A_R * q2) / t->c;
    /* sleeper plate: mass J1 = rho_S h per area, bending stiffness across the track */
    k->J1 = t->rho_S * t->h_s;
    k->Dy = t->E_Sk * t->h_s * t->h_s * t->h_s / 12.0;
}

/* Whether KT is not zero: rails and sleepers on the modes (weak, literal). */
static int has_operator(const pv_track *t)
{
    return t->kind == PV_TRACK_FULL && t->sleeper != PV_SLEEPER_MORTAR;
}

/* The load for a unit axle load (1 N) on z mode m. */
static double load_z(const pv_track *t, double a, int m)
{
    /* unit axle load spread over |y| < strip_b: traction 1 / (2 b) */
    if (t->kind == PV_TRACK_STRIP) return pv_interval_c(m, a, -t->strip_b, t->strip_b) / (2 * t->strip_b);
    if (t->kind == PV_TRACK_FULL && t->sleeper == PV_SLEEPER_MORTAR) return 0; /* through the contact tractions */
    /* each rail strip carries the wheel load, half the axle load: traction 1 / (2 c) */
    return 2 * pv_interval_c(m, a, t->b_R - t->c / 2, t->b_R + t->c / 2) / (2 * t->c);
}

/* The q-independent factors of KT for the mode pair (mo, mi): the rails'
 * strips (62), (63), the sleeper (64) and the plate's curvature product. */
static void geo_entry(const pv_track *t, double a, int mo, int mi, double g[4])
{
    double Dy = t->E_Sk * t->h_s * t->h_s * t->h_s / 12.0;
    double pi_ = mi * M_PI / a, po = mo * M_PI / a;
    g[0] = pv_strip_cc(mi, mo, a, t->b_R, t->c);
    g[1] = pv_strip_ss(mi, mo, a, t->b_R, t->c);
    g[2] = pv_interval_cc(mi, mo, a, -t->b_s, t->b_s);
    g[3] = t->sleeper == PV_SLEEPER_WEAK ? Dy * pi_ * pi_ * po * po : Dy * pi_ * pi_ * pi_ * pi_;
}

/* Rails smeared over their strips (the paper's (61)) and the sleeper plate. */
static double kt_entry(const pv_track_k *k, const double g[4], int c, int mo, int mi)
{
    if (c == 0) return k->KxR * g[0];
    if (c == 1) return mo > 0 && mi > 0 ? k->KyR * g[1] : 0;
    return k->KzR * g[0] + (-k->J1 * k->w2 + g[3]) * g[2];
}

void pv_track_operator(const pv_track *t, double a, int M, double q, double omega,
                       double complex *KT, double complex *f)
{
    size_t N = 3 * (size_t)M;
    memset(KT, 0, N * N * sizeof *KT);
    memset(f, 0, N * sizeof *f);
    for (int m = 0; m < M; m++) f[2 * M + m] = load_z(t, a, m);
    if (!has_operator(t)) return;
    pv_track_k k;
    pv_track_k_at(t, q, omega, &k);
    for (int mo = 0; mo < M; mo++)
        for (int mi = 0; mi < M; mi++) {
            double g[4];
            geo_entry(t, a, mo, mi, g);
            for (int c = 0; c < 3; c++) KT[(size_t)(c * M + mo) * N + c * M + mi] = kt_entry(&k, g, c, mo, mi);
        }
}

void pv_track_rail_weights(const pv_track *t, double a, int M, double *w)
{
    double c = t->kind == PV_TRACK_STRIP ? 2 * t->strip_b : t->c;
    double ctr = t->kind == PV_TRACK_STRIP ? 0.0 : t->b_R;
    for (int m = 0; m < M; m++) w[m] = pv_interval_c(m, a, ctr - c / 2, ctr + c / 2) / c;
}

int pv_track_tab_init(pv_track_tab *T, const pv_track *t, double a, int M, pv_err *err)
{
    memset(T, 0, sizeof *T);
    T->M = M;
    T->f = malloc(3 * (size_t)M * sizeof *T->f);
    T->wr = malloc((size_t)M * sizeof *T->wr);
    if (T->f && T->wr && has_operator(t)) T->geo = malloc(4 * (size_t)M * M * sizeof *T->geo);
    if (!T->f || !T->wr || (has_operator(t) && !T->geo)) {
        pv_track_tab_free(T);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory for the track operator (M=%d)", M);
    }
    for (int i = 0; i < 3 * M; i++) T->f[i] = i < 2 * M ? 0 : load_z(t, a, i - 2 * M);
    pv_track_rail_weights(t, a, M, T->wr);
    if (T->geo)
        for (int mo = 0; mo < M; mo++)
            for (int mi = 0; mi < M; mi++) geo_entry(t, a, mo, mi, T->geo + ((size_t)mo * M + mi) * 4);
    return 0;
}

void pv_track_tab_free(pv_track_tab *T)
{
    free(T->f);
    free(T->wr);
    free(T->geo);
    memset(T, 0, sizeof *T);
}

double complex pv_track_kt(const pv_track_k *k, const pv_track_tab *T, int c, int mo, int mi)
{
    return kt_entry(k, T->geo + ((size_t)mo * T->M + mi) * 4, c, mo, mi);
}
