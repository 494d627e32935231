/* Soil (ground) parameters: a fully saturated Biot medium, or a single-phase
 * (visco)elastic one. All SI. docs/THEORY.md gives the convention. */
#ifndef PV_SOIL_H
#define PV_SOIL_H

#include <complex.h>

#include "pv_common.h"

typedef struct {
    double lambda; /* drained Lame constant of the skeleton, Pa */
    double mu;     /* shear modulus, Pa */
    double rho;    /* bulk density of the saturated soil, kg/m^3 */
    double rho_f;  /* pore-fluid density, kg/m^3 */
    double m;      /* density-like parameter m1 (= rho_f * tortuosity / n), kg/m^3 */
    double alpha;  /* Biot effective-stress coefficient, - */
    double M;      /* Biot modulus, Pa */
    double b;      /* eta / permeability, N s/m^4 */
    double delta;  /* hysteretic damping ratio: mu* = mu (1 - 2 i delta sgn w) */
    double chi;    /* surface leakage conductance, m/(Pa s): the leaky surface's outflow per
                      unit pore pressure (PV_HYD_LEAKY; 0 unless given) */
    int elastic;   /* 1: single-phase medium, fluid parameters ignored */
} pv_soil;

/* Checks ranges and consistency; message names the parameter. */
int pv_soil_check(const pv_soil *s, pv_err *err);

/* Low-frequency wave speeds (undamped): S = sqrt(mu/rho), undrained P =
 * sqrt((lambda + 2 mu + alpha^2 M)/rho) (drained for an elastic soil). */
double pv_soil_cs(const pv_soil *s);
double pv_soil_cp_undrained(const pv_soil *s);

/* The Rayleigh wave number from the S wave number k_s (or slowness from
 * slowness) for Poisson's ratio nu, by Viktorov's approximation
 * c_R / c_s = (0.87 + 1.12 nu) / (1 + nu). */
static inline double complex pv_rayleigh_from_s(double complex ks, double nu)
{
    return ks * (1.0 + nu) / (0.87 + 1.12 * nu);
}

#endif

/* Named parameter sets (docs/TOOLS-kernel.md, "The soil"):
 *   paper            the paper's Table 4, b = 1e6 N s/m^4, rho = 1816 read as the
 *                    density of the whole saturated soil (see rho_reading)
 *   paper-lowperm    the same with b = 1e9 N s/m^4
 *   paper-elastic    the paper's skeleton as a single-phase viscoelastic soil
 *   paper-fluidless  the paper's own elastic limit: rho_f = b = M = alpha = 1e-4
 *   notes            the physics notes' undamped test case
 * Returns -1 for an unknown name. */
int pv_soil_preset(const char *name, pv_soil *s);
/* The preset names, "a|b|c", for usage texts and the tools' parameter tables. */
#define PV_SOIL_PRESETS "paper|paper-lowperm|paper-elastic|paper-fluidless|notes"
const char *pv_soil_preset_names(void); /* PV_SOIL_PRESETS */
