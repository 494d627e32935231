/* One medium of the ground (a saturated Biot or a single-phase elastic
 * soil) at one frequency: what every ground kind (the half-space,
 * halfspace.h; a layered site, layered.h) builds its waves from, and the
 * names of the surface's hydraulic cases and of the response's components,
 * which every kind shares.
 *
 * Convention (docs/THEORY.md): fields ~ exp(i(q x + p y - w t)), z positive
 * downward into the ground, surface z = 0. Inputs are the tractions t_j
 * applied to the ground surface (force per area on the ground, j = x, y, z;
 * t_z > 0 pushes down), i.e. sigma_jz(0) = -t_j, and a hydraulic input h:
 *   permeable         p_f(0)       = h
 *   impermeable       w_z(0)       = h   (no relative fluid flux: the default)
 *   impermeable-dpdz  dp_f/dz(0)   = h   (the paper's simplification)
 *   leaky             i w w_z(0) - chi p_f(0) = h: the upward relative flux velocity
 *                     i w w_z (z down, exp(-i w t)) through a surface of conductance
 *                     chi (m/(Pa s), soil.chi) is chi p_f; chi -> infinity is
 *                     permeable, chi = 0 impermeable (docs/THEORY.md, "The leaky surface")
 * With h = 0 these are the paper's boundary cases; the h column is the
 * response to a prescribed surface pore pressure or flux (mixed boundaries). */
#ifndef PV_MEDIUM_H
#define PV_MEDIUM_H

#include <complex.h>

#include "soil.h"

typedef enum {
    PV_HYD_PERMEABLE = 0,
    PV_HYD_IMPERMEABLE = 1,
    PV_HYD_DPDZ = 2,
    PV_HYD_LEAKY = 3,
    PV_HYD_MIXED = 4
} pv_hydraulic;
/* The uniform surface conditions the ground solves itself (0 .. 3). */
#define PV_HYD_SURFACE_COUNT 4
/* Every case a stream can hold: the uniform ones and `mixed` (drained beside
 * the footprint, a leakage law on it: lib/ground/mixed.h), whose ground
 * functions are those of its drained base (pv_green treats it as permeable). */
#define PV_HYD_COUNT 5

const char *pv_hydraulic_name(pv_hydraulic h); /* "permeable", ... */
int pv_hydraulic_from_name(const char *name);  /* -1 if unknown */

/* Components of a response: indices into G[i][.]. */
enum { PV_UX = 0, PV_UY = 1, PV_UZ = 2, PV_PF = 3 };
/* Inputs: indices into G[.][j]. */
enum { PV_TX = 0, PV_TY = 1, PV_TZ = 2, PV_TH = 3 };

/* Everything of one medium that depends on the frequency only (complex
 * moduli, the three body-wave numbers and the polarisation factors). */
typedef struct {
    double omega;
    int elastic;
    int is_static;              /* w = 0: drained static closed form (Boussinesq-Cerruti) */
    double complex mu, lambda;  /* damped moduli */
    double complex beta;        /* m w^2 + i b w */
    double complex theta;       /* rho_f w^2 / beta */
    double complex L2[3];       /* squared wave numbers: fast P, slow P, S */
    double complex Pi[2];       /* pore pressure per unit potential, fast and slow P */
    double complex dL12;        /* L1^2 - L2^2 computed without cancellation */
    double alpha, M, rho, rho_f;
    double chi;                 /* surface conductance of the leaky case, m/(Pa s) */
    double b;                   /* eta / k of the soil (the static leaky case's seepage) */
    pv_soil soil;               /* what it was built from (pv_medium_damped) */
} pv_medium;

int pv_medium_init(pv_medium *m, const pv_soil *s, double omega, pv_err *err);

/* Own wave numbers. Where k is one of the medium's body-wave numbers
 * exactly (gamma_j = 0: an undamped medium, w != 0), its down- and up-going
 * waves j coincide. In a half-space that is a branch point, and the basis
 * evaluates the response's (finite) value there; the SH compliance alone,
 * 1 / (mu gamma_3), is infinite at k_s, a true singularity. In a layer of
 * finite thickness the response is regular there (it depends on gamma_j^2
 * only), but the two waves no longer span its solutions: the singularity is
 * removable, and a layered ground evaluates it by its limit (layered.c):
 * the response is analytic in the layer's damping, so the mean M of the
 * responses at damping +-eps and +-2 eps, extrapolated (4 M(eps) - M(2 eps)) / 3,
 * is the undamped one to O(eps^4).
 *
 * pv_medium_own_wave: which of m's waves (1 fast P, 2 slow P, 3 S; 0 none)
 * has k for its wave number exactly, as the wave basis forms gamma^2.
 * pv_medium_damped: m with its damping ratio moved by eps (either sign).
 * pv_medium_limit_step: the eps for that wave in a layer of thickness h:
 * |gamma h| = 1e-3 at it (eps at most 1e-4, for thin layers), so the round-off of the nearly repeated wave,
 * 1e-16 / |gamma h|, stays near 1e-13 and the truncation, eps^4 times the
 * response's fourth derivative in the damping, below it (tests/unit/test_own_waves.c). */
int pv_medium_own_wave(const pv_medium *m, double k);
void pv_medium_damped(const pv_medium *m, double eps, pv_medium *out);
double pv_medium_limit_step(const pv_medium *m, int wave, double h);

#endif
