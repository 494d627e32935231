/* A rigid foundation's compliance from the ground's Green's functions, and
 * its kinematic and inertial transfers (foundation.h, docs/BUILDING.md). */
#include "foundation.h"

#include <math.h>
#include <string.h>

#include "layered.h"

double pv_foundation_radius(const pv_foundation *F)
{
    return F->disc ? F->a : sqrt(4 * F->a * F->b / M_PI);
}

double pv_foundation_passage(double k, double a)
{
    return j0(k * a);
}

void pv_foundation_nodes(double y0, double b, int n, double *y)
{
    for (int j = 1; j <= n; j++)
        y[j - 1] = y0 + b * cos((2.0 * j - 1) * M_PI / (2.0 * n));
}

/* The integrand of C(k) = (1/2 pi) int k G(k) (sin ka / ka)^2 dk for the
 * horizontal (the direction average of G_rr and the SH term) and the
 * vertical compliance. */
typedef struct {
    const pv_ground_freq *hf;
    pv_hydraulic hyd;
    double a;
} integrand;

static void eval_kG(const integrand *it, double k, double complex g[2])
{
    double complex A[3][3], sh;
    pv_green_rotated(it->hf, it->hyd, k, 0.0, A, &sh);
    g[0] = 0.5 * k * (A[0][0] + sh);
    g[1] = k * A[1][1];
}

static void eval(const integrand *it, double k, double complex f[2])
{
    if (k <= 0) /* the limit: k G(k) stays finite, S(0) = 1 (GK15 never asks for k = 0 itself) */
        k = 1e-9 / it->a;
    eval_kG(it, k, f);
    double s = sin(k * it->a) / (k * it->a);
    f[0] *= s * s;
    f[1] *= s * s;
}

/* Gauss-Kronrod 7-15 on [lo, hi]: the Kronrod estimate in I, |K - G| in *e. */
static const double xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                              0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                              0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                              0.207784955007898467600689403773245, 0.0};
static const double wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                              0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                              0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                              0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
static const double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                             0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

static void gk15(const integrand *it, double lo, double hi, double complex Q[2], double *e)
{
    double c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    double complex K[2] = {0, 0}, G[2] = {0, 0}, f[2], g[2];
    eval(it, c, f);
    for (int m = 0; m < 2; m++) {
        K[m] = wgk[7] * f[m];
        G[m] = wg[3] * f[m];
    }
    for (int j = 0; j < 7; j++) {
        eval(it, c - h * xgk[j], f);
        eval(it, c + h * xgk[j], g);
        for (int m = 0; m < 2; m++) {
            K[m] += wgk[j] * (f[m] + g[m]);
            if (j % 2 == 1)
                G[m] += wg[j / 2] * (f[m] + g[m]);
        }
    }
    *e = 0;
    for (int m = 0; m < 2; m++) {
        Q[m] = h * K[m];
        *e = fmax(*e, cabs(h * (K[m] - G[m])));
    }
}

/* Bisects [lo, hi] until its error is below eps per unit length; -1 when
 * 40 halvings do not reach it (a pole on the path). */
static int adapt(const integrand *it, double lo, double hi, double eps, int depth, double complex Q[2])
{
    double e;
    gk15(it, lo, hi, Q, &e);
    if (!isfinite(e))
        return -1;
    if (e <= eps * (hi - lo))
        return 0;
    if (depth >= 40)
        return -1;
    double complex L[2], R[2];
    double m = 0.5 * (lo + hi);
    if (adapt(it, lo, m, eps, depth + 1, L) || adapt(it, m, hi, eps, depth + 1, R))
        return -1;
    Q[0] = L[0] + R[0];
    Q[1] = L[1] + R[1];
    return 0;
}

/* pi/2 - Si(x) for x >= 100 (the asymptotic series, error below 1e-12). */
static double si_tail(double x)
{
    double x2 = x * x;
    return cos(x) / x * (1 - 2 / x2 + 24 / (x2 * x2)) + sin(x) / x2 * (1 - 6 / x2 + 120 / (x2 * x2));
}

/* The largest and the smallest shear wave number of the ground's media at
 * hf's frequency (0, 0 statically). */
static void wave_numbers(const pv_ground_freq *hf, double *kmax, double *ksmin)
{
    *kmax = 0;
    *ksmin = INFINITY;
    int n = pv_ground_media(hf);
    for (int i = 0; i < n; i++) {
        const pv_medium *m = pv_ground_medium(hf, i);
        if (m->is_static || m->omega == 0)
            continue;
        for (int j = 0; j < 3; j++)
            if (!(m->elastic && j == 1))
                *kmax = fmax(*kmax, cabs(csqrt(m->L2[j])));
        *ksmin = fmin(*ksmin, cabs(csqrt(m->L2[2])));
    }
}

int pv_foundation_compliance(const pv_ground_freq *hf, pv_hydraulic hyd, const pv_foundation *F, double tol,
                             double complex C[3], pv_err *err)
{
    double a = pv_foundation_radius(F);
    if (!(a > 0) || !isfinite(a))
        return pv_fail(err, PV_ERR_USAGE, "a foundation needs a positive size (radius %g m)", a);
    integrand it = {hf, hyd, a};
    double kmax, ksmin;
    wave_numbers(hf, &kmax, &ksmin);
    double K1 = fmax(60 / a, 40 * kmax);
    /* panels of a quarter shear wave length (the Rayleigh pole's neighbourhood)
     * and two of the footprint's lobes (sin ka/ka)^2; bisection does the rest */
    double h0 = fmin(2 * M_PI / a, fmax(0.25 * ksmin, K1 / 4000));
    size_t np = (size_t)ceil(K1 / h0);
    if (np > 100000)
        return pv_fail(err, PV_ERR_USAGE, "a foundation of radius %g m: %zu panels of the wave-number integral, "
                       "too many (a or the frequency too large for the ground)", a, np);
    h0 = K1 / (double)np;
    /* a first pass fixes the scale of the absolute tolerance */
    double complex S[2] = {0, 0}, Q[2];
    double e;
    for (size_t i = 0; i < np; i++) {
        gk15(&it, (double)i * h0, (double)(i + 1) * h0, Q, &e);
        S[0] += Q[0];
        S[1] += Q[1];
    }
    double eps = tol * fmax(cabs(S[0]), cabs(S[1])) / K1;
    S[0] = S[1] = 0;
    for (size_t i = 0; i < np; i++) {
        if (adapt(&it, (double)i * h0, (double)(i + 1) * h0, eps, 0, Q))
            return pv_fail(err, PV_ERR_RUNTIME, "the foundation's compliance integral did not converge near "
                           "k = %g 1/m (an undamped ground puts the Rayleigh pole on the path: give it damping)",
                           ((double)i + 0.5) * h0);
        S[0] += Q[0];
        S[1] += Q[1];
    }
    /* beyond K1, k G(k) is its quasi-static constant: the tail of (sin ka / ka)^2 */
    double complex g[2];
    eval_kG(&it, K1, g);
    double U = K1 * a, sU = sin(U);
    double tail = (sU * sU / U + si_tail(2 * U)) / a;
    for (int m = 0; m < 2; m++)
        S[m] += g[m] * tail;
    C[0] = C[1] = S[0] / (2 * M_PI);
    C[2] = S[1] / (2 * M_PI);
    for (int m = 0; m < 3; m++)
        if (!isfinite(creal(C[m])) || !isfinite(cimag(C[m])))
            return pv_fail(err, PV_ERR_RUNTIME, "the foundation's compliance is not finite");
    return 0;
}
