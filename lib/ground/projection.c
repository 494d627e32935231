/* Projection of the half-space transfer functions onto the footprint modes.
 *
 * With s = sin(p a), sigma_m = (-1)^m, D_m = p^2 - p_m^2 the mode transforms are
 *   f_m(p) = sigma_m 2 p s / D_m,   g_m(p) = -i sigma_m 2 p_m s / D_m,
 * regular at p = p_m because p_m a = m pi. Every integrand of the compliance is
 * even in p, and products 1/(D_m D_m') split by partial fractions, so the
 * 3M x 3M matrix needs only O(M) one-dimensional integrals per component:
 *   J0(m) = 1/pi int_0^inf G s^2 / D_m dp,   J1(m) = 1/pi int_0^inf G p s^2 / D_m dp,
 *   K0(m) = 1/pi int_0^inf G s^2 / D_m^2 dp, K1(m) = 1/pi int_0^inf G p s^2 / D_m^2 dp
 * (J1, K1 for the components odd in p). The sums over quadrature nodes are
 * real-by-complex matrix products. */
#include "projection.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cblas.h>

/* 8-point Gauss-Legendre on [-1, 1]. */
static const double gl_x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                               -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                               0.7966664774136267,  0.9602898564975363};
static const double gl_w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                               0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};

static int push_node(pv_quad *Q, double p, double w)
{
    if (Q->n == Q->cap) {
        size_t cap = Q->cap ? 2 * Q->cap : 1024;
        double *np = realloc(Q->p, cap * sizeof *np);
        if (!np) return -1;
        Q->p = np;
        double *nw = realloc(Q->w, cap * sizeof *nw);
        if (!nw) return -1;
        Q->w = nw;
        Q->cap = cap;
    }
    Q->p[Q->n] = p;
    Q->w[Q->n] = w;
    Q->n++;
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

void pv_quad_free(pv_quad *Q)
{
    free(Q->p);
    free(Q->w);
    memset(Q, 0, sizeof *Q);
}

int pv_quad_build(pv_quad *Q, const pv_ground_freq *hf, double q, double ymax, const pv_proj_opts *o,
                  pv_err *err)
{
    memset(Q, 0, sizeof *Q);
    int level = o->accuracy < 1 ? 2 : o->accuracy > 4 ? 4 : o->accuracy;
    double a = o->a;
    double pM = (o->M - 1) * M_PI / a;
    /* the kernel's own wave numbers: fast P, S and (approximately) Rayleigh,
     * of every medium of a layered site (its surface waves lie among them) */
    double complex kc[3 * PV_GROUND_MEDIA_MAX];
    int nk = 0;
    for (int i = 0; i < pv_ground_media(hf); i++) {
        const pv_medium *m = pv_ground_medium(hf, i);
        kc[nk++] = csqrt(m->L2[0]);
        kc[nk++] = csqrt(m->L2[2]);
        double nu = creal(m->lambda) / (2.0 * creal(m->lambda + m->mu));
        kc[nk] = pv_rayleigh_from_s(kc[nk - 1], nu);
        nk++;
    }
    double kmax = 0;
    for (int i = 0; i < nk; i++) kmax = fmax(kmax, fabs(creal(kc[i])));
    double P = o->pmax > 0 ? o->pmax
                           : (4.0 * (1 << level)) * fmax(fmax(pM, 4.0 / a), fmax(kmax, fabs(q)));
    Q->P = P;
    double h0 = M_PI / fmax(a, ymax) / level;

    /* breakpoints: uniform plus geometric grading towards each p where
     * sqrt(k_c^2 - q^2) is nearest the real axis */
    size_t nb = 0, capb = (size_t)(P / h0) + 256;
    double *bp = malloc(capb * sizeof *bp);
    if (!bp) return pv_fail(err, PV_ERR_RUNTIME, "out of memory building quadrature");
    bp[nb++] = 0.0;
    bp[nb++] = P;
    for (int i = 0; i < nk; i++) {
        double complex ps = csqrt(kc[i] * kc[i] - q * q);
        double c = fabs(creal(ps)), l = fmax(fabs(cimag(ps)), 1e-6 * cabs(kc[i]));
        if (c >= P) continue;
        for (double d = l; d < 4 * h0 && nb + 2 < capb; d *= 2.0) {
            if (c - d > 0) bp[nb++] = c - d;
            if (c + d < P) bp[nb++] = c + d;
        }
        if (nb + 1 < capb) bp[nb++] = c;
    }
    qsort(bp, nb, sizeof *bp, cmp_double);
    for (size_t i = 0; i + 1 < nb; i++) {
        double lo = bp[i], hi = bp[i + 1];
        if (hi - lo <= 1e-14 * P) continue;
        int np = (int)ceil((hi - lo) / h0);
        double h = (hi - lo) / np;
        for (int k = 0; k < np; k++) {
            double c = lo + (k + 0.5) * h;
            for (int g = 0; g < 8; g++)
                if (push_node(Q, c + 0.5 * h * gl_x[g], 0.5 * h * gl_w[g])) {
                    free(bp);
                    return pv_fail(err, PV_ERR_RUNTIME, "out of memory building quadrature");
                }
        }
    }
    free(bp);
    return 0;
}

/* Components of G used by the compliance, and whether each is odd in p. */
enum { C_XX, C_YY, C_ZZ, C_XZ, C_ZX, C_XY, C_YZ, C_ZY, NCOMP };
static const int comp_i[NCOMP] = {PV_UX, PV_UY, PV_UZ, PV_UX, PV_UZ, PV_UX, PV_UY, PV_UZ};
static const int comp_j[NCOMP] = {PV_TX, PV_TY, PV_TZ, PV_TZ, PV_TX, PV_TY, PV_TZ, PV_TY};
static const int comp_odd[NCOMP] = {0, 0, 0, 0, 0, 1, 1, 1};
/* far-field decay exponent of each component for p >> |q| (G ~ p^-nu) */
static const int comp_nu[NCOMP] = {1, 1, 1, 2, 2, 2, 1, 1};

/* Index of traction/displacement component c (0 x, 1 y, 2 z) and mode m. */
static inline size_t idx(int M, int c, int m) { return (size_t)c * M + m; }

/* Node chunk of the projection sums: keeps the weight matrices in cache. */
#define CHUNK 512

int pv_project_compliance(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                          const pv_quad *Q, const pv_proj_opts *o, double complex *Cout, pv_err *err)
{
    return pv_project_compliance_keep(hf, nhyd, hyd, q, Q, o, Cout, NULL, NULL, err);
}

/* The footprint's components split by parity: even ones need J0, K0; odd ones J1, K1. */
enum { NE = 5, NO = 3 };
static const int even_c[NE] = {C_XX, C_YY, C_ZZ, C_XZ, C_ZX}, odd_c[NO] = {C_XY, C_YZ, C_ZY};

/* The compliance's modal integrals per mode (rows) and (case, component)
 * column: J0 = int G s^2/D, K0 = int G s^2/D^2 for the even components,
 * J1, K1 the same with p for the odd ones (D = p^2 - p_m^2, s = sin(p a)). */
typedef struct {
    int M, ce, co; /* modes; complex columns, even and odd */
    double complex *J0, *K0, *J1, *K1;
} modal_sums;

/* One chunk of nodes: G by parity, the weights per mode (s^2/D, s^2/D^2,
 * p s^2/D, p s^2/D^2), the nodes and their s^2-weights. */
typedef struct {
    double complex *Ge, *Go, (*Gf)[4][4];
    double *W, *W0, *W2, *W0p, *W2p;
    double pt[CHUNK], ws2[CHUNK];
} chunk_space;

static void sums_free(modal_sums *S, chunk_space *c)
{
    free(S->J0); free(S->K0); free(S->J1); free(S->K1);
    free(c->Ge); free(c->Go); free(c->W); free(c->Gf);
}

static int sums_alloc(modal_sums *S, chunk_space *c, int M, int nhyd)
{
    S->M = M;
    S->ce = NE * nhyd;
    S->co = NO * nhyd;
    c->Ge = malloc((size_t)CHUNK * S->ce * sizeof *c->Ge);
    c->Go = malloc((size_t)CHUNK * S->co * sizeof *c->Go);
    c->W = malloc((size_t)4 * M * CHUNK * sizeof *c->W);
    S->J0 = calloc((size_t)M * S->ce, sizeof *S->J0), S->K0 = calloc((size_t)M * S->ce, sizeof *S->K0);
    S->J1 = calloc((size_t)M * S->co, sizeof *S->J1), S->K1 = calloc((size_t)M * S->co, sizeof *S->K1);
    c->Gf = malloc((size_t)nhyd * sizeof *c->Gf);
    if (!c->Ge || !c->Go || !c->W || !S->J0 || !S->K0 || !S->J1 || !S->K1 || !c->Gf) {
        sums_free(S, c);
        return -1;
    }
    c->W0 = c->W, c->W2 = c->W + (size_t)M * CHUNK, c->W0p = c->W + 2 * (size_t)M * CHUNK,
    c->W2p = c->W + 3 * (size_t)M * CHUNK;
    return 0;
}

/* G at the chunk's nb nodes from n0 (kept in Gkeep, with the flux in
 * Fhkeep, when asked), split by parity, and the nodes' s^2-weights. */
static void chunk_green(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q, const pv_quad *Q,
                        double a, size_t n0, int nb, chunk_space *c, int ce, int co,
                        double complex (*Gkeep)[4][4], double complex *Fhkeep)
{
    for (int t = 0; t < nb; t++) {
        double p = Q->p[n0 + t], s = sin(p * a);
        c->pt[t] = p;
        c->ws2[t] = Q->w[n0 + t] / M_PI * s * s;
        if (Fhkeep) pv_green_cases_flux(hf, nhyd, hyd, q, p, c->Gf, Fhkeep + (n0 + t) * (size_t)nhyd);
        else pv_green_cases(hf, nhyd, hyd, q, p, 0.0, c->Gf);
        if (Gkeep) memcpy(Gkeep[(n0 + t) * (size_t)nhyd], c->Gf, (size_t)nhyd * sizeof *c->Gf);
        for (int h = 0; h < nhyd; h++) {
            for (int k = 0; k < NE; k++)
                c->Ge[(size_t)t * ce + h * NE + k] = c->Gf[h][comp_i[even_c[k]]][comp_j[even_c[k]]];
            for (int k = 0; k < NO; k++)
                c->Go[(size_t)t * co + h * NO + k] = c->Gf[h][comp_i[odd_c[k]]][comp_j[odd_c[k]]];
        }
    }
}

/* The chunk's weights, mode by mode over contiguous nodes (vectorisable). */
static void chunk_weights(int M, double a, const pv_quad *Q, size_t n0, int nb, chunk_space *c)
{
    const double *pt = c->pt, *ws2 = c->ws2;
    for (int m = 0; m < M; m++) {
        double A = (m * M_PI / a) * (m * M_PI / a);
        double *w0 = c->W0 + (size_t)m * CHUNK, *w2 = c->W2 + (size_t)m * CHUNK;
        double *w0p = c->W0p + (size_t)m * CHUNK, *w2p = c->W2p + (size_t)m * CHUNK;
        for (int t = 0; t < nb; t++) {
            double id = 1.0 / (pt[t] * pt[t] - A);
            w0[t] = ws2[t] * id;
            w2[t] = w0[t] * id;
            w0p[t] = w0[t] * pt[t];
            w2p[t] = w2[t] * pt[t];
        }
        /* a node exactly on p = p_m: s^2/D -> 0 (m >= 1) or a^2 (m = 0), s^2/D^2 -> a^2/(4A) */
        for (int t = 0; t < nb; t++) {
            double D = pt[t] * pt[t] - A;
            if (fabs(D) < 1e-12 * (A + 1.0)) {
                double w = Q->w[n0 + t] / M_PI;
                w0[t] = w * (m == 0 ? a * a : 0.0);
                w2[t] = w * (m == 0 ? 0.0 : a * a / (4.0 * A));
                w0p[t] = w0[t] * pt[t];
                w2p[t] = w2[t] * pt[t];
            }
        }
    }
}

/* J (M x 2c) += W (M x nb) G (nb x 2c), complex G read as pairs of reals */
static void chunk_accumulate(modal_sums *S, const chunk_space *c, int nb)
{
    int M = S->M, ce = S->ce, co = S->co;
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, M, 2 * ce, nb, 1.0, c->W0, CHUNK,
                (const double *)c->Ge, 2 * ce, 1.0, (double *)S->J0, 2 * ce);
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, M, 2 * ce, nb, 1.0, c->W2, CHUNK,
                (const double *)c->Ge, 2 * ce, 1.0, (double *)S->K0, 2 * ce);
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, M, 2 * co, nb, 1.0, c->W0p, CHUNK,
                (const double *)c->Go, 2 * co, 1.0, (double *)S->J1, 2 * co);
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, M, 2 * co, nb, 1.0, c->W2p, CHUNK,
                (const double *)c->Go, 2 * co, 1.0, (double *)S->K1, 2 * co);
}

/* The tail beyond P: G ~ G(P) (P/p)^nu, s^2 ~ 1/2 on average (Gf at P). */
static void add_tail(modal_sums *S, int nhyd, double a, double P, const double complex (*Gf)[4][4])
{
    int ce = S->ce, co = S->co;
    for (int h = 0; h < nhyd; h++)
        for (int m = 0; m < S->M; m++) {
            double A = (m * M_PI / a) * (m * M_PI / a);
            for (int c = 0; c < NE; c++) {
                double nu = comp_nu[even_c[c]];
                double complex gP = Gf[h][comp_i[even_c[c]]][comp_j[even_c[c]]] / (2.0 * M_PI);
                S->J0[(size_t)m * ce + h * NE + c] += gP * (1.0 / ((nu + 1) * P) + A / ((nu + 3) * P * P * P));
                S->K0[(size_t)m * ce + h * NE + c] += gP * (1.0 / ((nu + 3) * P * P * P) + 2 * A / ((nu + 5) * pow(P, 5)));
            }
            for (int c = 0; c < NO; c++) {
                double nu = comp_nu[odd_c[c]];
                double complex gP = Gf[h][comp_i[odd_c[c]]][comp_j[odd_c[c]]] / (2.0 * M_PI);
                S->J1[(size_t)m * co + h * NO + c] += gP * (1.0 / nu + A / ((nu + 2) * P * P));
                S->K1[(size_t)m * co + h * NO + c] += gP * (1.0 / ((nu + 2) * P * P) + 2 * A / ((nu + 4) * P * P * P * P));
            }
        }
}

/* Component c's blocks of case h's compliance C (NN x NN) from its integrals. */
static void component_blocks(const modal_sums *S, int h, int c, double a, size_t NN, double complex *C)
{
    const int M = S->M;
    int ci = comp_i[c], cj = comp_j[c]; /* output (i, m'), input (j, m) */
    int yo = ci == PV_UY, yi = cj == PV_TY, odd = comp_odd[c];
    int col = 0;
    for (int t = 0; t < (odd ? NO : NE); t++)
        if ((odd ? odd_c[t] : even_c[t]) == c) col = t;
    const double complex *Jc = odd ? S->J1 : S->J0, *Kc = odd ? S->K1 : S->K0;
    size_t stride = odd ? (size_t)S->co : (size_t)S->ce, off = (size_t)h * (odd ? NO : NE) + col;
#define JJ(m) Jc[(size_t)(m) * stride + off]
#define KK(m) Kc[(size_t)(m) * stride + off]
    for (int mo = 0; mo < M; mo++)
        for (int mi = 0; mi < M; mi++) {
            if ((yo && mo == 0) || (yi && mi == 0)) continue;
            double po = mo * M_PI / a, pi_ = mi * M_PI / a;
            double Ao = po * po, Ai = pi_ * pi_;
            double sg = ((mo + mi) & 1) ? -4.0 : 4.0;
            double complex v;
            if (mo == mi) {
                if (!yo && !yi) v = JJ(mi) + Ai * KK(mi);
                else if (yo && yi) v = Ai * KK(mi);
                else if (yo) v = I * po * KK(mi);
                else v = -I * pi_ * KK(mi);
            } else {
                double dA = Ai - Ao;
                if (!yo && !yi) v = (Ai * JJ(mi) - Ao * JJ(mo)) / dA;
                else if (yo && yi) v = po * pi_ * (JJ(mi) - JJ(mo)) / dA;
                else if (yo) v = I * po * (JJ(mi) - JJ(mo)) / dA;
                else v = -I * pi_ * (JJ(mi) - JJ(mo)) / dA;
            }
            C[idx(M, ci, mo) * NN + idx(M, cj, mi)] = sg * v;
        }
    /* G_yx = G_xy: the (y, x) block from the xy integrals */
    if (c == C_XY)
        for (int mo = 1; mo < M; mo++)
            for (int mi = 0; mi < M; mi++) {
                double po = mo * M_PI / a, pi_ = mi * M_PI / a;
                double sg = ((mo + mi) & 1) ? -4.0 : 4.0;
                double complex v = mo == mi ? I * po * KK(mi) : I * po * (JJ(mi) - JJ(mo)) / (pi_ * pi_ - po * po);
                C[idx(M, 1, mo) * NN + idx(M, 0, mi)] = sg * v;
            }
#undef JJ
#undef KK
}

int pv_project_compliance_keep(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                               const pv_quad *Q, const pv_proj_opts *o, double complex *Cout,
                               double complex (*Gkeep)[4][4], double complex *Fhkeep, pv_err *err)
{
    const int M = o->M;
    const size_t N = Q->n, NN = pv_proj_size(M);
    modal_sums S;
    chunk_space c;
    if (sums_alloc(&S, &c, M, nhyd))
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory in the projection (N=%zu, M=%d)", N, M);
    for (size_t n0 = 0; n0 < N; n0 += CHUNK) {
        int nb = (int)(N - n0 < CHUNK ? N - n0 : CHUNK);
        chunk_green(hf, nhyd, hyd, q, Q, o->a, n0, nb, &c, S.ce, S.co, Gkeep, Fhkeep);
        chunk_weights(M, o->a, Q, n0, nb, &c);
        chunk_accumulate(&S, &c, nb);
    }
    pv_green_cases(hf, nhyd, hyd, q, Q->P, 0.0, c.Gf);
    add_tail(&S, nhyd, o->a, Q->P, (const double complex(*)[4][4])c.Gf);
    for (int h = 0; h < nhyd; h++) {
        double complex *C = Cout + (size_t)h * NN * NN;
        memset(C, 0, NN * NN * sizeof *C);
        for (int k = 0; k < NCOMP; k++) component_blocks(&S, h, k, o->a, NN, C);
    }
    sums_free(&S, &c);
    return 0;
}

/* Receiver r integrates G(q, p, z_r) phi_jm(p) e^{i p y_r}; its own panels
 * follow the oscillation of e^{i p y_r} and stop where exp(-p z_r) has decayed
 * below 1e-13 (a depth receiver needs far fewer nodes than the footprint). */
int pv_receiver_quad(const pv_ground_freq *hf, double q, const pv_quad *Q, const pv_proj_opts *o,
                     const pv_receiver *r, pv_quad *Qr, pv_err *err)
{
    pv_proj_opts ro = *o;
    ro.pmax = Q->P;
    if (r->z > 0) ro.pmax = fmin(Q->P, fmax(30.0 / r->z, 2.0 / o->a));
    if (ro.pmax < Q->P || fabs(r->y) > o->a) return pv_quad_build(Qr, hf, q, fabs(r->y), &ro, err);
    return 1; /* the footprint nodes serve */
}

int pv_project_receivers(const pv_ground_freq *hf, pv_hydraulic hyd, double q, const pv_quad *Q,
                         const pv_proj_opts *o, size_t nr, const pv_receiver *rc,
                         double complex *R, pv_err *err)
{
    return pv_project_receivers_cases(hf, 1, &hyd, q, Q, o, nr, rc, NULL, R, err);
}

/* Per node t of a chunk: A[t][i][j][re, im] = w cos|i sin(p y) G_ij for
 * j in (x, z) (16 reals) and for j = y (8 reals); F[t][m] = f_m(p),
 * Gm[t][m] = i g_m(p) (real). The sums over nodes are then two real matrix
 * products per case, R_ij(m) = sum_t A[t][i][j] F[t][m] (likewise for y). */
int pv_project_receivers_cases(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                               const pv_quad *Q, const pv_proj_opts *o, size_t nr,
                               const pv_receiver *rc, const double complex (*Gkeep)[4][4],
                               double complex *R, pv_err *err)
{
    return pv_project_receivers_pressure(hf, nhyd, hyd, q, Q, NULL, o, nr, rc, Gkeep, NULL, R, err);
}

/* The receiver projection's work space, one chunk of nodes: the mode
 * functions f_m, g_m per node, G times the weight and the phase per case
 * (x, z columns and y apart), the products per chunk, and per node. */
typedef struct {
    double *F, *Gm, *Axz, *Ay, *Oxz, *Oy, *phi;
    double complex (*Gc)[4][4];
} recv_space;

static void recv_free(recv_space *ws)
{
    free(ws->F); free(ws->Gm); free(ws->Axz); free(ws->Ay); free(ws->Oxz); free(ws->Oy);
    free(ws->Gc); free(ws->phi);
}

static int recv_alloc(recv_space *ws, int M, int nhyd, int K)
{
    ws->F = malloc((size_t)CHUNK * M * sizeof *ws->F), ws->Gm = malloc((size_t)CHUNK * M * sizeof *ws->Gm);
    ws->Axz = malloc((size_t)nhyd * CHUNK * 16 * sizeof *ws->Axz);
    ws->Ay = malloc((size_t)nhyd * CHUNK * 8 * sizeof *ws->Ay);
    ws->Oxz = malloc((size_t)16 * M * sizeof *ws->Oxz), ws->Oy = malloc((size_t)8 * M * sizeof *ws->Oy);
    ws->Gc = malloc((size_t)nhyd * sizeof *ws->Gc);
    ws->phi = malloc((size_t)K * sizeof *ws->phi);
    if (ws->F && ws->Gm && ws->Axz && ws->Ay && ws->Oxz && ws->Oy && ws->Gc && ws->phi) return 0;
    recv_free(ws);
    return -1;
}

/* G_ij phi_jm is odd in p exactly when i = y (for every j): even parts pair
 * with cos(p y), odd parts with i sin(p y); node t's rows of every case. */
static void node_rows(int nhyd, const double complex (*G)[4][4], double w, double cy, double sy, int t,
                      recv_space *ws)
{
    for (int h = 0; h < nhyd; h++) {
        double *axz = ws->Axz + ((size_t)h * CHUNK + t) * 16, *ay = ws->Ay + ((size_t)h * CHUNK + t) * 8;
        for (int i = 0; i < 4; i++) {
            double complex wt = w * (i == PV_UY ? I * sy : cy);
            double complex vx = wt * G[h][i][PV_TX], vz = wt * G[h][i][PV_TZ];
            double complex vy = wt * G[h][i][PV_TY];
            axz[4 * i + 0] = creal(vx);
            axz[4 * i + 1] = cimag(vx);
            axz[4 * i + 2] = creal(vz);
            axz[4 * i + 3] = cimag(vz);
            ay[2 * i + 0] = creal(vy);
            ay[2 * i + 1] = cimag(vy);
        }
    }
}

/* The chunk's sums into receiver r's functions of every case. */
static void chunk_receivers(int nhyd, int M, size_t NN, size_t nr, size_t r, int nb, recv_space *ws,
                            double complex *R)
{
    for (int h = 0; h < nhyd; h++) {
        cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, 16, M, nb, 1.0, ws->Axz + (size_t)h * CHUNK * 16, 16,
                    ws->F, M, 0.0, ws->Oxz, M);
        cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, 8, M, nb, 1.0, ws->Ay + (size_t)h * CHUNK * 8, 8,
                    ws->Gm, M, 0.0, ws->Oy, M);
        double complex *Rr = R + ((size_t)h * nr + r) * 4 * NN;
        const double *Oxz = ws->Oxz, *Oy = ws->Oy;
        for (int i = 0; i < 4; i++)
            for (int m = 0; m < M; m++) {
                Rr[i * NN + idx(M, 0, m)] += Oxz[(4 * i + 0) * M + m] + I * Oxz[(4 * i + 1) * M + m];
                Rr[i * NN + idx(M, 2, m)] += Oxz[(4 * i + 2) * M + m] + I * Oxz[(4 * i + 3) * M + m];
                /* times g_m = -i (i g_m) */
                if (m > 0) Rr[i * NN + idx(M, 1, m)] += -I * (Oy[(2 * i) * M + m] + I * Oy[(2 * i + 1) * M + m]);
            }
    }
}

/* Receiver r on its nodes Qr (G from the compliance's Gkeep where kept). */
static void project_receiver(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                             const pv_quad *Qr, const double complex (*Gkeep)[4][4], const pv_proj_opts *o,
                             size_t nr, size_t r, const pv_receiver *rc, const pv_receivers_pressure *rp,
                             recv_space *ws, double complex *R)
{
    const int M = o->M;
    const double a = o->a, y = rc->y, z = rc->z;
    for (size_t n0 = 0; n0 < Qr->n; n0 += CHUNK) {
        int nb = (int)(Qr->n - n0 < CHUNK ? Qr->n - n0 : CHUNK);
        for (int t = 0; t < nb; t++) {
            size_t n = n0 + (size_t)t;
            double p = Qr->p[n];
            const double complex (*G)[4][4] = (const double complex(*)[4][4])ws->Gc;
            if (Gkeep) G = Gkeep + n * (size_t)nhyd; /* the compliance's own G */
            else pv_green_cases(hf, nhyd, hyd, q, p, z, ws->Gc);
            double w = Qr->w[n] / M_PI, cy = cos(p * y), sy = sin(p * y);
            pv_mode_transforms(M, a, p, ws->F + (size_t)t * M, ws->Gm + (size_t)t * M); /* f_m, i g_m */
            if (rp) { /* the pressure functions: even, like f_m */
                pv_pressure_transforms(rp->K, a, p, ws->phi);
                double complex *Rr = rp->Rp + r * 4 * (size_t)rp->K;
                for (int i = 0; i < 4; i++) {
                    double complex wt = w * (i == PV_UY ? I * sy : cy) * G[rp->base][i][PV_TH];
                    for (int k = 0; k < rp->K; k++) Rr[i * rp->K + k] += wt * ws->phi[k];
                }
            }
            node_rows(nhyd, G, w, cy, sy, t, ws);
        }
        chunk_receivers(nhyd, M, pv_proj_size(M), nr, r, nb, ws, R);
    }
}

int pv_project_receivers_pressure(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                                  const pv_quad *Q, const pv_quad *const *rq, const pv_proj_opts *o, size_t nr,
                                  const pv_receiver *rc, const double complex (*Gkeep)[4][4],
                                  const pv_receivers_pressure *rp, double complex *R, pv_err *err)
{
    const size_t NN = pv_proj_size(o->M);
    recv_space ws;
    if (recv_alloc(&ws, o->M, nhyd, rp ? rp->K : 1))
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory in the receiver projection");
    memset(R, 0, (size_t)nhyd * nr * 4 * NN * sizeof *R);
    if (rp) memset(rp->Rp, 0, nr * 4 * (size_t)rp->K * sizeof *rp->Rp);
    int rc_out = 0;
    for (size_t r = 0; r < nr; r++) {
        pv_quad Qown;
        const pv_quad *given = rq ? rq[r] : NULL;
        int shared = given ? 1 : pv_receiver_quad(hf, q, Q, o, &rc[r], &Qown, err); /* 1: nothing to free */
        if (shared < 0) {
            rc_out = -1;
            break;
        }
        const pv_quad *Qr = given ? given : shared ? Q : &Qown;
        int kept = Qr == Q && Gkeep && pv_receiver_on_footprint(&rc[r], o->a);
        project_receiver(hf, nhyd, hyd, q, Qr, kept ? Gkeep : NULL, o, nr, r, &rc[r], rp, &ws, R);
        if (!shared) pv_quad_free(&Qown);
    }
    recv_free(&ws);
    return rc_out;
}
