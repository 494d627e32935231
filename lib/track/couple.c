/* The coupled system of the embankment's modes (couple.h): its unknowns,
 * the layer's top and base rows on the ground's compliance, the row and
 * column equilibration, the LU solve and the outputs. One job: the system.
 * The track's operators come from lib/track.c (rails and sleepers on the
 * modes, the weak and literal forms) and the mortar form's whole block,
 * rows, columns, tail and outputs, from lib/mortar.c through pv_mortar, so
 * that a walk through a solve stays in this file but for those two calls.
 *
 * A pv_couple_plan is built once per stream, like an FFTW plan: the sizes,
 * every buffer and every table that does not depend on q (the track's
 * integrals and loads, the mortar's projections and quadratures). A solve
 * for one q and case is then four steps, assemble, equilibrate, factor (LU,
 * condition estimate and back substitution, each LAPACK return checked) and
 * extract; a failing step says which, and at which q. The matrix is held
 * column-major, LAPACK's own layout, so that LAPACKE copies nothing. */
#include "couple.h"
#include "cnum.h"
#include "condense.h"

#include <lapacke.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct pv_couple_plan {
    pv_embankment E;
    int Mk;
    size_t n3, n;                  /* 3M; the system's size: 2 n3, and the mortar's block */
    pv_track_tab tt;               /* the track's load, rail weights, weak/literal operator */
    pv_mortar *mortar;             /* the mortar's block; NULL for the other forms */
    double complex *A, *b;         /* the system (column-major, n x n) and its right-hand side */
    double complex *x;             /* the solution (n) */
    double complex (*K)[6][6];     /* the layer's modal stiffness, mode m < M */
    double complex *work;          /* zgecon: 2n */
    double *rs, *cs, *rwork;       /* row scales, column scales (n each); zgecon: 2n */
    lapack_int *ipiv;
    /* the condensed system (KT = 0: every form but weak and literal): u_top
     * eliminated mode by mode, its nR = n - n3 unknowns u_bot and the
     * mortar's block; nc of the latter's columns (the contact tractions)
     * reach the top rows */
    int condense;                  /* 1: solve condensed (pv_couple_plan_condense) */
    pv_condense cd;
    double complex *S, *bS;        /* the condensed system (nR x nR) and its right-hand side */
    pv_couple_stats st;            /* the last solve's */
};

/* Indices, with M, Mk, n3 and n of the plan in scope. */
#define UT(c, m) ((size_t)(c) * M + (m))          /* unknown u_top; also the top equation */
#define UB(c, m) (n3 + (size_t)(c) * M + (m))     /* unknown u_bot; also the base equation */
#define CK(c, m) ((size_t)(c) * Mk + (m))         /* the kernel's compliance index */
#define AT(i, j) A[(size_t)(j) * n + (size_t)(i)] /* the system, column-major */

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

/* The embankment's entry to the mortar tail (mortar.h), for the tests. */
int pv_mortar_tail(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                   double complex *Ft, double complex *t0, pv_err *err)
{
    pv_mortar *mo = pv_mortar_new(&E->layer, &E->track, E->a, E->M, err);
    if (!mo) return -1;
    int rc = pv_mortar_tail_at(mo, q, omega, C, Mk, Ft, t0, err);
    pv_mortar_free(mo);
    return rc;
}

/* A failed step of a solve: "coupling at q=Q, STEP: what". */
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
static int step_fail(pv_err *err, const char *step, double q, const char *fmt, ...)
{
    char what[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return pv_fail(err, PV_ERR_RUNTIME, "coupling at q=%g, %s: %s", q, step, what);
}

int pv_couple_lapack_check(int info, const char *routine, const char *step, double q, pv_err *err)
{
    if (info == 0) return 0;
    if (info < 0) return step_fail(err, step, q, "%s info %d: argument %d had an illegal value", routine, info, -info);
    if (strcmp(routine, "zgetrf") == 0)
        return step_fail(err, step, q, "%s info %d: U(%d,%d) is exactly zero, the system is singular", routine, info,
                         info, info);
    return step_fail(err, step, q, "%s info %d", routine, info);
}

size_t pv_couple_plan_unknowns(const pv_couple_plan *p) { return p->condense ? p->cd.nR : p->n; }
size_t pv_couple_plan_size(const pv_couple_plan *p) { return p->n; }
void pv_couple_plan_condense(pv_couple_plan *p, int on) { p->condense = on && p->S != NULL; }
pv_couple_stats pv_couple_plan_stats(const pv_couple_plan *p) { return p->st; }

void pv_couple_plan_free(pv_couple_plan *p)
{
    if (!p) return;
    pv_track_tab_free(&p->tt);
    pv_mortar_free(p->mortar);
    pv_condense_free(&p->cd);
    free(p->A);
    free(p->b);
    free(p->x);
    free(p->S);
    free(p->bS);
    free(p->K);
    free(p->work);
    free(p->rs);
    free(p->cs);
    free(p->rwork);
    free(p->ipiv);
    free(p);
}

static int plan_alloc(pv_couple_plan *p)
{
    const size_t n = p->n;
    p->A = malloc(n * n * sizeof *p->A);
    p->b = malloc(n * sizeof *p->b);
    p->x = malloc(n * sizeof *p->x);
    p->K = malloc((size_t)p->E.M * sizeof *p->K);
    p->work = malloc(2 * n * sizeof *p->work);
    p->rs = malloc(n * sizeof *p->rs);
    p->cs = malloc(n * sizeof *p->cs);
    p->rwork = malloc(2 * n * sizeof *p->rwork);
    p->ipiv = malloc(n * sizeof *p->ipiv);
    if (!(p->A && p->b && p->x && p->K && p->work && p->rs && p->cs && p->rwork && p->ipiv)) return -1;
    if (!p->condense) return 0;
    /* the condensed system: the top rows reach the contact tractions of the mortar's block only */
    int np, nr;
    size_t nc = p->mortar ? (size_t)pv_mortar_sizes(&p->E.track, p->E.a, p->E.M, &np, &nr) : 0;
    if (pv_condense_init(&p->cd, p->E.M, n, nc)) return -1;
    p->S = malloc(p->cd.nR * p->cd.nR * sizeof *p->S);
    p->bS = malloc(p->cd.nR * sizeof *p->bS);
    return p->S && p->bS ? 0 : -1;
}

pv_couple_plan *pv_couple_plan_new(const pv_embankment *E, int Mk, pv_err *err)
{
    if (pv_embankment_check(E, err)) return NULL;
    if (Mk < E->M) {
        pv_fail(err, PV_ERR_USAGE, "modes=%d exceeds the kernel's %d modes", E->M, Mk);
        return NULL;
    }
    pv_couple_plan *p = calloc(1, sizeof *p);
    if (!p) goto oom;
    p->E = *E;
    p->Mk = Mk;
    p->n3 = 3 * (size_t)E->M;
    if (pv_track_tab_init(&p->tt, &E->track, E->a, E->M, err)) goto fail;
    if (E->track.kind == PV_TRACK_FULL && E->track.sleeper == PV_SLEEPER_MORTAR &&
        !(p->mortar = pv_mortar_new(&E->layer, &E->track, E->a, E->M, err)))
        goto fail;
    /* unknowns: u_top, u_bot; mortar: its block (contact tractions, plate, rails U_R, V_R) */
    p->n = 2 * p->n3 + (p->mortar ? pv_mortar_unknowns(p->mortar) : 0);
    p->condense = p->tt.geo == NULL; /* KT = 0: each mode's top rows stand alone */
    if (plan_alloc(p)) goto oom;
    return p;
oom:
    pv_fail(err, PV_ERR_RUNTIME, "out of memory for the coupling solve (M=%d)", E->M);
fail:
    pv_couple_plan_free(p);
    return NULL;
}

/* Top equation of mode mo, component c: Nrm t_top + KT u_top = f. */
static void top_row(pv_couple_plan *p, const pv_track_k *tk, int c, int mo)
{
    const int M = p->E.M;
    const size_t n3 = p->n3, n = p->n, rt = UT(c, mo);
    double complex *A = p->A, (*K)[6][6] = p->K;
    double nrm = pv_mode_norm(c, mo, p->E.a);
    for (int c2 = 0; c2 < 3; c2++) {
        if (c2 == 1 && mo == 0) continue;
        AT(rt, UT(c2, mo)) += nrm * K[mo][c][c2];
        AT(rt, UB(c2, mo)) += nrm * K[mo][c][3 + c2];
    }
    if (p->tt.geo) /* KT is zero for track=none, strip and the mortar */
        for (int mi = 0; mi < M; mi++) AT(rt, UT(c, mi)) += pv_track_kt(tk, &p->tt, c, mo, mi);
    p->b[rt] = p->tt.f[UT(c, mo)];
}

/* Base equation of mode mo, component c: Nrm u_bot + C t_bot = 0, t_bot = K_bt u_top + K_bb u_bot per mode. */
static void base_row(pv_couple_plan *p, const double complex *C, int c, int mo)
{
    const int M = p->E.M, Mk = p->Mk;
    const size_t n3 = p->n3, n = p->n, Nk = 3 * (size_t)Mk, rb = UB(c, mo);
    double complex *A = p->A, (*K)[6][6] = p->K;
    AT(rb, rb) += pv_mode_norm(c, mo, p->E.a);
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

/* Step 1: the layer's stiffness per mode and every entry of the system and
 * its right-hand side. zgetrf left its factors in A, so what is not set
 * outright is zeroed first: the modes' block here (its entries accumulate),
 * the mortar's rows and columns by pv_mortar_assemble. */
static int assemble(pv_couple_plan *p, double q, double omega, const double complex *C, pv_err *err)
{
    const int M = p->E.M;
    const size_t n3 = p->n3, n = p->n, off = 2 * n3;
    double complex *A = p->A;
    for (int m = 0; m < M; m++)
        if (pv_layer_stiffness(&p->E.layer, q, m * M_PI / p->E.a, omega, p->K[m], err)) return -1;
    for (size_t j = 0; j < off; j++) memset(&AT(0, j), 0, off * sizeof *A);
    memset(p->b, 0, off * sizeof *p->b);
    pv_track_k tk;
    pv_track_k_at(&p->E.track, q, omega, &tk);
    for (int c = 0; c < 3; c++)
        for (int mo = 0; mo < M; mo++) {
            if (c == 1 && mo == 0) { /* sin(0 y) = 0: no y mode 0 */
                AT(UT(c, mo), UT(c, mo)) = 1;
                AT(UB(c, mo), UB(c, mo)) = 1;
                continue;
            }
            top_row(p, &tk, c, mo);
            base_row(p, C, c, mo);
        }
    if (p->mortar && pv_mortar_assemble(p->mortar, q, omega, C, p->Mk, A, n, off, p->b, err)) return -1;
    return 0;
}

/* A system to equilibrate and solve in place: the whole one (A, b of the
 * plan) or the condensed one (S, bS); columns from col0 on are the mortar's. */
typedef struct {
    double complex *A, *b;
    size_t n, col0;
} linsys;

/* Step 2: rows scaled to max norm 1 (|re| + |im|, within sqrt 2 of the
 * modulus, needs no hypot), then the mortar's columns (tractions and body
 * unknowns) likewise. A zero or non-finite row is an error (a NaN entry
 * too: the row maxima keep it). */
static int equilibrate(pv_couple_plan *p, const linsys *L, double q, pv_err *err)
{
    const size_t n = L->n;
    double complex *A = L->A;
    double *rs = p->rs;
    for (size_t i = 0; i < n; i++) rs[i] = 0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            double v = fabs(creal(AT(i, j))) + fabs(cimag(AT(i, j)));
            if (!isnan(rs[i]) && !(v <= rs[i])) rs[i] = v;
        }
    for (size_t i = 0; i < n; i++) {
        if (!(rs[i] > 0) || !isfinite(rs[i]))
            return step_fail(err, "equilibrate", q, "system row %zu is %s", i, rs[i] == 0 ? "zero" : "not finite");
        rs[i] = 1 / rs[i];
        L->b[i] *= rs[i];
    }
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) AT(i, j) *= rs[i];
    for (size_t j = L->col0; j < n; j++) {
        double s = 0;
        for (size_t i = 0; i < n; i++) s = fmax(s, fabs(creal(AT(i, j))) + fabs(cimag(AT(i, j))));
        p->cs[j] = 1;
        if (s > 0 && isfinite(s)) {
            p->cs[j] = 1 / s;
            for (size_t i = 0; i < n; i++) AT(i, j) *= p->cs[j];
        }
    }
    return 0;
}

/* Step 3: LU with partial pivoting, the condition estimate of the
 * equilibrated system, the solution; then the mortar's unknowns unscaled. */
/* The 1-norm max_j sum_i |a_ij| (zlange's, without its hypot per entry;
 * the moduli of an equilibrated system cannot overflow their squares). */
static double norm1(const double complex *A, size_t n)
{
    double m = 0;
    for (size_t j = 0; j < n; j++) {
        double s = 0;
        for (size_t i = 0; i < n; i++) s += sqrt(pv_cabs2(A[j * n + i]));
        m = s > m || isnan(s) ? s : m;
    }
    return m;
}

static int factor_solve(pv_couple_plan *p, const linsys *L, double q, double *rcond, pv_err *err)
{
    const lapack_int n = (lapack_int)L->n;
    double anorm = norm1(L->A, L->n);
    lapack_int info = LAPACKE_zgetrf_work(LAPACK_COL_MAJOR, n, n, L->A, n, p->ipiv);
    if (pv_couple_lapack_check((int)info, "zgetrf", "factor", q, err)) return -1;
    info = LAPACKE_zgecon_work(LAPACK_COL_MAJOR, '1', n, L->A, n, anorm, rcond, p->work, p->rwork);
    if (pv_couple_lapack_check((int)info, "zgecon", "condition estimate", q, err)) return -1;
    info = LAPACKE_zgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, L->A, n, p->ipiv, L->b, n);
    if (pv_couple_lapack_check((int)info, "zgetrs", "solve", q, err)) return -1;
    for (size_t j = L->col0; j < L->n; j++) L->b[j] *= p->cs[j];
    return 0;
}

/* Steps 2 and 3 on the whole system: the solution into x. */
static int solve_whole(pv_couple_plan *p, double q, double *rcond, pv_err *err)
{
    linsys L = {p->A, p->b, p->n, 2 * p->n3};
    if (equilibrate(p, &L, q, err) || factor_solve(p, &L, q, rcond, err)) return -1;
    memcpy(p->x, p->b, p->n * sizeof *p->x);
    return 0;
}

/* Steps 2 and 3 on the condensed system (condense.h), u_top substituted
 * back, and the solution's backward error on the whole system, which A and
 * b still are. Returns 0, or 1 for the whole system to be solved instead:
 * when the backward error exceeds PV_COUPLE_BERR_MAX, so the condensation is
 * never less accurate than the whole LU, and when a step fails (a singular
 * block, a zero, NaN or singular condensed system), so a failure is found
 * and named by the whole system's steps as before. */
static int solve_condensed(pv_couple_plan *p, double q, double *rcond)
{
    pv_condense *cd = &p->cd;
    pv_err ignored = {0};
    if (pv_condense_system(cd, p->A, p->b, p->S, p->bS)) return 1;
    linsys L = {p->S, p->bS, cd->nR, cd->n3};
    if (equilibrate(p, &L, q, &ignored) || factor_solve(p, &L, q, rcond, &ignored)) return 1;
    pv_condense_back(cd, p->bS, p->x);
    p->st.berr = pv_backward_error(p->A, p->n, p->x, p->b, p->work, p->rwork);
    return p->st.berr <= PV_COUPLE_BERR_MAX ? 0 : 1;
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

/* Step 4: the outputs from the solution. */
static int extract(const pv_couple_plan *p, double q, pv_couple_out *out, pv_err *err)
{
    const int M = p->E.M;
    const size_t n3 = p->n3, n = p->n;
    const double complex *x = p->x, (*K)[6][6] = (const double complex (*)[6][6])p->K;
    for (size_t i = 0; i < n3; i++) {
        out->u_top[i] = x[i];
        out->u_bot[i] = x[n3 + i];
    }
    /* traction on the ground = minus the traction on the layer's base */
    for (int c = 0; c < 3; c++)
        for (int m = 0; m < M; m++) {
            double complex t = 0;
            if (!(c == 1 && m == 0))
                for (int c2 = 0; c2 < 3; c2++)
                    t += K[m][3 + c][c2] * x[UT(c2, m)] + K[m][3 + c][3 + c2] * x[UB(c2, m)];
            out->Tg[UT(c, m)] = -t;
        }
    out->Fz_ground = 2 * p->E.a * out->Tg[UT(2, 0)];
    /* the embankment top on the centre line, and the rail's vertical displacement:
     * the mean of w_top (or of the plate) over its strip */
    out->top0[0] = out->top0[1] = out->top0[2] = 0;
    for (int m = 0; m < M; m++) {
        out->top0[0] += x[UT(0, m)];
        out->top0[2] += x[UT(2, m)];
    }
    out->nplate = out->nrail = 0;
    out->w_rail = out->rail_x = out->rail_y = 0;
    if (p->mortar) {
        pv_mortar_out mo;
        pv_mortar_extract(p->mortar, x + 2 * n3, out->top0, &mo);
        copy_mortar_out(out, &mo);
    } else {
        for (int m = 0; m < M; m++) out->w_rail += p->tt.wr[m] * x[UT(2, m)];
    }
    for (size_t i = 0; i < n; i++)
        if (!isfinite(creal(x[i])) || !isfinite(cimag(x[i])))
            return step_fail(err, "extract", q, "solution not finite (unknown %zu)", i);
    return 0;
}

int pv_couple_solve_plan(pv_couple_plan *p, double q, double omega, const double complex *C, pv_couple_out *out,
                         pv_err *err)
{
    if (assemble(p, q, omega, C, err)) return -1;
    p->st = (pv_couple_stats){.condensed = p->condense, .berr = 0};
    int rc = p->condense ? solve_condensed(p, q, &out->rcond) : 1;
    if (rc) {
        /* the condensation overwrote neither A nor b */
        p->st.condensed = 0;
        p->st.fell_back = p->condense;
        if (solve_whole(p, q, &out->rcond, err)) return -1;
    }
    return extract(p, q, out, err);
}

int pv_couple_solve(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                    pv_couple_out *out, pv_err *err)
{
    pv_couple_plan *p = pv_couple_plan_new(E, Mk, err);
    if (!p) return -1;
    int rc = pv_couple_solve_plan(p, q, omega, C, out, err);
    pv_couple_plan_free(p);
    return rc;
}
