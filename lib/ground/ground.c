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
    pv_quad Q; /* the footprint's nodes; receivers off it build their own */
    if (pv_quad_build(&Q, &hf, q, 0.0, &gc->proj, err)) return -1;
    if (st) *st = (pv_ground_stats){.nodes = Q.n};
    int rc = 0;
    /* The mixed case runs as its drained base, then condenses its pressure
     * unknowns. With permeable in the list too, the base is computed once
     * (the list without the mixed slot) and copied into the mixed slot. */
    pv_hydraulic hyd[PV_HYD_COUNT];
    int mixed = -1, perm = -1, nrun = 0, base = -1;
    for (int h = 0; h < gc->nhyd; h++) {
        if (gc->hyd[h] == PV_HYD_MIXED) mixed = h;
        if (gc->hyd[h] == PV_HYD_PERMEABLE) perm = h;
    }
    for (int h = 0; h < gc->nhyd; h++)
        if (!(h == mixed && perm >= 0)) hyd[nrun++] = gc->hyd[h] == PV_HYD_MIXED ? PV_HYD_PERMEABLE : gc->hyd[h];
    for (int h = 0; h < nrun; h++)
        if (hyd[h] == PV_HYD_PERMEABLE) base = h;
    /* surface receivers on the footprint's nodes reuse the compliance's G, and
     * so does the mixed surface (with the flux of its base) */
    int keep = mixed >= 0;
    for (size_t r = 0; r < gc->nr; r++) keep |= R && pv_receiver_on_footprint(&gc->rc[r], gc->proj.a);
    double complex(*Gkeep)[4][4] = NULL, *Fhkeep = NULL;
    if (C && keep &&
        (!(Gkeep = malloc(Q.n * (size_t)nrun * sizeof *Gkeep)) ||
         (mixed >= 0 && !(Fhkeep = malloc(Q.n * (size_t)nrun * sizeof *Fhkeep))))) {
        free(Gkeep);
        pv_quad_free(&Q);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory keeping G at %zu nodes", Q.n);
    }
    /* with a table, the surface receivers' own nodes once: it counts them and
     * the projection uses them */
    int tabulate = gc->interp > 0 && !hf.top.is_static;
    size_t nrq = R && tabulate ? gc->nr : 0;
    pv_quad *own = calloc(nrq + 1, sizeof *own);
    const pv_quad **rq = calloc(nrq + 1, sizeof *rq);
    if (!own || !rq) rc = pv_fail(err, PV_ERR_RUNTIME, "out of memory for the receivers' nodes");
    else if (nrq && receiver_quads(gc, &hf, q, &Q, own, rq, err)) rc = -1;
    pv_green_table *tab = NULL;
    if (!rc && tabulate && !(tab = surface_table(gc, &hf, q, &Q, nrq ? rq : NULL, nrun, hyd, mixed >= 0, err)))
        rc = -1;
    hf.tab = tab;
    if (tab && st) {
        pv_green_table_stats ts;
        pv_green_table_get_stats(tab, &ts);
        st->table_evals = ts.evals;
        st->table_intervals = ts.intervals;
    }
    pv_mixed_blocks B = {0};
    size_t N = pv_proj_size(gc->proj.M), nrm = R ? gc->nr : 0;
    if (!rc && mixed >= 0 && pv_mixed_blocks_new(&B, gc->proj.M, gc->proj.pfun, nrm, err)) rc = -1;
    if (!rc && C) rc = pv_project_compliance_keep(&hf, nrun, hyd, q, &Q, &gc->proj, C, Gkeep, Fhkeep, err);
    pv_receivers_pressure rp = {B.K, base, B.Rp};
    if (!rc && R && gc->nr)
        rc = pv_project_receivers_pressure(&hf, nrun, hyd, q, &Q, nrq ? rq : NULL, &gc->proj, gc->nr, gc->rc,
                                           (const double complex(*)[4][4])Gkeep, mixed >= 0 ? &rp : NULL, R, err);
    if (!rc && nrun < gc->nhyd) { /* open the mixed slot: later blocks move up one, perm's is copied */
        size_t lc = pv_ground_compliance_len(gc) / gc->nhyd, lr = pv_ground_receivers_len(gc) / gc->nhyd;
        for (int h = gc->nhyd - 1; h > mixed; h--) {
            if (C) memcpy(C + h * lc, C + (h - 1) * lc, lc * sizeof *C);
            if (R) memcpy(R + h * lr, R + (h - 1) * lr, lr * sizeof *R);
        }
        if (C) memcpy(C + mixed * lc, C + perm * lc, lc * sizeof *C);
        if (R) memcpy(R + mixed * lr, R + perm * lr, lr * sizeof *R);
    }
    if (!rc && mixed >= 0) {
        pv_mixed_nodes kn = {(const double complex(*)[4][4])Gkeep, Fhkeep, nrun, base};
        rc = pv_mixed_project(&hf, q, &Q, &gc->proj, Fhkeep ? &kn : NULL, &B, err);
        pv_mixed_surface_pressure(&B, gc->proj.a, gc->rc);
        if (!rc)
            rc = pv_mixed_condense(&B, gc->proj.a, gc->soil.chi, q, C ? C + (size_t)mixed * N * N : NULL,
                                   R ? R + (size_t)mixed * gc->nr * 4 * N : NULL, err);
    }
    pv_mixed_blocks_free(&B);
    pv_green_table_free(tab);
    for (size_t r = 0; own && r < nrq; r++) pv_quad_free(&own[r]); /* empty where Q served */
    free(own);
    free(rq);
    free(Fhkeep);
    free(Gkeep);
    pv_quad_free(&Q);
    return rc;
}
