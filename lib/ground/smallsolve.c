/* The small dense solver (smallsolve.h). */
#include "smallsolve.h"

#include <math.h>

#include "cnum.h"

int pv_small_solve(int n, double complex *A, int lda, int m, double complex *B, int ldb)
{
#define AA(i, j) A[(i) * lda + (j)]
#define BB(i, j) B[(i) * ldb + (j)]
    for (int i = 0; i < n; i++) {
        double s = 0;
        for (int j = 0; j < n; j++) s = fmax(s, pv_cabs1(AA(i, j)));
        if (s > 0)
            for (int j = 0; j < n; j++) AA(i, j) /= s;
        if (s > 0)
            for (int j = 0; j < m; j++) BB(i, j) /= s;
    }
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int i = c + 1; i < n; i++)
            if (pv_cabs1(AA(i, c)) > pv_cabs1(AA(piv, c))) piv = i;
        if (AA(piv, c) == 0) { /* singular: loud NaNs, never a partial answer */
            for (int i = 0; i < n; i++)
                for (int j = 0; j < m; j++) BB(i, j) = NAN;
            return -1;
        }
        if (piv != c) {
            for (int j = 0; j < n; j++) {
                double complex t = AA(c, j); AA(c, j) = AA(piv, j); AA(piv, j) = t;
            }
            for (int j = 0; j < m; j++) {
                double complex t = BB(c, j); BB(c, j) = BB(piv, j); BB(piv, j) = t;
            }
        }
        double complex inv = 1.0 / AA(c, c);
        AA(c, c) = inv; /* kept as its reciprocal for the back substitution */
        for (int i = c + 1; i < n; i++) {
            double complex f = AA(i, c) * inv;
            for (int j = c + 1; j < n; j++) AA(i, j) -= f * AA(c, j);
            for (int j = 0; j < m; j++) BB(i, j) -= f * BB(c, j);
        }
    }
    for (int c = n - 1; c >= 0; c--)
        for (int j = 0; j < m; j++) {
            double complex v = BB(c, j);
            for (int i = c + 1; i < n; i++) v -= AA(c, i) * BB(i, j);
            BB(c, j) = v * AA(c, c);
        }
    return 0;
#undef AA
#undef BB
}
