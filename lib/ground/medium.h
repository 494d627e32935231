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
} pv_medium;

int pv_medium_init(pv_medium *m, const pv_soil *s, double omega, pv_err *err);

#endif
