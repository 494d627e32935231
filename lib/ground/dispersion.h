/* The guided surface-wave modes of a layered elastic site, found by
 * counting, not by scanning (docs/SITES.md, "Which mode is which").
 *
 * At a frequency w and a trial phase velocity c below the half-space's S
 * speed, the number of modes slower than c is the number of negative
 * eigenvalues of the site's dynamic stiffness matrix K(w, k = w/c)
 * (Wittrick & Williams 1971, the count Kausel's stiffness-matrix method of
 * layered soils uses): each layer is cut into sublayers thin enough that
 * none has a clamped natural frequency below w (h < pi c_s / (2 w): the
 * Rayleigh quotient of a clamped layer is at least mu (pi/h)^2 / rho), so
 * the count's J_0 term is 0, and the negative eigenvalues are summed over
 * the 2x2 pivots of K's block LDL^T (Sylvester's inertia). The count is
 * exact: it needs no scan step and no root of the secular function, so mode
 * m is the m-th jump of the count in c, whatever the modes' spacing.
 *
 * The count is of the undamped site (delta ignored) and of single-phase
 * (elastic) media only; a saturated medium has no such count here, and
 * pv_disp_countable says so. The count takes the modes' phase velocity to
 * fall as k rises at fixed w (positive group velocity), which holds for
 * layered ground on a half-space but not for every plate. */
#ifndef PV_DISPERSION_H
#define PV_DISPERSION_H

#include <stddef.h>

#include "layered.h"

/* 1 when every medium of s is elastic (the count applies), else 0 with the
 * reason in why. */
int pv_disp_countable(const pv_site *s, char *why, size_t len);

/* The fastest phase velocity the count reaches: the half-space's S speed
 * (above it the half-space radiates and the modes are leaky). */
double pv_disp_c_limit(const pv_site *s);

/* The number of modes slower than c at w (> 0), for 0 < c < the limit;
 * -1 when c is outside it or the site would need more than
 * PV_DISP_SUBLAYERS_MAX sublayers (c far below every S speed). */
#define PV_DISP_SUBLAYERS_MAX 20000
long pv_disp_count(const pv_site *s, double omega, double c);

/* Mode m's (1: the fundamental) phase velocity at w between clo and chi
 * (chi clipped just below the limit), by bisection on the count to a
 * relative 1e-13; NaN when fewer than m modes are slower than chi, or when
 * m - 1 or more are already slower than clo. */
double pv_disp_mode_speed(const pv_site *s, double omega, int m, double clo, double chi);

/* For tests: the dynamic stiffness of one elastic medium, 4x4 (a layer of
 * thickness h > 0: [top; bottom] displacements (u_x, -i u_z) to nodal
 * forces) or 2x2 (h = 0: the half-space, for w/k below its S speed), in the
 * real variables that make it symmetric. Returns 0, or -1 where undefined. */
int pv_disp_stiffness(const pv_soil *m, double omega, double k, double h, double K[4][4]);

#endif
