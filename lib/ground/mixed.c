/* The mixed surface's pressure functions, the blocks of its extended ground
 * system and their condensation (mixed.h; docs/THEORY.md, "The mixed surface").
 *
 * Every integrand is even in p (the pressure functions are even in y, like
 * the x and z modes), so (1/2pi) int over the real line is (1/pi) int_0^inf,
 * on the footprint's own nodes. Beyond their range P the flux-pressure block
 * decays only as p^-2 (F ~ -k/beta grows like p, phi^2 ~ p^-3); its tail
 * takes F ~ F(P) p / P against the closed form
 *   (1/pi) int_0^inf p phi_k phi_k' dp = delta_kk' pi (2k + 1) / 2
 * (Weber-Schafheitlin: the basis diagonalises the leading operator), minus
 * the same integrand summed on the nodes. The other blocks decay as p^-5/2
 * or faster and need no tail. */
#include "mixed.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cblas.h>
#include <lapacke.h>

int pv_mixed_blocks_new(pv_mixed_blocks *B, int M, int K, size_t nr, pv_err *err)
{
    memset(B, 0, sizeof *B);
    if (K < 1 || K > PV_PFUN_MAX)
        return pv_fail(err, PV_ERR_USAGE, "the mixed surface needs 1 to %d pressure functions (got %d)",
                       PV_PFUN_MAX, K);
    B->K = K;
    B->N = pv_proj_size(M);
    B->nr = nr;
    B->Ctp = calloc(B->N * K, sizeof *B->Ctp);
    B->Cft = calloc(B->N * K, sizeof *B->Cft);
    B->Cfp = calloc((size_t)K * K, sizeof *B->Cfp);
    B->Rp = calloc(nr * 4 * K + 1, sizeof *B->Rp);
    if (!B->Ctp || !B->Cft || !B->Cfp || !B->Rp) {
        pv_mixed_blocks_free(B);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory for the mixed surface's blocks");
    }
    return 0;
}

void pv_mixed_blocks_free(pv_mixed_blocks *B)
{
    free(B->Ctp);
    free(B->Cft);
    free(B->Cfp);
    free(B->Rp);
    memset(B, 0, sizeof *B);
}

/* Per chunk of nodes the mixed surface's sums are real matrix products (as
 * in projection.c), with the node weight w folded into E:
 *   Of (M x 4K) = f^T  [w phi_k (G_xh, G_zh)]   (x and z modes)
 *   Og (M x 2K) = ig^T [w phi_k i G_yh]         (y modes)
 *   Oh (K x 3K) = phi^T [w phi_k (F_h, p)]      (flux-pressure block, tail sum)
 * The flux-per-traction block needs no sums of its own: by reciprocity
 * F_x = -i w G_xh, F_y = -i w G_yh, F_z = i w G_zh at every (q, p). */
enum { CH = 256 };
typedef struct {
    int M, K, nf, ng, nh;
    double *fT, *gT, *pT, *Ef, *Eg, *Eh; /* one chunk: the transforms, the weighted G */
    double *Of, *Og, *Oh;                /* the sums */
} mixed_sums;

static void mixed_sums_free(mixed_sums *S)
{
    free(S->fT); free(S->gT); free(S->pT); free(S->Ef); free(S->Eg); free(S->Eh);
    free(S->Of); free(S->Og); free(S->Oh);
}

static int mixed_sums_alloc(mixed_sums *S, int M, int K)
{
    S->M = M, S->K = K, S->nf = 4 * K, S->ng = 2 * K, S->nh = 3 * K;
    S->fT = malloc((size_t)CH * M * sizeof *S->fT), S->gT = malloc((size_t)CH * M * sizeof *S->gT);
    S->pT = malloc((size_t)CH * K * sizeof *S->pT);
    S->Ef = malloc((size_t)CH * S->nf * sizeof *S->Ef), S->Eg = malloc((size_t)CH * S->ng * sizeof *S->Eg);
    S->Eh = malloc((size_t)CH * S->nh * sizeof *S->Eh);
    S->Of = calloc((size_t)M * S->nf, sizeof *S->Of), S->Og = calloc((size_t)M * S->ng, sizeof *S->Og);
    S->Oh = calloc((size_t)K * S->nh, sizeof *S->Oh);
    if (S->fT && S->gT && S->pT && S->Ef && S->Eg && S->Eh && S->Of && S->Og && S->Oh) return 0;
    mixed_sums_free(S);
    return -1;
}

/* Node t of the chunk: the transforms at p and the weighted drained-base G_.h and flux. */
static void mixed_node(mixed_sums *S, int t, double a, double p, double w, const double complex (*G)[4],
                       double complex Fh)
{
    const int K = S->K;
    double *ph = S->pT + (size_t)t * K;
    pv_pressure_transforms(K, a, p, ph);
    pv_mode_transforms(S->M, a, p, S->fT + (size_t)t * S->M, S->gT + (size_t)t * S->M);
    /* psi_m'(-p) is f_m' (x, z) or g_m'(-p) = i (i g_m') (y) */
    const double complex vf[2] = {w * G[PV_UX][PV_TH], w * G[PV_UZ][PV_TH]};
    const double complex vg = I * w * G[PV_UY][PV_TH], vh = w * Fh;
    double *ef = S->Ef + (size_t)t * S->nf, *eg = S->Eg + (size_t)t * S->ng, *eh = S->Eh + (size_t)t * S->nh;
    for (int k = 0; k < K; k++) {
        for (int c = 0; c < 2; c++) {
            ef[2 * (c * K + k)] = creal(vf[c]) * ph[k];
            ef[2 * (c * K + k) + 1] = cimag(vf[c]) * ph[k];
        }
        eg[2 * k] = creal(vg) * ph[k];
        eg[2 * k + 1] = cimag(vg) * ph[k];
        eh[2 * k] = creal(vh) * ph[k];
        eh[2 * k + 1] = cimag(vh) * ph[k];
        eh[2 * K + k] = w * p * ph[k];
    }
}

static void mixed_chunk(mixed_sums *S, int nb)
{
    const int M = S->M, K = S->K, nf = S->nf, ng = S->ng, nh = S->nh;
    cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, M, nf, nb, 1.0, S->fT, M, S->Ef, nf, 1.0, S->Of, nf);
    cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, M, ng, nb, 1.0, S->gT, M, S->Eg, ng, 1.0, S->Og, ng);
    cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, K, nh, nb, 1.0, S->pT, K, S->Eh, nh, 1.0, S->Oh, nh);
}

/* The blocks from the sums: C_TP and (by reciprocity) C_FT, C_FP and Sp,
 * the tail's sum of p phi_k phi_k'. */
static void mixed_blocks_from_sums(const mixed_sums *S, double omega, pv_mixed_blocks *B, double *Sp)
{
    const int M = S->M, K = S->K, nf = S->nf, ng = S->ng, nh = S->nh;
    const size_t N = B->N;
    const double complex iw = I * omega;
    for (int m = 0; m < M; m++)
        for (int k = 0; k < K; k++) {
            const double *of = S->Of + (size_t)m * nf, *og = S->Og + (size_t)m * ng;
            double complex cx = of[2 * k] + I * of[2 * k + 1], cz = of[2 * (K + k)] + I * of[2 * (K + k) + 1];
            double complex cy = og[2 * k] + I * og[2 * k + 1];
            B->Ctp[(size_t)m * K + k] = cx;
            B->Ctp[(size_t)(M + m) * K + k] = cy;
            B->Ctp[(size_t)(2 * M + m) * K + k] = cz;
            B->Cft[(size_t)k * N + m] = -iw * cx;
            B->Cft[(size_t)k * N + M + m] = iw * cy;
            B->Cft[(size_t)k * N + 2 * M + m] = iw * cz;
        }
    for (int k = 0; k < K; k++)
        for (int k2 = 0; k2 < K; k2++) {
            const double *oh = S->Oh + (size_t)k * nh;
            B->Cfp[k * K + k2] = oh[2 * k2] + I * oh[2 * k2 + 1];
            Sp[k * K + k2] = oh[2 * K + k2];
        }
}

int pv_mixed_project(const pv_ground_freq *hf, double q, const pv_quad *Q, const pv_proj_opts *o,
                     const pv_mixed_nodes *kept_nodes, pv_mixed_blocks *B, pv_err *err)
{
    const int K = B->K;
    mixed_sums S;
    double *Sp = calloc((size_t)K * K, sizeof *Sp);
    if (!Sp || mixed_sums_alloc(&S, o->M, K)) {
        free(Sp);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory projecting the mixed surface");
    }
    const pv_hydraulic perm = PV_HYD_PERMEABLE;
    double complex Gn[4][4];
    for (size_t n0 = 0; n0 < Q->n; n0 += CH) {
        int nb = (int)(Q->n - n0 < CH ? Q->n - n0 : CH);
        for (int t = 0; t < nb; t++) {
            size_t n = n0 + (size_t)t;
            const double complex (*G)[4] = (const double complex(*)[4])Gn;
            double complex Fh;
            if (kept_nodes) {
                size_t at = n * (size_t)kept_nodes->stride + (size_t)kept_nodes->index;
                G = (const double complex(*)[4])kept_nodes->G[at];
                Fh = kept_nodes->Fh[at];
            } else {
                pv_green_cases_flux(hf, 1, &perm, q, Q->p[n], &Gn, &Fh);
            }
            mixed_node(&S, t, o->a, Q->p[n], Q->w[n] / M_PI, G, Fh);
        }
        mixed_chunk(&S, nb);
    }
    mixed_blocks_from_sums(&S, hf->top.omega, B, Sp);
    mixed_sums_free(&S);
    /* the flux-pressure tail beyond P: F ~ F(P) p / P */
    double complex G[4][4], F[4];
    pv_green_surface_flux(hf, PV_HYD_PERMEABLE, q, Q->P, G, F);
    double complex slope = F[PV_TH] / Q->P;
    for (int k = 0; k < K; k++)
        for (int k2 = 0; k2 < K; k2++)
            B->Cfp[k * K + k2] += slope * ((k == k2 ? 0.5 * M_PI * (2 * k + 1) : 0.0) - Sp[k * K + k2]);
    free(Sp);
    return 0;
}

void pv_mixed_surface_pressure(pv_mixed_blocks *B, double a, const pv_receiver *rc)
{
    const int K = B->K;
    for (size_t r = 0; r < B->nr; r++)
        if (rc[r].z == 0.0)
            for (int k = 0; k < K; k++) B->Rp[(r * 4 + PV_PF) * K + k] = pv_pressure_function(k, a, rc[r].y);
}

int pv_mixed_condense(pv_mixed_blocks *B, double a, double chi, double q, double complex *C,
                      double complex *R, pv_err *err)
{
    const int K = B->K;
    const size_t N = B->N;
    double complex *S = malloc((size_t)K * K * sizeof *S);
    lapack_int *ipiv = malloc(K * sizeof *ipiv);
    if (!S || !ipiv) {
        free(S);
        free(ipiv);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory condensing the mixed surface");
    }
    for (int k = 0; k < K; k++)
        for (int k2 = 0; k2 < K; k2++) S[k * K + k2] = B->Cfp[k * K + k2] - chi * pv_pressure_gram(k, k2, a);
    /* X = S^-1 Cft, in Cft's place */
    lapack_int info = LAPACKE_zgesv(LAPACK_ROW_MAJOR, K, (lapack_int)N, S, K, ipiv, B->Cft, (lapack_int)N);
    free(S);
    free(ipiv);
    if (info != 0)
        return pv_fail(err, PV_ERR_RUNTIME, "mixed surface at q=%g 1/m: the pressure system is singular "
                       "(zgesv info %d); try fewer pressure functions", q, (int)info);
    const double complex minus = -1.0, one = 1.0;
    if (C)
        cblas_zgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)N, (int)N, K, &minus, B->Ctp, K,
                    B->Cft, (int)N, &one, C, (int)N);
    if (R && B->nr)
        cblas_zgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)(B->nr * 4), (int)N, K, &minus, B->Rp,
                    K, B->Cft, (int)N, &one, R, (int)N);
    return 0;
}
