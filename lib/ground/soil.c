#include "soil.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "units.h"

static const pv_soil_range ranges[] = {
    {"mu", PV_U_STRESS, PV_SOIL_MU_MIN, PV_SOIL_MU_MAX, 0},
    {"E", PV_U_STRESS, PV_SOIL_E_MIN, PV_SOIL_E_MAX, 0},
    {"nu", PV_U_NONE, PV_SOIL_NU_MIN, PV_SOIL_NU_MAX, 0},
    {"rho", PV_U_DENSITY, PV_SOIL_RHO_MIN, PV_SOIL_RHO_MAX, 0},
    {"rho_f", PV_U_DENSITY, PV_SOIL_RHO_F_MIN, PV_SOIL_RHO_F_MAX, 1},
    {"m1", PV_U_DENSITY, PV_SOIL_M1_MIN, PV_SOIL_M1_MAX, 1},
    {"alpha", PV_U_NONE, PV_SOIL_ALPHA_MIN, PV_SOIL_ALPHA_MAX, 1},
    {"biotM", PV_U_STRESS, PV_SOIL_BIOTM_MIN, PV_SOIL_BIOTM_MAX, 1},
    {"b", PV_U_VISCOUS, PV_SOIL_B_MIN, PV_SOIL_B_MAX, 1},
    {"delta", PV_U_NONE, PV_SOIL_DELTA_MIN, PV_SOIL_DELTA_MAX, 0},
};

const pv_soil_range *pv_soil_range_of(const char *key)
{
    for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++)
        if (strcmp(key, ranges[i].key) == 0) return &ranges[i];
    return NULL;
}

int pv_soil_range_check(const char *key, const char *text, double v, pv_err *err)
{
    const pv_soil_range *r = pv_soil_range_of(key);
    if (!r) return pv_fail(err, PV_ERR_USAGE, "internal error: '%s' is not a soil parameter", key);
    if (v >= r->min && v <= r->max) return 0;
    const char *unit = pv_unit_si((pv_unit)r->unit), *sp = *unit ? " " : "";
    char shown[96];
    if (text) snprintf(shown, sizeof shown, "%s (%g%s%s)", text, v, sp, unit);
    else snprintf(shown, sizeof shown, "%g%s%s", v, sp, unit);
    return pv_fail(err, PV_ERR_USAGE, "%s=%s is outside the range [%g, %g]%s%s", key, shown, r->min, r->max,
                   sp, unit);
}

/* The stored parameters of s against the table (nu is checked where it is
 * given: lambda from it moves it by round-off). */
static int soil_in_ranges(const pv_soil *s, pv_err *err)
{
    const struct {
        const char *key;
        double v;
    } v[] = {{"mu", s->mu}, {"rho", s->rho}, {"delta", s->delta}, {"rho_f", s->rho_f},
             {"m1", s->m},  {"alpha", s->alpha}, {"biotM", s->M}, {"b", s->b}};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        if (s->elastic && pv_soil_range_of(v[i].key)->fluid) break; /* the fluid's come last */
        if (pv_soil_range_check(v[i].key, NULL, v[i].v, err)) {
            char msg[sizeof err->msg];
            snprintf(msg, sizeof msg, "%s", err->msg);
            return pv_fail(err, PV_ERR_USAGE, "soil parameter %s", msg);
        }
    }
    return 0;
}

int pv_soil_check(const pv_soil *s, pv_err *err)
{
    const double v[] = {s->lambda, s->mu, s->rho, s->rho_f, s->m, s->alpha, s->M, s->b, s->delta};
    const char *name[] = {"lambda", "mu", "rho", "rho_f", "m", "alpha", "M", "b", "delta"};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i]))
            return pv_fail(err, PV_ERR_USAGE, "soil parameter %s is not a finite number", name[i]);
    if (!(s->mu > 0)) return pv_fail(err, PV_ERR_USAGE, "soil shear modulus mu=%g must be > 0", s->mu);
    /* nu = lambda / (2 (lambda + mu)) in (-1, 0.5)  <=>  lambda > -2 mu / 3 */
    if (!(s->lambda > -2.0 * s->mu / 3.0))
        return pv_fail(err, PV_ERR_USAGE,
                       "soil lambda=%g with mu=%g gives Poisson's ratio outside (-1, 0.5)",
                       s->lambda, s->mu);
    if (!(s->rho > 0)) return pv_fail(err, PV_ERR_USAGE, "soil density rho=%g must be > 0", s->rho);
    if (!(s->delta >= 0 && s->delta < 0.5))
        return pv_fail(err, PV_ERR_USAGE, "soil damping delta=%g must be in [0, 0.5)", s->delta);
    if (!(s->chi >= 0 && isfinite(s->chi)))
        return pv_fail(err, PV_ERR_USAGE, "surface conductance chi=%g must be a finite number >= 0", s->chi);
    if (s->elastic) return soil_in_ranges(s, err);
    if (!(s->rho_f > 0)) return pv_fail(err, PV_ERR_USAGE, "fluid density rho_f=%g must be > 0", s->rho_f);
    if (!(s->m > 0)) return pv_fail(err, PV_ERR_USAGE, "density-like parameter m=%g must be > 0", s->m);
    if (!(s->alpha > 0 && s->alpha <= 1))
        return pv_fail(err, PV_ERR_USAGE, "Biot coefficient alpha=%g must be in (0, 1]", s->alpha);
    if (!(s->M > 0)) return pv_fail(err, PV_ERR_USAGE, "Biot modulus M=%g must be > 0", s->M);
    if (!(s->b >= 0)) return pv_fail(err, PV_ERR_USAGE, "b = eta/k = %g must be >= 0", s->b);
    if (!(s->rho_f < s->rho))
        return pv_fail(err, PV_ERR_USAGE, "fluid density rho_f=%g must be below the soil density rho=%g",
                       s->rho_f, s->rho);
    /* Positive kinetic energy of the two-phase mixture needs rho m > rho_f^2. */
    if (!(s->rho * s->m > s->rho_f * s->rho_f))
        return pv_fail(err, PV_ERR_USAGE, "rho * m = %g must exceed rho_f^2 = %g", s->rho * s->m,
                       s->rho_f * s->rho_f);
    return soil_in_ranges(s, err);
}

double pv_soil_cs(const pv_soil *s) { return sqrt(s->mu / s->rho); }

double pv_soil_cp_undrained(const pv_soil *s)
{
    double K = s->lambda + 2.0 * s->mu + (s->elastic ? 0.0 : s->alpha * s->alpha * s->M);
    return sqrt(K / s->rho);
}

#include <string.h>

typedef struct {
    const char *name;
    pv_soil s;
} preset;

/* Table 4: mu = 6 MPa, nu = 0.35 => lambda = 2 mu nu / (1 - 2 nu) = 14 MPa. */
#define PAPER_SKELETON .lambda = 14e6, .mu = 6e6, .rho = 1816, .delta = 0.05
static const preset presets[] = {
    {"paper", {PAPER_SKELETON, .rho_f = 1000, .m = 2500, .alpha = 0.97, .M = 5e9, .b = 1e6}},
    {"paper-lowperm", {PAPER_SKELETON, .rho_f = 1000, .m = 2500, .alpha = 0.97, .M = 5e9, .b = 1e9}},
    {"paper-elastic", {PAPER_SKELETON, .elastic = 1}},
    {"paper-fluidless", {PAPER_SKELETON, .rho_f = 1e-4, .m = 2500, .alpha = 1e-4, .M = 1e-4, .b = 1e-4}},
    {"notes", {.lambda = 20e6, .mu = 10e6, .rho = 1990, .rho_f = 1000, .m = 2500, .alpha = 1,
               .M = 5.625e9, .b = 9.81e7, .delta = 0}},
};

int pv_soil_preset(const char *name, pv_soil *s)
{
    for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++)
        if (strcmp(name, presets[i].name) == 0) {
            *s = presets[i].s;
            return 0;
        }
    return -1;
}

const char *pv_soil_preset_names(void)
{
    return PV_SOIL_PRESETS;
}
