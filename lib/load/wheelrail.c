/* Dynamic wheel-rail forces (wheelrail.h). */
#include "wheelrail.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cnum.h"

int pv_vehicle_preset(const char *train, pv_vehicle *v, const char **source)
{
    static const struct {
        const char *train, *source;
        pv_vehicle v;
    } table[] = {
        /* AVE S103 / ICE 3 / Velaro E (Goicolea 2014, as TTB-2D transcribes
         * it): wheelset 1800 kg, bogie 3500 kg over two axles, primary 1.2
         * MN/m and 10 kN s/m per side */
        {"ice3", "Goicolea (2014) via TTB-2D: Velaro/ICE 3", {1800, 2.4e6, 2.0e4, 1750, 0}},
        /* Thalys and TGV: Eurostar's trailers (Domenech 2014, a TGV
         * derivative) as the nearest published vehicle: an estimate */
        {"thalys", "estimate: Eurostar trailers (Domenech 2014, via TTB-2D)", {1900, 2.0e6, 1.2e4, 1450, 0}},
        {"tgv", "estimate: Eurostar trailers (Domenech 2014, via TTB-2D)", {1900, 2.0e6, 1.2e4, 1450, 0}},
        /* X2000 and the paper's train: no published values found; typical
         * high-speed stock, the Manchester benchmark's primary stage */
        {"x2000", "estimate: typical HS stock, Manchester benchmark primary (Iwnicki 1998)", {1800, 2.4e6, 8e3, 1300, 0}},
        {"paper5", "estimate: typical HS stock, Manchester benchmark primary (Iwnicki 1998)", {1800, 2.4e6, 8e3, 1300, 0}},
        {"single", "estimate: an unsprung mass of 1800 kg alone", {1800, 0, 0, 0, 0}},
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (train && !strcmp(train, table[i].train)) {
            *v = table[i].v;
            if (source)
                *source = table[i].source;
            return 0;
        }
    return -1;
}

double complex pv_wheel_receptance(const pv_vehicle *v, double Omega)
{
    double W2 = Omega * Omega;
    double complex Ks = 0;
    if (v->k1 > 0 && v->bogie > 0) {
        double complex k = v->k1 - I * Omega * v->c1; /* spring and damper, exp(-i Omega t) */
        Ks = k * (-v->bogie * W2) / (k - v->bogie * W2);
    } else if (v->k1 > 0) {
        Ks = v->k1 - I * Omega * v->c1; /* to a fixed bogie */
    }
    return 1 / (Ks - v->unsprung * W2);
}

double pv_hertz_stiffness(double P, double R)
{
    double G = 4.57e-8 * pow(R, -0.149);
    return 1.5 * cbrt(P) / G;
}

/* (dq / 2pi) sum_i H_i exp(-i q_i xi) into *plus and the same at -xi into *minus. */
static void receptance_pair(long nq, double q0, double dq, const double complex *H, double xi,
                            double complex *plus, double complex *minus)
{
    enum { RESTART = 64 };
    double complex step = cexp(-I * dq * xi), sp = 0, sm = 0, z = 0;
    for (long i = 0; i < nq; i++) {
        z = i % RESTART ? z * step : cexp(-I * (q0 + (double)i * dq) * xi);
        sp += H[i] * z;
        sm += H[i] * conj(z);
    }
    *plus = sp * dq / (2 * M_PI);
    *minus = sm * dq / (2 * M_PI);
}

typedef struct {
    double d; /* |pos_k - pos_l| */
    size_t k, l;
} pair;

static int by_distance(const void *a, const void *b)
{
    double x = ((const pair *)a)->d, y = ((const pair *)b)->d;
    return x < y ? -1 : x > y;
}

/* The pairs k <= l (k = l alone without cross), sorted by distance; NULL on out of memory. */
static pair *sorted_pairs(size_t n, const double *pos, int cross, size_t *np)
{
    size_t m = cross ? n * (n + 1) / 2 : n, j = 0;
    pair *p = malloc((m ? m : 1) * sizeof *p);
    if (!p)
        return NULL;
    for (size_t k = 0; k < n; k++)
        for (size_t l = k; l < (cross ? n : k + 1); l++)
            p[j++] = (pair){fabs(pos[k] - pos[l]), k, l};
    qsort(p, m, sizeof *p, by_distance);
    *np = m;
    return p;
}

size_t pv_receptance_distances(size_t n, const double *pos, int cross)
{
    size_t np, groups = 0;
    pair *p = sorted_pairs(n, pos, cross, &np);
    for (size_t j = 0, first = 0; p && j < np; j++)
        if (j == 0 || p[j].d - p[first].d > PV_RECEPTANCE_XI_TOL) {
            groups++;
            first = j;
        }
    free(p);
    return groups;
}

int pv_receptances(size_t n, const double *pos, int cross, long nq, double q0, double dq, const double complex *H,
                   double complex *A, pv_progress_fn progress, void *ctx, pv_err *err)
{
    size_t np;
    pair *p = sorted_pairs(n, pos, cross, &np);
    if (!p)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory for the %zu axles' distances", n);
    for (size_t e = 0; e < n * n; e++)
        A[e] = 0;
    size_t total = pv_receptance_distances(n, pos, cross), done = 0, first = 0;
    double complex plus = 0, minus = 0;
    for (size_t j = 0; j < np; j++) {
        const pair *e = &p[j];
        if (j == 0 || e->d - p[first].d > PV_RECEPTANCE_XI_TOL) {
            first = j;
            receptance_pair(nq, q0, dq, H, e->d, &plus, &minus);
            if (progress)
                progress(++done, total, ctx);
        }
        /* A_kl = A(pos_k - pos_l): +d where pos_k >= pos_l */
        int ahead = pos[e->k] >= pos[e->l];
        A[e->k + n * e->l] = ahead ? plus : minus;
        A[e->l + n * e->k] = ahead ? minus : plus;
    }
    free(p);
    return 0;
}

/* Gaussian elimination column by column, the inner loops down a column
 * (contiguous in column-major storage); row r's multiplier is kept in M[r, c]. */
int pv_csolve(size_t n, double complex *M, double complex *b)
{
    for (size_t c = 0; c < n; c++) {
        size_t p = c;
        for (size_t r = c + 1; r < n; r++)
            if (pv_cabs1(M[r + n * c]) > pv_cabs1(M[p + n * c]))
                p = r;
        if (!(pv_cabs1(M[p + n * c]) > 0))
            return -1;
        if (p != c) {
            for (size_t k = 0; k < n; k++) {
                double complex t = M[c + n * k];
                M[c + n * k] = M[p + n * k];
                M[p + n * k] = t;
            }
            double complex t = b[c];
            b[c] = b[p];
            b[p] = t;
        }
        double complex *mc = M + n * c;
        for (size_t r = c + 1; r < n; r++) {
            mc[r] /= mc[c];
            b[r] -= mc[r] * b[c];
        }
        for (size_t k = c + 1; k < n; k++) {
            double complex t = M[c + n * k];
            if (t == 0)
                continue;
            /* mk[r] -= mc[r] t in real arithmetic: the same numbers as the
             * complex product for finite values, without its call per element */
            double tr = creal(t), ti = cimag(t), *mk = (double *)(M + n * k);
            const double *m = (const double *)mc;
            for (size_t r = c + 1; r < n; r++) {
                double a = m[2 * r], b = m[2 * r + 1];
                mk[2 * r] -= a * tr - b * ti;
                mk[2 * r + 1] -= a * ti + b * tr;
            }
        }
    }
    for (size_t c = n; c-- > 0;) {
        double complex s = b[c];
        for (size_t k = c + 1; k < n; k++)
            s -= M[c + n * k] * b[k];
        b[c] = s / M[c + n * c];
    }
    return 0;
}

int pv_wheelrail_forces(size_t n, const double complex *A, const pv_vehicle *v, double Omega,
                        const double complex *r, double complex *F, pv_err *err)
{
    if (n == 0)
        return pv_fail(err, PV_ERR_USAGE, "no axles");
    if (!(Omega != 0) || !isfinite(Omega))
        return pv_fail(err, PV_ERR_USAGE, "the dynamic forces need a load frequency f0 != 0");
    double complex *M = malloc(n * n * sizeof *M);
    if (!M)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory for the %zu x %zu wheel-rail system", n, n);
    memcpy(M, A, n * n * sizeof *M);
    double complex d = pv_wheel_receptance(v, Omega) + (v->kH > 0 ? 1 / v->kH : 0);
    for (size_t k = 0; k < n; k++)
        M[k + n * k] += d;
    memcpy(F, r, n * sizeof *F);
    int rc = pv_csolve(n, M, F);
    free(M);
    if (rc)
        return pv_fail(err, PV_ERR_RUNTIME, "the wheel-rail system at %g Hz is singular", Omega / (2 * M_PI));
    for (size_t k = 0; k < n; k++)
        if (!isfinite(creal(F[k])) || !isfinite(cimag(F[k])))
            return pv_fail(err, PV_ERR_RUNTIME, "the contact force of axle %zu at %g Hz is not finite", k,
                           Omega / (2 * M_PI));
    return 0;
}
