/* The ground's rotated-frame response tabulated in p at one q, with
 * error control: piecewise Chebyshev interpolants of degree 16 whose
 * trailing coefficients are below tol of their block's largest value, built
 * where the projection's nodes are dense enough to pay for them; elsewhere
 * (and where an interval will not converge) G is evaluated exactly.
 * docs/THEORY.md ("The tabulated layered kernel") gives the rules.
 *
 * A layered site's G costs a few microseconds per (k, w), the half-space's
 * a third of one; the projection asks for it at every quadrature node, and
 * the nodes follow the oscillation of the mode functions and of e^{i p y}
 * at far receivers, far more densely than G itself varies. */
#ifndef PV_GREENTABLE_H
#define PV_GREENTABLE_H

#include <complex.h>
#include <stddef.h>

#include "groundfreq.h"
#include "projection.h"

typedef struct pv_green_table pv_green_table;

/* Tabulates the ground hf (any kind, groundfreq.h; w != 0) at q and depth z for
 * the nhyd cases (with their surface flux if flux, z = 0), on p in [0, P].
 * quads (nquad of them, each sorted) are the nodes that will ask: a
 * stretch of p is tabulated only with fewer exact evaluations than half of
 * the nodes in it. Returns NULL (and sets err) on failure of memory. */
pv_green_table *pv_green_table_build(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                                     double z, int flux, double P, double tol, const pv_quad *const *quads,
                                     size_t nquad, pv_err *err);
void pv_green_table_free(pv_green_table *T);

/* Whether T serves these cases at (q, z) (with the flux if asked). */
int pv_green_table_serves(const pv_green_table *T, int nhyd, const pv_hydraulic *hyd, double q, double z,
                          int flux);

/* G (and if Fr is not NULL each case's rotated-frame surface flux per
 * (t_r, t_z, h)) of the cases asked, at p: interpolated in a tabulated
 * stretch, exact elsewhere. pv_green_table_serves must hold. */
void pv_green_table_cases(const pv_green_table *T, int nhyd, const pv_hydraulic *hyd, double p,
                          double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3]);

/* Counts: exact evaluations spent building, intervals tabulated. */
typedef struct {
    size_t evals, intervals;
} pv_green_table_stats;
void pv_green_table_get_stats(const pv_green_table *T, pv_green_table_stats *s);

#endif
