#include "soil.h"

#include <math.h>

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
    if (s->elastic) return 0;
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
    return 0;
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
