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

/* The range of each soil parameter, in SI, as a user sets it: one table
 * for pvkernel's command line (its parameter table uses these bounds), site
 * files (each key=value as it is read, the refusal naming FILE:LINE and the
 * key) and every medium that pv_soil_check sees (presets, the media of a
 * site, a stream's case). Beyond them the wave numbers overflow or the
 * kernel's systems lose every digit: mu = 1e300 gave a NaN payload. */
#define PV_SOIL_MU_MIN 1e-3
#define PV_SOIL_MU_MAX 1e13
/* Young's modulus E = 2 mu (1 + nu), the other codes' input: given with nu,
 * mu = E / (2 (1 + nu)) is then held to mu's own range. */
#define PV_SOIL_E_MIN 1e-3
#define PV_SOIL_E_MAX 3e13
#define PV_SOIL_NU_MIN -0.999
#define PV_SOIL_NU_MAX 0.4999
#define PV_SOIL_RHO_MIN 1e-6
#define PV_SOIL_RHO_MAX 1e5
#define PV_SOIL_RHO_F_MIN 1e-12
#define PV_SOIL_RHO_F_MAX 1e5
#define PV_SOIL_M1_MIN 1e-12
#define PV_SOIL_M1_MAX 1e6
#define PV_SOIL_ALPHA_MIN 1e-12
#define PV_SOIL_ALPHA_MAX 1.0
#define PV_SOIL_BIOTM_MIN 1e-12
#define PV_SOIL_BIOTM_MAX 1e13
#define PV_SOIL_B_MIN 0.0
#define PV_SOIL_B_MAX 1e20
#define PV_SOIL_DELTA_MIN 0.0
#define PV_SOIL_DELTA_MAX 0.4999

typedef struct {
    const char *key; /* as pvkernel and site files spell it: mu, E, nu, rho, rho_f, m1, alpha, biotM, b, delta */
    int unit;        /* a pv_unit */
    double min, max; /* inclusive, SI */
    int fluid;       /* 1: a saturated medium's only (ignored when elastic) */
} pv_soil_range;

/* The table's row of key; NULL if key is not a soil parameter. */
const pv_soil_range *pv_soil_range_of(const char *key);
/* v (SI; text: as written, or NULL) against key's range: 0, or a usage
 * error "key=text (v unit) is outside the range [min, max] unit". */
int pv_soil_range_check(const char *key, const char *text, double v, pv_err *err);
/* The shear modulus of Young's modulus E and Poisson's ratio nu:
 * E / (2 (1 + nu)), exact when the quotient is representable. */
static inline double pv_soil_mu_of_E(double E, double nu) { return E / (2.0 * (1.0 + nu)); }

/* Checks ranges (the table above) and consistency; message names the parameter. */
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
