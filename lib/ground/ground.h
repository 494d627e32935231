/* One pvkernel case: the ground, the moving load and what to project, and the
 * per-q computation shared by the tool, the tests and the benchmark. */
#ifndef PV_GROUND_H
#define PV_GROUND_H

#include "halfspace.h"
#include "layered.h"
#include "projection.h"

typedef struct {
    pv_soil soil;            /* the half-space, or a layered site's top layer */
    const pv_site *site;     /* a layered site (layered.h); NULL: the half-space soil */
    double V;     /* train speed, m/s (> 0) */
    double Omega; /* circular frequency of the load, rad/s: w = Omega + q V */
    pv_proj_opts proj;
    int nhyd;
    pv_hydraulic hyd[PV_HYD_COUNT];
    size_t nr;
    const pv_receiver *rc;
    double interp; /* relative tolerance of the kernel tabulated per q
                      (greentable.h); 0: G exact at every node */
} pv_ground_case;

/* Uniform wave-number grid q_n = (n - nq/2 + 1/2) dq: symmetric about 0 and
 * never on q = 0 itself (where a constant load's displacement diverges). */
typedef struct {
    size_t nq;
    double dq;
} pv_qgrid;

static inline double pv_qgrid_at(const pv_qgrid *g, size_t n)
{
    return ((double)n - 0.5 * (double)g->nq + 0.5) * g->dq;
}

/* Default grid for a time window T (s) and receiver frequencies up to fmax
 * (Hz) around the load frequency: dq = 2 pi / (V T), nq the next power of two
 * covering |q| <= 2 pi fmax / V. */
int pv_qgrid_default(double V, double T, double fmax, pv_qgrid *g, pv_err *err);

/* Sizes of the outputs of pv_ground_at. */
size_t pv_ground_compliance_len(const pv_ground_case *gc); /* nhyd * N * N */
size_t pv_ground_receivers_len(const pv_ground_case *gc);  /* nhyd * nr * 4 * N */

/* What one q cost: the footprint's quadrature nodes, and the
 * kernel table's exact evaluations and intervals (0, 0: no table). */
typedef struct {
    size_t nodes, table_evals, table_intervals;
} pv_ground_stats;

/* Computes, for wave number q (w = Omega + q V), the compliance and receiver
 * functions of every hydraulic case, laid out [hyd][...] as in projection.h.
 * st (may be NULL) receives what it cost. */
int pv_ground_at(const pv_ground_case *gc, double q, double complex *C, double complex *R,
                 pv_ground_stats *st, pv_err *err);

#endif
