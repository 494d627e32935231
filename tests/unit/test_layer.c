/* Embankment layer: residuals, face conditions, symmetries, limits, a
 * binary128 reference and bad input. */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "layer.h"

typedef double complex cmat6[6][6];

static double maxabs6(const cmat6 A)
{
    double m = 0;
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) m = pvt_max(m, cabs(A[i][j]));
    return m;
}

/* max |A - B| / max |B| */
static double relerr6(const cmat6 A, const cmat6 B)
{
    double m = 0;
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) m = pvt_max(m, cabs(A[i][j] - B[i][j]));
    return m / maxabs6(B);
}

static int finite6(const cmat6 A)
{
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            if (!isfinite(creal(A[i][j])) || !isfinite(cimag(A[i][j]))) return 0;
    return 1;
}

static pv_layer mat(double mu, double nu, double rho, double delta, double d)
{
    pv_layer L;
    pv_err e;
    if (pv_layer_from_mu_nu(mu, nu, rho, delta, d, &L, &e)) {
        printf("bad test material: %s\n", e.msg);
        exit(2);
    }
    return L;
}

/* Deterministic pseudo-random numbers in [0, 1). */
static unsigned long long rng_state = 0x9E3779B97F4A7C15ull;
static double urand(void)
{
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return (double)(rng_state >> 11) / 9007199254740992.0;
}

/* ---- binary128 reference: transfer matrix of the modal first-order system ----
 * The 6-state s = (U, V, W, Sxz, Syz, Szz) obeys s' = A s (written below
 * straight from the mode shapes cos/sin, independent of the library's
 * rotation and potentials). P = exp(A d) by scaling and squaring of the Taylor
 * series; the stiffness follows from the blocks of P. It is the naive formula
 * (growing exponentials, no special cases) and is valid for k d, ks d of a few
 * tens thanks to the 113-bit mantissa; w = 0 and k = 0 need no special case. */
typedef __float128 qr;
typedef struct {
    qr re, im;
} qc;

static qc qcx(qr re, qr im) { qc r = {re, im}; return r; }
static qc qadd(qc a, qc b) { return qcx(a.re + b.re, a.im + b.im); }
static qc qsub(qc a, qc b) { return qcx(a.re - b.re, a.im - b.im); }
static qc qmul(qc a, qc b) { return qcx(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re); }
static qc qdiv(qc a, qc b)
{
    qr den = b.re * b.re + b.im * b.im;
    return qcx((a.re * b.re + a.im * b.im) / den, (a.im * b.re - a.re * b.im) / den);
}
static qc qsc(qc a, qr s) { return qcx(a.re * s, a.im * s); }
static qr qabs1(qc a) { return (a.re < 0 ? -a.re : a.re) + (a.im < 0 ? -a.im : a.im); }
static double complex qtod(qc a) { return (double)a.re + I * (double)a.im; }

typedef struct {
    qc mu, lam, H, rw2, iq, p;
    qr mu0;
} qpar;

/* s' for the state s (tractions scaled by 1/mu0). */
static void q_rhs(const qpar *P, const qc s[6], qc ds[6])
{
    qc U = s[0], V = s[1], W = s[2];
    qc Sx = qsc(s[3], P->mu0), Sy = qsc(s[4], P->mu0), Sz = qsc(s[5], P->mu0);
    qc lat = qadd(qmul(P->iq, U), qmul(P->p, V)); /* iq U + p V */
    qc Wp = qdiv(qsub(Sz, qmul(P->lam, lat)), P->H);
    qc D = qadd(lat, Wp);
    qc lD = qmul(P->lam, D);
    qc Up = qsub(qdiv(Sx, P->mu), qmul(P->iq, W));
    qc Vp = qadd(qdiv(Sy, P->mu), qmul(P->p, W));
    qc two = qcx(2, 0);
    /* Sxz' = -rw2 U - iq (lambda D + 2 iq mu U) - p mu (iq V - p U) */
    qc t1 = qadd(lD, qmul(qmul(two, P->iq), qmul(P->mu, U)));
    qc shear = qsub(qmul(P->iq, V), qmul(P->p, U));
    qc Sxp = qsub(qsub(qsc(qmul(P->rw2, U), -1), qmul(P->iq, t1)), qmul(P->p, qmul(P->mu, shear)));
    /* Syz' = -rw2 V - iq mu (iq V - p U) + p (lambda D + 2 mu p V) */
    qc t2 = qadd(lD, qmul(qmul(two, P->mu), qmul(P->p, V)));
    qc Syp = qadd(qsub(qsc(qmul(P->rw2, V), -1), qmul(P->iq, qmul(P->mu, shear))), qmul(P->p, t2));
    /* Szz' = -rw2 W - iq Sxz - p Syz */
    qc Szp = qsub(qsub(qsc(qmul(P->rw2, W), -1), qmul(P->iq, Sx)), qmul(P->p, Sy));
    ds[0] = Up, ds[1] = Vp, ds[2] = Wp;
    qr r = 1 / P->mu0;
    ds[3] = qsc(Sxp, r), ds[4] = qsc(Syp, r), ds[5] = qsc(Szp, r);
}

static void qmatmul(qc A[6][6], qc B[6][6], qc C[6][6])
{
    qc T[6][6];
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) {
            qc s = qcx(0, 0);
            for (int l = 0; l < 6; l++) s = qadd(s, qmul(A[i][l], B[l][j]));
            T[i][j] = s;
        }
    memcpy(C, T, sizeof T);
}

/* 3x3 inverse, Gauss-Jordan with partial pivoting. */
static void qinv3(qc A[3][3], qc X[3][3])
{
    qc M[3][6];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 6; j++) M[i][j] = j < 3 ? A[i][j] : qcx(j - 3 == i, 0);
    for (int c = 0; c < 3; c++) {
        int piv = c;
        for (int r = c + 1; r < 3; r++)
            if (qabs1(M[r][c]) > qabs1(M[piv][c])) piv = r;
        for (int j = 0; j < 6; j++) {
            qc t = M[c][j];
            M[c][j] = M[piv][j];
            M[piv][j] = t;
        }
        qc inv = qdiv(qcx(1, 0), M[c][c]);
        for (int j = 0; j < 6; j++) M[c][j] = qmul(M[c][j], inv);
        for (int r = 0; r < 3; r++)
            if (r != c) {
                qc f = M[r][c];
                for (int j = 0; j < 6; j++) M[r][j] = qsub(M[r][j], qmul(f, M[c][j]));
            }
    }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) X[i][j] = M[i][3 + j];
}

static void q_params(const pv_layer *L, double q, double pm, double omega, qpar *P)
{
    qr sg = omega > 0 ? 1 : (omega < 0 ? -1 : 0);
    qc damp = qcx(1, -2 * (qr)L->delta * sg);
    P->mu = qsc(damp, L->mu);
    P->lam = qsc(damp, L->lambda);
    P->H = qadd(P->lam, qsc(P->mu, 2));
    P->rw2 = qcx((qr)L->rho * (qr)omega * (qr)omega, 0);
    P->iq = qcx(0, q);
    P->p = qcx(pm, 0);
    P->mu0 = L->mu;
}

/* E = exp(A len) */
static void q_expm(const qpar *P, qr len, qc E[6][6])
{
    qc A[6][6], T[6][6];
    for (int j = 0; j < 6; j++) {
        qc e[6], ds[6];
        for (int i = 0; i < 6; i++) e[i] = qcx(i == j, 0);
        q_rhs(P, e, ds);
        for (int i = 0; i < 6; i++) A[i][j] = qsc(ds[i], len);
    }
    qr nrm = 0;
    for (int j = 0; j < 6; j++) {
        qr s = 0;
        for (int i = 0; i < 6; i++) s += qabs1(A[i][j]);
        if (s > nrm) nrm = s;
    }
    int sq = 0;
    qr scale = 1;
    while (nrm * scale > 0.25) scale /= 2, sq++;
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) A[i][j] = qsc(A[i][j], scale), E[i][j] = qcx(i == j, 0), T[i][j] = E[i][j];
    for (int n = 1; n <= 40; n++) {
        qmatmul(T, A, T);
        qr tn = 0;
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) {
                T[i][j] = qsc(T[i][j], (qr)1 / n);
                E[i][j] = qadd(E[i][j], T[i][j]);
                tn += qabs1(T[i][j]);
            }
        if (tn < 1e-40) break;
    }
    for (int s = 0; s < sq; s++) qmatmul(E, E, E);
}

static void ref_stiffness_q(const pv_layer *L, double q, double pm, double omega, qc K[6][6])
{
    qpar P;
    qc E[6][6];
    q_params(L, q, pm, omega, &P);
    q_expm(&P, L->d, E);
    qc Puu[3][3], Put[3][3], Ptu[3][3], Ptt[3][3], Pi[3][3], X[3][3], Y[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            Puu[i][j] = E[i][j], Put[i][j] = E[i][3 + j], Ptu[i][j] = E[3 + i][j], Ptt[i][j] = E[3 + i][3 + j];
    qinv3(Put, Pi);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            qc x = qcx(0, 0), y = qcx(0, 0);
            for (int l = 0; l < 3; l++) x = qadd(x, qmul(Pi[i][l], Puu[l][j]));
            for (int l = 0; l < 3; l++) y = qadd(y, qmul(Ptt[i][l], Pi[l][j]));
            X[i][j] = x; /* Put^-1 Puu */
            Y[i][j] = y; /* Ptt Put^-1 */
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            qc z = qcx(0, 0);
            for (int l = 0; l < 3; l++) z = qadd(z, qmul(Y[i][l], Puu[l][j]));
            K[i][j] = qsc(X[i][j], L->mu);
            K[i][3 + j] = qsc(Pi[i][j], -L->mu);
            K[3 + i][j] = qsc(qsub(Ptu[i][j], z), L->mu);
            K[3 + i][3 + j] = qsc(Y[i][j], L->mu);
        }
}

static void ref_stiffness(const pv_layer *L, double q, double pm, double omega, cmat6 K)
{
    qc Kq[6][6];
    ref_stiffness_q(L, q, pm, omega, Kq);
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) K[i][j] = qtod(Kq[i][j]);
}

/* Reference state at depth z: s(z) = exp(A (z + d)) s(-d), s(-d) = (u_top,
 * -t_top) with t_top from the reference stiffness. */
static void ref_field(const pv_layer *L, double q, double pm, double omega, const double complex ut[3],
                      const double complex ub[3], double z, double complex st[6])
{
    qc K[6][6], E[6][6], s0[6], u[6];
    qpar P;
    ref_stiffness_q(L, q, pm, omega, K);
    q_params(L, q, pm, omega, &P);
    q_expm(&P, (qr)z + (qr)L->d, E);
    for (int i = 0; i < 3; i++) u[i] = qcx(creal(ut[i]), cimag(ut[i])), u[3 + i] = qcx(creal(ub[i]), cimag(ub[i]));
    for (int i = 0; i < 3; i++) {
        qc t = qcx(0, 0);
        for (int j = 0; j < 6; j++) t = qadd(t, qmul(K[i][j], u[j]));
        s0[i] = u[i];
        s0[3 + i] = qsc(t, -1 / (qr)L->mu);
    }
    for (int i = 0; i < 6; i++) {
        qc x = qcx(0, 0);
        for (int j = 0; j < 6; j++) x = qadd(x, qmul(E[i][j], s0[j]));
        st[i] = qtod(x) * (i < 3 ? 1 : L->mu);
    }
}

/* ---- independent helpers for the limits --------------------------------- */

/* Rotated-frame (r, theta, z) 3x3 stiffness -> mode components for (q, pm):
 * mode = diag(1, i, 1) Rot rotated, Rot = [[c, -s, 0], [s, c, 0], [0, 0, 1]]. */
static void rot_to_mode(double q, double pm, const double complex Kr[3][3], double complex Km[3][3])
{
    double k = hypot(q, pm), c = k > 0 ? q / k : 1, s = k > 0 ? pm / k : 0;
    double complex M[3][3] = {{c, -s, 0}, {I * s, I * c, 0}, {0, 0, 1}};
    double complex Mi[3][3] = {{c, -I * s, 0}, {-s, -I * c, 0}, {0, 0, 1}}; /* Rot^T diag(1, -i, 1) */
    double complex T[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            T[i][j] = 0;
            for (int l = 0; l < 3; l++) T[i][j] += Kr[i][l] * Mi[l][j];
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            Km[i][j] = 0;
            for (int l = 0; l < 3; l++) Km[i][j] += M[i][l] * T[l][j];
        }
}

/* Elastic half-space z' > 0 loaded on its surface (t = -sigma.z), rotated
 * frame, from down-going P (phi = e^{-gp z'}: u = (ik, -gp)) and S (psi:
 * u = (gs, ik)) waves: K = -T U^-1 worked out by hand,
 *   K = [[-mu gp ks^2/R, -i mu k (2 + ks^2/R)], [i mu k (2 + ks^2/R), -mu gs ks^2/R]],
 * R = gp gs - k^2 = (kp^2 ks^2 - k^2 (kp^2 + ks^2))/(gp gs + k^2) (no Rayleigh
 * cancellation, valid for k >> ks); SH: mu gs. */
static void halfspace_rot(const pv_layer *L, double k, double omega, double complex Kr[3][3])
{
    double sg = omega > 0 ? 1 : (omega < 0 ? -1 : 0);
    double complex damp = 1 - 2 * I * L->delta * sg, mu = L->mu * damp, H = (L->lambda + 2 * L->mu) * damp;
    double complex ks2 = L->rho * omega * omega / mu, kp2 = L->rho * omega * omega / H, k2 = k * k;
    double complex gp = csqrt(k2 - kp2), gs = csqrt(k2 - ks2);
    double complex R = (kp2 * ks2 - k2 * (kp2 + ks2)) / (gp * gs + k2), r = ks2 / R;
    memset(Kr, 0, 9 * sizeof(double complex));
    Kr[0][0] = -mu * gp * r;
    Kr[0][2] = -I * mu * k * (2.0 + r);
    Kr[2][0] = I * mu * k * (2.0 + r);
    Kr[2][2] = -mu * gs * r;
    Kr[1][1] = mu * gs;
}

/* Static half-space (derived from u = ((A + B z') e^{-k z'}, (C + i B z') e^{-k z'})):
 * K = 2 mu k/(lambda + 3 mu) [[lambda + 2 mu, -i mu], [i mu, lambda + 2 mu]], SH mu k,
 * with the moduli of frequency w (hysteretic damping scales them all alike). */
static void halfspace_static_rot(const pv_layer *L, double k, double omega, double complex Kr[3][3])
{
    double sg = omega > 0 ? 1 : (omega < 0 ? -1 : 0);
    double complex damp = 1 - 2 * I * L->delta * sg;
    double mu = L->mu, H = L->lambda + 2 * mu, f = 2 * mu * k / (L->lambda + 3 * mu);
    memset(Kr, 0, 9 * sizeof(double complex));
    Kr[0][0] = f * H * damp, Kr[0][2] = -I * f * mu * damp, Kr[2][0] = I * f * mu * damp, Kr[2][2] = f * H * damp;
    Kr[1][1] = mu * k * damp;
}

/* Top and bottom half-space blocks (bottom face: body above, mirror z). */
static void halfspace_blocks(double q, double pm, const double complex Kr[3][3], double complex Kt[3][3],
                             double complex Kb[3][3])
{
    double complex Krb[3][3];
    const double R[3] = {1, 1, -1};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) Krb[i][j] = R[i] * Kr[i][j] * R[j];
    rot_to_mode(q, pm, Kr, Kt);
    rot_to_mode(q, pm, Krb, Kb);
}

/* Two-node linear finite element of the layer in plane-wave components,
 * converted to mode components (consistent mass, 2-point Gauss, exact). */
static void fe_stiffness(const pv_layer *L, double q, double pm, double omega, cmat6 K)
{
    double sg = omega > 0 ? 1 : (omega < 0 ? -1 : 0), d = L->d;
    double complex damp = 1 - 2 * I * L->delta * sg, mu = L->mu * damp, lam = L->lambda * damp;
    double gz[2] = {-0.5 * d * (1 - 1 / sqrt(3.0)), -0.5 * d * (1 + 1 / sqrt(3.0))};
    double complex Kp[6][6] = {{0}};
    for (int g = 0; g < 2; g++) {
        double z = gz[g], wgt = 0.5 * d;
        double N[2] = {-z / d, 1 + z / d}, dN[2] = {-1 / d, 1 / d};
        double complex eps[6][3][3], sig[6][3][3];
        for (int a = 0; a < 6; a++) {
            int node = a / 3, b = a % 3;
            double complex grad[3] = {I * q * N[node], I * pm * N[node], dN[node]};
            double complex G[3][3] = {{0}};
            for (int j = 0; j < 3; j++) G[b][j] = grad[j]; /* d_j u_i, u = e_b */
            double complex tr = 0;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) eps[a][i][j] = 0.5 * (G[i][j] + G[j][i]);
            for (int i = 0; i < 3; i++) tr += eps[a][i][i];
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) sig[a][i][j] = 2 * mu * eps[a][i][j] + (i == j ? lam * tr : 0);
        }
        for (int a = 0; a < 6; a++)
            for (int b = 0; b < 6; b++) {
                double complex s = 0;
                for (int i = 0; i < 3; i++)
                    for (int j = 0; j < 3; j++) s += sig[b][i][j] * conj(eps[a][i][j]);
                if (a % 3 == b % 3) s -= L->rho * omega * omega * N[a / 3] * N[b / 3];
                Kp[a][b] += wgt * s;
            }
    }
    /* mode = D plane, D = diag(1, i, 1, 1, i, 1) */
    double complex D[6] = {1, I, 1, 1, I, 1};
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) K[i][j] = D[i] * Kp[i][j] / D[j];
}

/* ---- the checks --------------------------------------------------------- */

typedef struct {
    const char *group;
    pv_layer L;
    double q, pm, w;
} kcase;

static void test_reference(void)
{
    pv_err e;
    pv_layer T3 = pv_layer_table3();
    double cs = sqrt(T3.mu / T3.rho);
    double a_e = 1.6; /* half-width for transverse modes */
    pv_layer soft = mat(20e6, 0.45, 1900, 0.05, 0.8), aux = mat(10e6, -0.5, 1700, 0.02, 2.0);
    pv_layer und = T3;
    und.delta = 0;
    pv_layer thick = T3;
    thick.d = 6.0;
    /* Groups by physics: long waves / low frequency on the thin embankment,
     * short waves or thick layers (static-like, where P and S columns become
     * parallel), and the wave regime. Between them the library uses all three
     * of its bases (divided-difference, face-centred difference, plain). */
    kcase cases[] = {
        {"long-wave", T3, 0.3, M_PI / a_e, 2 * M_PI * 0.5},
        {"long-wave", T3, 2.0, 0, 2 * M_PI * 2},
        {"long-wave", T3, 0, 0, 0},
        {"long-wave", T3, 0.7, 0, 0},
        {"long-wave", T3, 0, 0, 1e-6},
        {"long-wave", T3, 0, 3 * M_PI / a_e, 0},
        {"long-wave", soft, 1.0, 2 * M_PI / a_e, 1.0},
        {"long-wave", aux, 0.1, 0, 3.0},
        {"short-wave", T3, 30.0, 0, 1e-6},
        {"short-wave", T3, 20.0, 5 * M_PI / a_e, 2 * M_PI * 5},
        {"short-wave", thick, 3.0, M_PI / a_e, 2 * M_PI * 3},
        {"short-wave", thick, -4.0, 0, -2 * M_PI * 2},
        {"short-wave", soft, 25.0, 0, 0},
        {"short-wave", aux, 6.0, 2 * M_PI / a_e, 2 * M_PI * 10},
        {"wave", T3, 0.5 * 2 * M_PI * 40 / cs, M_PI / a_e, 2 * M_PI * 40},
        {"wave", T3, 0, 0, 2 * M_PI * 60},
        {"wave", T3, 2 * M_PI * 80 / cs, 0, 2 * M_PI * 80},
        {"wave", und, 1.3, 0, 2 * M_PI * 25},
        {"wave", thick, 0.8, M_PI / a_e, 2 * M_PI * 12},
        {"wave", thick, 1.2 * 2 * M_PI * 12 / cs, 0, -2 * M_PI * 12},
        {"wave", soft, 4.0, 4 * M_PI / a_e, 2 * M_PI * 150},
        {"wave", aux, 1.0, 0, 2 * M_PI * 40},
    };
    const char *groups[] = {"long-wave", "short-wave", "wave"};
    for (int g = 0; g < 3; g++) {
        double worst = 0;
        int ok = 1, n = 0;
        for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
            if (strcmp(cases[i].group, groups[g])) continue;
            cmat6 K, R;
            if (pv_layer_stiffness(&cases[i].L, cases[i].q, cases[i].pm, cases[i].w, K, &e)) {
                ok = 0;
                printf("  %s\n", e.msg);
                continue;
            }
            ref_stiffness(&cases[i].L, cases[i].q, cases[i].pm, cases[i].w, R);
            double r = relerr6(K, R);
            worst = pvt_max(worst, r);
            n++;
        }
        char name[64];
        snprintf(name, sizeof name, "binary128-reference-%s", groups[g]);
        CHECK(name, ok && worst < 1e-12, "worst max-norm relative error %.3g over %d cases", worst, n);
        printf("  info: %s: worst relative error %.2e over %d cases\n", name, worst, n);
    }

    /* random sweep over materials, wave numbers, frequencies and heights */
    double worst = 0;
    int nbad = 0, ncase = 200;
    const double nus[] = {-0.6, 0.0, 0.25, 0.3, 0.45, 0.49};
    for (int i = 0; i < ncase; i++) {
        double nu = nus[i % 6], delta = 0.005 + 0.2 * urand();
        double dd = pow(10, -2 + 2.5 * urand());
        pv_layer L = mat(5.4e6, nu, 1800, delta, dd);
        double csL = sqrt(L.mu / L.rho);
        double kd = pow(10, -3 + 4.2 * urand()); /* up to 16 */
        double ksd = urand() < 0.15 ? 0 : pow(10, -4 + 5.3 * urand()); /* up to 20 */
        double th = 2 * M_PI * urand();
        double k = kd / dd, w = (urand() < 0.5 ? 1 : -1) * ksd / dd * csL;
        double q = k * cos(th), pm = k * sin(th);
        cmat6 K, R;
        if (pv_layer_stiffness(&L, q, pm, w, K, &e)) {
            nbad++;
            continue;
        }
        ref_stiffness(&L, q, pm, w, R);
        double r = relerr6(K, R);
        worst = pvt_max(worst, r);
    }
    CHECK("binary128-reference-random", nbad == 0 && worst < 1e-11,
          "worst relative error %.3g over %d cases, %d failures", worst, ncase, nbad);
    printf("  info: random sweep (kd <= 16, ks d <= 20, nu in [-0.6, 0.49]): worst %.2e over %d\n", worst,
           ncase);
}

/* Navier residual with the library's analytic z-derivatives, mode by mode:
 *   x: mu (U'' - k^2 U) + (lambda + mu) iq D + rho w^2 U = 0
 *   y: mu (V'' - k^2 V) - (lambda + mu) p D + rho w^2 V = 0
 *   z: mu (W'' - k^2 W) + (lambda + mu) D' + rho w^2 W = 0,  D = iq U + p V + W'
 * (d/dy of cos -> -p sin, of sin -> +p cos), and the tractions
 *   Sxz = mu (U' + iq W), Syz = mu (V' - p W), Szz = lambda (iq U + p V) + (lambda + 2 mu) W'. */
static void test_residuals(void)
{
    pv_err e;
    pv_layer T3 = pv_layer_table3(), thick = T3, soft = mat(20e6, 0.45, 1900, 0.05, 0.8);
    thick.d = 40.0;
    double cs = sqrt(T3.mu / T3.rho);
    struct {
        pv_layer L;
        double q, pm, w;
    } cs_[] = {
        {T3, 0.3, M_PI / 1.6, 2 * M_PI * 0.5}, {T3, 0, 0, 0},         {T3, 30, 0, 1e-6},
        {T3, 1.0, 2 * M_PI / 1.6, 2 * M_PI * 40}, {T3, 0, 0, 2 * M_PI * 60},
        {thick, 2.0, M_PI / 1.6, 2 * M_PI * 3}, {thick, 0.5 * 2 * M_PI * 20 / cs, 0, 2 * M_PI * 20},
        {thick, 200, 0, 2 * M_PI * 5}, {soft, 4.0, 4 * M_PI / 1.6, 2 * M_PI * 150},
    };
    double worst_nav = 0, worst_tr = 0, worst_fd = 0;
    double complex ut[3] = {0.3 - 0.2 * I, -0.7 + 0.1 * I, 1.0}, ub[3] = {-0.4 + 0.5 * I, 0.2, 0.6 - 0.8 * I};
    int ok = 1;
    for (size_t c = 0; c < sizeof cs_ / sizeof cs_[0]; c++) {
        const pv_layer *L = &cs_[c].L;
        double q = cs_[c].q, p = cs_[c].pm, w = cs_[c].w, d = L->d;
        double sg = w > 0 ? 1 : (w < 0 ? -1 : 0);
        double complex damp = 1 - 2 * I * L->delta * sg, mu = L->mu * damp, lam = L->lambda * damp;
        double k2 = q * q + p * p, rw2 = L->rho * w * w;
        for (int iz = 0; iz <= 8; iz++) {
            double z = -d * iz / 8.0;
            double complex s0[6], s1[6], s2[6];
            if (pv_layer_field_deriv(L, q, p, w, ut, ub, z, 0, s0, &e) ||
                pv_layer_field_deriv(L, q, p, w, ut, ub, z, 1, s1, &e) ||
                pv_layer_field_deriv(L, q, p, w, ut, ub, z, 2, s2, &e)) {
                ok = 0;
                continue;
            }
            double complex U = s0[0], V = s0[1], W = s0[2];
            double complex D = I * q * U + p * V + s1[2], Dp = I * q * s1[0] + p * s1[1] + s2[2];
            double complex tx[4] = {mu * s2[0], -mu * k2 * U, (lam + mu) * I * q * D, rw2 * U};
            double complex ty[4] = {mu * s2[1], -mu * k2 * V, -(lam + mu) * p * D, rw2 * V};
            double complex tz[4] = {mu * s2[2], -mu * k2 * W, (lam + mu) * Dp, rw2 * W};
            double complex *t3[3] = {tx, ty, tz};
            for (int r = 0; r < 3; r++) {
                double complex sum = 0;
                double mag = 0;
                for (int j = 0; j < 4; j++) sum += t3[r][j], mag += cabs(t3[r][j]);
                if (mag != 0) worst_nav = pvt_max(worst_nav, cabs(sum) / mag);
            }
            double complex tr[3][3] = {{s0[3], mu * s1[0], mu * I * q * W},
                                       {s0[4], mu * s1[1], -mu * p * W},
                                       {s0[5], lam * (I * q * U + p * V), (lam + 2 * mu) * s1[2]}};
            for (int r = 0; r < 3; r++) {
                double mag = cabs(tr[r][0]) + cabs(tr[r][1]) + cabs(tr[r][2]);
                if (mag != 0) worst_tr = pvt_max(worst_tr, cabs(tr[r][0] - tr[r][1] - tr[r][2]) / mag);
            }
        }
        /* the analytic derivative is the derivative of pv_layer_field (6th-order differences) */
        {
            double z = -0.37 * d, kk = sqrt(k2) + sqrt(cabs(rw2 / mu)) + 1 / d;
            double hs = 0.02 / kk;
            double complex f[7][6], s1[6];
            int okf = pv_layer_field_deriv(L, q, p, w, ut, ub, z, 1, s1, &e) == 0;
            for (int j = -3; j <= 3; j++) okf &= pv_layer_field(L, q, p, w, ut, ub, z + j * hs, f[j + 3], &e) == 0;
            double scale = 0, err = 0;
            for (int i = 0; i < 6; i++) {
                double complex fd = (-f[0][i] + 9 * f[1][i] - 45 * f[2][i] + 45 * f[4][i] - 9 * f[5][i] + f[6][i]) /
                                    (60 * hs);
                err = pvt_max(err, cabs(fd - s1[i]) / (i < 3 ? 1 : cabs(mu)));
                scale = pvt_max(scale, cabs(s1[i]) / (i < 3 ? 1 : cabs(mu)));
            }
            ok &= okf;
            worst_fd = pvt_max(worst_fd, err == 0 ? 0 : err / scale); /* q d = 8000: the field underflows to 0 */
        }
    }
    CHECK("navier-residual", ok && worst_nav < 1e-12, "worst residual/terms %.3g", worst_nav);
    CHECK("traction-definition", ok && worst_tr < 1e-12, "worst %.3g", worst_tr);
    CHECK("derivative-vs-differences", ok && worst_fd < 1e-8, "worst %.3g", worst_fd);
    printf("  info: Navier residual %.2e, traction rows %.2e, d/dz vs 6th-order differences %.2e\n", worst_nav,
           worst_tr, worst_fd);

    /* Side conditions: v = V sin(p_m y), du/dy = -p_m U sin(p_m y) and
     * dw/dy = -p_m W sin(p_m y) vanish at y = a_e because p_m a_e = m pi: they
     * hold by the choice of mode shapes, for any amplitudes. */
    double a_e = 1.6, worst_side = 0;
    for (int m = 0; m <= 6; m++) {
        double p = m * M_PI / a_e;
        double complex s[6];
        if (pv_layer_field(&T3, 0.8, p, 2 * M_PI * 10, ut, ub, -0.2, s, &e)) {
            ok = 0;
            continue;
        }
        double sn = sin(p * a_e);
        double scale = cabs(s[0]) + cabs(s[1]) + cabs(s[2]);
        worst_side = pvt_max(worst_side, cabs(s[1] * sn) / scale);
        worst_side = pvt_max(worst_side, cabs(-p * s[0] * sn) / (scale * (p + 1)));
        worst_side = pvt_max(worst_side, cabs(-p * s[2] * sn) / (scale * (p + 1)));
    }
    CHECK("side-conditions-at-a_e", ok && worst_side < 1e-14, "worst %.3g", worst_side);
}

/* pv_layer_field at the faces reproduces the inputs, and -S(-d), S(0) = K u. */
static void test_faces(void)
{
    pv_err e;
    pv_layer T3 = pv_layer_table3(), thick = T3;
    thick.d = 30;
    double complex ut[3] = {0.1 + 0.9 * I, 0.4, -1.0 + 0.2 * I}, ub[3] = {0.5, -0.3 - 0.3 * I, 0.25 * I};
    struct {
        pv_layer L;
        double q, pm, w;
    } cs_[] = {{T3, 0.3, M_PI / 1.6, 2 * M_PI * 0.5}, {T3, 0, 0, 0},        {T3, 30, 0, 1e-6},
               {T3, 1.0, 2 * M_PI / 1.6, 2 * M_PI * 40}, {thick, 3.0, 0, 2 * M_PI * 3},
               {thick, -1.0, 2 * M_PI / 1.6, -2 * M_PI * 30}, {T3, 0, 0, 2 * M_PI * 60}};
    double wu = 0, wt = 0;
    int ok = 1;
    for (size_t c = 0; c < sizeof cs_ / sizeof cs_[0]; c++) {
        const pv_layer *L = &cs_[c].L;
        cmat6 K;
        double complex st[6], sb[6];
        if (pv_layer_stiffness(L, cs_[c].q, cs_[c].pm, cs_[c].w, K, &e) ||
            pv_layer_field(L, cs_[c].q, cs_[c].pm, cs_[c].w, ut, ub, -L->d, st, &e) ||
            pv_layer_field(L, cs_[c].q, cs_[c].pm, cs_[c].w, ut, ub, 0.0, sb, &e)) {
            ok = 0;
            continue;
        }
        double complex u[6] = {ut[0], ut[1], ut[2], ub[0], ub[1], ub[2]}, t[6];
        double tscale = 0;
        for (int i = 0; i < 6; i++) {
            t[i] = 0;
            for (int j = 0; j < 6; j++) t[i] += K[i][j] * u[j], tscale = pvt_max(tscale, cabs(K[i][j] * u[j]));
        }
        for (int i = 0; i < 3; i++) {
            wu = pvt_max(wu, pvt_max(cabs(st[i] - ut[i]), cabs(sb[i] - ub[i])));
            wt = pvt_max(wt, pvt_max(cabs(-st[3 + i] - t[i]), cabs(sb[3 + i] - t[3 + i])) / tscale);
        }
    }
    CHECK("faces-reproduce-displacements", ok && wu < 1e-13, "worst %.3g", wu);
    CHECK("faces-tractions-equal-K-u", ok && wt < 1e-13, "worst %.3g (relative)", wt);
    printf("  info: face displacement error %.2e, traction vs K u %.2e\n", wu, wt);

    /* interior field against the binary128 transfer matrix (k d, |g| d <= 16
     * so that the growing exponentials of the reference stay resolved), all bases */
    pv_layer mid = T3;
    mid.d = 5;
    struct {
        pv_layer L;
        double q, pm, w;
    } cf[] = {{T3, 0.3, M_PI / 1.6, 2 * M_PI * 0.5}, {T3, 0, 0, 0},         {T3, 30, 0, 1e-6},
              {T3, 1.0, 2 * M_PI / 1.6, 2 * M_PI * 40}, {mid, 2.5, 0, 2 * M_PI * 3},
              {mid, -1.0, 2 * M_PI / 1.6, -2 * M_PI * 30}, {T3, 0, 0, 2 * M_PI * 60}, {mid, 3, 0, 0}};
    double wf = 0;
    for (size_t c = 0; c < sizeof cf / sizeof cf[0]; c++) {
        const pv_layer *L = &cf[c].L;
        double complex s[9][6], r[9][6];
        double su = 0, stt = 0, eu = 0, et = 0;
        for (int iz = 0; iz < 9; iz++) {
            double z = -L->d * iz / 8.0;
            ok &= pv_layer_field(L, cf[c].q, cf[c].pm, cf[c].w, ut, ub, z, s[iz], &e) == 0;
            ref_field(L, cf[c].q, cf[c].pm, cf[c].w, ut, ub, z, r[iz]);
            for (int i = 0; i < 3; i++) {
                su = pvt_max(su, cabs(r[iz][i])), stt = pvt_max(stt, cabs(r[iz][3 + i]));
                eu = pvt_max(eu, cabs(s[iz][i] - r[iz][i])), et = pvt_max(et, cabs(s[iz][3 + i] - r[iz][3 + i]));
            }
        }
        wf = pvt_max(wf, pvt_max(eu / su, et / stt));
        if (eu / su > 1e-13 || et / stt > 1e-13) printf("  field case %zu: %.3g %.3g\n", c, eu / su, et / stt);
    }
    CHECK("interior-field-vs-binary128", ok && wf < 1e-13, "worst %.3g (relative to the largest value)", wf);
    printf("  info: interior field vs binary128: %.2e\n", wf);
}

/* Hermitian-part eigenvalues of the anti-Hermitian part (K - K^H)/(2i). */
static void antiherm_eigs(const cmat6 K, double ev[6])
{
    lapack_complex_double A[36];
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) A[6 * i + j] = (K[i][j] - conj(K[j][i])) / (2 * I);
    LAPACKE_zheev(LAPACK_ROW_MAJOR, 'N', 'U', 6, A, 6, ev);
}

static void test_symmetries(void)
{
    pv_err e;
    pv_layer T3 = pv_layer_table3(), und = T3, thick = T3;
    und.delta = 0;
    thick.d = 20;
    double cs = sqrt(T3.mu / T3.rho);
    struct {
        pv_layer L;
        double q, pm, w;
    } cs_[] = {{T3, 0.3, M_PI / 1.6, 2 * M_PI * 0.5}, {T3, 1.0, 2 * M_PI / 1.6, 2 * M_PI * 40},
               {T3, 30, 3 * M_PI / 1.6, 1e-3},          {thick, 0.7 * 2 * M_PI * 8 / cs, M_PI / 1.6, 2 * M_PI * 8},
               {thick, 3.0, M_PI / 1.6, 2 * M_PI * 3},  {T3, 0, 0, 2 * M_PI * 60},
               {T3, 2.0, 0, 2 * M_PI * 20}};
    const double s2[6] = {-1, 1, 1, -1, 1, 1}; /* squares of s = (i, 1, 1, i, 1, 1) */
    const double Px[6] = {-1, 1, 1, -1, 1, 1}, Py[6] = {1, -1, 1, 1, -1, 1};
    double wsym = 0, wconj = 0, wpx = 0, wpy = 0, wherm = 0, wdiss = -INFINITY, mindiss = 0;
    int ok = 1;
    for (size_t c = 0; c < sizeof cs_ / sizeof cs_[0]; c++) {
        const pv_layer *L = &cs_[c].L;
        double q = cs_[c].q, p = cs_[c].pm, w = cs_[c].w;
        cmat6 K, Kc, Kq, Kp, Ku;
        if (pv_layer_stiffness(L, q, p, w, K, &e) || pv_layer_stiffness(L, -q, p, -w, Kc, &e) ||
            pv_layer_stiffness(L, -q, p, w, Kq, &e) || pv_layer_stiffness(L, q, -p, w, Kp, &e) ||
            pv_layer_stiffness(&und, q, p, w, Ku, &e)) {
            ok = 0;
            printf("  %s\n", e.msg);
            continue;
        }
        double n = maxabs6(K), nu = maxabs6(Ku);
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) {
                /* reciprocity: K_ij s_j^2 = K_ji s_i^2 */
                wsym = pvt_max(wsym, cabs(K[i][j] * s2[j] - K[j][i] * s2[i]) / n);
                wconj = pvt_max(wconj, cabs(Kc[i][j] - conj(K[i][j])) / n);
                wpx = pvt_max(wpx, cabs(Kq[i][j] - Px[i] * K[i][j] * Px[j]) / n);
                wpy = pvt_max(wpy, cabs(Kp[i][j] - Py[i] * K[i][j] * Py[j]) / n);
                wherm = pvt_max(wherm, cabs(Ku[i][j] - conj(Ku[j][i])) / nu);
            }
        double ev[6];
        antiherm_eigs(K, ev);
        wdiss = pvt_max(wdiss, ev[5] / n); /* largest eigenvalue: must be <= 0 */
        mindiss = pvt_min(mindiss, ev[0] / n);
    }
    CHECK("reciprocity-s-scaled-symmetric", ok && wsym < 1e-13, "worst %.3g", wsym);
    CHECK("reality-K(-q,-w)=conj", ok && wconj < 1e-13, "worst %.3g", wconj);
    CHECK("parity-in-q", ok && wpx < 1e-13, "worst %.3g", wpx);
    CHECK("parity-in-p", ok && wpy < 1e-13, "worst %.3g", wpy);
    CHECK("undamped-hermitian", ok && wherm < 1e-12, "worst %.3g", wherm);
    CHECK("damped-dissipation-nonnegative", ok && wdiss <= 1e-14 && mindiss < -1e-6,
          "max eigenvalue of Im part %.3g (must be <= 0), min %.3g", wdiss, mindiss);
    printf("  info: symmetric %.1e, conj %.1e, parity q %.1e p %.1e, hermitian (undamped) %.1e, "
           "Im-part eigenvalues in [%.1e, %.1e] |K|\n",
           wsym, wconj, wpx, wpy, wherm, mindiss, wdiss);
}

static void test_limits(void)
{
    pv_err e;
    pv_layer T3 = pv_layer_table3();
    double mu = T3.mu, H = T3.lambda + 2 * mu;
    cmat6 K, K2, R;
    int ok;

    /* k = 0, w = 0: the static column (1/d) [[E, -E], [-E, E]] */
    ok = pv_layer_stiffness(&T3, 0, 0, 0, K, &e) == 0;
    {
        double E[3] = {mu, mu, H}, worst = 0;
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) {
                double want = (i % 3 == j % 3) ? E[i % 3] / T3.d * ((i < 3) == (j < 3) ? 1 : -1) : 0;
                worst = pvt_max(worst, cabs(K[i][j] - want) / (H / T3.d));
            }
        CHECK("static-column-k0-w0", ok && worst < 1e-15, "worst %.3g", worst);
    }

    /* thin layer, k = 0: K = E/d [[1,-1],[-1,1]] - rho w^2 d [[1/3,1/6],[1/6,1/3]] + O(d^3) */
    {
        double w = 2 * M_PI * 30, errs[2];
        double complex damp = 1 - 2 * I * T3.delta;
        for (int t = 0; t < 2; t++) {
            pv_layer L = T3;
            L.d = t ? 0.005 : 0.05;
            ok = pv_layer_stiffness(&L, 0, 0, w, K, &e) == 0;
            double complex E[3] = {mu * damp, mu * damp, H * damp};
            double worst = 0;
            for (int i = 0; i < 6; i++)
                for (int j = 0; j < 6; j++) {
                    double complex want = 0;
                    if (i % 3 == j % 3) {
                        int same = (i < 3) == (j < 3);
                        want = E[i % 3] / L.d * (same ? 1 : -1) - L.rho * w * w * L.d * (same ? 1.0 / 3 : 1.0 / 6);
                    }
                    worst = pvt_max(worst, cabs(K[i][j] - want));
                }
            errs[t] = worst / (cabs(E[2]) / L.d);
        }
        CHECK("thin-layer-k0-mass-O(d^3)", ok && errs[1] < 1e-9 && errs[0] / errs[1] > 5e3,
              "relative errors %.3g (d=0.05), %.3g (d=0.005)", errs[0], errs[1]);
        printf("  info: thin layer k=0: rel. error of E/d + consistent mass %.2e (d=0.05), %.2e (d=0.005)\n",
               errs[0], errs[1]);
    }
    /* thin layer, k != 0: d K -> [[E,-E],[-E,E]] and K - K_FE(linear element) = O(d) */
    {
        double q = 1.5, p = 2 * M_PI / 1.6, w = 2 * M_PI * 20, e1[2], e2[2];
        double complex damp = 1 - 2 * I * T3.delta;
        for (int t = 0; t < 2; t++) {
            pv_layer L = T3;
            L.d = t ? 0.004 : 0.04;
            cmat6 F;
            ok = pv_layer_stiffness(&L, q, p, w, K, &e) == 0;
            fe_stiffness(&L, q, p, w, F);
            double complex E[3] = {mu * damp, mu * damp, H * damp};
            double a = 0, b = 0;
            for (int i = 0; i < 6; i++)
                for (int j = 0; j < 6; j++) {
                    double complex want = (i % 3 == j % 3) ? E[i % 3] * ((i < 3) == (j < 3) ? 1 : -1) : 0;
                    a = pvt_max(a, cabs(L.d * K[i][j] - want));
                    b = pvt_max(b, cabs(K[i][j] - F[i][j]));
                }
            e1[t] = a / cabs(E[2]);
            e2[t] = b / (cabs(E[2]) / L.d);
        }
        CHECK("thin-layer-dK-to-E-block", ok && e1[1] < 1e-2 && e1[0] / e1[1] > 7 && e1[0] / e1[1] < 13,
              "relative |dK - E| %.3g (d=0.04), %.3g (d=0.004)", e1[0], e1[1]);
        CHECK("thin-layer-vs-linear-element", ok && e2[0] / e2[1] > 70 && e2[0] / e2[1] < 130,
              "relative |K - K_FE| %.3g (d=0.04), %.3g (d=0.004): expected ratio 100", e2[0], e2[1]);
        printf("  info: thin layer k!=0: |dK - E|/|E| %.2e -> %.2e, |K - K_FE|/|K| %.2e -> %.2e (d 0.04 -> 0.004)\n",
               e1[0], e1[1], e2[0], e2[1]);
    }

    /* static limit: finite and continuous as w -> 0 (undamped: hysteretic
     * damping jumps at w = 0 since sgn 0 = 0, so with damping the limit
     * w -> 0+ is checked against the reference at w = 1e-6), and equal to the
     * static layer (the binary128 transfer matrix at w = 0 is the exact
     * static solution) */
    {
        double worst_c = 0, worst_d = 0, worst_r = 0;
        double ks[] = {0.05, 1.0, 8.0, 40.0};
        pv_layer und = T3;
        und.delta = 0;
        ok = 1;
        for (int i = 0; i < 4; i++) {
            ok &= pv_layer_stiffness(&und, ks[i], M_PI / 1.6, 0, K, &e) == 0;
            ok &= pv_layer_stiffness(&und, ks[i], M_PI / 1.6, 1e-6, K2, &e) == 0;
            worst_c = pvt_max(worst_c, relerr6(K2, K));
            ok &= pv_layer_stiffness(&T3, ks[i], M_PI / 1.6, 1e-6, K2, &e) == 0;
            ref_stiffness(&T3, ks[i], M_PI / 1.6, 1e-6, R);
            worst_d = pvt_max(worst_d, relerr6(K2, R));
            ok &= pv_layer_stiffness(&T3, ks[i], M_PI / 1.6, 0, K, &e) == 0;
            ref_stiffness(&T3, ks[i], M_PI / 1.6, 0, R);
            worst_r = pvt_max(worst_r, relerr6(K, R));
        }
        CHECK("static-limit-continuous-undamped", ok && worst_c < 1e-12, "|K(1e-6) - K(0)|/|K| = %.3g", worst_c);
        CHECK("static-limit-damped-w-1e-6", ok && worst_d < 1e-13, "vs binary128: %.3g", worst_d);
        CHECK("static-limit-vs-static-layer", ok && worst_r < 1e-13, "worst %.3g", worst_r);
        printf("  info: static: |K(1e-6)-K(0)| undamped %.2e; damped w=1e-6 vs binary128 %.2e; w=0 vs static "
               "layer %.2e\n",
               worst_c, worst_d, worst_r);
    }

    /* thick layer: top and bottom blocks -> half-space, coupling -> 0 */
    {
        /* evanescent waves decouple over 60 m; propagating ones only through
         * damping (Re g ~ delta |g|), hence 1500 m for k = 0.45 ks */
        pv_layer L = T3;
        double cs = sqrt(T3.mu / T3.rho), w = 2 * M_PI * 10, kk[3] = {1.3 * w / cs, 3 * w / cs, 0.45 * w / cs};
        double dd[3] = {60, 60, 1500};
        double wt = 0, wc = 0, wz = 0;
        ok = 1;
        for (int i = 0; i < 3; i++) {
            double q = kk[i] * 0.8, p = kk[i] * 0.6;
            L.d = dd[i];
            double complex Kr[3][3], Kt[3][3], Kb[3][3];
            ok &= pv_layer_stiffness(&L, q, p, w, K, &e) == 0;
            halfspace_rot(&L, kk[i], w, Kr);
            halfspace_blocks(q, p, Kr, Kt, Kb);
            double n = maxabs6(K);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) {
                    wt = pvt_max(wt, cabs(K[a][b] - Kt[a][b]) / n);
                    wt = pvt_max(wt, cabs(K[3 + a][3 + b] - Kb[a][b]) / n);
                    wc = pvt_max(wc, pvt_max(cabs(K[a][3 + b]), cabs(K[3 + a][b])) / n);
                }
            /* the classical vertical compliance u_z/t_z = ks^2 gp/(mu (4 k^2 gp gs - (2k^2 - ks^2)^2)) */
            double complex mus = T3.mu * (1 - 2 * I * T3.delta), Hs = (T3.lambda + 2 * T3.mu) * (1 - 2 * I * T3.delta);
            double complex ks2 = T3.rho * w * w / mus, kp2 = T3.rho * w * w / Hs, k2 = kk[i] * kk[i];
            double complex gp = csqrt(k2 - kp2), gs = csqrt(k2 - ks2);
            double complex cz = ks2 * gp / (mus * (4 * k2 * gp * gs - (2 * k2 - ks2) * (2 * k2 - ks2)));
            /* u_z of the top block's inverse for t = e_z: solve K_tt x = e_z */
            lapack_complex_double A[9], bz[3] = {0, 0, 1};
            lapack_int piv[3];
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) A[3 * a + b] = K[a][b];
            LAPACKE_zgesv(LAPACK_ROW_MAJOR, 3, 1, A, 3, piv, bz, 1);
            wz = pvt_max(wz, cabs(bz[2] - cz) / cabs(cz));
        }
        CHECK("thick-layer-blocks-to-halfspace", ok && wt < 1e-12, "worst %.3g", wt);
        CHECK("thick-layer-coupling-vanishes", ok && wc < 1e-12, "worst %.3g", wc);
        CHECK("thick-layer-vertical-compliance", ok && wz < 1e-12, "worst %.3g", wz);
        printf("  info: thick layer (d=60, 1500 m): blocks vs half-space %.2e, coupling %.2e, u_z/t_z %.2e\n", wt, wc,
               wz);
    }

    /* extreme thickness and frequency: finite, and the static half-space per face */
    {
        double worst = 0, worst_dyn = 0;
        int fin = 1;
        double kds[] = {1e-3, 1, 30, 300, 1e4};
        double ws[] = {1e-6, 1e-3, 1, 2 * M_PI * 100};
        for (int i = 0; i < 5; i++)
            for (int j = 0; j < 4; j++)
                for (int m = 0; m < 3; m++) {
                    double p = m * M_PI / 1.6, k = kds[i] / T3.d;
                    double q = sqrt(fmax(k * k - p * p, 0)), kk = hypot(q, p);
                    if (pv_layer_stiffness(&T3, q, p, ws[j], K, &e) || !finite6(K)) {
                        fin = 0;
                        printf("  kd=%g w=%g: %s\n", kds[i], ws[j], e.msg);
                        continue;
                    }
                    if (kk * T3.d >= 30 && ws[j] <= 1e-3) {
                        double complex Kr[3][3], Kt[3][3], Kb[3][3];
                        halfspace_static_rot(&T3, kk, ws[j], Kr);
                        halfspace_blocks(q, p, Kr, Kt, Kb);
                        double n = maxabs6(K);
                        for (int a = 0; a < 3; a++)
                            for (int b = 0; b < 3; b++) {
                                worst = pvt_max(worst, cabs(K[a][b] - Kt[a][b]) / n);
                                worst = pvt_max(worst, cabs(K[3 + a][3 + b] - Kb[a][b]) / n);
                            }
                    }
                }
        /* dynamic thick layer vs dynamic half-space at large k d */
        for (int i = 3; i < 5; i++) {
            double w = 2 * M_PI * 20, k = kds[i] / T3.d, q = 0.6 * k, p = 0.8 * k;
            double complex Kr[3][3], Kt[3][3], Kb[3][3];
            if (pv_layer_stiffness(&T3, q, p, w, K, &e)) {
                fin = 0;
                continue;
            }
            halfspace_rot(&T3, k, w, Kr);
            halfspace_blocks(q, p, Kr, Kt, Kb);
            double n = maxabs6(K);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) worst_dyn = pvt_max(worst_dyn, cabs(K[a][b] - Kt[a][b]) / n);
        }
        CHECK("finite-kd-to-1e4-w-to-1e-6", fin, "non-finite or failed evaluation");
        CHECK("large-kd-static-halfspace", fin && worst < 1e-12, "worst %.3g", worst);
        CHECK("large-kd-dynamic-halfspace", fin && worst_dyn < 1e-10, "worst %.3g", worst_dyn);
        printf("  info: kd >= 30, w <= 1e-3: vs static half-space %.2e; kd 300..1e4 at 20 Hz vs half-space %.2e\n",
               worst, worst_dyn);
    }
}

/* m = 0: v = V sin(0) = 0 physically; the V rows/columns are those of the
 * plane wave with p = 0, i.e. the SH layer: mu gs [[coth, -csch], [-csch, coth]](gs d),
 * decoupled from U and W. */
static void test_mode0(void)
{
    pv_err e;
    pv_layer T3 = pv_layer_table3();
    double qs[] = {0, 1.2, 9.0}, ws[] = {0, 2 * M_PI * 20, -2 * M_PI * 70};
    double worst = 0, wcpl = 0;
    int ok = 1;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            cmat6 K;
            if (pv_layer_stiffness(&T3, qs[i], 0, ws[j], K, &e)) {
                ok = 0;
                continue;
            }
            double sg = ws[j] > 0 ? 1 : (ws[j] < 0 ? -1 : 0);
            double complex mu = T3.mu * (1 - 2 * I * T3.delta * sg);
            double complex gs = csqrt(qs[i] * qs[i] - T3.rho * ws[j] * ws[j] / mu), x = gs * T3.d;
            double complex kc = cabs(x) > 0 ? mu * gs * ccosh(x) / csinh(x) : mu / T3.d;
            double complex kx = cabs(x) > 0 ? -mu * gs / csinh(x) : -mu / T3.d;
            double n = maxabs6(K);
            worst = pvt_max(worst, pvt_max(cabs(K[1][1] - kc), cabs(K[4][4] - kc)) / n);
            worst = pvt_max(worst, pvt_max(cabs(K[1][4] - kx), cabs(K[4][1] - kx)) / n);
            int others[4] = {0, 2, 3, 5};
            for (int a = 0; a < 4; a++) {
                int l = others[a];
                wcpl = pvt_max(wcpl, pvt_max(pvt_max(cabs(K[1][l]), cabs(K[l][1])), pvt_max(cabs(K[4][l]), cabs(K[l][4]))) / n);
            }
        }
    CHECK("mode0-V-rows-are-SH-layer", ok && worst < 1e-14, "worst %.3g", worst);
    CHECK("mode0-V-decoupled", ok && wcpl < 1e-15, "worst %.3g", wcpl);
}

static void test_input(void)
{
    pv_err e;
    pv_layer T3 = pv_layer_table3(), L;
    CHECK_CLOSE("table3-lambda", T3.lambda, 8.1e6, 1e-15, 0);
    CHECK("table3-values", T3.mu == 5.4e6 && T3.rho == 1800 && T3.delta == 0.03 && T3.d == 0.5, "got %g %g %g %g",
          T3.mu, T3.rho, T3.delta, T3.d);
    CHECK("from-E", pv_layer_from_E_nu(2 * 5.4e6 * 1.3, 0.3, 1800, 0.03, 0.5, &L, &e) == 0 &&
                        fabs(L.mu - 5.4e6) < 1e-6 && fabs(L.lambda - 8.1e6) < 1e-6,
          "mu %g lambda %g", L.mu, L.lambda);
    cmat6 K;
    double complex u[3] = {1, 0, 0}, s[6];
    struct {
        const char *name;
        pv_layer L;
    } bad[] = {{"d-zero", {8.1e6, 5.4e6, 1800, 0.03, 0}},      {"d-negative", {8.1e6, 5.4e6, 1800, 0.03, -1}},
               {"mu-zero", {8.1e6, 0, 1800, 0.03, 0.5}},        {"mu-negative", {8.1e6, -1, 1800, 0.03, 0.5}},
               {"bulk-negative", {-4e6, 5.4e6, 1800, 0.03, 0.5}}, {"rho-zero", {8.1e6, 5.4e6, 0, 0.03, 0.5}},
               {"delta-negative", {8.1e6, 5.4e6, 1800, -0.1, 0.5}}, {"lambda-nan", {NAN, 5.4e6, 1800, 0.03, 0.5}},
               {"d-inf", {8.1e6, 5.4e6, 1800, 0.03, INFINITY}}};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char name[64];
        e.msg[0] = 0;
        int r1 = pv_layer_stiffness(&bad[i].L, 1, 0, 1, K, &e);
        int ok1 = r1 == -1 && e.cls == PV_ERR_USAGE && strstr(e.msg, "layer:") != NULL;
        int r2 = pv_layer_field(&bad[i].L, 1, 0, 1, u, u, -0.1, s, &e);
        snprintf(name, sizeof name, "refuses-%s", bad[i].name);
        CHECK(name, ok1 && r2 == -1, "stiffness %d field %d: %s", r1, r2, e.msg);
    }
    CHECK("refuses-nu-0.5", pv_layer_from_mu_nu(5.4e6, 0.5, 1800, 0.03, 0.5, &L, &e) == -1, "accepted");
    CHECK("refuses-nu--1", pv_layer_from_mu_nu(5.4e6, -1.0, 1800, 0.03, 0.5, &L, &e) == -1, "accepted");
    CHECK("refuses-nu-nan", pv_layer_from_E_nu(1e7, NAN, 1800, 0.03, 0.5, &L, &e) == -1, "accepted");
    CHECK("refuses-w-nan", pv_layer_stiffness(&T3, 1, 0, NAN, K, &e) == -1, "accepted");
    CHECK("refuses-q-inf", pv_layer_stiffness(&T3, INFINITY, 0, 1, K, &e) == -1, "accepted");
    CHECK("refuses-z-outside", pv_layer_field(&T3, 1, 0, 1, u, u, 0.1, s, &e) == -1 &&
                                   pv_layer_field(&T3, 1, 0, 1, u, u, -0.6, s, &e) == -1,
          "accepted");
    CHECK("refuses-order-3", pv_layer_field_deriv(&T3, 1, 0, 1, u, u, -0.1, 3, s, &e) == -1, "accepted");
    CHECK("null-err-ok", pv_layer_stiffness(&bad[0].L, 1, 0, 1, K, NULL) == -1, "accepted");
}

int main(void)
{
    PVT_SUITE("layer");
    test_reference();
    test_residuals();
    test_faces();
    test_symmetries();
    test_limits();
    test_mode0();
    test_input();
    PVT_END();
}
