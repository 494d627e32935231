/* What users type, read one way everywhere (issue 21): the decimal number
 * reader of every text format, and the soil range table that the command
 * line, site files and presets share. */
#include <string.h>

#include "harness.h"
#include "sitefile.h"
#include "soil.h"
#include "train.h"
#include "units.h"

static void decimals(void)
{
    static const struct {
        const char *s;
        double v;
    } ok[] = {{"0", 0}, {"-2.5", -2.5}, {"+3e-7", 3e-7}, {".5", 0.5}, {"7.", 7}, {"1E+3", 1e3}, {"152", 152}};
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
        double v = NAN;
        char name[64];
        snprintf(name, sizeof name, "decimal/ok/%s", ok[i].s);
        CHECK(name, pv_parse_decimal(ok[i].s, &v) == PV_DEC_OK && v == ok[i].v, "'%s' read as %g", ok[i].s, v);
    }
    /* what strtod takes and a user never meant as a number */
    static const char *const none[] = {"0x98", "0x1p4", "0X10", "inf", "-inf", "infinity", "nan", "nan(1)",
                                       " 5", "5 ", "1.5.2", "1e5x", "", "+", ".", "e5", "1e"};
    for (size_t i = 0; i < sizeof none / sizeof none[0]; i++) {
        double v = -1;
        char name[64];
        snprintf(name, sizeof name, "decimal/refused/'%s'", none[i]);
        CHECK(name, pv_parse_decimal(none[i], &v) == PV_DEC_NONE && v == -1, "accepted as %g", v);
    }
    double v;
    CHECK("decimal/range/1e400", pv_parse_decimal("1e400", &v) == PV_DEC_RANGE, "not a range error");
    CHECK("decimal/range/1e-320", pv_parse_decimal("1e-320", &v) == PV_DEC_RANGE, "subnormal taken");
    size_t n = 0;
    CHECK("decimal/prefix", pv_decimal_read("2.5,3", &v, &n) == PV_DEC_OK && n == 3 && v == 2.5, "n=%zu", n);
    CHECK("decimal/prefix-hex", pv_decimal_read("0x2,3", &v, &n) == PV_DEC_NONE, "hex prefix read");
    long l = 0;
    CHECK("integer/ok", pv_parse_integer("-42", &l) == 0 && l == -42, "%ld", l);
    CHECK("integer/hex", pv_parse_integer("0x10", &l) != 0, "0x10 taken");
    CHECK("integer/blank", pv_parse_integer(" 1", &l) != 0, "' 1' taken");
    CHECK("integer/overflow", pv_parse_integer("99999999999999999999", &l) != 0, "overflow taken");
    CHECK("quantity/hex", pv_parse_quantity("0x98kN", PV_U_FORCE, &v, &(pv_err){0}) != 0, "0x98kN taken");
}

static void trains(void)
{
    pv_train t;
    pv_err err = {0};
    CHECK("train/hex-load", pv_train_parse("units kN\n0 0x98\n", "t", &t, &err) != 0 && strstr(err.msg, "t:2:"),
          "accepted or unlocated: '%s'", err.msg);
    int rc = pv_train_parse("units kN\n0 1.52e2\n", "t", &t, &err);
    CHECK("train/decimal-load", rc == 0 && t.n == 1 && t.ax[0].load == 152e3, "rc=%d", rc);
    if (rc == 0) pv_train_free(&t);
}

/* nu of a soil, to check it against the table like the stored parameters */
static double nu_of(const pv_soil *s) { return s->lambda / (2 * (s->lambda + s->mu)); }

static void soil_ranges(void)
{
    /* every preset lies inside the table (pv_soil_check applies it) */
    const char *soils = pv_soil_preset_names(), *sites = pv_site_preset_names();
    char list[256];
    snprintf(list, sizeof list, "%s|%s", soils, sites);
    for (char *save, *name = strtok_r(list, "|", &save); name; name = strtok_r(NULL, "|", &save)) {
        pv_site s;
        pv_err err = {0};
        int r = pv_site_named(name, &s, &err);
        int ok = r >= 0 && pv_site_check(&s, &err) == 0;
        for (int i = 0; ok && i <= s.nl; i++) {
            double nu = nu_of(i < s.nl ? &s.layer[i] : &s.half);
            ok = nu >= PV_SOIL_NU_MIN && nu <= PV_SOIL_NU_MAX;
        }
        char check[64];
        snprintf(check, sizeof check, "preset-in-range/%s", name);
        CHECK(check, ok, "r=%d: %s", r, err.msg);
    }
    /* the table's edges: in, and one step beyond out, for each key */
    static const char *const keys[] = {"mu", "E", "nu", "rho", "rho_f", "m1", "alpha", "biotM", "b", "delta"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const pv_soil_range *r = pv_soil_range_of(keys[i]);
        pv_err err = {0};
        char check[64];
        snprintf(check, sizeof check, "range/%s", keys[i]);
        CHECK(check, r && pv_soil_range_check(keys[i], NULL, r->min, &err) == 0 &&
                         pv_soil_range_check(keys[i], NULL, r->max, &err) == 0 &&
                         pv_soil_range_check(keys[i], NULL, nextafter(r->max, INFINITY), &err) != 0 &&
                         strstr(err.msg, keys[i]) && pv_soil_range_check(keys[i], NULL, -INFINITY, &err) != 0,
              "%s", err.msg);
    }
    /* a medium beyond the table is refused whoever built it (a stream's case) */
    pv_soil s;
    pv_soil_preset("paper", &s);
    s.mu = 1e300;
    s.lambda = 2e300;
    pv_err err = {0};
    CHECK("soil-check/mu", pv_soil_check(&s, &err) != 0 && strstr(err.msg, "mu=1e+300"), "'%s'", err.msg);
    pv_soil_preset("paper-elastic", &s);
    s.b = 1e300; /* a fluid parameter of an elastic soil is not read */
    CHECK("soil-check/elastic-ignores-fluid", pv_soil_check(&s, &err) == 0, "'%s'", err.msg);
    /* a site file: FILE:LINE and the key */
    pv_site site;
    int rc = pv_site_parse("# x\nhalfspace rho=1e300\n", "s.site", &site, &err);
    CHECK("site/range-located", rc != 0 && strstr(err.msg, "s.site:2: rho=1e300"), "'%s'", err.msg);
    /* E with nu is the mu it implies, in either order; E with mu is refused */
    pv_site byE, bymu;
    int rE = pv_site_parse("layer thickness=2 E=15MPa nu=0.25\nhalfspace nu=0.25 E=30e6\n", "e.site", &byE, &err);
    int rmu = pv_site_parse("layer thickness=2 mu=6MPa nu=0.25\nhalfspace mu=12e6 nu=0.25\n", "m.site", &bymu, &err);
    CHECK("site/E-is-mu", rE == 0 && rmu == 0 && byE.layer[0].mu == 6e6 && byE.half.mu == 12e6 &&
                              byE.layer[0].lambda == bymu.layer[0].lambda && byE.half.lambda == bymu.half.lambda,
          "%d %d mu %.17g %.17g", rE, rmu, byE.layer[0].mu, byE.half.mu);
    rc = pv_site_parse("halfspace mu=6MPa E=15MPa\n", "em.site", &site, &err);
    CHECK("site/E-and-mu", rc != 0 && strstr(err.msg, "em.site:1: E= and mu="), "'%s'", err.msg);
    rc = pv_site_parse("halfspace E=1e14 nu=0.25\n", "eh.site", &site, &err);
    CHECK("site/E-range", rc != 0 && strstr(err.msg, "eh.site:1: E=1e14"), "'%s'", err.msg);
    /* E in range, nu near -1: the mu it implies beyond mu's range, named */
    rc = pv_site_parse("halfspace E=2e13 nu=-0.99\n", "en.site", &site, &err);
    CHECK("site/E-nu-mu-range", rc != 0 && strstr(err.msg, "en.site:1:") && strstr(err.msg, "mu"), "'%s'", err.msg);
}

int main(void)
{
    PVT_SUITE("textinput");
    decimals();
    trains();
    soil_ranges();
    PVT_END();
}
