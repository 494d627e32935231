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

/* ---- the mortar form ---- */

/* P_n(s), P_n'(s), P_n''(s) for n = 0..nmax by the three-term recurrences. */
static void legendre(int nmax, double s, double *P, double *P1, double *P2)
{
    P[0] = 1, P1[0] = 0, P2[0] = 0;
    if (nmax < 1) return;
    P[1] = s, P1[1] = 1, P2[1] = 0;
    for (int k = 1; k < nmax; k++) {
        P[k + 1] = ((2 * k + 1) * s * P[k] - k * P[k - 1]) / (k + 1);
        P1[k + 1] = P1[k - 1] + (2 * k + 1) * P[k];
        P2[k + 1] = P2[k - 1] + (2 * k + 1) * P1[k];
    }
}

/* ng-point Gauss-Legendre rule on [-1, 1] (Newton on P_ng), ng <= GLMAX. */
enum { GLMAX = 2 * PV_PLATE_MAX + 4 };
static void gauss_legendre(int ng, double *x, double *w)
{
    for (int i = 0; i < ng; i++) {
        double s = cos(M_PI * (i + 0.75) / (ng + 0.5)), dp = 1;
        for (int it = 0; it < 100; it++) {
            double p0 = 1, p1 = s;
            for (int k = 1; k < ng; k++) {
                double p2 = ((2 * k + 1) * s * p1 - k * p0) / (k + 1);
                p0 = p1;
                p1 = p2;
            }
            dp = ng * (s * p1 - p0) / (s * s - 1); /* P_ng' */
            double ds = p1 / dp;
            s -= ds;
            if (fabs(ds) < 1e-16) break;
        }
        x[i] = s;
        w[i] = 2 / ((1 - s * s) * dp * dp);
    }
}

int pv_mortar_sizes(const pv_track *t, double a, int M, int *np, int *nr)
{
    int n = t->plate_n, r = t->rail_n;
    if (t->tail == PV_TAIL_NONE) {
        /* plain truncation: T_2k must be resolved by the modes (J_2k(p b_s) is
         * small for p b_s < 2k), so keep np small against p_{M-1} b_s; the
         * rail feet, c/2 wide, are resolved by even fewer modes */
        double pb = (M - 1) * M_PI * t->b_s / a, ph = (M - 1) * M_PI * t->c / (2 * a);
        if (n <= 0) n = 1 + (int)floor(pb / 5), n = n > 4 ? 4 : n;
        if (r <= 0) r = 1 + (int)floor(ph / 2), r = r > 2 ? 2 : r;
    } else {
        /* with the tail every contact function sees its whole spectrum: converged
         * to ~1e-5 (plate) and ~1e-4 (rail feet) in the tests' cases */
        if (n <= 0) n = 8;
        if (r <= 0) r = 4;
    }
    *np = n;
    *nr = r;
    return n + 2 * r;
}

void pv_mortar_mode(const pv_track *t, double a, int m, int np, int nr, double *B)
{
    double b = t->b_s, h = t->c / 2, p = m * M_PI / a;
    for (int k = 0; k < np; k++) B[k] = M_PI * b * (k % 2 ? -1 : 1) * jn(2 * k, p * b);
    /* int_strip T_k(s) e^{i p y} / sqrt(1 - s^2) dy = h e^{i p b_R} pi i^k J_k(p h); both strips:
     * x (even) twice the real part, y (odd) twice the imaginary part */
    double cr = cos(p * t->b_R), sr = sin(p * t->b_R);
    for (int k = 0; k < nr; k++) {
        double Jk = M_PI * h * jn(k, p * h);
        double re, im; /* i^k J */
        switch (k % 4) {
        case 0: re = Jk, im = 0; break;
        case 1: re = 0, im = Jk; break;
        case 2: re = -Jk, im = 0; break;
        default: re = 0, im = -Jk; break;
        }
        B[np + k] = 2 * (cr * re - sr * im);
        B[np + nr + k] = 2 * (sr * re + cr * im);
    }
}

void pv_mortar_modes(const pv_track *t, double a, int M, int np, int nr, double *B)
{
    int nI = np + 2 * nr;
    double Bm[PV_PLATE_MAX + 2 * PV_RAIL_MAX];
    for (int m = 0; m < M; m++) {
        pv_mortar_mode(t, a, m, np, nr, Bm);
        for (int fi = 0; fi < nI; fi++) B[(size_t)fi * M + m] = Bm[fi];
    }
}

void pv_rail_feet(const pv_track *t, double q, double omega, double complex *kx, double complex *ky)
{
    double w2 = omega * omega, q2 = q * q, mR = t->rho_R * t->A_R;
    *kx = 2 * (t->E_R * t->A_R * q2 - mR * w2);
    *ky = 2 * (t->E_R * t->I_zR * q2 * q2 - mR * w2);
}

void pv_mortar_plate(const pv_track *t, int n, double *E)
{
    /* Gauss-Chebyshev with ng points is exact for degree < 2 ng; here <= 4 n - 4 */
    int ng = 2 * n + 2, nl = 2 * n;
    double P[2 * PV_PLATE_MAX + 1], P1[2 * PV_PLATE_MAX + 1], P2[2 * PV_PLATE_MAX + 1];
    memset(E, 0, (size_t)n * n * sizeof *E);
    for (int i = 0; i < ng; i++) {
        double th = M_PI * (i + 0.5) / ng, s = cos(th);
        legendre(nl, s, P, P1, P2);
        for (int k = 0; k < n; k++)
            for (int j = 0; j < n; j++) E[k * n + j] += t->b_s * M_PI / ng * cos(2 * k * th) * P[2 * j];
    }
    for (int k = 0; k < n; k++) /* exact zeros: T_2k is orthogonal to lower degrees */
        for (int j = 0; j < k; j++) E[k * n + j] = 0;
}

void pv_plate_operator(const pv_track *t, int n, double q, double omega, double complex *Kp, double *F)
{
    double b = t->b_s, w2 = omega * omega, q2 = q * q;
    double J1 = t->rho_S * t->h_s, Dy = t->E_Sk * t->h_s * t->h_s * t->h_s / 12.0;
    double KzR = (-t->rho_R * t->A_R * w2 + t->E_R * t->I_yR * q2 * q2) / t->c;
    int ng = 2 * n + 2, nl = 2 * n;
    double x[GLMAX], wg[GLMAX], P[2 * PV_PLATE_MAX + 1], P1[2 * PV_PLATE_MAX + 1], P2[2 * PV_PLATE_MAX + 1];
    gauss_legendre(ng, x, wg);
    memset(Kp, 0, (size_t)n * n * sizeof *Kp);
    for (int i = 0; i < n; i++) F[i] = 0;
    /* plate: D / b^3 int P'' P'' ds - w^2 J1 b int P P ds over [-1, 1] */
    for (int g = 0; g < ng; g++) {
        legendre(nl, x[g], P, P1, P2);
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                Kp[i * n + j] += wg[g] * (Dy / (b * b * b) * P2[2 * i] * P2[2 * j] - w2 * J1 * b * P[2 * i] * P[2 * j]);
    }
    /* the two rail strips, s in [s1, s2] and its mirror: twice one strip */
    double s1 = (t->b_R - t->c / 2) / b, s2 = (t->b_R + t->c / 2) / b, h = (s2 - s1) / 2, mid = (s1 + s2) / 2;
    for (int g = 0; g < ng; g++) {
        legendre(nl, mid + h * x[g], P, P1, P2);
        double wy = 2 * wg[g] * h * b; /* dy, both strips */
        for (int i = 0; i < n; i++) {
            F[i] += wy / (2 * t->c) * P[2 * i]; /* traction 1 / (2c): half the axle load per strip */
            for (int j = 0; j < n; j++) Kp[i * n + j] += KzR * wy * P[2 * i] * P[2 * j];
        }
    }
}

void pv_plate_rail_weights(const pv_track *t, int n, double *w)
{
    double b = t->b_s, s1 = (t->b_R - t->c / 2) / b, s2 = (t->b_R + t->c / 2) / b;
    double h = (s2 - s1) / 2, mid = (s1 + s2) / 2;
    int ng = 2 * n + 2, nl = 2 * n;
    double x[GLMAX], wg[GLMAX], P[2 * PV_PLATE_MAX + 1], P1[2 * PV_PLATE_MAX + 1], P2[2 * PV_PLATE_MAX + 1];
    gauss_legendre(ng, x, wg);
    for (int j = 0; j < n; j++) w[j] = 0;
    for (int g = 0; g < ng; g++) {
        legendre(nl, mid + h * x[g], P, P1, P2);
        for (int j = 0; j < n; j++) w[j] += wg[g] * h * b / t->c * P[2 * j];
    }
}

void pv_plate_functions(const pv_track *t, int n, double y, double *Pout)
{
    double P[2 * PV_PLATE_MAX + 1], P1[2 * PV_PLATE_MAX + 1], P2[2 * PV_PLATE_MAX + 1];
    legendre(2 * n, y / t->b_s, P, P1, P2);
    for (int j = 0; j < n; j++) Pout[j] = P[2 * j];
}
