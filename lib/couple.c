#include "couple.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int pv_embankment_check(const pv_embankment *E, pv_err *err)
{
    if (E->M < 1) return pv_fail(err, PV_ERR_USAGE, "modes=%d: at least one mode is needed", E->M);
    if (!(E->a > 0)) return pv_fail(err, PV_ERR_USAGE, "embankment half-width a_e=%g must be > 0", E->a);
    if (pv_layer_check(&E->layer, err)) return -1;
    if (pv_track_check(&E->track, E->a, err)) return -1;
    /* the mortar tail must reach p h >= 16 for the rail feet's asymptotics:
     * a footprint that asks for more tail modes than the cap is refused, not cut */
    double mh = 16 * E->a / (M_PI * E->track.c / 2);
    if (E->track.kind == PV_TRACK_FULL && E->track.sleeper == PV_SLEEPER_MORTAR && mh > PV_MORTAR_TAIL_MAX)
        return pv_fail(err, PV_ERR_USAGE,
                       "sleeper=mortar with c=%g m and ae=%g m needs %.0f tail modes, more than %d: widen c, "
                       "narrow ae, or use sleeper=weak", E->track.c, E->a, mh, PV_MORTAR_TAIL_MAX);
    return 0;
}

/* Solves S X = R for three right-hand sides in place (partial pivoting). */
static int solve6(double complex S[6][6], double complex R[6][3])
{
    for (int c = 0; c < 6; c++) {
        int piv = c;
        for (int i = c + 1; i < 6; i++)
            if (cabs(S[i][c]) > cabs(S[piv][c])) piv = i;
        if (!(cabs(S[piv][c]) > 0)) return -1;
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

int pv_mortar_tail_modes(const pv_embankment *E)
{
    const double a = E->a, h = E->track.c / 2;
    int Mt = PV_MORTAR_TAIL * E->M;
    if (Mt < E->M + 64) Mt = E->M + 64;
    /* far enough for the Bessel functions of the rail feet to be asymptotic,
     * p h >= 16 (272 modes for the paper's track), within reason */
    double mh = 16 * a / (M_PI * h); /* <= PV_MORTAR_TAIL_MAX: pv_embankment_check */
    if (Mt < (int)mh) Mt = (int)mh;
    return Mt;
}

int pv_mortar_tail(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                   double complex *Ft, double complex *t0, pv_err *err)
{
    const int M = E->M;
    const double a = E->a;
    const size_t Nk = 3 * (size_t)Mk;
    int np, nr;
    const int nI = pv_mortar_sizes(&E->track, a, M, &np, &nr);
    const int Mt = pv_mortar_tail_modes(E);
    memset(Ft, 0, (size_t)nI * nI * sizeof *Ft);
    memset(t0, 0, 3 * (size_t)nI * sizeof *t0);
    if (E->track.tail == PV_TAIL_NONE) return 0;
    /* the ground under the tail: the kernel's diagonal block of mode M - 1, scaled like 1/k */
    double complex Cl[3][3] = {{0}};
    const double kl = hypot(q, (M - 1) * M_PI / a);
    if (M >= 2 && E->track.tail == PV_TAIL_GROUND)
        for (int c = 0; c < 3; c++)
            for (int c2 = 0; c2 < 3; c2++) Cl[c][c2] = C[((size_t)c * Mk + M - 1) * Nk + (size_t)c2 * Mk + M - 1];
    int comp[PV_PLATE_MAX + 2 * PV_RAIL_MAX];
    for (int fi = 0; fi < nI; fi++) comp[fi] = pv_mortar_comp(fi, np, nr);
    double complex Alast[3] = {0, 0, 0};
    for (int m = M; m < Mt; m++) {
        double p = m * M_PI / a, k = hypot(q, p);
        double complex K[6][6], S[6][6], R[6][3] = {{0}};
        if (pv_layer_stiffness(&E->layer, q, p, omega, K, err)) return -1;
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
        /* R[c][c2]: the top's displacement c per unit modal traction c2 */
        double B[PV_PLATE_MAX + 2 * PV_RAIL_MAX];
        pv_mortar_mode(&E->track, a, m, np, nr, B);
        for (int fi = 0; fi < nI; fi++) {
            t0[0 * nI + fi] += R[0][comp[fi]] * B[fi] / a; /* cos modes are 1 at y = 0, sin modes 0 */
            t0[2 * nI + fi] += R[2][comp[fi]] * B[fi] / a;
            for (int fj = 0; fj < nI; fj++) Ft[fi * nI + fj] += B[fi] * R[comp[fi]][comp[fj]] * B[fj] / a;
        }
        for (int c = 0; c < 3; c++) Alast[c] = R[c][c] * k;
    }
    /* Beyond Mt the flexibility goes like A / p and the products of the
     * projections average pi b_s / p (plate), pi c / p for rail-foot functions
     * whose orders differ by an even number, 0 otherwise: sum_{m >= Mt} 1/p_m^2
     * = (a / pi)^2 / (Mt - 1/2). */
    double s2 = a * a / (M_PI * M_PI) / (Mt - 0.5) / a;
    for (int fi = 0; fi < nI; fi++)
        for (int fj = 0; fj < nI; fj++) {
            if (comp[fi] != comp[fj]) continue;
            if (comp[fi] == 2) Ft[fi * nI + fj] += M_PI * E->track.b_s * Alast[2] * s2;
            else {
                int kI = fi < np + nr ? fi - np : fi - np - nr, kJ = fj < np + nr ? fj - np : fj - np - nr;
                if ((kI - kJ) % 2 == 0) Ft[fi * nI + fj] += M_PI * E->track.c * Alast[comp[fi]] * s2;
            }
        }
    return 0;
}

int pv_couple_solve(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                    pv_couple_out *out, pv_err *err)
{
    const int M = E->M;
    const int mortar = E->track.kind == PV_TRACK_FULL && E->track.sleeper == PV_SLEEPER_MORTAR;
    int np = 0, nr = 0;
    const int nI = mortar ? pv_mortar_sizes(&E->track, E->a, M, &np, &nr) : 0;
    /* unknowns: u_top, u_bot; mortar: contact tractions (nI), plate (np), rails U_R, V_R */
    const size_t n3 = 3 * (size_t)M, nx = mortar ? (size_t)nI + np + 2 : 0, n = 2 * n3 + nx;
    const size_t Nk = 3 * (size_t)Mk;
    const double a = E->a;
    if (Mk < M) return pv_fail(err, PV_ERR_USAGE, "modes=%d exceeds the kernel's %d modes", M, Mk);
    if (np > PV_PLATE_MAX || nr > PV_RAIL_MAX)
        return pv_fail(err, PV_ERR_USAGE, "mortar functions %d, %d exceed %d, %d", np, nr, PV_PLATE_MAX, PV_RAIL_MAX);
    double complex *A = calloc(n * n, sizeof *A), *b = calloc(n, sizeof *b);
    double complex *KT = malloc(n3 * n3 * sizeof *KT), *f = malloc(n3 * sizeof *f);
    double complex (*K)[6][6] = malloc((size_t)M * sizeof *K);
    lapack_int *ipiv = malloc(n * sizeof *ipiv);
    double *Bm = malloc(((size_t)nI * M + 1) * sizeof *Bm), *cs = malloc(n * sizeof *cs);
    double complex *Ft = malloc(((size_t)nI * nI + 1) * sizeof *Ft), *t0 = malloc((3 * (size_t)nI + 1) * sizeof *t0);
    if (!A || !b || !KT || !f || !K || !ipiv || !Bm || !cs || !Ft || !t0) {
        free(A); free(b); free(KT); free(f); free(K); free(ipiv); free(Bm); free(cs); free(Ft); free(t0);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory in the coupling solve (M=%d)", M);
    }
    int rc = 0;
    for (int m = 0; m < M && !rc; m++) rc = pv_layer_stiffness(&E->layer, q, m * M_PI / a, omega, K[m], err);
    if (rc) goto done;
    pv_track_operator(&E->track, a, M, q, omega, KT, f);
#define UT(c, m) ((size_t)(c) * M + (m))              /* unknown u_top */
#define UB(c, m) (n3 + (size_t)(c) * M + (m))         /* unknown u_bot */
#define CK(c, m) ((size_t)(c) * Mk + (m))             /* kernel compliance index */
#define LK(fi) (2 * n3 + (size_t)(fi))                  /* unknown contact traction l_I */
#define WP(j) (2 * n3 + (size_t)nI + (size_t)(j))     /* unknown plate coefficient w_j */
#define UR (2 * n3 + (size_t)nI + (size_t)np)         /* unknown rail feet U_R; V_R is UR + 1 */
#define AT(i, j) A[(size_t)(j) * n + (size_t)(i)]       /* column-major, LAPACK's own layout */
    for (int c = 0; c < 3; c++)
        for (int mo = 0; mo < M; mo++) {
            size_t rt = UT(c, mo), rb = UB(c, mo);
            if (c == 1 && mo == 0) { /* sin(0 y) = 0: no y mode 0 */
                AT(rt, rt) = 1;
                AT(rb, rb) = 1;
                continue;
            }
            /* top: Nrm t_top + KT u_top = f */
            double nrm = pv_mode_norm(c, mo, a);
            for (int c2 = 0; c2 < 3; c2++) {
                if (c2 == 1 && mo == 0) continue;
                AT(rt, UT(c2, mo)) += nrm * K[mo][c][c2];
                AT(rt, UB(c2, mo)) += nrm * K[mo][c][3 + c2];
            }
            for (int mi = 0; mi < M; mi++) AT(rt, UT(c, mi)) += KT[UT(c, mo) * n3 + UT(c, mi)];
            b[rt] = f[UT(c, mo)];
            /* bottom: Nrm u_bot + C t_bot = 0, t_bot = K_bt u_top + K_bb u_bot per mode */
            AT(rb, rb) += nrm;
            for (int c1 = 0; c1 < 3; c1++)
                for (int mi = 0; mi < M; mi++) {
                    if (c1 == 1 && mi == 0) continue;
                    double complex Cv = C[CK(c, mo) * Nk + CK(c1, mi)];
                    if (Cv == 0) continue;
                    for (int c2 = 0; c2 < 3; c2++) {
                        if (c2 == 1 && mi == 0) continue;
                        AT(rb, UT(c2, mi)) += Cv * K[mi][3 + c1][c2];
                        AT(rb, UB(c2, mi)) += Cv * K[mi][3 + c1][3 + c2];
                    }
                }
        }
    if (mortar) {
        double Ep[PV_PLATE_MAX * PV_PLATE_MAX], Fp[PV_PLATE_MAX];
        double complex Kp[PV_PLATE_MAX * PV_PLATE_MAX], kx, ky;
        pv_mortar_modes(&E->track, a, M, np, nr, Bm);
        pv_mortar_plate(&E->track, np, Ep);
        pv_plate_operator(&E->track, np, q, omega, Kp, Fp);
        pv_rail_feet(&E->track, q, omega, &kx, &ky);
        if (pv_mortar_tail(E, q, omega, C, Mk, Ft, t0, err)) {
            rc = -1;
            goto done;
        }
        for (int fi = 0; fi < nI; fi++) {
            int c = pv_mortar_comp(fi, np, nr);
            /* the contact traction on the top's modes, and the contact condition */
            for (int m = 0; m < M; m++) {
                if (c == 1 && m == 0) continue;
                AT(UT(c, m), LK(fi)) = -Bm[(size_t)fi * M + m];
                AT(LK(fi), UT(c, m)) = Bm[(size_t)fi * M + m];
            }
            for (int fj = 0; fj < nI; fj++) AT(LK(fi), LK(fj)) = Ft[(size_t)fi * nI + fj];
            if (fi < np)
                for (int j = 0; j < np; j++) AT(LK(fi), WP(j)) = -Ep[fi * np + j];
            else if (fi == np) /* int over both strips of T_0 / sqrt(1 - s^2) = pi c */
                AT(LK(fi), UR) = -M_PI * E->track.c;
            else if (fi == np + nr)
                AT(LK(fi), UR + 1) = -M_PI * E->track.c;
        }
        for (int i = 0; i < np; i++) { /* the plate, tested with P_2i */
            for (int j = 0; j < np; j++) AT(WP(i), WP(j)) = Kp[i * np + j];
            for (int k = 0; k < np; k++) AT(WP(i), LK(k)) = Ep[k * np + i];
            b[WP(i)] = Fp[i];
        }
        /* the rail feet: k U + (force of the feet on the top) = 0 */
        AT(UR, UR) = kx;
        AT(UR, LK(np)) = M_PI * E->track.c;
        AT(UR + 1, UR + 1) = ky;
        AT(UR + 1, LK(np + nr)) = M_PI * E->track.c;
    }
    /* row equilibration, then LU with a condition estimate; |re| + |im| is
     * within sqrt 2 of the modulus and needs no hypot */
    for (size_t i = 0; i < n; i++) {
        double s = 0;
        for (size_t j = 0; j < n; j++) s = fmax(s, fabs(creal(AT(i, j))) + fabs(cimag(AT(i, j))));
        if (!(s > 0) || !isfinite(s)) {
            rc = pv_fail(err, PV_ERR_RUNTIME, "coupling system row %zu is %s at q=%g", i,
                         isfinite(s) ? "zero" : "not finite", q);
            goto done;
        }
        double inv = 1 / s;
        for (size_t j = 0; j < n; j++) AT(i, j) *= inv;
        b[i] *= inv;
    }
    /* the mortar's columns (tractions and body unknowns) equilibrated too */
    for (size_t j = 0; j < n; j++) cs[j] = 1;
    for (size_t j = 2 * n3; j < n; j++) {
        double s = 0;
        for (size_t i = 0; i < n; i++) s = fmax(s, fabs(creal(AT(i, j))) + fabs(cimag(AT(i, j))));
        if (s > 0 && isfinite(s)) {
            cs[j] = 1 / s;
            for (size_t i = 0; i < n; i++) AT(i, j) *= cs[j];
        }
    }
    double anorm = LAPACKE_zlange(LAPACK_COL_MAJOR, '1', (lapack_int)n, (lapack_int)n, A, (lapack_int)n);
    lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, A, (lapack_int)n, ipiv);
    if (info != 0) {
        rc = pv_fail(err, PV_ERR_RUNTIME, "coupling system singular at q=%g (zgetrf info %d)", q, (int)info);
        goto done;
    }
    double rcond = 0;
    LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', (lapack_int)n, A, (lapack_int)n, anorm, &rcond);
    out->rcond = rcond;
    LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, A, (lapack_int)n, ipiv, b, (lapack_int)n);
    for (size_t j = 2 * n3; j < n; j++) b[j] *= cs[j];
    for (size_t i = 0; i < n3; i++) {
        out->u_top[i] = b[i];
        out->u_bot[i] = b[n3 + i];
    }
    /* traction on the ground = minus the traction on the layer's base */
    for (int c = 0; c < 3; c++)
        for (int m = 0; m < M; m++) {
            double complex t = 0;
            if (!(c == 1 && m == 0))
                for (int c2 = 0; c2 < 3; c2++)
                    t += K[m][3 + c][c2] * b[UT(c2, m)] + K[m][3 + c][3 + c2] * b[UB(c2, m)];
            out->Tg[UT(c, m)] = -t;
        }
    out->Fz_ground = 2 * a * out->Tg[UT(2, 0)];
    /* the embankment top on the centre line, and the rail's vertical displacement:
     * the mean of w_top (or of the plate) over its strip */
    out->top0[0] = out->top0[1] = out->top0[2] = 0;
    for (int m = 0; m < M; m++) {
        out->top0[0] += b[UT(0, m)];
        out->top0[2] += b[UT(2, m)];
    }
    out->nplate = np;
    out->nrail = nr;
    out->w_rail = out->rail_x = out->rail_y = 0;
    if (mortar) {
        double wr[PV_PLATE_MAX];
        pv_plate_rail_weights(&E->track, np, wr);
        for (int j = 0; j < np; j++) {
            out->wp[j] = b[WP(j)];
            out->w_rail += wr[j] * b[WP(j)];
        }
        for (int fi = 0; fi < nI; fi++) {
            if (fi < np) out->lam[fi] = b[LK(fi)];
            else if (fi < np + nr) out->lam_x[fi - np] = b[LK(fi)];
            else out->lam_y[fi - np - nr] = b[LK(fi)];
            out->top0[0] += t0[0 * nI + fi] * b[LK(fi)];
        }
        /* under the sleeper the top is the plate (the contact condition); the
         * modes and tail at a point see the high multiplier functions' noise */
        double P0[PV_PLATE_MAX];
        pv_plate_functions(&E->track, np, 0.0, P0);
        out->top0[2] = 0;
        for (int j = 0; j < np; j++) out->top0[2] += P0[j] * b[WP(j)];
        out->rail_x = b[UR];
        out->rail_y = b[UR + 1];
    } else {
        double *wr = cs; /* M <= n weights; cs is not needed any more */
        pv_track_rail_weights(&E->track, a, M, wr);
        for (int m = 0; m < M; m++) out->w_rail += wr[m] * b[UT(2, m)];
    }
    for (size_t i = 0; i < n; i++)
        if (!isfinite(creal(b[i])) || !isfinite(cimag(b[i]))) {
            rc = pv_fail(err, PV_ERR_RUNTIME, "coupling solution not finite at q=%g", q);
            break;
        }
#undef UT
#undef UB
#undef CK
#undef LK
#undef WP
#undef UR
#undef AT
done:
    free(A); free(b); free(KT); free(f); free(K); free(ipiv); free(Bm); free(cs); free(Ft); free(t0);
    return rc;
}
