/* Test oracle: a saturated Biot (or single-phase elastic) half-space loaded on
 * its surface, solved numerically as a first-order ODE system in depth.
 * Independent of lib/halfspace.c: everything below is derived here from the
 * governing equations; it only shares the convention and the meaning of G.
 *
 * Convention: fields ~ exp(i(q x + p y - w t)), so d/dt -> -i w, d/dx -> i q,
 * d/dy -> i p; z positive downward, the half-space is z > 0, surface z = 0.
 *
 * Governing equations (u-w form, u solid displacement, w = n(U - u)):
 *   mu lap u + (lambda + alpha^2 M + mu) grad div u + alpha M grad div w
 *       = rho u_tt + rho_f w_tt                                          (S)
 *   alpha M grad div u + M grad div w = rho_f u_tt + m w_tt + b w_t      (F)
 *   p_f = -M (alpha div u + div w)                                       (P)
 *   sigma_ij = lambda div u delta_ij + mu (u_i,j + u_j,i) - alpha p_f delta_ij
 * (S) is div sigma = rho u_tt + rho_f w_tt, and with (P), (F) is
 *   -grad p_f = -w^2 rho_f u - beta w,   beta = m w^2 + i b w,           (D)
 * i.e. Darcy with inertia. Hysteretic damping: mu, lambda -> mu (1 - 2 i
 * delta sgn w), lambda (1 - 2 i delta sgn w); alpha, M undamped.
 *
 * State vector s = (u_x, u_y, u_z, p_f, s_xz, s_yz, s_zz, w_z), D = d/dz,
 *   H = lambda + 2 mu, theta = w^2 rho_f / beta, rho' = rho - rho_f theta,
 *   k^2 = q^2 + p^2, xi = i q u_x + i p u_y (horizontal divergence of u).
 * Eliminated: w_x = (i q p_f - w^2 rho_f u_x) / beta, w_y likewise [(D) x,y],
 *   and the horizontal stresses s_xx, s_yy, s_xy [constitutive law].
 * Rows of ds/dz = A s:
 *   r0  D u_x  = s_xz / mu - i q u_z                    [s_xz = mu (D u_x + i q u_z)]
 *   r1  D u_y  = s_yz / mu - i p u_z                    [s_yz = mu (D u_y + i p u_z)]
 *   r2  D u_z  = (s_zz + alpha p_f - lambda xi) / H     [s_zz = lambda div u + 2 mu D u_z - alpha p_f]
 *   r3  D p_f  = w^2 rho_f u_z + beta w_z               [(D), z component]
 *   r4  D s_xz = (-w^2 rho' + mu p^2 + 4 mu (lambda + mu) q^2 / H) u_x
 *               + mu q p (3 lambda + 2 mu) / H u_y
 *               + i q (2 mu alpha / H - theta) p_f - i q lambda / H s_zz
 *                                         [(S) x: D s_xz + i q s_xx + i p s_xy = -w^2 (rho u_x + rho_f w_x)]
 *   r5  D s_yz = mu q p (3 lambda + 2 mu) / H u_x
 *               + (-w^2 rho' + mu q^2 + 4 mu (lambda + mu) p^2 / H) u_y
 *               + i p (2 mu alpha / H - theta) p_f - i p lambda / H s_zz
 *                                         [(S) y, likewise]
 *   r6  D s_zz = -w^2 rho u_z - i q s_xz - i p s_yz - w^2 rho_f w_z
 *                                         [(S) z]
 *   r7  D w_z  = i q (theta - 2 mu alpha / H) u_x + i p (theta - 2 mu alpha / H) u_y
 *               + (k^2 / beta - 1/M - alpha^2 / H) p_f - alpha / H s_zz
 *                                         [(P): D w_z = -p_f/M - alpha div u - i q w_x - i p w_y]
 * (div u = 2 mu xi / H + (s_zz + alpha p_f) / H after r2.)
 * Elastic single phase: alpha = rho_f = 0; rows r3, r7 and columns p_f, w_z
 * drop out and the remaining 6x6 system acts on (u_x, u_y, u_z, s_xz, s_yz, s_zz).
 *
 * Solution: s(z) = sum_m c_m v_m exp(lambda_m z) over the eigenpairs of A
 * (LAPACKE_zgeev) that decay, Re lambda_m < 0 (decay rate gamma = -lambda,
 * Re gamma > 0); for an undamped elastic medium with purely imaginary
 * eigenvalues the radiating one (Im lambda sgn w > 0, the limit of vanishing
 * damping) is taken. The eigenvalues come in pairs +-gamma: gamma^2 =
 * k^2 - L^2 with L the fast P, slow P and S (twice: SV and SH) body wave
 * numbers. The n/2 coefficients c follow from the surface conditions (an
 * n/2 x n/2 LU solve, LAPACKE_zgetrf/zgetrs as in zgesv plus zgecon for the
 * condition number, rows equilibrated):
 *   s_xz(0) = -t_x, s_yz(0) = -t_y, s_zz(0) = -t_z and
 *   hydraulic 0 permeable p_f(0) = h, 1 impermeable w_z(0) = h,
 *             2 impermeable-dpdz D p_f(0) = h.
 * G[i][j] is the state component i in {u_x, u_y, u_z, p_f} at depth z for the
 * unit input j in {t_x, t_y, t_z, h} (as pv_green); for an elastic soil the
 * p_f row and the h column are zero.
 *
 * Scaling: inside the eigen- and BC solves the stress-like components
 * (p_f, s_*z) are carried in units of |mu| and the displacement-like ones
 * (u, w_z) in units of 1/khat, khat = max(k, k_S), so that the entries of the
 * scaled matrix are mostly of order khat (a diagonal similarity), then
 * balanced by LAPACKE_zgebal (scaling only); the product of both scalings
 * is used consistently in the eigen-solve, the null-space repair and the BC
 * solve, and undone for the output.
 *
 * Limits (expected for an oracle): w = 0 is refused (beta = 0 and the static
 * problem is defective: all gamma -> k, z exp(-k z) terms). k = 0 is not
 * degenerate for w != 0 (the x, y and P-fluid blocks decouple) and is
 * handled directly. The S eigenvalue is double for every k (SV, SH); the two
 * eigenvectors are re-derived as an orthonormal basis of the null space of
 * A - lambda I (SVD) so that they stay independent. Accuracy degrades where
 * eigenvalues of different waves approach each other: k >> k_S (all
 * gamma -> k, separation ~ k_S^2 / k^2, error ~ 1e-16 k^2 / k_S^2), hence also
 * w -> 0 at fixed k, and at the branch points k = k_P, k_S (gamma = 0, a
 * Jordan block); at depth the relative error grows like |d lambda| z, and a
 * column whose own waves decay fast is polluted at the 1e-16 level (of its
 * surface value) by slowly decaying waves. sol->rcond (BC matrix) and
 * sol->vsep (smallest singular value of the normalised selected
 * eigenvectors) report the conditioning. Measured (test_biot_oracle_self):
 * for 0.5..200 Hz, k <= 13 k_S, z <= 10 m, the oracle agrees with Lamb's
 * closed form, with itself under rotation of (q, p) and with the dispersion
 * relation to <= 5e-11 relative to the largest entry of a column of the
 * dimensionless G (oracle_scales); residuals of the equations and the
 * surface conditions are <= 5e-11 and <= 2e-12.
 */
#ifndef PV_ORACLE_BIOT_ODE_H
#define PV_ORACLE_BIOT_ODE_H

#include <complex.h>
#include <math.h>
#include <lapacke.h>

typedef struct {
    double lambda, mu, rho, rho_f, m, alpha, M, b, delta;
    int elastic;
    double chi; /* hyd = 3 (leaky): i w w_z - chi p_f = h at the surface */
} oracle_soil;

enum { ORC_UX = 0, ORC_UY, ORC_UZ, ORC_PF, ORC_SXZ, ORC_SYZ, ORC_SZZ, ORC_WZ };

/* Everything that depends on w only. */
typedef struct {
    double w;
    double complex mu, lambda, H, beta, theta;
    double rho, rho_f, alpha, M;
    int elastic;
} oracle_freq;

/* One solved (q, p, w, hydraulic) problem. States are always reported in the
 * 8-component layout (p_f = w_z = 0 for an elastic soil). */
typedef struct {
    int n;                    /* 8 Biot, 6 elastic */
    int nm;                   /* n / 2 decaying modes */
    int map[8];               /* local index -> 8-layout index */
    double q, p;
    oracle_freq f;
    double complex A[8][8];   /* physical units, 8-layout (rows/cols unused for elastic are 0) */
    double complex lam[4];    /* decaying eigenvalues (gamma = -lam) */
    double complex V[8][4];   /* physical eigenvectors, 8-layout, column m for lam[m] */
    double complex C[4][4];   /* C[m][j]: coefficient of mode m for unit input j */
    int hyd;
    double khat;              /* max(k, k_S): the wave number scale */
    double rcond;             /* reciprocal condition (1-norm) of the equilibrated BC matrix */
    double vsep;              /* smallest singular value of the normalised selected eigenvectors */
    double complex lam_all[8];/* all eigenvalues as zgeev returned them */
} oracle_sol;

static inline double orc_sgn(double w) { return w > 0 ? 1.0 : (w < 0 ? -1.0 : 0.0); }

static inline int oracle_freq_init(const oracle_soil *s, double w, oracle_freq *f)
{
    if (!(w != 0.0) || !isfinite(w) || !(s->mu > 0) || !(s->rho > 0)) return -1;
    double complex d = 1.0 - 2.0 * I * s->delta * orc_sgn(w);
    f->w = w;
    f->elastic = s->elastic;
    f->mu = s->mu * d;
    f->lambda = s->lambda * d;
    f->H = f->lambda + 2.0 * f->mu;
    f->rho = s->rho;
    if (s->elastic) {
        f->rho_f = 0.0;
        f->alpha = 0.0;
        f->M = 0.0;
        f->beta = 0.0;
        f->theta = 0.0;
    } else {
        if (!(s->M > 0) || !(s->m > 0 || s->b > 0)) return -1;
        f->rho_f = s->rho_f;
        f->alpha = s->alpha;
        f->M = s->M;
        f->beta = s->m * w * w + I * s->b * w;
        f->theta = w * w * s->rho_f / f->beta;
    }
    return 0;
}

/* The 8x8 matrix A of ds/dz = A s (rows r0..r7 of the header comment). */
static inline void oracle_matrix_f(const oracle_freq *f, double q, double p, double complex A[8][8])
{
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) A[i][j] = 0;
    const double w2 = f->w * f->w, k2 = q * q + p * p;
    const double complex mu = f->mu, la = f->lambda, H = f->H, th = f->theta;
    const double al = f->alpha, rf = f->rho_f;
    const double complex rhop = f->rho - rf * th;
    const double complex cxy = mu * q * p * (3.0 * la + 2.0 * mu) / H;
    const double complex c4 = 4.0 * mu * (la + mu) / H;
    const double complex cp = 2.0 * mu * al / H - th;
    /* r0 */ A[0][2] = -I * q; A[0][4] = 1.0 / mu;
    /* r1 */ A[1][2] = -I * p; A[1][5] = 1.0 / mu;
    /* r2 */ A[2][0] = -I * q * la / H; A[2][1] = -I * p * la / H;
             A[2][3] = al / H; A[2][6] = 1.0 / H;
    /* r3 */ A[3][2] = w2 * rf; A[3][7] = f->beta;
    /* r4 */ A[4][0] = -w2 * rhop + mu * p * p + c4 * q * q; A[4][1] = cxy;
             A[4][3] = I * q * cp; A[4][6] = -I * q * la / H;
    /* r5 */ A[5][0] = cxy; A[5][1] = -w2 * rhop + mu * q * q + c4 * p * p;
             A[5][3] = I * p * cp; A[5][6] = -I * p * la / H;
    /* r6 */ A[6][2] = -w2 * f->rho; A[6][4] = -I * q; A[6][5] = -I * p; A[6][7] = -w2 * rf;
    if (!f->elastic) {
    /* r7 */ A[7][0] = -I * q * cp; A[7][1] = -I * p * cp;
             A[7][3] = k2 / f->beta - 1.0 / f->M - al * al / H; A[7][6] = -al / H;
    } else {
        A[3][2] = A[3][7] = 0; /* p_f, w_z decoupled and unused */
    }
}

static inline int oracle_matrix(const oracle_soil *s, double q, double p, double w, double complex A[8][8])
{
    oracle_freq f;
    if (oracle_freq_init(s, w, &f)) return -1;
    oracle_matrix_f(&f, q, p, A);
    return 0;
}

/* Squared body wave numbers L^2 (fast P, slow P, S); elastic: (P, 0, S).
 * Biot P waves, from potentials u = grad phi, w = grad chi, lap -> -L^2:
 *   H M L^4 - [(H + alpha^2 M) beta + w^2 M (rho - 2 alpha rho_f)] L^2
 *       + w^2 (rho beta - w^2 rho_f^2) = 0
 * (the determinant of [L^2 (H + a^2 M) - w^2 rho, L^2 a M - w^2 rho_f;
 *                      L^2 a M - w^2 rho_f, L^2 M - beta]).
 * S: mu L^2 = w^2 (rho - rho_f theta) (w = -theta u for a rotational field). */
static inline void oracle_wavenumbers(const oracle_soil *s, double w, double complex L2[3])
{
    oracle_freq f = {0};
    L2[0] = L2[1] = L2[2] = NAN;
    if (oracle_freq_init(s, w, &f)) return;
    const double w2 = w * w;
    if (f.elastic) {
        L2[0] = w2 * f.rho / f.H;
        L2[1] = 0;
        L2[2] = w2 * f.rho / f.mu;
        return;
    }
    const double complex a = f.H * f.M;
    const double complex b = (f.H + f.alpha * f.alpha * f.M) * f.beta
                             + w2 * f.M * (f.rho - 2.0 * f.alpha * f.rho_f);
    const double complex c = w2 * (f.rho * f.beta - w2 * f.rho_f * f.rho_f);
    double complex sq = csqrt(b * b - 4.0 * a * c);
    if (creal(conj(b) * sq) < 0) sq = -sq; /* |b + sq| maximal: no cancellation */
    const double complex big = (b + sq) / (2.0 * a), small = 2.0 * c / (b + sq);
    L2[0] = small; /* fast P: small wave number */
    L2[1] = big;   /* slow P */
    L2[2] = w2 * (f.rho - f.rho_f * f.theta) / f.mu;
}

/* Wave number with Im L >= 0 (Re L >= 0 if real): for w > 0 the decaying
 * choice in e^{i L r}; for w < 0 use conj of the w > 0 result. */
static inline double complex oracle_wavenumber(double complex L2)
{
    double complex L = csqrt(L2);
    if (cimag(L) < 0 || (cimag(L) == 0 && creal(L) < 0)) L = -L;
    return L;
}

/* Orthonormal basis of the nk-dimensional null space of X (n x n, column
 * major), written to out columns: the right singular vectors of the nk
 * smallest singular values. */
static inline int orc_nullspace(int n, const double complex *X, int nk, double complex *out /* n x nk */)
{
    double complex a[64], u[1], vt[64];
    double sv[8], sup[8];
    for (int i = 0; i < n * n; i++) a[i] = X[i];
    lapack_int info = LAPACKE_zgesvd(LAPACK_COL_MAJOR, 'N', 'A', n, n, a, n, sv, u, 1, vt, n, sup);
    if (info != 0) return -1;
    /* rows n-nk .. n-1 of VT, conjugated, are the null vectors */
    for (int c = 0; c < nk; c++) {
        int r = n - nk + c;
        for (int i = 0; i < n; i++) out[i + c * n] = conj(vt[r + i * n]);
    }
    return 0;
}

static inline double orc_min_singular(int rows, int cols, const double complex *X)
{
    double complex a[64], u[1], vt[1];
    double sv[8], sup[8];
    for (int i = 0; i < rows * cols; i++) a[i] = X[i];
    if (LAPACKE_zgesvd(LAPACK_COL_MAJOR, 'N', 'N', rows, cols, a, rows, sv, u, 1, vt, 1, sup)) return 0;
    return sv[(rows < cols ? rows : cols) - 1];
}

/* Solve the boundary-value problem for (q, p, w) and a hydraulic case. */
static inline int oracle_solve(const oracle_soil *s, int hyd, double q, double p, double w, oracle_sol *o)
{
    if (hyd < 0 || hyd > 3) return -1;
    if (oracle_freq_init(s, w, &o->f)) return -1;
    o->q = q;
    o->p = p;
    o->hyd = hyd;
    const int el = s->elastic;
    const int n = el ? 6 : 8, nm = n / 2;
    static const int map_b[8] = {0, 1, 2, 3, 4, 5, 6, 7}, map_e[6] = {0, 1, 2, 4, 5, 6};
    o->n = n;
    o->nm = nm;
    for (int i = 0; i < n; i++) o->map[i] = el ? map_e[i] : map_b[i];
    oracle_matrix_f(&o->f, q, p, o->A);

    /* scaled local matrix, column major */
    double sc[8];
    const double mur = cabs(o->f.mu);
    const double khat = fmax(hypot(q, p), fabs(w) * sqrt(o->f.rho / mur)); /* max(k, k_S) */
    o->khat = khat;
    for (int i = 0; i < n; i++) {
        int g = o->map[i];
        sc[i] = (g == ORC_PF || g == ORC_SXZ || g == ORC_SYZ || g == ORC_SZZ) ? mur : 1.0 / khat;
    }
    double complex a[64], ev[8], vl[1], vr[64];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) a[i + j * n] = o->A[o->map[i]][o->map[j]] * sc[j] / sc[i];
    /* diagonal balancing on top of the physical scaling (no permutation),
     * folded into sc so that eigenvectors and the null-space repair below
     * work on the same balanced matrix */
    {
        lapack_int ilo, ihi;
        double bs[8];
        if (LAPACKE_zgebal(LAPACK_COL_MAJOR, 'S', n, a, n, &ilo, &ihi, bs)) return -1;
        for (int i = 0; i < n; i++) sc[i] *= bs[i];
    }
    double complex as[64];
    for (int i = 0; i < n * n; i++) as[i] = a[i];
    if (LAPACKE_zgeev(LAPACK_COL_MAJOR, 'N', 'V', n, a, n, ev, vl, 1, vr, n)) return -1;
    for (int i = 0; i < 8; i++) o->lam_all[i] = i < n ? ev[i] : 0;

    /* select the decaying half */
    int sel[8], ns = 0;
    double anorm = 0;
    for (int i = 0; i < n * n; i++) anorm = fmax(anorm, cabs(as[i]));
    for (int i = 0; i < n; i++) {
        double re = creal(ev[i]), tol = 1e-10 * fmax(cabs(ev[i]), 1e-3 * anorm);
        int dec = re < -tol || (fabs(re) <= tol && cimag(ev[i]) * orc_sgn(w) > 0);
        if (dec) sel[ns++] = i;
    }
    if (ns != nm) return -1;

    /* selected eigenvectors (scaled units); repair clusters of (near-)equal
     * eigenvalues by a null-space basis so that they stay independent */
    double complex vs[64];
    int done[8] = {0};
    for (int c = 0; c < nm; c++) {
        if (done[c]) continue;
        int cl[4], ncl = 0;
        for (int d = c; d < nm; d++)
            if (!done[d] && cabs(ev[sel[d]] - ev[sel[c]]) <= 1e-7 * cabs(ev[sel[c]])) cl[ncl++] = d;
        if (ncl == 1) {
            for (int i = 0; i < n; i++) vs[i + c * n] = vr[i + sel[c] * n];
        } else {
            double complex lm = 0, X[64], nb[32];
            for (int t = 0; t < ncl; t++) lm += ev[sel[cl[t]]];
            lm /= ncl;
            for (int i = 0; i < n * n; i++) X[i] = as[i];
            for (int i = 0; i < n; i++) X[i + i * n] -= lm;
            if (orc_nullspace(n, X, ncl, nb)) return -1;
            for (int t = 0; t < ncl; t++) {
                ev[sel[cl[t]]] = lm;
                for (int i = 0; i < n; i++) vs[i + cl[t] * n] = nb[i + t * n];
            }
        }
        for (int t = 0; t < ncl; t++) done[cl[t]] = 1;
    }
    for (int c = 0; c < nm; c++) {
        double nr = 0;
        for (int i = 0; i < n; i++) nr += creal(vs[i + c * n] * conj(vs[i + c * n]));
        nr = sqrt(nr);
        for (int i = 0; i < n; i++) vs[i + c * n] /= nr;
    }
    o->vsep = orc_min_singular(n, nm, vs);

    /* boundary-condition matrix (scaled units) and right-hand sides */
    int lsxz = el ? 3 : 4, lsyz = el ? 4 : 5, lszz = el ? 5 : 6, lpf = 3, lwz = 7;
    double complex B[16], R[16];
    for (int c = 0; c < nm; c++) {
        double complex lm = ev[sel[c]];
        B[0 + c * nm] = vs[lsxz + c * n];
        B[1 + c * nm] = vs[lsyz + c * n];
        B[2 + c * nm] = vs[lszz + c * n];
        if (!el) /* leaky: in physical units, i w w_z - chi p_f */
            B[3 + c * nm] = hyd == 0 ? vs[lpf + c * n] : hyd == 1 ? vs[lwz + c * n]
                          : hyd == 3 ? I * w * vs[lwz + c * n] * sc[lwz] - s->chi * vs[lpf + c * n] * sc[lpf]
                                     : lm * vs[lpf + c * n];
    }
    /* inputs: columns t_x, t_y, t_z (and h) */
    const int nin = el ? 3 : 4;
    for (int r = 0; r < nm; r++)
        for (int j = 0; j < nin; j++) R[r + j * nm] = 0;
    R[0 + 0 * nm] = -1.0 / sc[lsxz];
    R[1 + 1 * nm] = -1.0 / sc[lsyz];
    R[2 + 2 * nm] = -1.0 / sc[lszz];
    if (!el) R[3 + 3 * nm] = hyd == 3 ? 1.0 : 1.0 / (hyd == 1 ? sc[lwz] : sc[lpf]);
    for (int r = 0; r < nm; r++) { /* row equilibration */
        double mx = 0;
        for (int c = 0; c < nm; c++) mx = fmax(mx, cabs(B[r + c * nm]));
        if (!(mx > 0)) return -1;
        for (int c = 0; c < nm; c++) B[r + c * nm] /= mx;
        for (int j = 0; j < nin; j++) R[r + j * nm] /= mx;
    }
    double bnorm = 0;
    for (int c = 0; c < nm; c++) {
        double cs = 0;
        for (int r = 0; r < nm; r++) cs += cabs(B[r + c * nm]);
        bnorm = fmax(bnorm, cs);
    }
    lapack_int ipiv[4];
    if (LAPACKE_zgetrf(LAPACK_COL_MAJOR, nm, nm, B, nm, ipiv)) return -1;
    if (LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', nm, B, nm, bnorm, &o->rcond)) return -1;
    if (LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', nm, nin, B, nm, ipiv, R, nm)) return -1;

    for (int c = 0; c < 4; c++) {
        o->lam[c] = c < nm ? ev[sel[c]] : 0;
        for (int i = 0; i < 8; i++) o->V[i][c] = 0;
        for (int j = 0; j < 4; j++) o->C[c][j] = (c < nm && j < nin) ? R[c + j * nm] : 0;
    }
    for (int c = 0; c < nm; c++)
        for (int i = 0; i < n; i++) o->V[o->map[i]][c] = vs[i + c * n] * sc[i];
    return 0;
}

/* State S[i][j] (8-layout component i, unit input j) at depth z, and if dS
 * is not NULL its z derivative computed from the modes (sum c lam v e^{lam z}). */
static inline void oracle_state(const oracle_sol *o, double z, double complex S[8][4], double complex dS[8][4])
{
    double complex e[4];
    for (int c = 0; c < 4; c++) e[c] = c < o->nm ? cexp(o->lam[c] * z) : 0;
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 4; j++) {
            double complex v = 0, dv = 0;
            for (int c = 0; c < o->nm; c++) {
                double complex t = o->V[i][c] * e[c] * o->C[c][j];
                v += t;
                dv += o->lam[c] * t;
            }
            S[i][j] = v;
            if (dS) dS[i][j] = dv;
        }
}

/* Natural scales for comparisons: rs[i] multiplies state component i (u and
 * w_z by khat, p_f and stresses by 1/|mu|), cs[j] multiplies input column j
 * (tractions by |mu|; h by |mu| permeable, 1/khat impermeable, |mu| khat
 * dpdz), so that rs[i] S[i][j] cs[j] is dimensionless and of order one. */
static inline void oracle_scales(const oracle_sol *o, double rs[8], double cs[4])
{
    const double mur = cabs(o->f.mu), kh = o->khat;
    for (int i = 0; i < 8; i++)
        rs[i] = (i == ORC_PF || i == ORC_SXZ || i == ORC_SYZ || i == ORC_SZZ) ? 1.0 / mur : kh;
    cs[0] = cs[1] = cs[2] = mur;
    cs[3] = o->hyd == 0 ? mur : o->hyd == 1 ? 1.0 / kh : mur * kh;
}

/* G[i][j], i in {u_x, u_y, u_z, p_f}, j in {t_x, t_y, t_z, h} at depth z >= 0.
 * hydraulic: 0 permeable, 1 impermeable (w_z = h), 2 dp_f/dz = h. */
static inline int oracle_green(const oracle_soil *s, int hydraulic, double q, double p, double w, double z,
                        double complex G[4][4])
{
    oracle_sol o;
    double complex S[8][4];
    if (oracle_solve(s, hydraulic, q, p, w, &o)) return -1;
    oracle_state(&o, z, S, (double complex (*)[4])0);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) G[i][j] = S[i][j];
    return 0;
}

#endif
