/* The coupled system condensed on the layer's base (condense.h): the top
 * rows' 3 x 3 blocks solved mode by mode, the Schur complement of the rest
 * formed from the sparsity that the layout guarantees (a mode's top rows
 * reach its own u_bot and the contact columns only), and the back
 * substitution. One job: the elimination; couple.c decides when to use it
 * and checks each solution against the whole system. */
#include "condense.h"
#include "cnum.h"

#include <cblas.h>
#include <stdlib.h>
#include <string.h>

#define AT(i, j) A[(size_t)(j) * n + (size_t)(i)] /* the whole system, column-major */

int pv_condense_init(pv_condense *cd, int M, size_t n, size_t nc)
{
    memset(cd, 0, sizeof *cd);
    cd->M = M;
    cd->n = n;
    cd->n3 = 3 * (size_t)M;
    cd->nR = n - cd->n3;
    cd->nc = nc;
    cd->Z = malloc(9 * (size_t)M * sizeof *cd->Z);
    cd->Zc = malloc((cd->n3 * nc + 1) * sizeof *cd->Zc);
    cd->z = malloc(cd->n3 * sizeof *cd->z);
    return cd->Z && cd->Zc && cd->z ? 0 : -1;
}

void pv_condense_free(pv_condense *cd)
{
    free(cd->Z);
    free(cd->Zc);
    free(cd->z);
    memset(cd, 0, sizeof *cd);
}

/* Solves T X = R in place for the 3 x 3 block T and nrhs right-hand sides
 * (R row-major, 3 x nrhs), partial pivoting; 1 when T is singular. */
static int solve3(double complex T[3][3], double complex *R, size_t nrhs)
{
    for (int c = 0; c < 3; c++) {
        int piv = c;
        for (int i = c + 1; i < 3; i++)
            if (pv_cabs1(T[i][c]) > pv_cabs1(T[piv][c])) piv = i;
        if (T[piv][c] == 0) return 1;
        if (piv != c) {
            for (int j = 0; j < 3; j++) {
                double complex t = T[c][j];
                T[c][j] = T[piv][j], T[piv][j] = t;
            }
            for (size_t j = 0; j < nrhs; j++) {
                double complex t = R[c * nrhs + j];
                R[c * nrhs + j] = R[piv * nrhs + j], R[piv * nrhs + j] = t;
            }
        }
        for (int i = c + 1; i < 3; i++) {
            double complex f = T[i][c] / T[c][c];
            if (f == 0) continue;
            for (int j = c; j < 3; j++) T[i][j] -= f * T[c][j];
            for (size_t j = 0; j < nrhs; j++) R[i * nrhs + j] -= f * R[c * nrhs + j];
        }
    }
    for (int c = 2; c >= 0; c--)
        for (size_t j = 0; j < nrhs; j++) {
            double complex s = R[c * nrhs + j];
            for (int l = c + 1; l < 3; l++) s -= T[c][l] * R[l * nrhs + j];
            R[c * nrhs + j] = s / T[c][c];
        }
    return 0;
}

/* Mode m's top rows: T_m^-1 [u_bot columns | contact columns | b_T] into Z, Zc, z. */
static int eliminate_mode(pv_condense *cd, const double complex *A, const double complex *b, int m,
                          double complex *R)
{
    const int M = cd->M;
    const size_t n = cd->n, n3 = cd->n3, nc = cd->nc, w = 4 + nc;
    double complex T[3][3];
    for (int c = 0; c < 3; c++) {
        size_t row = (size_t)c * M + m;
        for (int c2 = 0; c2 < 3; c2++) {
            T[c][c2] = AT(row, (size_t)c2 * M + m);
            R[c * w + c2] = AT(row, n3 + (size_t)c2 * M + m);
        }
        for (size_t k = 0; k < nc; k++) R[c * w + 3 + k] = AT(row, 2 * n3 + k);
        R[c * w + 3 + nc] = b[row];
    }
    if (solve3(T, R, w)) return 1;
    for (int c = 0; c < 3; c++) {
        size_t row = (size_t)c * M + m;
        for (int c2 = 0; c2 < 3; c2++) cd->Z[9 * (size_t)m + 3 * c + c2] = R[c * w + c2];
        for (size_t k = 0; k < nc; k++) cd->Zc[k * n3 + row] = R[c * w + 3 + k];
        cd->z[row] = R[c * w + 3 + nc];
    }
    return 0;
}

int pv_condense_system(pv_condense *cd, const double complex *A, const double complex *b, double complex *S,
                       double complex *bS)
{
    const int M = cd->M;
    const size_t n = cd->n, n3 = cd->n3, nR = cd->nR, nc = cd->nc;
    double complex R[3 * (4 + 64)], *Rw = nc <= 64 ? R : malloc(3 * (4 + nc) * sizeof *Rw);
    if (!Rw) return 1;
    int singular = 0;
    for (int m = 0; m < M && !singular; m++) singular = eliminate_mode(cd, A, b, m, Rw);
    if (Rw != R) free(Rw);
    if (singular) return 1;
    for (size_t j = 0; j < nR; j++) memcpy(S + j * nR, &AT(n3, n3 + j), nR * sizeof *S);
    memcpy(bS, b + n3, nR * sizeof *bS);
    /* u_bot of mode m: S[:, c2 M + m] -= sum_c A_RT[:, c M + m] Z_m[c][c2] */
    for (int m = 0; m < M; m++)
        for (int c2 = 0; c2 < 3; c2++) {
            double complex *Sj = S + ((size_t)c2 * M + m) * nR;
            for (int c = 0; c < 3; c++) {
                double complex f = cd->Z[9 * (size_t)m + 3 * c + c2];
                if (f == 0) continue;
                const double complex *Ac = &AT(n3, (size_t)c * M + m);
                for (size_t i = 0; i < nR; i++) Sj[i] -= f * Ac[i];
            }
        }
    const double complex one = 1, minus = -1;
    if (nc)
        cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)nR, (int)nc, (int)n3, &minus, &AT(n3, 0),
                    (int)n, cd->Zc, (int)n3, &one, S + n3 * nR, (int)nR);
    cblas_zgemv(CblasColMajor, CblasNoTrans, (int)nR, (int)n3, &minus, &AT(n3, 0), (int)n, cd->z, 1, &one, bS, 1);
    return 0;
}

void pv_condense_back(const pv_condense *cd, const double complex *xR, double complex *x)
{
    const int M = cd->M;
    const size_t n3 = cd->n3, nc = cd->nc;
    memcpy(x + n3, xR, cd->nR * sizeof *x);
    for (int m = 0; m < M; m++)
        for (int c = 0; c < 3; c++) {
            size_t row = (size_t)c * M + m;
            double complex s = cd->z[row];
            for (int c2 = 0; c2 < 3; c2++) s -= cd->Z[9 * (size_t)m + 3 * c + c2] * xR[(size_t)c2 * M + m];
            for (size_t k = 0; k < nc; k++) s -= cd->Zc[k * n3 + row] * xR[n3 + k];
            x[row] = s;
        }
}

double pv_backward_error(const double complex *A, size_t n, const double complex *x, const double complex *b,
                         double complex *r, double *den)
{
    for (size_t i = 0; i < n; i++) {
        r[i] = -b[i];
        den[i] = pv_cabs1(b[i]);
    }
    for (size_t j = 0; j < n; j++) {
        const double complex xj = x[j], *Aj = &AT(0, j);
        const double ax = pv_cabs1(xj);
        if (xj == 0) continue;
        for (size_t i = 0; i < n; i++) {
            r[i] += Aj[i] * xj;
            den[i] += pv_cabs1(Aj[i]) * ax;
        }
    }
    double e = 0;
    for (size_t i = 0; i < n; i++) {
        double ri = pv_cabs1(r[i]);
        if (ri == 0) continue;
        double v = ri / den[i];
        if (!(v <= e)) e = v;
    }
    return e;
}
