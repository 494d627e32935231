/* A small dense complex solver for the ground's boundary and interface
 * systems (at most 6 x 6): the half-space's surface, the layered
 * recursion's interfaces and surface. */
#ifndef PV_SMALLSOLVE_H
#define PV_SMALLSOLVE_H

#include <complex.h>

/* Solves the n x n system A X = B (row-major with leading dimensions lda and
 * ldb, m right-hand sides; both overwritten, X in B) by Gaussian
 * elimination with partial pivoting after row equilibration: the boundary
 * and interface rows mix displacements, pressures and stresses, whose
 * magnitudes differ by orders, and column scaling would not change the
 * pivots. A singular system fills B with NaN and returns -1. */
int pv_small_solve(int n, double complex *A, int lda, int m, double complex *B, int ldb);

#endif
