/* Guided modes of a layered elastic site by counting (dispersion.h).
 *
 * Plane strain, fields ~ exp(i(k x - w t)), z down. With u_z = i w and
 * sigma_zz = i tau, the state y = (u_x, w, sigma_xz, tau) is real and obeys
 * y' = A y; the work u* . t pairs (u_x, w) with (sigma_xz, tau), so the
 * stiffness matrices built from A are real and symmetric. */
#include "dispersion.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int pv_disp_countable(const pv_site *s, char *why, size_t len)
{
    for (int i = 0; i <= s->nl; i++) {
        const pv_soil *m = i < s->nl ? &s->layer[i] : &s->half;
        if (!m->elastic) {
            if (why) {
                if (i < s->nl) snprintf(why, len, "layer %d is saturated (Biot)", i + 1);
                else snprintf(why, len, "the half-space is saturated (Biot)");
            }
            return 0;
        }
    }
    return 1;
}

double pv_disp_c_limit(const pv_site *s) { return sqrt(s->half.mu / s->half.rho); }

/* y' = A y for one medium at (w, k). */
static void system_matrix(const pv_soil *m, double w, double k, double A[4][4])
{
    double l = m->lambda, mu = m->mu, l2m = l + 2 * mu, rw2 = m->rho * w * w;
    memset(A, 0, 16 * sizeof A[0][0]);
    A[0][1] = k;
    A[0][2] = 1 / mu;
    A[1][0] = -l * k / l2m;
    A[1][3] = 1 / l2m;
    A[2][0] = k * k * 4 * mu * (l + mu) / l2m - rw2;
    A[2][3] = k * l / l2m;
    A[3][1] = -rw2;
    A[3][2] = -k;
}

static void mat4_mul(const double X[4][4], const double Y[4][4], double Z[4][4])
{
    double T[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0;
            for (int l = 0; l < 4; l++) s += X[i][l] * Y[l][j];
            T[i][j] = s;
        }
    memcpy(Z, T, sizeof T);
}

/* P = exp(A h) across a layer: in variables scaled so that every entry of
 * A is of the size of q = max(k, w/c_s, 1/h) (tractions / (mu q)), by a
 * Taylor series after scaling by 2^-s, then squaring. */
static void propagator(const pv_soil *m, double w, double k, double h, double P[4][4])
{
    double A[4][4], E[4][4], term[4][4];
    system_matrix(m, w, k, A);
    double q = fmax(fmax(k, w * sqrt(m->rho / m->mu)), 1 / h), d[4] = {1, 1, 1 / (m->mu * q), 1 / (m->mu * q)};
    double norm = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            A[i][j] *= d[i] / d[j] * h;
            norm = fmax(norm, fabs(A[i][j]));
        }
    int s = 0;
    while (4 * norm > 0.5 && s < 60) norm /= 2, s++;
    double scale = ldexp(1.0, -s);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) A[i][j] *= scale;
    memset(E, 0, sizeof E);
    memset(term, 0, sizeof term);
    for (int i = 0; i < 4; i++) E[i][i] = term[i][i] = 1;
    for (int n = 1; n <= 24; n++) { /* (1/2)^24 / 24! is far below round-off */
        mat4_mul(term, A, term);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) E[i][j] += (term[i][j] /= n);
    }
    for (int i = 0; i < s; i++) mat4_mul(E, E, E);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) P[i][j] = E[i][j] * d[j] / d[i];
}

static int inv2(const double M[2][2], double R[2][2])
{
    double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    if (!(det != 0) || !isfinite(det)) return -1;
    R[0][0] = M[1][1] / det;
    R[1][1] = M[0][0] / det;
    R[0][1] = -M[0][1] / det;
    R[1][0] = -M[1][0] / det;
    return 0;
}

static void mul2(const double X[2][2], const double Y[2][2], double Z[2][2])
{
    double T[2][2];
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) T[i][j] = X[i][0] * Y[0][j] + X[i][1] * Y[1][j];
    memcpy(Z, T, sizeof T);
}

/* A layer's 4x4 stiffness from its propagator: d_b = P11 d_t + P12 t_t,
 * t_b = P21 d_t + P22 t_t, nodal forces F_t = -t_t, F_b = t_b. */
static int layer_stiffness(const pv_soil *m, double w, double k, double h, double K[4][4])
{
    double P[4][4], B[2][2][2][2], Q[2][2], QP11[2][2], P22Q[2][2], T[2][2];
    propagator(m, w, k, h, P);
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++)
            for (int i = 0; i < 2; i++)
                for (int j = 0; j < 2; j++) B[a][b][i][j] = P[2 * a + i][2 * b + j];
    if (inv2(B[0][1], Q)) return -1;
    mul2(Q, B[0][0], QP11);
    mul2(B[1][1], Q, P22Q);
    mul2(P22Q, B[0][0], T);
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            K[i][j] = QP11[i][j];
            K[i][j + 2] = -Q[i][j];
            K[i + 2][j] = B[1][0][i][j] - T[i][j];
            K[i + 2][j + 2] = P22Q[i][j];
        }
    return 0;
}

/* The half-space's 2x2 stiffness for w/k below its S speed: its two
 * decaying waves, P (u_x, w) = (k, g_p) and S (g_s, k), times exp(-g z). */
static int halfspace_stiffness(const pv_soil *m, double w, double k, double K[2][2])
{
    double mu = m->mu, rw2 = m->rho * w * w;
    double gp2 = k * k - rw2 / (m->lambda + 2 * mu), gs2 = k * k - rw2 / mu;
    if (!(gs2 > 0)) return -1;
    double gp = sqrt(gp2), gs = sqrt(gs2);
    double U[2][2] = {{k, gs}, {gp, k}}, T[2][2] = {{-2 * mu * k * gp, -mu * (gs2 + k * k)},
                                                   {rw2 - 2 * mu * k * k, -2 * mu * k * gs}}, Ui[2][2];
    if (inv2(U, Ui)) return -1;
    mul2(T, Ui, K);
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) K[i][j] = -K[i][j];
    return 0;
}

int pv_disp_stiffness(const pv_soil *m, double omega, double k, double h, double K[4][4])
{
    if (h > 0) return layer_stiffness(m, omega, k, h, K);
    double K2[2][2];
    if (halfspace_stiffness(m, omega, k, K2)) return -1;
    memset(K, 0, 16 * sizeof K[0][0]);
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) K[i][j] = K2[i][j];
    return 0;
}

/* Negative eigenvalues of a symmetric 2x2 pivot. */
static int negatives(const double S[2][2])
{
    double b = 0.5 * (S[0][1] + S[1][0]), det = S[0][0] * S[1][1] - b * b, tr = S[0][0] + S[1][1];
    return det < 0 ? 1 : tr < 0 ? (det > 0 ? 2 : 1) : 0;
}

/* Sublayers of a layer at (w, k): none with a clamped frequency below w
 * (h < pi c_s / (2 w)), and k h <= 2 for a well-conditioned propagator. */
static long sublayers(const pv_soil *m, double h, double w, double k)
{
    double hmax = fmin(0.5 * M_PI * sqrt(m->mu / m->rho) / w, 2 / k);
    double n = ceil(h / hmax);
    return n < 1 ? 1 : n > PV_DISP_SUBLAYERS_MAX ? PV_DISP_SUBLAYERS_MAX + 1 : (long)n;
}

long pv_disp_count(const pv_site *s, double omega, double c)
{
    if (!(c > 0 && c < pv_disp_c_limit(s) && omega > 0)) return -1;
    double k = omega / c, acc[2][2] = {{0, 0}, {0, 0}};
    long negs = 0, total = 0;
    for (int i = 0; i < s->nl; i++) {
        long n = sublayers(&s->layer[i], s->h[i], omega, k);
        if ((total += n) > PV_DISP_SUBLAYERS_MAX) return -1;
        double K[4][4];
        if (layer_stiffness(&s->layer[i], omega, k, s->h[i] / (double)n, K)) return -1;
        for (long e = 0; e < n; e++) { /* the node at this sublayer's top, eliminated */
            double S[2][2], Si[2][2], X[2][2];
            for (int a = 0; a < 2; a++)
                for (int b = 0; b < 2; b++) S[a][b] = acc[a][b] + K[a][b];
            negs += negatives(S);
            if (inv2(S, Si)) return -1; /* exactly on a root of a sub-problem */
            double Kbt[2][2] = {{K[2][0], K[2][1]}, {K[3][0], K[3][1]}}, Ktb[2][2] = {{K[0][2], K[0][3]}, {K[1][2], K[1][3]}};
            mul2(Kbt, Si, X);
            mul2(X, Ktb, X);
            for (int a = 0; a < 2; a++)
                for (int b = 0; b < 2; b++) acc[a][b] = K[a + 2][b + 2] - X[a][b];
        }
    }
    double H[2][2];
    if (halfspace_stiffness(&s->half, omega, k, H)) return -1;
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) H[a][b] += acc[a][b];
    return negs + negatives(H);
}

double pv_disp_mode_speed(const pv_site *s, double omega, int m, double clo, double chi)
{
    double lim = pv_disp_c_limit(s) * (1 - 1e-12);
    if (chi > lim) chi = lim;
    if (!(clo > 0 && chi > clo)) return NAN;
    long nlo = pv_disp_count(s, omega, clo), nhi = pv_disp_count(s, omega, chi);
    if (nlo < 0 || nhi < 0 || nlo >= m || nhi < m) return NAN;
    for (int it = 0; it < 200 && chi - clo > 1e-13 * chi; it++) {
        double mid = 0.5 * (clo + chi);
        long n = pv_disp_count(s, omega, mid);
        if (n < 0) return NAN;
        if (n >= m) chi = mid;
        else clo = mid;
    }
    return 0.5 * (clo + chi);
}
