/* The ground's transfer functions in (x, y, z) components at (q, p): what
 * the projection and the mixed surface ask for, from the ground's exact
 * rotated response (groundfreq.h) or, where the ground carries a kernel
 * table that serves (q, z), interpolated from it (greentable.h). */
#ifndef PV_GREEN_H
#define PV_GREEN_H

#include <complex.h>

#include "groundfreq.h"

/* Response at depth z >= 0 to unit inputs: G[i][j], i in {ux, uy, uz, pf},
 * j in {tx, ty, tz, h}. Regular at k = sqrt(q^2 + p^2) = 0 except for w = 0,
 * where the static response grows like 1/k (callers must avoid k = 0).
 * Always exact. */
void pv_green(const pv_ground_freq *g, pv_hydraulic hyd, double q, double p, double z, double complex G[4][4]);

/* pv_green for several hydraulic cases at once, sharing the waves (the table where it serves). */
void pv_green_cases(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double q, double p, double z,
                    double complex (*G)[4][4]);

/* G at the surface (z = 0) as pv_green, and the upward relative flux
 * velocity through it, F[j] = i w w_z(0) per unit input j in {tx, ty, tz, h}
 * (m/s per Pa; at w = 0 the steady Darcy flux (1/b) dp_f/dz(0)). Elastic soil: F = 0. */
void pv_green_surface_flux(const pv_ground_freq *g, pv_hydraulic hyd, double q, double p, double complex G[4][4],
                           double complex F[4]);

/* pv_green_cases at z = 0 with the flux of each case's hydraulic input,
 * Fh[h] = F[PV_TH] of pv_green_surface_flux. (The traction columns' flux
 * needs no solve of its own: by reciprocity F_x = -i w G_xh, F_y = -i w G_yh,
 * F_z = i w G_zh, tested in tests/unit/test_mixed.c.) */
void pv_green_cases_flux(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double q, double p,
                         double complex (*G)[4][4], double complex *Fh);

#endif
