/* The mortar sleeper form (mortar.h): its sizes and contact functions, the
 * plate's operators and quadratures, the rail feet, the tail of high layer
 * modes, and its block of the coupled system. One job: the mortar form, whole.
 * What is independent of q (projections, quadrature nodes, Legendre values,
 * E, the rail and centre-line weights) is tabulated once by pv_mortar_new;
 * the q-dependent part is evaluated from those tables with the same
 * arithmetic, in the same order, as the direct routines below compute it. */
#include "mortar.h"
#include "cnum.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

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
    double Bm[PV_MORTAR_NI_MAX];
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

/* The plate's quadratures, independent of q: Gauss-Legendre with ng = 2 n + 2
 * nodes over the plate (P_2i, P_2i'' there) and over the rail strips (P_2i,
 * the weight wy of dy on both strips), and the load F. */
typedef struct {
    int n, ng;
    double wg[GLMAX], wy[GLMAX];
    double P[GLMAX][PV_PLATE_MAX], P2[GLMAX][PV_PLATE_MAX], Ps[GLMAX][PV_PLATE_MAX];
    double F[PV_PLATE_MAX];
} plate_tab;

static void plate_tab_init(const pv_track *t, int n, plate_tab *T)
{
    double b = t->b_s;
    int ng = 2 * n + 2, nl = 2 * n;
    double x[GLMAX], P[2 * PV_PLATE_MAX + 1], P1[2 * PV_PLATE_MAX + 1], P2[2 * PV_PLATE_MAX + 1];
    T->n = n;
    T->ng = ng;
    gauss_legendre(ng, x, T->wg);
    for (int g = 0; g < ng; g++) {
        legendre(nl, x[g], P, P1, P2);
        for (int i = 0; i < n; i++) T->P[g][i] = P[2 * i], T->P2[g][i] = P2[2 * i];
    }
    /* the two rail strips, s in [s1, s2] and its mirror: twice one strip */
    double s1 = (t->b_R - t->c / 2) / b, s2 = (t->b_R + t->c / 2) / b, h = (s2 - s1) / 2, mid = (s1 + s2) / 2;
    for (int i = 0; i < n; i++) T->F[i] = 0;
    for (int g = 0; g < ng; g++) {
        legendre(nl, mid + h * x[g], P, P1, P2);
        double wy = 2 * T->wg[g] * h * b; /* dy, both strips */
        T->wy[g] = wy;
        for (int i = 0; i < n; i++) {
            T->Ps[g][i] = P[2 * i];
            T->F[i] += wy / (2 * t->c) * P[2 * i]; /* traction 1 / (2c): half the axle load per strip */
        }
    }
}

/* Kp at (q, omega) from the tables. */
static void plate_kp(const pv_track *t, const plate_tab *T, double q, double omega, double complex *Kp)
{
    const int n = T->n;
    const double b = t->b_s;
    pv_track_k k; /* the rails' K_zR and the plate's D, J1 */
    pv_track_k_at(t, q, omega, &k);
    memset(Kp, 0, (size_t)n * n * sizeof *Kp);
    /* plate: D / b^3 int P'' P'' ds - w^2 J1 b int P P ds over [-1, 1] */
    for (int g = 0; g < T->ng; g++) {
        const double *P = T->P[g], *P2 = T->P2[g];
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                Kp[i * n + j] += T->wg[g] * (k.Dy / (b * b * b) * P2[i] * P2[j] - k.w2 * k.J1 * b * P[i] * P[j]);
    }
    /* the rails on their strips */
    for (int g = 0; g < T->ng; g++) {
        const double *P = T->Ps[g];
        double wy = T->wy[g];
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) Kp[i * n + j] += k.KzR * wy * P[i] * P[j];
    }
}

void pv_plate_operator(const pv_track *t, int n, double q, double omega, double complex *Kp, double *F)
{
    plate_tab T;
    plate_tab_init(t, n, &T);
    plate_kp(t, &T, q, omega, Kp);
    for (int i = 0; i < n; i++) F[i] = T.F[i];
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

/* ---- the tail ---- */

int pv_mortar_tail_modes(const pv_track *t, double a, int M)
{
    const double h = t->c / 2;
    int Mt = PV_MORTAR_TAIL * M;
    if (Mt < M + 64) Mt = M + 64;
    /* far enough for the Bessel functions of the rail feet to be asymptotic,
     * p h >= 16 (272 modes for the paper's track), within reason */
    double mh = 16 * a / (M_PI * h); /* <= PV_MORTAR_TAIL_MAX: pv_mortar_check */
    if (Mt < (int)mh) Mt = (int)mh;
    return Mt;
}

int pv_mortar_check(const pv_track *t, double a, pv_err *err)
{
    /* the mortar tail must reach p h >= 16 for the rail feet's asymptotics:
     * a footprint that asks for more tail modes than the cap is refused, not cut */
    double mh = 16 * a / (M_PI * t->c / 2);
    if (mh > PV_MORTAR_TAIL_MAX)
        return pv_fail(err, PV_ERR_USAGE,
                       "sleeper=mortar with c=%g m and ae=%g m needs %.0f tail modes, more than %d: widen c, "
                       "narrow ae, or use sleeper=weak", t->c, a, mh, PV_MORTAR_TAIL_MAX);
    return 0;
}

struct pv_mortar {
    pv_layer L;
    pv_track t;
    double a;
    int M, np, nr, nI, Mt;
    int comp[PV_MORTAR_NI_MAX];
    double *Bm; /* [fi M + m]: the contact functions on the solved modes m < M */
    double *Bt; /* [(m - M) nI + fi]: on the tail modes M <= m < Mt; NULL for tail=none */
    /* the tail's flexibility F_m is smooth in m: it is evaluated at nodes
     * only and interpolated (local cubic Lagrange), with the node weights
     * W[j nI^2 + I nI + J] = sum_m L_j(m) B_Im B_Jm / a and
     * V[j nI + J] = sum_m L_j(m) B_Jm / a summed once per stream */
    int nn, exact;
    int *node;       /* nn node modes, M .. Mt - 1, the last Mt - 1 */
    double *W, *V;
    double Ep[PV_PLATE_MAX * PV_PLATE_MAX], wr[PV_PLATE_MAX], P0[PV_PLATE_MAX];
    plate_tab pt;
    /* the last q: */
    double complex Ft[PV_MORTAR_NI_MAX * PV_MORTAR_NI_MAX], t0[3 * PV_MORTAR_NI_MAX];
    double complex Kp[PV_PLATE_MAX * PV_PLATE_MAX];
};

/* Tail nodes: every mode up to M + 4, then spaced like m / 8 (F_m varies on
 * the scale of p_m itself, and of 1 / d and |q|, which the first modes
 * resolve), the last one Mt - 1. Each tail mode takes the cubic through its
 * four nearest nodes (fewer at the ends). */
static int tail_nodes(pv_mortar *mo, pv_err *err)
{
    const int M = mo->M, Mt = mo->Mt, nI = mo->nI;
    int cap = Mt - M, nn = 0;
    mo->node = malloc((size_t)cap * sizeof *mo->node);
    if (!mo->node) return pv_fail(err, PV_ERR_RUNTIME, "out of memory for the mortar tail");
    for (int m = M; m < Mt - 1; m += m < M + 4 ? 1 : (m / 8 > 1 ? m / 8 : 1)) mo->node[nn++] = m;
    mo->node[nn++] = Mt - 1;
    mo->nn = nn;
    mo->W = calloc((size_t)nn * nI * nI, sizeof *mo->W);
    mo->V = calloc((size_t)nn * nI, sizeof *mo->V);
    if (!mo->W || !mo->V) return pv_fail(err, PV_ERR_RUNTIME, "out of memory for the mortar tail");
    int j0 = 0;
    for (int m = M; m < Mt; m++) {
        /* the four nodes around m: node[j0] .. node[j0 + 3] */
        while (j0 + 4 < nn && mo->node[j0 + 2] <= m) j0++;
        int k = nn < 4 ? nn : 4;
        double L[4];
        for (int i = 0; i < k; i++) {
            L[i] = 1;
            for (int l = 0; l < k; l++)
                if (l != i) L[i] *= (double)(m - mo->node[j0 + l]) / (mo->node[j0 + i] - mo->node[j0 + l]);
        }
        const double *B = mo->Bt + (size_t)(m - M) * nI;
        for (int i = 0; i < k; i++) {
            double *Wj = mo->W + (size_t)(j0 + i) * nI * nI, *Vj = mo->V + (size_t)(j0 + i) * nI;
            double w = L[i] / mo->a;
            if (w == 0) continue;
            for (int fi = 0; fi < nI; fi++) {
                Vj[fi] += w * B[fi];
                for (int fj = 0; fj < nI; fj++) Wj[fi * nI + fj] += w * B[fi] * B[fj];
            }
        }
    }
    return 0;
}

pv_mortar *pv_mortar_new(const pv_layer *L, const pv_track *t, double a, int M, pv_err *err)
{
    int np, nr;
    const int nI = pv_mortar_sizes(t, a, M, &np, &nr);
    if (M < 1) {
        pv_fail(err, PV_ERR_USAGE, "modes=%d: at least one mode is needed", M);
        return NULL;
    }
    if (np > PV_PLATE_MAX || nr > PV_RAIL_MAX) {
        pv_fail(err, PV_ERR_USAGE, "mortar functions %d, %d exceed %d, %d", np, nr, PV_PLATE_MAX, PV_RAIL_MAX);
        return NULL;
    }
    pv_mortar *mo = calloc(1, sizeof *mo);
    const int Mt = pv_mortar_tail_modes(t, a, M);
    const size_t ntail = t->tail == PV_TAIL_NONE ? 0 : (size_t)(Mt - M) * nI;
    if (mo) mo->Bm = malloc((size_t)nI * M * sizeof *mo->Bm);
    if (mo && ntail) mo->Bt = malloc(ntail * sizeof *mo->Bt);
    if (!mo || !mo->Bm || (ntail && !mo->Bt)) {
        pv_mortar_free(mo);
        pv_fail(err, PV_ERR_RUNTIME, "out of memory for the mortar form (M=%d)", M);
        return NULL;
    }
    mo->L = *L;
    mo->t = *t;
    mo->a = a;
    mo->M = M, mo->np = np, mo->nr = nr, mo->nI = nI, mo->Mt = Mt;
    for (int fi = 0; fi < nI; fi++) mo->comp[fi] = pv_mortar_comp(fi, np, nr);
    pv_mortar_modes(t, a, M, np, nr, mo->Bm);
    if (ntail)
        for (int m = M; m < Mt; m++) pv_mortar_mode(t, a, m, np, nr, mo->Bt + (size_t)(m - M) * nI);
    pv_mortar_plate(t, np, mo->Ep);
    pv_plate_rail_weights(t, np, mo->wr);
    pv_plate_functions(t, np, 0.0, mo->P0);
    plate_tab_init(t, np, &mo->pt);
    if (ntail && tail_nodes(mo, err)) {
        pv_mortar_free(mo);
        return NULL;
    }
    return mo;
}

void pv_mortar_tail_exact(pv_mortar *mo, int exact) { mo->exact = exact; }
int pv_mortar_tail_nodes(const pv_mortar *mo) { return mo->nn; }

void pv_mortar_free(pv_mortar *mo)
{
    if (!mo) return;
    free(mo->Bm);
    free(mo->Bt);
    free(mo->node);
    free(mo->W);
    free(mo->V);
    free(mo);
}

size_t pv_mortar_unknowns(const pv_mortar *mo)
{
    return (size_t)mo->nI + (size_t)mo->np + 2;
}

/* Solves S X = R for three right-hand sides in place (partial pivoting). */
static int solve6(double complex S[6][6], double complex R[6][3])
{
    for (int c = 0; c < 6; c++) {
        int piv = c;
        for (int i = c + 1; i < 6; i++)
            if (pv_cabs1(S[i][c]) > pv_cabs1(S[piv][c])) piv = i;
        if (!(pv_cabs1(S[piv][c]) > 0)) return -1;
        if (piv != c) {
            for (int j = 0; j < 6; j++) {
                double complex t = S[c][j];
                S[c][j] = S[piv][j];
                S[piv][j] = t;
            }
            for (int j = 0; j < 3; j++) {
                double complex t = R[c][j];
                R[c][j] = R[piv][j];
                R[piv][j] = t;
            }
        }
        for (int i = c + 1; i < 6; i++) {
            double complex l = S[i][c] / S[c][c];
            for (int j = c; j < 6; j++) S[i][j] -= l * S[c][j];
            for (int j = 0; j < 3; j++) R[i][j] -= l * R[c][j];
        }
    }
    for (int i = 5; i >= 0; i--)
        for (int r = 0; r < 3; r++) {
            for (int j = i + 1; j < 6; j++) R[i][r] -= S[i][j] * R[j][r];
            R[i][r] /= S[i][i];
        }
    return 0;
}

/* The top's 3x3 flexibility R[c][c2] of layer mode m (rows 0-2 of R) on the
 * base support Cl (scaled by kl / k), and k = |(q, p_m)|. */
static int tail_flexibility(const pv_mortar *mo, int m, double q, double omega, double complex Cl[3][3],
                            double kl, double complex R[6][3], double *kout, pv_err *err)
{
    const double a = mo->a;
    double p = m * M_PI / a, k = hypot(q, p);
    double complex K[6][6], S[6][6];
    memset(R, 0, 6 * sizeof *R);
    if (pv_layer_stiffness(&mo->L, q, p, omega, K, err)) return -1;
    /* top: K_t u = unit modal traction; base: u_b + (C_m / a) K_b u = 0 */
    for (int i = 0; i < 3; i++) {
        R[i][i] = 1;
        for (int j = 0; j < 6; j++) {
            S[i][j] = K[i][j];
            double complex cb = 0;
            for (int l = 0; l < 3; l++) cb += Cl[i][l] * K[3 + l][j];
            S[3 + i][j] = cb * (kl / k) / a + (j == 3 + i);
        }
    }
    if (solve6(S, R)) return pv_fail(err, PV_ERR_RUNTIME, "mortar tail: layer mode %d singular at q=%g", m, q);
    *kout = k;
    return 0;
}

/* Beyond Mt the flexibility goes like A / p and the products of the
 * projections average pi b_s / p (plate), pi c / p for rail-foot functions
 * whose orders differ by an even number, 0 otherwise: sum_{m >= Mt} 1/p_m^2
 * = (a / pi)^2 / (Mt - 1/2). */
static void tail_remainder(const pv_mortar *mo, const double complex Alast[3], double complex *Ft)
{
    const int np = mo->np, nr = mo->nr, nI = mo->nI;
    const int *comp = mo->comp;
    const double a = mo->a;
    double s2 = a * a / (M_PI * M_PI) / (mo->Mt - 0.5) / a;
    for (int fi = 0; fi < nI; fi++)
        for (int fj = 0; fj < nI; fj++) {
            if (comp[fi] != comp[fj]) continue;
            if (comp[fi] == 2) Ft[fi * nI + fj] += M_PI * mo->t.b_s * Alast[2] * s2;
            else {
                int kI = fi < np + nr ? fi - np : fi - np - nr, kJ = fj < np + nr ? fj - np : fj - np - nr;
                if ((kI - kJ) % 2 == 0) Ft[fi * nI + fj] += M_PI * mo->t.c * Alast[comp[fi]] * s2;
            }
        }
}

int pv_mortar_tail_at(pv_mortar *mo, double q, double omega, const double complex *C, int Mk,
                      double complex *Ft, double complex *t0, pv_err *err)
{
    const int M = mo->M, nI = mo->nI;
    const int *comp = mo->comp;
    const double a = mo->a;
    const size_t Nk = 3 * (size_t)Mk;
    memset(Ft, 0, (size_t)nI * nI * sizeof *Ft);
    memset(t0, 0, 3 * (size_t)nI * sizeof *t0);
    if (mo->t.tail == PV_TAIL_NONE) return 0;
    /* the ground under the tail: the kernel's diagonal block of mode M - 1, scaled like 1/k */
    double complex Cl[3][3] = {{0}};
    const double kl = hypot(q, (M - 1) * M_PI / a);
    if (M >= 2 && mo->t.tail == PV_TAIL_GROUND)
        for (int c = 0; c < 3; c++)
            for (int c2 = 0; c2 < 3; c2++) Cl[c][c2] = C[((size_t)c * Mk + M - 1) * Nk + (size_t)c2 * Mk + M - 1];
    double complex Alast[3] = {0, 0, 0};
    if (!mo->exact) {
        for (int j = 0; j < mo->nn; j++) {
            double complex R[6][3];
            double k = 0;
            if (tail_flexibility(mo, mo->node[j], q, omega, Cl, kl, R, &k, err)) return -1;
            const double *W = mo->W + (size_t)j * nI * nI, *V = mo->V + (size_t)j * nI;
            for (int fi = 0; fi < nI; fi++) {
                t0[0 * nI + fi] += R[0][comp[fi]] * V[fi];
                t0[2 * nI + fi] += R[2][comp[fi]] * V[fi];
                for (int fj = 0; fj < nI; fj++) Ft[fi * nI + fj] += R[comp[fi]][comp[fj]] * W[fi * nI + fj];
            }
            if (j == mo->nn - 1)
                for (int c = 0; c < 3; c++) Alast[c] = R[c][c] * k;
        }
        tail_remainder(mo, Alast, Ft);
        return 0;
    }
    for (int m = M; m < mo->Mt; m++) {
        double complex R[6][3];
        double k = 0;
        if (tail_flexibility(mo, m, q, omega, Cl, kl, R, &k, err)) return -1;
        /* R[c][c2]: the top's displacement c per unit modal traction c2 */
        const double *B = mo->Bt + (size_t)(m - M) * nI;
        for (int fi = 0; fi < nI; fi++) {
            t0[0 * nI + fi] += R[0][comp[fi]] * B[fi] / a; /* cos modes are 1 at y = 0, sin modes 0 */
            t0[2 * nI + fi] += R[2][comp[fi]] * B[fi] / a;
            for (int fj = 0; fj < nI; fj++) Ft[fi * nI + fj] += B[fi] * R[comp[fi]][comp[fj]] * B[fj] / a;
        }
        for (int c = 0; c < 3; c++) Alast[c] = R[c][c] * k;
    }
    tail_remainder(mo, Alast, Ft);
    return 0;
}

/* ---- the block in the coupled system ---- */

#define AT(i, j) A[(size_t)(j) * lda + (size_t)(i)] /* column-major */

/* Zeroes the entries of the block's rows and columns that the block does not
 * set outright (the contact rows of the contact columns are Ft, whole). */
static void block_clear(const pv_mortar *mo, double complex *A, size_t lda, size_t off, double complex *b)
{
    const size_t nx = pv_mortar_unknowns(mo), nI = (size_t)mo->nI;
    for (size_t j = 0; j < off; j++) memset(&AT(off, j), 0, nx * sizeof *A);
    for (size_t j = off; j < off + nI; j++) {
        memset(&AT(0, j), 0, off * sizeof *A);
        memset(&AT(off + nI, j), 0, (nx - nI) * sizeof *A);
    }
    for (size_t j = off + nI; j < off + nx; j++) memset(&AT(0, j), 0, (off + nx) * sizeof *A);
    memset(b + off, 0, nx * sizeof *b);
}

/* The contact tractions on the top's modes and the contact conditions. */
static void block_contact(const pv_mortar *mo, double complex *A, size_t lda, size_t off)
{
    const int M = mo->M, np = mo->np, nr = mo->nr, nI = mo->nI;
    const size_t LK = off, WP = off + (size_t)nI, UR = WP + (size_t)np; /* first l_I, w_j; U_R (V_R: UR + 1) */
    for (int fi = 0; fi < nI; fi++) {
        int c = mo->comp[fi];
        for (int m = 0; m < M; m++) {
            if (c == 1 && m == 0) continue;
            AT((size_t)c * M + m, LK + fi) = -mo->Bm[(size_t)fi * M + m];
            AT(LK + fi, (size_t)c * M + m) = mo->Bm[(size_t)fi * M + m];
        }
        for (int fj = 0; fj < nI; fj++) AT(LK + fi, LK + fj) = mo->Ft[(size_t)fi * nI + fj];
        if (fi < np)
            for (int j = 0; j < np; j++) AT(LK + fi, WP + j) = -mo->Ep[fi * np + j];
        else if (fi == np) /* int over both strips of T_0 / sqrt(1 - s^2) = pi c */
            AT(LK + fi, UR) = -M_PI * mo->t.c;
        else if (fi == np + nr)
            AT(LK + fi, UR + 1) = -M_PI * mo->t.c;
    }
}

/* The plate, tested with P_2i, and the rail feet: k U + (force of the feet on the top) = 0. */
static void block_bodies(const pv_mortar *mo, double complex *A, size_t lda, size_t off, double complex *b,
                         double complex kx, double complex ky)
{
    const int np = mo->np, nr = mo->nr, nI = mo->nI;
    const size_t LK = off, WP = off + (size_t)nI, UR = WP + (size_t)np;
    for (int i = 0; i < np; i++) {
        for (int j = 0; j < np; j++) AT(WP + i, WP + j) = mo->Kp[i * np + j];
        for (int k = 0; k < np; k++) AT(WP + i, LK + k) = mo->Ep[k * np + i];
        b[WP + i] = mo->pt.F[i];
    }
    AT(UR, UR) = kx;
    AT(UR, LK + np) = M_PI * mo->t.c;
    AT(UR + 1, UR + 1) = ky;
    AT(UR + 1, LK + np + nr) = M_PI * mo->t.c;
}

#undef AT

int pv_mortar_assemble(pv_mortar *mo, double q, double omega, const double complex *C, int Mk,
                       double complex *A, size_t lda, size_t off, double complex *b, pv_err *err)
{
    if (pv_mortar_tail_at(mo, q, omega, C, Mk, mo->Ft, mo->t0, err)) return -1;
    double complex kx, ky;
    plate_kp(&mo->t, &mo->pt, q, omega, mo->Kp);
    pv_rail_feet(&mo->t, q, omega, &kx, &ky);
    block_clear(mo, A, lda, off, b);
    block_contact(mo, A, lda, off);
    block_bodies(mo, A, lda, off, b, kx, ky);
    return 0;
}

void pv_mortar_extract(const pv_mortar *mo, const double complex *x, double complex top0[3], pv_mortar_out *o)
{
    const int np = mo->np, nr = mo->nr, nI = mo->nI;
    const double complex *w = x + nI; /* the plate's coefficients after the tractions */
    o->nplate = np;
    o->nrail = nr;
    o->w_rail = 0;
    for (int j = 0; j < np; j++) {
        o->wp[j] = w[j];
        o->w_rail += mo->wr[j] * w[j];
    }
    for (int fi = 0; fi < nI; fi++) {
        if (fi < np) o->lam[fi] = x[fi];
        else if (fi < np + nr) o->lam_x[fi - np] = x[fi];
        else o->lam_y[fi - np - nr] = x[fi];
        top0[0] += mo->t0[0 * nI + fi] * x[fi];
    }
    /* under the sleeper the top is the plate (the contact condition); the
     * modes and tail at a point see the high multiplier functions' noise */
    top0[2] = 0;
    for (int j = 0; j < np; j++) top0[2] += mo->P0[j] * w[j];
    o->rail_x = x[nI + np];
    o->rail_y = x[nI + np + 1];
}
