/* A floor as a resonator on the foundation (docs/BUILDING.md): one mode of
 * natural frequency f0 and damping ratio zeta whose base moves with the
 * foundation, x'' + 2 zeta w0 (x' - u') + w0^2 (x - u) = 0. In the project's
 * convention (fields ~ exp(-i w t)) the floor's motion per unit foundation
 * motion is
 *   H(f) = (w0^2 - 2 i zeta w0 w) / (w0^2 - w^2 - 2 i zeta w0 w),   w = 2 pi f,
 * |H(f0)| = sqrt(1 + 4 zeta^2) / (2 zeta), H(0) = 1, |H| -> 2 zeta f0 / f. A
 * causal filter's response to exp(+i w t) is conj(H). Storeys attenuate by a
 * fixed dB each (the manuals' floor-to-floor figure). */
#ifndef PV_BLDFLOOR_H
#define PV_BLDFLOOR_H

#include <complex.h>

double complex pv_floor_transfer(double f0, double zeta, double f);

/* The band's energy mean of |H|^2 between lo and hi (Hz), as dB (10 lg):
 * what the resonance adds to the band level of a spectrum flat in the band. */
double pv_floor_band_db(double f0, double zeta, double lo, double hi);

/* The storey attenuation in dB at floor k >= 0 above the ground floor: k
 * storeys of db_low each up to the fifth, db_high each above it. */
double pv_storey_db(int k, double db_low, double db_high);

#endif
