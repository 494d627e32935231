#include "casemeta.h"
#include "chainkeys.h"
#include "limits.h"
#include "mixed.h"
#include "units.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int pv_meta_put_soil(pv_meta *m, const pv_soil *s, const char *name)
{
    int rc = 0;
    if (name) rc |= pv_meta_set(m, "soil.name", "%s", name);
    rc |= pv_meta_set(m, "soil.elastic", "%d", s->elastic);
    rc |= pv_meta_set(m, "soil.lambda", "%.17g", s->lambda);
    rc |= pv_meta_set(m, "soil.mu", "%.17g", s->mu);
    rc |= pv_meta_set(m, "soil.rho", "%.17g", s->rho);
    rc |= pv_meta_set(m, "soil.delta", "%.17g", s->delta);
    if (!s->elastic) {
        rc |= pv_meta_set(m, "soil.rho_f", "%.17g", s->rho_f);
        rc |= pv_meta_set(m, "soil.m", "%.17g", s->m);
        rc |= pv_meta_set(m, "soil.alpha", "%.17g", s->alpha);
        rc |= pv_meta_set(m, "soil.M", "%.17g", s->M);
        rc |= pv_meta_set(m, "soil.b", "%.17g", s->b);
        if (s->chi > 0) rc |= pv_meta_set(m, "soil.chi", "%.17g", s->chi);
    }
    return rc ? -1 : 0;
}

static int need(const pv_meta *m, const char *key, double *v, pv_err *err)
{
    if (pv_meta_get_double(m, key, v))
        return pv_fail(err, PV_ERR_FORMAT, "frame metadata lacks a numeric '%s'", key);
    return 0;
}

int pv_meta_get_soil(const pv_meta *m, pv_soil *s, pv_err *err)
{
    memset(s, 0, sizeof *s);
    long el = 0;
    if (pv_meta_get_long(m, "soil.elastic", &el))
        return pv_fail(err, PV_ERR_FORMAT, "frame metadata lacks 'soil.elastic'");
    s->elastic = el != 0;
    if (need(m, "soil.lambda", &s->lambda, err) || need(m, "soil.mu", &s->mu, err) ||
        need(m, "soil.rho", &s->rho, err) || need(m, "soil.delta", &s->delta, err))
        return -1;
    if (!s->elastic &&
        (need(m, "soil.rho_f", &s->rho_f, err) || need(m, "soil.m", &s->m, err) ||
         need(m, "soil.alpha", &s->alpha, err) || need(m, "soil.M", &s->M, err) ||
         need(m, "soil.b", &s->b, err)))
        return -1;
    if (pv_meta_get(m, "soil.chi") && need(m, "soil.chi", &s->chi, err)) return -1; /* absent: 0 */
    return pv_soil_check(s, err);
}

void pv_receiver_name(char buf[PV_RECEIVER_NAME_MAX], double y, double z)
{
    char ys[32], zs[32];
    pv_fmt_exact(ys, sizeof ys, y);
    pv_fmt_exact(zs, sizeof zs, z);
    snprintf(buf, PV_RECEIVER_NAME_MAX, "y%s:z%s", ys, zs);
}

int pv_meta_put_list(pv_meta *m, const char *key, const double *v, size_t n)
{
    size_t cap = 32 * n + 2, len = 0;
    char *buf = malloc(cap);
    if (!buf) {
        pv_meta_mark_failed(m, key);
        return -1;
    }
    buf[0] = 0;
    for (size_t i = 0; i < n; i++) len += snprintf(buf + len, cap - len, "%s%.17g", i ? "," : "", v[i]);
    int rc = pv_meta_set(m, key, "%s", buf);
    free(buf);
    return rc;
}

int pv_meta_get_list(const pv_meta *m, const char *key, double **v, size_t *n, pv_err *err)
{
    *v = NULL;
    *n = 0;
    const char *s = pv_meta_get(m, key);
    if (!s) return pv_fail(err, PV_ERR_FORMAT, "frame metadata lacks '%s'", key);
    if (!*s) return 0;
    size_t cap = 1;
    for (const char *c = s; *c; c++) cap += *c == ',';
    double *out = malloc(cap * sizeof *out);
    if (!out) return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    const char *c = s;
    while (*c) {
        size_t len;
        double x;
        const char *end = c;
        if (pv_decimal_read(c, &x, &len) != PV_DEC_OK || (end = c + len, *end && *end != ',')) {
            free(out);
            *n = 0;
            return pv_fail(err, PV_ERR_FORMAT, "bad number in metadata '%s=%s'", key, s);
        }
        out[(*n)++] = x;
        c = *end ? end + 1 : end;
    }
    *v = out;
    return 0;
}

int pv_parse_hydraulic_list(const char *text, pv_hydraulic hyd[PV_HYD_COUNT], int *n, pv_err *err)
{
    *n = 0;
    char buf[256];
    if (strlen(text) >= sizeof buf) return pv_fail(err, PV_ERR_USAGE, "hydraulic list too long");
    strcpy(buf, text);
    if (strcmp(buf, "all") == 0) strcpy(buf, "permeable,impermeable,impermeable-dpdz"); /* the paper's */
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        int h = pv_hydraulic_from_name(tok);
        if (h < 0)
            return pv_fail(err, PV_ERR_USAGE,
                           "unknown hydraulic case '%s' (permeable, impermeable, impermeable-dpdz, leaky, "
                           "mixed, all)", tok);
        for (int i = 0; i < *n; i++)
            if (hyd[i] == (pv_hydraulic)h)
                return pv_fail(err, PV_ERR_USAGE, "hydraulic case '%s' given twice", tok);
        if (*n == PV_HYD_COUNT) return pv_fail(err, PV_ERR_USAGE, "too many hydraulic cases");
        hyd[(*n)++] = h;
    }
    if (*n == 0) return pv_fail(err, PV_ERR_USAGE, "empty hydraulic list");
    return 0;
}

int pv_meta_put_case(pv_meta *m, const pv_ground_case *gc)
{
    int rc = 0;
    rc |= pv_meta_set(m, "load.speed", "%.17g", gc->V);
    rc |= pv_meta_set(m, "load.omega", "%.17g", gc->Omega);
    rc |= pv_meta_set(m, "footprint.a", "%.17g", gc->proj.a);
    rc |= pv_meta_set(m, "footprint.modes", "%d", gc->proj.M);
    rc |= pv_meta_set(m, "footprint.accuracy", "%d", gc->proj.accuracy);
    char hb[128] = "";
    for (int h = 0; h < gc->nhyd; h++) {
        strcat(hb, h ? "," : "");
        strcat(hb, pv_hydraulic_name(gc->hyd[h]));
    }
    rc |= pv_meta_set(m, "hydraulic", "%s", hb);
    rc |= pv_meta_set(m, "kernel.interp", "%.3g", gc->interp);
    if (gc->site) { /* a layered site: every medium, from the top; soil.* is its top medium */
        const pv_site *st = gc->site;
        rc |= pv_meta_set(m, "site.layers", "%d", st->nl);
        rc |= pv_meta_put_list(m, "site.thickness", st->h, (size_t)st->nl);
        for (int i = 0; i <= st->nl; i++) {
            const pv_soil *s = i < st->nl ? &st->layer[i] : &st->half;
            char key[32];
            snprintf(key, sizeof key, "site.%d", i + 1);
            rc |= pv_meta_set(m, key, s->elastic ? "elastic lambda=%.17g mu=%.17g rho=%.17g delta=%.17g"
                                                 : "biot lambda=%.17g mu=%.17g rho=%.17g delta=%.17g rho_f=%.17g "
                                                   "m=%.17g alpha=%.17g M=%.17g b=%.17g",
                              s->lambda, s->mu, s->rho, s->delta, s->rho_f, s->m, s->alpha, s->M, s->b);
        }
    }
    for (int h = 0; h < gc->nhyd; h++)
        if (gc->hyd[h] == PV_HYD_MIXED) { /* its law's conductance, 0 (sealed) included */
            rc |= pv_meta_set(m, "footprint.pressure_functions", "%d", gc->proj.pfun);
            rc |= pv_meta_set(m, "soil.chi", "%.17g", gc->soil.chi);
        }
    double *ys = malloc((gc->nr + 1) * sizeof *ys), *zs = malloc((gc->nr + 1) * sizeof *zs);
    if (!ys || !zs) {
        free(ys);
        free(zs);
        return -1;
    }
    for (size_t r = 0; r < gc->nr; r++) {
        ys[r] = gc->rc[r].y;
        zs[r] = gc->rc[r].z;
    }
    rc |= pv_meta_put_list(m, "receivers.y", ys, gc->nr);
    rc |= pv_meta_put_list(m, "receivers.z", zs, gc->nr);
    free(ys);
    free(zs);
    return rc ? -1 : 0;
}

int pv_meta_get_case(const pv_meta *m, pv_ground_case *gc, pv_receiver **rc, pv_err *err)
{
    memset(gc, 0, sizeof *gc);
    *rc = NULL;
    long M = 0, acc = 2;
    if (need(m, PV_KEY_LOAD_SPEED, &gc->V, err) || need(m, PV_KEY_LOAD_OMEGA, &gc->Omega, err) ||
        need(m, "footprint.a", &gc->proj.a, err))
        return -1;
    if (!(gc->V >= PV_SPEED_MIN && gc->V <= PV_SPEED_MAX))
        return pv_fail(err, PV_ERR_FORMAT, "frame metadata load.speed = %g m/s is outside [%g, %g] m/s",
                       gc->V, PV_SPEED_MIN, PV_SPEED_MAX);
    if (!(gc->proj.a > 0))
        return pv_fail(err, PV_ERR_FORMAT, "frame metadata footprint.a = %g m must be > 0", gc->proj.a);
    if (pv_meta_get_long(m, "footprint.modes", &M) || M < 1 || M > 4096)
        return pv_fail(err, PV_ERR_FORMAT, "frame metadata lacks a valid 'footprint.modes'");
    pv_meta_get_long(m, "footprint.accuracy", &acc);
    gc->proj.M = (int)M;
    gc->proj.accuracy = (int)acc;
    long K = 0;
    if (pv_meta_get(m, "footprint.pressure_functions") &&
        (pv_meta_get_long(m, "footprint.pressure_functions", &K) || K < 1 || K > PV_PFUN_MAX))
        return pv_fail(err, PV_ERR_FORMAT, "frame metadata 'footprint.pressure_functions' must be 1 to %d", PV_PFUN_MAX);
    gc->proj.pfun = (int)K;
    const char *h = pv_meta_get(m, "hydraulic");
    if (!h) return pv_fail(err, PV_ERR_FORMAT, "frame metadata lacks 'hydraulic'");
    if (pv_parse_hydraulic_list(h, gc->hyd, &gc->nhyd, err)) {
        if (err) err->cls = PV_ERR_FORMAT;
        return -1;
    }
    if (pv_meta_get_soil(m, &gc->soil, err)) return -1;
    double *ys, *zs;
    size_t ny, nz;
    if (pv_meta_get_list(m, "receivers.y", &ys, &ny, err)) return -1;
    if (pv_meta_get_list(m, "receivers.z", &zs, &nz, err)) {
        free(ys);
        return -1;
    }
    if (ny != nz) {
        free(ys);
        free(zs);
        return pv_fail(err, PV_ERR_FORMAT, "receivers.y and receivers.z differ in length");
    }
    pv_receiver *r = malloc((ny + 1) * sizeof *r);
    if (!r) {
        free(ys);
        free(zs);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    for (size_t i = 0; i < ny; i++) {
        r[i].y = ys[i];
        r[i].z = zs[i];
    }
    free(ys);
    free(zs);
    gc->nr = ny;
    gc->rc = r;
    *rc = r;
    return 0;
}
