/* The functions on the embankment's footprint |y| < a and their transforms
 * (footprint.h): the traction modes cos(p_m y), sin(p_m y), and the mixed
 * surface's pore-pressure functions. */
#include "footprint.h"

#include <math.h>

/* sin(x)/x, accurate for every x (its Taylor series near 0). */
static double sinc(double x)
{
    double x2 = x * x;
    return fabs(x) < 1e-4 ? 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0) : sin(x) / x;
}

/* s / D_m = sin(p a) / (p^2 - p_m^2), without cancellation near p = +-p_m:
 * sin(p a) = sigma_m sin((p -+ p_m) a), so s / D_m = sigma_m a sinc((p -+ p_m) a) / (p +- p_m),
 * taking the sign of the root nearer p. Needs m >= 1. */
static double s_over_D(int m, double a, double p)
{
    double pm = m * M_PI / a, sg = (m & 1) ? -1.0 : 1.0;
    return p >= 0 ? sg * a * sinc((p - pm) * a) / (p + pm) : sg * a * sinc((p + pm) * a) / (p - pm);
}

double pv_mode_f(int m, double a, double p)
{
    if (m == 0) return 2.0 * a * sinc(p * a); /* its limit 2 a at p = 0 included */
    double sg = (m & 1) ? -1.0 : 1.0;
    return sg * 2.0 * p * s_over_D(m, a, p);
}

double complex pv_mode_g(int m, double a, double p)
{
    if (m == 0) return 0;
    double pm = m * M_PI / a, sg = (m & 1) ? -1.0 : 1.0;
    return -I * sg * 2.0 * pm * s_over_D(m, a, p);
}

/* s / D_m for m = 0 .. M-1 from one sin(p a): s / D_m = sin(p a) / ((p - p_m)(p + p_m)),
 * with the sinc form (s_over_D) where p is within 1e-4 / a of p_m. */
static void s_over_D_all(int M, double a, double p, double s, double *sm)
{
    sm[0] = 0.0; /* mode 0 goes through f_0 */
    for (int m = 1; m < M; m++) {
        double pm = m * M_PI / a, d = p - pm;
        sm[m] = fabs(d * a) < 1e-4 ? s_over_D(m, a, p) : s / (d * (p + pm));
    }
}

void pv_mode_transforms(int M, double a, double p, double *f, double *ig)
{
    double *sm = f; /* s / D_m first, then overwritten mode by mode */
    s_over_D_all(M, a, p, sin(p * a), sm);
    for (int m = 1; m < M; m++) {
        double sg = (m & 1) ? -2.0 : 2.0, v = sm[m];
        f[m] = sg * p * v;
        ig[m] = sg * (m * M_PI / a) * v;
    }
    f[0] = 2.0 * a * sinc(p * a);
    ig[0] = 0.0;
}

double pv_pressure_function(int k, double a, double y)
{
    double s = y / a;
    if (!(fabs(s) < 1.0)) return 0.0;
    /* U_n(s) by its three-term recurrence */
    double u0 = 1.0, u1 = 2.0 * s;
    for (int n = 1; n < 2 * k; n++) {
        double u2 = 2.0 * s * u1 - u0;
        u0 = u1;
        u1 = u2;
    }
    return sqrt(1.0 - s * s) * (k == 0 ? 1.0 : u1);
}

/* J_{2k+1}(x) for k < K. Upward recurrence is stable for orders below x;
 * below that Miller's downward recurrence from an order where J is
 * negligible, normalised by J_0 + 2 sum J_2k = 1 (Numerical Recipes' start
 * m = n + sqrt(40 n), rescaled against overflow). */
static void bessel_odd(int K, double x, double *j)
{
    int nmax = 2 * K - 1;
    if (x > nmax + 1.0) {
        double jm = j0(x), jc = j1(x);
        j[0] = jc;
        for (int n = 1; n < nmax; n++) {
            double jp = 2.0 * n / x * jc - jm;
            jm = jc;
            jc = jp;
            if (n % 2 == 0) j[n / 2] = jc; /* order n + 1 = 2 (n/2) + 1 */
        }
        return;
    }
    int m = 2 * ((nmax + (int)sqrt(40.0 * nmax) + (int)x) / 2 + 1);
    double jp = 0.0, jc = 1e-30, sum = 0.0; /* J_{m+1}, J_m up to scale */
    for (int k = 0; k < K; k++) j[k] = 0.0;
    for (int n = m; n > 0; n--) {
        double jn1 = 2.0 * n / x * jc - jp; /* J_{n-1} */
        jp = jc;
        jc = jn1;
        if (fabs(jc) > 1e200) { /* rescale everything kept so far */
            jc *= 1e-200;
            jp *= 1e-200;
            sum *= 1e-200;
            for (int k = 0; k < K; k++) j[k] *= 1e-200;
        }
        int order = n - 1;
        if (order % 2 == 0) sum += order ? 2.0 * jc : jc;
        else if (order <= nmax) j[order / 2] = jc;
    }
    for (int k = 0; k < K; k++) j[k] /= sum;
}

void pv_pressure_transforms(int K, double a, double p, double *phi)
{
    double x = fabs(p) * a;
    if (x < 1e-8) { /* J_1(x) / x -> 1/2; higher orders vanish */
        for (int k = 0; k < K; k++) phi[k] = k == 0 ? 0.5 * M_PI * a : 0.0;
        return;
    }
    bessel_odd(K, x, phi);
    for (int k = 0; k < K; k++) phi[k] *= ((k & 1) ? -1.0 : 1.0) * M_PI * a * (2 * k + 1) / x;
}

/* int_0^pi cos(j t) sin t dt for even j */
static double cos_sin_integral(int j) { return 2.0 / (1.0 - (double)j * j); }

double pv_pressure_gram(int k, int k2, double a)
{
    /* y = a cos t: phi_k phi_k' dy = sin((2k+1)t) sin((2k'+1)t) sin t a dt */
    int n = 2 * k + 1, m = 2 * k2 + 1;
    return 0.5 * a * (cos_sin_integral(n - m) - cos_sin_integral(n + m));
}
