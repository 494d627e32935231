#include "ground.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "limits.h"
#include "greentable.h"
#include "mixed.h"

int pv_qgrid_default(double V, double T, double fmax, pv_qgrid *g, pv_err *err)
{
    if (!(V > 0) || !(T > 0) || !(fmax > 0))
        return pv_fail(err, PV_ERR_USAGE, "q grid needs speed, window and fmax > 0");
    g->dq = 2.0 * M_PI / (V * T);
    double qmax = 2.0 * M_PI * fmax / V;
    /* the count is derived from user numbers: bound it before looping */
    double need = 2.0 * qmax / g->dq;
    if (!(need <= (double)PV_NQ_MAX))
        return pv_fail(err, PV_ERR_USAGE,
                       "window=%g s and fmax=%g Hz at %g m/s need %.3g q samples, more than the %ld "
                       "allowed: shorten window or lower fmax", T, fmax, V, need, (long)PV_NQ_MAX);
    size_t n = 16;
    while ((double)n < need) n *= 2;
    g->nq = n;
    return 0;
}

size_t pv_ground_compliance_len(const pv_ground_case *gc)
{
    size_t N = pv_proj_size(gc->proj.M);
    return (size_t)gc->nhyd * N * N;
}

size_t pv_ground_receivers_len(const pv_ground_case *gc)
{
    return (size_t)gc->nhyd * gc->nr * 4 * pv_proj_size(gc->proj.M);
}

/* The surface receivers' nodes, built once for the surface table and the
 * projection: the footprint's Q where it serves (own[r] left empty); depth
 * receivers' are left to the projection (rq[r] NULL). */
static int receiver_quads(const pv_ground_case *gc, const pv_ground_freq *hf, double q, const pv_quad *Q, pv_quad *own,
                          const pv_quad **rq, pv_err *err)
{
    for (size_t r = 0; r < gc->nr; r++) {
        if (gc->rc[r].z != 0.0) continue;
        int shared = pv_receiver_quad(hf, q, Q, &gc->proj, &gc->rc[r], &own[r], err);
        if (shared < 0) return -1;
        rq[r] = shared ? Q : &own[r];
    }
    return 0;
}

/* The ground's surface table at q, paid for by the nodes that will ask at
 * z = 0: the footprint's and the surface receivers' own (rq; NULL: none). */
static pv_green_table *surface_table(const pv_ground_case *gc, const pv_ground_freq *hf, double q, const pv_quad *Q,
                                     const pv_quad *const *rq, int nrun, const pv_hydraulic *hyd, int flux,
                                     pv_err *err)
{
    size_t nq = 1;
    const pv_quad **quads = calloc(gc->nr + 1, sizeof *quads);
    if (!quads) {
        pv_fail(err, PV_ERR_RUNTIME, "out of memory tabulating the kernel");
        return NULL;
    }
    quads[0] = Q;
    for (size_t r = 0; rq && r < gc->nr; r++)
        if (rq[r] && rq[r] != Q) quads[nq++] = rq[r];
    pv_green_table *T = pv_green_table_build(hf, nrun, hyd, q, 0.0, flux, Q->P, gc->interp, quads, nq, err);
    free(quads);
    return T;
}

/* The cases that run: the mixed case runs as its drained base, then
 * condenses its pressure unknowns. With permeable in the list too, the base
 * is computed once (the list without the mixed slot) and copied into the
 * mixed slot. */
typedef struct {
    pv_hydraulic hyd[PV_HYD_COUNT];
    int nrun;
    int mixed, perm, base; /* the mixed, permeable slots of the case and the base's run; -1: none */
} case_runs;

static void plan_runs(const pv_ground_case *gc, case_runs *cr)
{
    cr->mixed = cr->perm = cr->base = -1;
    cr->nrun = 0;
    for (int h = 0; h < gc->nhyd; h++) {
        if (gc->hyd[h] == PV_HYD_MIXED) cr->mixed = h;
        if (gc->hyd[h] == PV_HYD_PERMEABLE) cr->perm = h;
    }
    for (int h = 0; h < gc->nhyd; h++)
        if (!(h == cr->mixed && cr->perm >= 0))
            cr->hyd[cr->nrun++] = gc->hyd[h] == PV_HYD_MIXED ? PV_HYD_PERMEABLE : gc->hyd[h];
    for (int h = 0; h < cr->nrun; h++)
        if (cr->hyd[h] == PV_HYD_PERMEABLE) cr->base = h;
}

/* What one q holds besides the ground: the footprint's nodes, G kept at
 * them, the surface receivers' own nodes and the kernel table. */
typedef struct {
    pv_quad Q;
    double complex (*Gkeep)[4][4], *Fhkeep;
    size_t nrq; /* surface receivers' nodes built here (with a table) */
    pv_quad *own;
    const pv_quad **rq;
    pv_green_table *tab;
} q_work;

static void q_work_free(q_work *qw)
{
    pv_green_table_free(qw->tab);
    for (size_t r = 0; qw->own && r < qw->nrq; r++) pv_quad_free(&qw->own[r]); /* empty where Q served */
    free(qw->own);
    free(qw->rq);
    free(qw->Fhkeep);
    free(qw->Gkeep);
    pv_quad_free(&qw->Q);
}

/* Surface receivers on the footprint's nodes reuse the compliance's G, and
 * so does the mixed surface (with the flux of its base). */
static int keep_green(const pv_ground_case *gc, int want_C, int want_R, const case_runs *cr, q_work *qw,
                      pv_err *err)
{
    int keep = cr->mixed >= 0;
    for (size_t r = 0; r < gc->nr; r++) keep |= want_R && pv_receiver_on_footprint(&gc->rc[r], gc->proj.a);
    size_t n = qw->Q.n * (size_t)cr->nrun;
    if (want_C && keep &&
        (!(qw->Gkeep = malloc(n * sizeof *qw->Gkeep)) ||
         (cr->mixed >= 0 && !(qw->Fhkeep = malloc(n * sizeof *qw->Fhkeep)))))
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory keeping G at %zu nodes", qw->Q.n);
    return 0;
}

/* With a table, the surface receivers' own nodes once (it counts them and
 * the projection uses them), then the table; its counts into st. */
static int tabulate(const pv_ground_case *gc, pv_ground_freq *hf, double q, int want_R, const case_runs *cr,
                    q_work *qw, pv_ground_stats *st, pv_err *err)
{
    int table = gc->interp > 0 && !hf->top.is_static;
    qw->nrq = want_R && table ? gc->nr : 0;
    qw->own = calloc(qw->nrq + 1, sizeof *qw->own);
    qw->rq = calloc(qw->nrq + 1, sizeof *qw->rq);
    if (!qw->own || !qw->rq) return pv_fail(err, PV_ERR_RUNTIME, "out of memory for the receivers' nodes");
    if (qw->nrq && receiver_quads(gc, hf, q, &qw->Q, qw->own, qw->rq, err)) return -1;
    if (!table) return 0;
    qw->tab = surface_table(gc, hf, q, &qw->Q, qw->nrq ? qw->rq : NULL, cr->nrun, cr->hyd, cr->mixed >= 0, err);
    if (!qw->tab) return -1;
    hf->tab = qw->tab;
    if (st) {
        pv_green_table_stats ts;
        pv_green_table_get_stats(qw->tab, &ts);
        st->table_evals = ts.evals;
        st->table_intervals = ts.intervals;
    }
    return 0;
}

/* Opens the mixed slot: later blocks move up one, the permeable one's is copied in. */
static void open_mixed_slot(const pv_ground_case *gc, const case_runs *cr, double complex *C, double complex *R)
{
    size_t lc = pv_ground_compliance_len(gc) / gc->nhyd, lr = pv_ground_receivers_len(gc) / gc->nhyd;
    for (int h = gc->nhyd - 1; h > cr->mixed; h--) {
        if (C) memcpy(C + h * lc, C + (h - 1) * lc, lc * sizeof *C);
        if (R) memcpy(R + h * lr, R + (h - 1) * lr, lr * sizeof *R);
    }
    if (C) memcpy(C + cr->mixed * lc, C + cr->perm * lc, lc * sizeof *C);
    if (R) memcpy(R + cr->mixed * lr, R + cr->perm * lr, lr * sizeof *R);
}

/* The projections of the runs, and the mixed surface's condensation into its slot. */
static int project_cases(const pv_ground_case *gc, const pv_ground_freq *hf, double q, const case_runs *cr,
                         q_work *qw, double complex *C, double complex *R, pv_err *err)
{
    pv_mixed_blocks B = {0};
    size_t N = pv_proj_size(gc->proj.M), nrm = R ? gc->nr : 0;
    int rc = 0, mixed = cr->mixed;
    if (mixed >= 0 && pv_mixed_blocks_new(&B, gc->proj.M, gc->proj.pfun, nrm, err)) rc = -1;
    if (!rc && C)
        rc = pv_project_compliance_keep(hf, cr->nrun, cr->hyd, q, &qw->Q, &gc->proj, C, qw->Gkeep, qw->Fhkeep, err);
    pv_receivers_pressure rp = {B.K, cr->base, B.Rp};
    if (!rc && R && gc->nr)
        rc = pv_project_receivers_pressure(hf, cr->nrun, cr->hyd, q, &qw->Q, qw->nrq ? qw->rq : NULL, &gc->proj,
                                           gc->nr, gc->rc, (const double complex(*)[4][4])qw->Gkeep,
                                           mixed >= 0 ? &rp : NULL, R, err);
    if (!rc && cr->nrun < gc->nhyd) open_mixed_slot(gc, cr, C, R);
    if (!rc && mixed >= 0) {
        pv_mixed_nodes kn = {(const double complex(*)[4][4])qw->Gkeep, qw->Fhkeep, cr->nrun, cr->base};
        rc = pv_mixed_project(hf, q, &qw->Q, &gc->proj, qw->Fhkeep ? &kn : NULL, &B, err);
        pv_mixed_surface_pressure(&B, gc->proj.a, gc->rc);
        if (!rc)
            rc = pv_mixed_condense(&B, gc->proj.a, gc->soil.chi, q, C ? C + (size_t)mixed * N * N : NULL,
                                   R ? R + (size_t)mixed * gc->nr * 4 * N : NULL, err);
    }
    pv_mixed_blocks_free(&B);
    return rc;
}

int pv_ground_at(const pv_ground_case *gc, double q, double complex *C, double complex *R,
                 pv_ground_stats *st, pv_err *err)
{
    double w = gc->Omega + q * gc->V;
    /* w = 0 with q != 0 is a regular static point (drained closed form) */
    if (w == 0.0 && q == 0.0)
        return pv_fail(err, PV_ERR_USAGE, "q = 0 with w = 0: the static line load diverges; the q "
                                          "grid must avoid q = 0 for a constant load");
    pv_ground_freq hf;
    pv_layers_freq lay;
    if (gc->site ? pv_layers_freq_init(&lay, gc->site, w, &hf, err) : pv_halfspace_init(&hf, &gc->soil, w, err))
        return -1;
    q_work qw = {0}; /* the footprint's nodes; receivers off it build their own */
    if (pv_quad_build(&qw.Q, &hf, q, 0.0, &gc->proj, err)) return -1;
    if (st) *st = (pv_ground_stats){.nodes = qw.Q.n};
    case_runs cr;
    plan_runs(gc, &cr);
    int rc = keep_green(gc, C != NULL, R != NULL, &cr, &qw, err);
    if (!rc) rc = tabulate(gc, &hf, q, R != NULL, &cr, &qw, st, err);
    if (!rc) rc = project_cases(gc, &hf, q, &cr, &qw, C, R, err);
    q_work_free(&qw);
    return rc;
}
