/* Layered sites from text files and presets (sitefile.h; docs/SITES.md). */
#include "sitefile.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "textfile.h"
#include "units.h"

/* The paper's skeleton dry, above the water table: grains 2360 kg/m^3 at
 * porosity 0.4 (the saturated 1816 kg/m^3 with water), so rho = 1416. */
static const pv_soil dry_paper = {.lambda = 14e6, .mu = 6e6, .rho = 1416, .delta = 0.05, .elastic = 1};

int pv_site_preset(const char *name, pv_site *s)
{
    memset(s, 0, sizeof *s);
    if (strcmp(name, "site-paper") == 0) { /* the paper's soil as a site: its half-space alone */
        pv_soil_preset("paper", &s->half);
        return 0;
    }
    if (strcmp(name, "crust") == 0) { /* a dry crust of the paper's skeleton, water table at 1.5 m */
        s->nl = 1;
        s->h[0] = 1.5;
        s->layer[0] = dry_paper;
        pv_soil_preset("paper", &s->half);
        return 0;
    }
    if (strcmp(name, "mezher2016") == 0) {
        /* Mezher et al. (2016), Railway critical velocity - analytical
         * prediction and analysis, Transportation Geotechnics 6, Fig. 15a, as
         * TrainCritSpeed's tests transcribe it: E 30/40/75 MPa, nu
         * 0.35/0.35/0.40, rho 2000 kg/m^3, h 2 and 4 m, dry. The damping
         * (delta = 0.03) is porovib's choice: the profile gives none. */
        static const double E[3] = {30e6, 40e6, 75e6}, nu[3] = {0.35, 0.35, 0.40};
        pv_soil m[3];
        for (int i = 0; i < 3; i++) {
            double mu = E[i] / (2 * (1 + nu[i]));
            m[i] = (pv_soil){.mu = mu, .lambda = 2 * mu * nu[i] / (1 - 2 * nu[i]), .rho = 2000, .delta = 0.03,
                             .elastic = 1};
        }
        s->nl = 2;
        s->h[0] = 2;
        s->h[1] = 4;
        s->layer[0] = m[0];
        s->layer[1] = m[1];
        s->half = m[2];
        return 0;
    }
    if (strcmp(name, "ledsgard") == 0) {
        /* Ledsgard (Sweden), the X2000 site of 1997-2000: a RECONSTRUCTION.
         * The profile as Kaynia, Madshus & Zackrisson (2000, J. Geotech.
         * Geoenviron. Eng. 126(6), Table 1) are remembered to give it, not
         * read here (docs/SITES.md grades every number): a dry crust, organic
         * clay, then clay, in total stresses (undrained, single-phase: v_p of
         * 500 m/s above and 1500 m/s in the clays). */
        static const double h[4] = {1.1, 3.0, 4.5, 6.0};
        static const double vs[5] = {72, 41, 65, 87, 100}, vp[5] = {500, 500, 1500, 1500, 1500};
        static const double rho[5] = {1500, 1260, 1475, 1475, 1475}, beta[5] = {0.04, 0.02, 0.05, 0.05, 0.05};
        s->nl = 4;
        for (int i = 0; i < 5; i++) {
            double mu = rho[i] * vs[i] * vs[i];
            pv_soil m = {.mu = mu, .lambda = rho[i] * vp[i] * vp[i] - 2 * mu, .rho = rho[i], .delta = beta[i],
                         .elastic = 1};
            if (i < 4) {
                s->h[i] = h[i];
                s->layer[i] = m;
            } else {
                s->half = m;
            }
        }
        return 0;
    }
    return -1;
}

const char *pv_site_preset_names(void) { return PV_SITE_PRESETS; }

/* One key=value of a medium; the keys and units of pvkernel's own. */
static int set_key(pv_soil *m, double *thick, int is_layer, const char *key, const char *val, double *nu,
                   double *E, pv_err *err)
{
    static const struct {
        const char *key;
        pv_unit unit;
    } keys[] = {{"thickness", PV_U_LENGTH}, {"mu", PV_U_STRESS},       {"nu", PV_U_NONE},
                {"rho", PV_U_DENSITY},      {"rho_f", PV_U_DENSITY},   {"m1", PV_U_DENSITY},
                {"alpha", PV_U_NONE},       {"biotM", PV_U_STRESS},    {"b", PV_U_VISCOUS},
                {"delta", PV_U_NONE},       {"E", PV_U_STRESS}};
    if (strcmp(key, "soil") == 0) {
        pv_soil p;
        if (pv_soil_preset(val, &p))
            return pv_fail(err, PV_ERR_USAGE, "unknown soil preset '%s' (%s)", val, pv_soil_preset_names());
        *m = p;
        *nu = p.lambda / (2 * (p.lambda + p.mu));
        return 0;
    }
    if (strcmp(key, "elastic") == 0) {
        if (strcmp(val, "y") && strcmp(val, "n") && strcmp(val, "1") && strcmp(val, "0"))
            return pv_fail(err, PV_ERR_USAGE, "elastic=%s: y or n", val);
        m->elastic = val[0] == 'y' || val[0] == '1';
        return 0;
    }
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        if (strcmp(key, keys[i].key)) continue;
        double v;
        pv_err e = {0};
        if (pv_parse_quantity(val, keys[i].unit, &v, &e))
            return pv_fail(err, PV_ERR_USAGE, "%s=%s: %s", key, val, e.msg);
        if (i > 0 && pv_soil_range_check(key, val, v, err)) return -1; /* the command line's ranges */
        switch (i) {
        case 0:
            if (!is_layer) return pv_fail(err, PV_ERR_USAGE, "the half-space has no thickness");
            *thick = v;
            break;
        case 1: m->mu = v; break;
        case 2: *nu = v; break;
        case 3: m->rho = v; break;
        case 4: m->rho_f = v; break;
        case 5: m->m = v; break;
        case 6: m->alpha = v; break;
        case 7: m->M = v; break;
        case 8: m->b = v; break;
        case 9: m->delta = v; break;
        default: *E = v; break;
        }
        return 0;
    }
    return pv_fail(err, PV_ERR_USAGE, "unknown key '%s' (thickness, soil, mu, E, nu, rho, rho_f, m1, alpha, "
                                      "biotM, b, delta, elastic)", key);
}

/* One line "layer key=value ..." or "halfspace key=value ...". */
static int parse_line(char *line, pv_site *s, int *have_half, pv_err *err)
{
    char *save = NULL, *word = strtok_r(line, " \t\r", &save);
    int is_layer = strcmp(word, "layer") == 0;
    if (!is_layer && strcmp(word, "halfspace"))
        return pv_fail(err, PV_ERR_USAGE, "'%s': a line is 'layer key=value ...' or 'halfspace key=value ...'", word);
    if (*have_half) return pv_fail(err, PV_ERR_USAGE, "nothing may follow the half-space");
    if (is_layer && s->nl == PV_SITE_LAYERS_MAX)
        return pv_fail(err, PV_ERR_USAGE, "more than %d layers", PV_SITE_LAYERS_MAX);
    pv_soil m;
    pv_soil_preset("paper", &m);
    double thick = NAN, nu = m.lambda / (2 * (m.lambda + m.mu)), E = NAN;
    int nparams = 0, have_mu = 0;
    for (char *kv = strtok_r(NULL, " \t\r", &save); kv; kv = strtok_r(NULL, " \t\r", &save)) {
        char *eq = strchr(kv, '=');
        if (!eq || eq == kv) return pv_fail(err, PV_ERR_USAGE, "'%s' is not key=value", kv);
        *eq = 0;
        if (strcmp(kv, "soil") == 0 && nparams)
            return pv_fail(err, PV_ERR_USAGE, "soil= comes before the keys that change its preset");
        nparams += strcmp(kv, "thickness") != 0;
        have_mu |= strcmp(kv, "mu") == 0;
        if (set_key(&m, &thick, is_layer, kv, eq + 1, &nu, &E, err)) return -1;
    }
    if (have_mu && !isnan(E)) return pv_fail(err, PV_ERR_USAGE, "E= and mu= together: give one (with nu=)");
    /* lambda from mu and nu (pvkernel's reading): nu as given or, unset, the
     * preset's, so that a new mu scales lambda with it */
    if (!(nu > -1 && nu < 0.5)) return pv_fail(err, PV_ERR_USAGE, "nu=%g must lie in (-1, 0.5)", nu);
    if (!isnan(E)) { /* Young's modulus, after every nu of the line */
        m.mu = pv_soil_mu_of_E(E, nu);
        if (pv_soil_range_check("mu", NULL, m.mu, err)) {
            char msg[sizeof err->msg];
            snprintf(msg, sizeof msg, "%s", err->msg);
            return pv_fail(err, PV_ERR_USAGE, "E=%g Pa with nu=%g gives %s", E, nu, msg);
        }
    }
    m.lambda = 2 * m.mu * nu / (1 - 2 * nu);
    if (pv_soil_check(&m, err)) return -1;
    if (is_layer) {
        if (!(thick > 0)) return pv_fail(err, PV_ERR_USAGE, "a layer needs thickness= (m, > 0)");
        s->h[s->nl] = thick;
        s->layer[s->nl++] = m;
    } else {
        s->half = m;
        *have_half = 1;
    }
    return 0;
}

typedef struct {
    pv_site *s;
    int have_half;
} site_reading;

static int site_line(char *line, void *ctx, pv_err *err)
{
    site_reading *r = ctx;
    return parse_line(line, r->s, &r->have_half, err);
}

int pv_site_parse(const char *text, const char *name, pv_site *s, pv_err *err)
{
    memset(s, 0, sizeof *s);
    site_reading r = {s, 0};
    int rc = pv_text_each_line(text, name, site_line, &r, err), have_half = r.have_half;
    if (!rc && !have_half) rc = pv_fail(err, PV_ERR_USAGE, "%s: no 'halfspace' line (the last line of a site)", name);
    if (!rc && pv_site_check(s, err)) {
        char msg[sizeof err->msg];
        snprintf(msg, sizeof msg, "%s", err->msg);
        rc = pv_fail(err, PV_ERR_USAGE, "%s: %s", name, msg);
    }
    return rc;
}

int pv_site_load(const char *path, pv_site *s, pv_err *err)
{
    char *text;
    if (pv_text_file_read(path, path, &text, err)) return -1;
    int rc = pv_site_parse(text, path, s, err);
    free(text);
    return rc;
}

int pv_site_named(const char *name, pv_site *s, pv_err *err)
{
    memset(s, 0, sizeof *s);
    if (pv_soil_preset(name, &s->half) == 0) return 1;
    if (pv_site_preset(name, s) == 0) return 0;
    if (pv_site_load(name, s, err) == 0) return 0;
    /* a bare word that names nothing: list the presets rather than "cannot open" */
    if (err->cls == PV_ERR_USAGE && !strchr(name, '/') && !strchr(name, '.') && !strchr(name, ':'))
        pv_fail(err, PV_ERR_USAGE, "soil=%s: unknown soil preset (%s), site preset (%s) or site file", name,
                pv_soil_preset_names(), pv_site_preset_names());
    return -1;
}
