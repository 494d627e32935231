/* The half-space (saturated Biot or elastic) loaded on its surface: one
 * kind of ground (groundfreq.h), its transfer functions in the
 * frequency-wavenumber domain. The surface conditions and the convention
 * are medium.h's; docs/THEORY.md derives the solution. */
#ifndef PV_HALFSPACE_H
#define PV_HALFSPACE_H

#include "green.h"

/* The half-space of soil s at frequency w: g's only medium is its top.
 * Every groundfreq.h and green.h function then evaluates it; w = 0 is the
 * drained static closed form (Boussinesq-Cerruti). */
int pv_halfspace_init(pv_ground_freq *g, const pv_soil *s, double omega, pv_err *err);

#endif
