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
    if (E->track.kind == PV_TRACK_FULL && E->track.sleeper == PV_SLEEPER_MORTAR)
        return pv_mortar_check(&E->track, E->a, err);
    return 0;
}

int pv_mortar_tail(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                   double complex *Ft, double complex *t0, pv_err *err)
{
    pv_mortar *mo = pv_mortar_new(&E->layer, &E->track, E->a, E->M, err);
    if (!mo) return -1;
    int rc = pv_mortar_tail_at(mo, q, omega, C, Mk, Ft, t0, err);
    pv_mortar_free(mo);
    return rc;
}

/* The mortar's outputs into the coupling's (whose field names the callers use). */
static void copy_mortar_out(pv_couple_out *out, const pv_mortar_out *m)
{
    out->nplate = m->nplate;
    out->nrail = m->nrail;
    memcpy(out->wp, m->wp, (size_t)m->nplate * sizeof *m->wp);
    memcpy(out->lam, m->lam, (size_t)m->nplate * sizeof *m->lam);
    memcpy(out->lam_x, m->lam_x, (size_t)m->nrail * sizeof *m->lam_x);
    memcpy(out->lam_y, m->lam_y, (size_t)m->nrail * sizeof *m->lam_y);
    out->w_rail = m->w_rail;
    out->rail_x = m->rail_x;
    out->rail_y = m->rail_y;
}

int pv_couple_solve(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                    pv_couple_out *out, pv_err *err)
{
    const int M = E->M;
    const int mortar = E->track.kind == PV_TRACK_FULL && E->track.sleeper == PV_SLEEPER_MORTAR;
    const size_t n3 = 3 * (size_t)M, Nk = 3 * (size_t)Mk;
    const double a = E->a;
    if (Mk < M) return pv_fail(err, PV_ERR_USAGE, "modes=%d exceeds the kernel's %d modes", M, Mk);
    pv_mortar *mt = mortar ? pv_mortar_new(&E->layer, &E->track, a, M, err) : NULL;
    if (mortar && !mt) return -1;
    /* unknowns: u_top, u_bot; mortar: its block (contact tractions, plate, rails U_R, V_R) */
    const size_t nx = mortar ? pv_mortar_unknowns(mt) : 0, n = 2 * n3 + nx;
    double complex *A = calloc(n * n, sizeof *A), *b = calloc(n, sizeof *b);
    pv_track_tab tt;
    if (pv_track_tab_init(&tt, &E->track, a, M, err)) {
        pv_mortar_free(mt);
        return -1;
    }
    double complex (*K)[6][6] = malloc((size_t)M * sizeof *K);
    lapack_int *ipiv = malloc(n * sizeof *ipiv);
    double *cs = malloc(n * sizeof *cs);
    if (!A || !b || !K || !ipiv || !cs) {
        free(A); free(b); free(K); free(ipiv); free(cs); pv_mortar_free(mt); pv_track_tab_free(&tt);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory in the coupling solve (M=%d)", M);
    }
    int rc = 0;
    for (int m = 0; m < M && !rc; m++) rc = pv_layer_stiffness(&E->layer, q, m * M_PI / a, omega, K[m], err);
    if (rc) goto done;
    pv_track_k tk;
    pv_track_k_at(&E->track, q, omega, &tk);
#define UT(c, m) ((size_t)(c) * M + (m))              /* unknown u_top */
#define UB(c, m) (n3 + (size_t)(c) * M + (m))         /* unknown u_bot */
#define CK(c, m) ((size_t)(c) * Mk + (m))             /* kernel compliance index */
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
            if (tt.geo) /* KT is zero for track=none, strip and the mortar */
                for (int mi = 0; mi < M; mi++) AT(rt, UT(c, mi)) += pv_track_kt(&tk, &tt, c, mo, mi);
            b[rt] = tt.f[UT(c, mo)];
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
    if (mortar && pv_mortar_assemble(mt, q, omega, C, Mk, A, n, 2 * n3, b, err)) {
        rc = -1;
        goto done;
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
    out->nplate = out->nrail = 0;
    out->w_rail = out->rail_x = out->rail_y = 0;
    if (mortar) {
        pv_mortar_out mout;
        pv_mortar_extract(mt, b + 2 * n3, out->top0, &mout);
        copy_mortar_out(out, &mout);
    } else {
        for (int m = 0; m < M; m++) out->w_rail += tt.wr[m] * b[UT(2, m)];
    }
    for (size_t i = 0; i < n; i++)
        if (!isfinite(creal(b[i])) || !isfinite(cimag(b[i]))) {
            rc = pv_fail(err, PV_ERR_RUNTIME, "coupling solution not finite at q=%g", q);
            break;
        }
#undef UT
#undef UB
#undef CK
#undef AT
done:
    free(A); free(b); free(K); free(ipiv); free(cs); pv_mortar_free(mt); pv_track_tab_free(&tt);
    return rc;
}
