/* Axis values, distributions and word lists of the study file (axisvalues.h). */
#include "axisvalues.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "textfile.h"
#include "units.h"

int pv_study_quantity(const char *text, double *out, pv_err *err)
{
    int kind;
    return pv_study_quantity_kind(text, out, &kind, err);
}

int pv_study_quantity_kind(const char *text, double *out, int *kind, pv_err *err)
{
    *kind = -1; /* a percentage */
    size_t n = pv_number_span(text);
    if (!n)
        return pv_fail(err, PV_ERR_USAGE, "'%.60s' is not a number", text);
    if (!strcmp(text + n, "%")) {
        char num[64];
        if (n >= sizeof num)
            return pv_fail(err, PV_ERR_USAGE, "'%.60s' is too long for a number", text);
        memcpy(num, text, n);
        num[n] = 0;
        *out = strtod(num, NULL) / 100;
        return isfinite(*out) ? 0 : pv_fail(err, PV_ERR_USAGE, "'%.60s' is out of range", text);
    }
    for (int u = PV_U_NONE; u <= PV_U_INERTIA; u++) {
        pv_err e2;
        if (pv_parse_quantity(text, (pv_unit)u, out, &e2) == 0 && (*kind = u) >= 0)
            return isfinite(*out) ? 0 : pv_fail(err, PV_ERR_USAGE, "'%.60s' is out of range", text);
    }
    return pv_fail(err, PV_ERR_USAGE, "'%.60s': not a number with a known unit", text);
}

/* A text value is one shell word that needs no quoting. */
static int plain_text(const char *t)
{
    if (!*t)
        return 0;
    for (const char *p = t; *p; p++)
        if (!(isalnum((unsigned char)*p) || strchr("_.+-/:@%", *p)))
            return 0;
    return 1;
}

static int push(pv_value **v, size_t *n, size_t *cap, const char *text, double num, pv_err *err)
{
    if (*n >= PV_STUDY_VALUES_MAX)
        return pv_fail(err, PV_ERR_USAGE, "more than %d values", PV_STUDY_VALUES_MAX);
    if (*n == *cap) {
        size_t c = *cap ? 2 * *cap : 16;
        pv_value *nv = realloc(*v, c * sizeof *nv);
        if (!nv)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        *v = nv;
        *cap = c;
    }
    if (!((*v)[*n].text = strdup(text)))
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    (*v)[(*n)++].num = num;
    return 0;
}

/* One number as typed (with suffix, or the list's default suffix). */
/* *kind: the quantity of the axis's first number (-2 before it); every
 * other number must be of it (1m,2km/h is a typing error, not two cases). */
static int push_number(pv_value **v, size_t *n, size_t *cap, const char *item, const char *suffix, int *kind,
                       pv_err *err)
{
    char buf[128], exact[32];
    int bare = pv_number_span(item) == strlen(item);
    if (snprintf(buf, sizeof buf, "%s%s", item, bare ? suffix : "") >= (int)sizeof buf)
        return pv_fail(err, PV_ERR_USAGE, "'%.40s...' is too long", item);
    double x;
    int k;
    if (pv_study_quantity_kind(buf, &x, &k, err))
        return -1;
    if (*kind != -2 && k != *kind)
        return pv_fail(err, PV_ERR_USAGE, "'%.40s' is not of the unit of the axis's first number", buf);
    *kind = k;
    pv_fmt_exact(exact, sizeof exact, x);
    return push(v, n, cap, exact, x, err);
}

/* from:to:step, every number in the typed unit, so that 70:250:10km/h gives
 * exactly what 70km/h, 80km/h, ... give */
static int push_range(pv_value **v, size_t *n, size_t *cap, char *item, const char *suffix, int *kind,
                      pv_err *err)
{
    char *part[3];
    int np = 0;
    for (char *p = item, *c; np < 3; p = c + 1) {
        part[np++] = p;
        if (!(c = strchr(p, ':')))
            break;
        *c = 0;
    }
    if (np != 3 || strchr(part[2], ':'))
        return pv_fail(err, PV_ERR_USAGE, "a range is FROM:TO:STEP[unit]");
    double a[3];
    for (int i = 0; i < 3; i++) {
        size_t s = pv_number_span(part[i]);
        if (!s || (part[i][s] && strcmp(part[i] + s, suffix)))
            return pv_fail(err, PV_ERR_USAGE, "range part '%.40s' is not a number%s%s", part[i],
                           *suffix ? " in " : "", suffix);
        a[i] = strtod(part[i], NULL);
    }
    double span = (a[1] - a[0]) / a[2];
    if (!(a[2] != 0) || !isfinite(span) || span < -1e-9)
        return pv_fail(err, PV_ERR_USAGE, "range %g:%g:%g: the step must lead from FROM to TO", a[0], a[1], a[2]);
    if (span >= PV_STUDY_VALUES_MAX)
        return pv_fail(err, PV_ERR_USAGE, "range %g:%g:%g gives more than %d values", a[0], a[1], a[2],
                       PV_STUDY_VALUES_MAX);
    size_t count = (size_t)floor(span + 1e-9) + 1;
    for (size_t i = 0; i < count; i++) {
        char num[64];
        snprintf(num, sizeof num, "%.15g", a[0] + (double)i * a[2]);
        if (push_number(v, n, cap, num, suffix, kind, err))
            return -1;
    }
    return 0;
}

/* The unit suffix of a list's last item: the default of its bare numbers. */
static void list_suffix(const char *text, char *suffix, size_t len)
{
    const char *last = strrchr(text, ',') ? strrchr(text, ',') + 1 : text;
    if (strrchr(last, ':'))
        last = strrchr(last, ':') + 1;
    size_t s = pv_number_span(last);
    snprintf(suffix, len, "%s", s ? last + s : "");
}

static int parse_items(const char *text, pv_value **v, size_t *n, size_t *cap, pv_err *err)
{
    char suffix[32];
    list_suffix(text, suffix, sizeof suffix);
    char *copy = strdup(text);
    if (!copy)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    int rc = 0, kind = -2;
    for (char *item = copy, *c; item && !rc; item = c) {
        if ((c = strchr(item, ',')))
            *c++ = 0;
        while (isspace((unsigned char)*item))
            item++;
        size_t l = strlen(item);
        while (l && isspace((unsigned char)item[l - 1]))
            item[--l] = 0;
        if (!*item)
            rc = pv_fail(err, PV_ERR_USAGE, "an empty value in '%.60s'", text);
        else if (pv_number_span(item) && strchr(item, ':'))
            rc = push_range(v, n, cap, item, suffix, &kind, err);
        else if (pv_number_span(item))
            rc = push_number(v, n, cap, item, suffix, &kind, err);
        else if (!plain_text(item))
            rc = pv_fail(err, PV_ERR_USAGE, "'%.40s' is neither a number nor a plain word "
                         "(letters, digits and _.+-/:@%%)", item);
        else
            rc = push(v, n, cap, item, NAN, err);
    }
    free(copy);
    return rc;
}

static void free_values(pv_value *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(v[i].text);
    free(v);
}

static int by_text(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* Two equal values would be two cases computing the same thing. */
static int check_distinct(const pv_value *v, size_t n, pv_err *err)
{
    const char **t = malloc((n + 1) * sizeof *t);
    if (!t)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    for (size_t i = 0; i < n; i++)
        t[i] = v[i].text;
    qsort(t, n, sizeof *t, by_text);
    int rc = 0;
    for (size_t i = 1; i < n && !rc; i++)
        if (!strcmp(t[i], t[i - 1]))
            rc = pv_fail(err, PV_ERR_USAGE, "the value %s is given twice", t[i]);
    free(t);
    return rc;
}

int pv_axis_values_parse(const char *text, pv_value **out, size_t *n, pv_err *err)
{
    size_t cap = 0;
    *out = NULL;
    *n = 0;
    if (!*text)
        return pv_fail(err, PV_ERR_USAGE, "an axis needs values");
    if (parse_items(text, out, n, &cap, err) || check_distinct(*out, *n, err)) {
        free_values(*out, *n);
        *out = NULL;
        *n = 0;
        return -1;
    }
    return 0;
}

typedef struct {
    pv_value **v;
    size_t *n, cap;
} file_ctx;

static int file_line(char *line, void *ctx, pv_err *err)
{
    file_ctx *c = ctx;
    size_t l = strlen(line);
    while (l && isspace((unsigned char)line[l - 1]))
        line[--l] = 0;
    return parse_items(line, c->v, c->n, &c->cap, err);
}

int pv_axis_values_file(const char *path, const char *shown, pv_value **out, size_t *n, pv_err *err)
{
    char *text;
    *out = NULL;
    *n = 0;
    if (pv_text_file_read(path, shown, &text, err))
        return -1;
    file_ctx c = {out, n, 0};
    int rc = pv_text_each_line(text, shown, file_line, &c, err);
    free(text);
    if (!rc && !*n)
        rc = pv_fail(err, PV_ERR_USAGE, "%s holds no values", shown);
    if (!rc)
        rc = check_distinct(*out, *n, err);
    if (rc) {
        free_values(*out, *n);
        *out = NULL;
        *n = 0;
    }
    return rc;
}

/* A spread given as P% is P % of the mean. */
static int spread(const char *w, double mean, double *out, int of_mean, pv_err *err)
{
    if (pv_study_quantity(w, out, err))
        return -1;
    if (of_mean && strchr(w, '%'))
        *out *= fabs(mean);
    return 0;
}

/* The numbers of a distribution typed with units are of one quantity
 * (normal 1m/s 2MPa is a typing error); bare numbers and P% go with any. */
static int same_quantity(char **w, int n, int skip, pv_err *err)
{
    int first = -2;
    for (int i = 1; i < n; i++) {
        double x;
        int k;
        if (i == 3 || i == skip || pv_study_quantity_kind(w[i], &x, &k, err) || k <= PV_U_NONE)
            continue;
        if (first != -2 && k != first)
            return pv_fail(err, PV_ERR_USAGE, "'%.40s' is not of the unit of the distribution's other numbers", w[i]);
        first = k;
    }
    return 0;
}

int pv_dist_parse(const char *text, pv_dist *d, pv_err *err)
{
    char buf[512], *w[8];
    int n = 0;
    if (snprintf(buf, sizeof buf, "%s", text) >= (int)sizeof buf)
        return pv_fail(err, PV_ERR_USAGE, "a distribution is at most %zu characters", sizeof buf - 1);
    for (char *t = strtok(buf, " \t"); t; t = strtok(NULL, " \t")) {
        if (n == 8)
            return pv_fail(err, PV_ERR_USAGE, "too many words in a distribution");
        w[n++] = t;
    }
    static const char *usage = "a distribution is 'normal MEAN SD', 'lognormal MEAN COV' or 'uniform LO HI', "
                               "then optionally 'truncate LO HI' (SD and COV may be P%)";
    if (n != 3 && !(n == 6 && !strcmp(w[3], "truncate")))
        return pv_fail(err, PV_ERR_USAGE, "%s", usage);
    d->lo = -INFINITY;
    d->hi = INFINITY;
    if (!strcmp(w[0], "normal"))
        d->kind = PV_DIST_NORMAL;
    else if (!strcmp(w[0], "lognormal"))
        d->kind = PV_DIST_LOGNORMAL;
    else if (!strcmp(w[0], "uniform"))
        d->kind = PV_DIST_UNIFORM;
    else
        return pv_fail(err, PV_ERR_USAGE, "unknown distribution '%.30s': %s", w[0], usage);
    if (pv_study_quantity(w[1], &d->a, err))
        return -1;
    if (d->kind == PV_DIST_UNIFORM ? pv_study_quantity(w[2], &d->b, err)
                                   : spread(w[2], d->a, &d->b, d->kind == PV_DIST_NORMAL, err))
        return -1;
    if (n == 6 && (pv_study_quantity(w[4], &d->lo, err) || pv_study_quantity(w[5], &d->hi, err)))
        return -1;
    if (same_quantity(w, n, d->kind == PV_DIST_LOGNORMAL ? 2 : 0, err))
        return -1;
    return pv_dist_check(d, err);
}

int pv_word_in(const char *list, const char *w)
{
    size_t l = strlen(w);
    for (const char *p = list; (p = strstr(p, w)); p++)
        if ((p == list || p[-1] == ' ') && (p[l] == ' ' || p[l] == 0))
            return 1;
    return 0;
}

size_t pv_word_count(const char *list)
{
    size_t n = 0;
    for (const char *p = list; *p;) {
        while (*p == ' ')
            p++;
        if (!*p)
            break;
        n++;
        while (*p && *p != ' ')
            p++;
    }
    return n;
}

const char *pv_word_at(const char *list, size_t k, char *buf, size_t len)
{
    for (const char *p = list; *p;) {
        while (*p == ' ')
            p++;
        size_t l = strcspn(p, " ");
        if (!l)
            break;
        if (k-- == 0) {
            snprintf(buf, len, "%.*s", (int)l, p);
            return buf;
        }
        p += l;
    }
    return NULL;
}
