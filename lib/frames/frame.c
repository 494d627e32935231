/* Frames in memory: kinds and dtypes, payload allocation, axis metadata and
 * history lines. The wire format lives in frame_io.c. */
#include "frame.h"
#include "frame_priv.h"
#include "units.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const kind_names[PV_KIND_MAX + 1] = {
    "unknown", "table", "kernel", "ground", "coupled", "loaded", "history", "spectrum", "stat",
};

const char *pv_kind_name(int kind)
{
    return kind >= 1 && kind <= PV_KIND_MAX ? kind_names[kind] : "unknown";
}

int pv_kind_from_name(const char *name)
{
    for (int k = 1; k <= PV_KIND_MAX; k++)
        if (strcmp(name, kind_names[k]) == 0)
            return k;
    return -1;
}

size_t pv_dtype_size(int dtype)
{
    return dtype == PV_F64 ? 8 : dtype == PV_C128 ? 16 : 0;
}

const char *pv_dtype_name(int dtype)
{
    return dtype == PV_F64 ? "float64" : dtype == PV_C128 ? "complex128" : "unknown";
}

int pv_frame_init(pv_frame *f, pv_kind kind, pv_dtype dtype, uint64_t count, pv_err *err)
{
    memset(f, 0, sizeof *f);
    size_t es = pv_dtype_size(dtype);
    if (!es)
        return pv_fail(err, PV_ERR_RUNTIME, "unknown dtype %d", (int)dtype);
    if (kind < 1 || kind > PV_KIND_MAX)
        return pv_fail(err, PV_ERR_RUNTIME, "unknown frame kind %d", (int)kind);
    if (count > PV_PAYLOAD_MAX_BYTES / es)
        return pv_fail(err, PV_ERR_RUNTIME,
                       "frame of %llu %s elements exceeds the payload limit of %llu bytes",
                       (unsigned long long)count, pv_dtype_name(dtype),
                       (unsigned long long)PV_PAYLOAD_MAX_BYTES);
    if (count) {
        f->data = calloc((size_t)count, es);
        if (!f->data)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory for %llu payload bytes",
                           (unsigned long long)(count * es));
    }
    f->kind = kind;
    f->dtype = dtype;
    f->count = count;
    return 0;
}

void pv_frame_free(pv_frame *f)
{
    free(f->data);
    pv_meta_free(&f->meta);
    memset(f, 0, sizeof *f);
}

/* ---- axes ---- */

static const char *const axis_fields[] = {"n", "o", "d", "label", "unit", "coords", "labels"};
#define N_AXIS_FIELDS (sizeof axis_fields / sizeof axis_fields[0])

static void axis_key(char *buf, size_t len, const char *field, int i)
{
    snprintf(buf, len, "%s%d", field, i);
}

int pv_meta_is_axis_key(const char *key)
{
    for (size_t k = 0; k < N_AXIS_FIELDS; k++) {
        size_t fl = strlen(axis_fields[k]);
        if (strncmp(key, axis_fields[k], fl) != 0)
            continue;
        const char *d = key + fl;
        if (*d >= '1' && *d <= '9' && d[1] == '\0')
            return 1;
    }
    return 0;
}

static void axis_clear(pv_frame *f, int i)
{
    char key[32];
    for (size_t k = 0; k < N_AXIS_FIELDS; k++) {
        axis_key(key, sizeof key, axis_fields[k], i);
        pv_meta_del(&f->meta, key);
    }
}

/* 1 if label and unit fit pv_axis and are valid metadata values. */
static int names_fit(const char *label, const char *unit)
{
    pv_axis ax;
    return (!label || (strlen(label) < sizeof ax.label && pv_meta_valid_value(label))) &&
           (!unit || (strlen(unit) < sizeof ax.unit && pv_meta_valid_value(unit)));
}

/* A setter's failure is remembered in the metadata (see pv_meta). */
static int axis_fail(pv_frame *f, int i)
{
    char key[32];
    snprintf(key, sizeof key, "axis %d", i);
    pv_meta_mark_failed(&f->meta, key);
    return -1;
}

/* Sets label and unit (NULL or "" omits them). */
static int axis_names(pv_frame *f, int i, const char *label, const char *unit)
{
    char key[32];
    if (label && *label) {
        axis_key(key, sizeof key, "label", i);
        if (pv_meta_set(&f->meta, key, "%s", label) != 0)
            return -1;
    }
    if (unit && *unit) {
        axis_key(key, sizeof key, "unit", i);
        if (pv_meta_set(&f->meta, key, "%s", unit) != 0)
            return -1;
    }
    return 0;
}

int pv_frame_set_axis(pv_frame *f, int i, const char *label, size_t n, double o, double d,
                      const char *unit)
{
    char key[32];
    if (i < 1 || i > PV_MAX_AXES || !isfinite(o) || !isfinite(d) || !names_fit(label, unit))
        return axis_fail(f, i);
    axis_clear(f, i);
    axis_key(key, sizeof key, "n", i);
    if (pv_meta_set(&f->meta, key, "%zu", n) != 0)
        return -1;
    axis_key(key, sizeof key, "o", i);
    if (pv_meta_set(&f->meta, key, "%.17g", o) != 0)
        return -1;
    axis_key(key, sizeof key, "d", i);
    if (pv_meta_set(&f->meta, key, "%.17g", d) != 0)
        return -1;
    return axis_names(f, i, label, unit);
}

/* The n numbers as a comma list that reads back exactly; malloc'd. */
static char *join_doubles(const double *v, size_t n)
{
    size_t cap = n * 26 + 1, len = 0;
    char *s = malloc(cap);
    if (!s)
        return NULL;
    s[0] = '\0';
    for (size_t j = 0; j < n; j++)
        len += (size_t)snprintf(s + len, cap - len, "%s%.17g", j ? "," : "", v[j]);
    return s;
}

int pv_frame_set_axis_coords(pv_frame *f, int i, const char *label, size_t n,
                             const double *coords, const char *unit)
{
    char key[32];
    if (i < 1 || i > PV_MAX_AXES || n == 0 || !names_fit(label, unit))
        return axis_fail(f, i);
    for (size_t j = 0; j < n; j++)
        if (!isfinite(coords[j]))
            return axis_fail(f, i);
    char *list = join_doubles(coords, n);
    if (!list)
        return axis_fail(f, i);
    axis_clear(f, i);
    int rc = 0;
    axis_key(key, sizeof key, "n", i);
    rc |= pv_meta_set(&f->meta, key, "%zu", n);
    axis_key(key, sizeof key, "o", i);
    rc |= pv_meta_set(&f->meta, key, "%.17g", coords[0]);
    axis_key(key, sizeof key, "coords", i);
    rc |= pv_meta_set(&f->meta, key, "%s", list);
    free(list);
    if (rc)
        return -1;
    return axis_names(f, i, label, unit);
}

int pv_frame_set_axis_labels(pv_frame *f, int i, const char *label, size_t n,
                             const char *const *names)
{
    char key[32];
    if (i < 1 || i > PV_MAX_AXES || n == 0 || !names_fit(label, NULL))
        return axis_fail(f, i);
    size_t len = 1;
    for (size_t j = 0; j < n; j++) {
        if (!names[j] || !*names[j] || strchr(names[j], ',') || !pv_meta_valid_value(names[j]))
            return axis_fail(f, i);
        len += strlen(names[j]) + 1;
    }
    char *list = malloc(len);
    if (!list)
        return axis_fail(f, i);
    size_t at = 0;
    for (size_t j = 0; j < n; j++) {
        size_t l = strlen(names[j]);
        if (j)
            list[at++] = ',';
        memcpy(list + at, names[j], l);
        at += l;
    }
    list[at] = '\0';
    axis_clear(f, i);
    int rc = 0;
    axis_key(key, sizeof key, "n", i);
    rc |= pv_meta_set(&f->meta, key, "%zu", n);
    axis_key(key, sizeof key, "labels", i);
    rc |= pv_meta_set(&f->meta, key, "%s", list);
    free(list);
    if (rc)
        return -1;
    return axis_names(f, i, label, NULL);
}

int pv_frame_naxes(const pv_frame *f)
{
    char key[32];
    int k = 0;
    while (k < PV_MAX_AXES) {
        axis_key(key, sizeof key, "n", k + 1);
        if (!pv_meta_get(&f->meta, key))
            break;
        k++;
    }
    return k;
}

/* Parses a size: decimal digits only. */
static int parse_size(const char *s, size_t *out)
{
    if (!s || !*s)
        return -1;
    uint64_t v = 0;
    for (const char *c = s; *c; c++) {
        if (*c < '0' || *c > '9')
            return -1;
        if (v > (UINT64_MAX - 9) / 10)
            return -1;
        v = v * 10 + (uint64_t)(*c - '0');
    }
    if (v > SIZE_MAX)
        return -1;
    *out = (size_t)v;
    return 0;
}

/* Splits a comma list into exactly n items; returns the item count or -1. */
static long count_items(const char *s)
{
    long n = 1;
    for (const char *c = s; *c; c++)
        n += *c == ',';
    return n;
}

static int parse_coords(const char *s, size_t n, double **out)
{
    if ((size_t)count_items(s) != n)
        return -1;
    double *v = malloc(n * sizeof *v);
    if (!v)
        return -1;
    const char *p = s;
    for (size_t j = 0; j < n; j++) {
        size_t len;
        const char *end = p;
        if (pv_decimal_read(p, &v[j], &len) != PV_DEC_OK || (end = p + len, *end != ',' && *end != '\0')) {
            free(v);
            return -1;
        }
        p = end + (*end == ',');
    }
    *out = v;
    return 0;
}

static int parse_labels(const char *s, size_t n, char ***out)
{
    if ((size_t)count_items(s) != n)
        return -1;
    char **v = calloc(n, sizeof *v);
    if (!v)
        return -1;
    const char *p = s;
    for (size_t j = 0; j < n; j++) {
        size_t len = strcspn(p, ",");
        if (len == 0 || !(v[j] = strndup(p, len))) {
            for (size_t k = 0; k < j; k++)
                free(v[k]);
            free(v);
            return -1;
        }
        p += len + (p[len] == ',');
    }
    *out = v;
    return 0;
}

int pv_frame_axis(const pv_frame *f, int i, pv_axis *ax, pv_err *err)
{
    char key[32];
    memset(ax, 0, sizeof *ax);
    ax->d = 1;
    if (i < 1 || i > PV_MAX_AXES)
        return pv_fail(err, PV_ERR_FORMAT, "axis %d out of range 1..%d", i, PV_MAX_AXES);
    axis_key(key, sizeof key, "n", i);
    if (parse_size(pv_meta_get(&f->meta, key), &ax->n) != 0)
        return pv_fail(err, PV_ERR_FORMAT, "axis %d: %s is %s", i, key,
                       pv_meta_get(&f->meta, key) ? "not a non-negative integer" : "missing");
    axis_key(key, sizeof key, "o", i);
    if (pv_meta_get(&f->meta, key) && pv_meta_get_double(&f->meta, key, &ax->o) != 0)
        return pv_fail(err, PV_ERR_FORMAT, "axis %d: %s='%s' is not a finite number", i, key,
                       pv_meta_get(&f->meta, key));
    axis_key(key, sizeof key, "d", i);
    if (pv_meta_get(&f->meta, key) && pv_meta_get_double(&f->meta, key, &ax->d) != 0)
        return pv_fail(err, PV_ERR_FORMAT, "axis %d: %s='%s' is not a finite number", i, key,
                       pv_meta_get(&f->meta, key));
    const char *s;
    axis_key(key, sizeof key, "label", i);
    if ((s = pv_meta_get(&f->meta, key))) {
        if (strlen(s) >= sizeof ax->label)
            return pv_fail(err, PV_ERR_FORMAT, "axis %d: %s longer than %zu bytes", i, key,
                           sizeof ax->label - 1);
        strcpy(ax->label, s);
    }
    axis_key(key, sizeof key, "unit", i);
    if ((s = pv_meta_get(&f->meta, key))) {
        if (strlen(s) >= sizeof ax->unit)
            return pv_fail(err, PV_ERR_FORMAT, "axis %d: %s longer than %zu bytes", i, key,
                           sizeof ax->unit - 1);
        strcpy(ax->unit, s);
    }
    axis_key(key, sizeof key, "coords", i);
    if ((s = pv_meta_get(&f->meta, key)) && parse_coords(s, ax->n, &ax->coords) != 0)
        return pv_fail(err, PV_ERR_FORMAT,
                       "axis %d: %s is not a list of %zu finite numbers", i, key, ax->n);
    axis_key(key, sizeof key, "labels", i);
    if ((s = pv_meta_get(&f->meta, key)) && parse_labels(s, ax->n, &ax->labels) != 0) {
        pv_axis_free(ax);
        return pv_fail(err, PV_ERR_FORMAT, "axis %d: %s is not a list of %zu names", i, key,
                       ax->n);
    }
    return 0;
}

void pv_axis_free(pv_axis *ax)
{
    free(ax->coords);
    if (ax->labels)
        for (size_t j = 0; j < ax->n; j++)
            free(ax->labels[j]);
    free(ax->labels);
    ax->coords = NULL;
    ax->labels = NULL;
}

double pv_axis_coord(const pv_axis *ax, size_t j)
{
    return ax->coords ? ax->coords[j] : ax->o + (double)j * ax->d;
}

int pv_axis_find_label(const pv_axis *ax, const char *name)
{
    if (!ax->labels)
        return -1;
    for (size_t j = 0; j < ax->n; j++)
        if (strcmp(ax->labels[j], name) == 0)
            return (int)j;
    return -1;
}

int pv_frame_check_axes(const pv_frame *f, pv_err *err)
{
    int k = pv_frame_naxes(f);
    if (k == 0)
        return pv_fail(err, PV_ERR_FORMAT, "frame has no axes (n1 missing) for %llu elements",
                       (unsigned long long)f->count);
    /* An axis key beyond the last n_i means a gap (n3 without n2). */
    for (size_t e = 0; e < f->meta.n; e++) {
        const char *key = f->meta.kv[e].key;
        if (!pv_meta_is_axis_key(key))
            continue;
        int i = key[strlen(key) - 1] - '0';
        if (i > k)
            return pv_fail(err, PV_ERR_FORMAT, "metadata '%s' but no n%d (axes must be 1..K without gaps)",
                           key, k + 1);
    }
    uint64_t prod = 1;
    char dims[256] = "";
    size_t dl = 0;
    for (int i = 1; i <= k; i++) {
        pv_axis ax;
        if (pv_frame_axis(f, i, &ax, err) != 0)
            return -1;
        pv_axis_free(&ax);
        if (ax.n && prod > UINT64_MAX / ax.n)
            return pv_fail(err, PV_ERR_FORMAT, "axis sizes overflow");
        prod *= ax.n;
        if (dl < sizeof dims)
            dl += (size_t)snprintf(dims + dl, sizeof dims - dl, "%sn%d=%zu", i > 1 ? " x " : "",
                                   i, ax.n);
    }
    if (prod != f->count)
        return pv_fail(err, PV_ERR_FORMAT,
                       "axes %s give %llu elements but the payload holds %llu", dims,
                       (unsigned long long)prod, (unsigned long long)f->count);
    return 0;
}

/* Appends arg to buf (room for 4 bytes per byte of arg + 2): in single quotes
 * when it holds blanks or quotes; control characters become blanks and bytes
 * that are not UTF-8 become \xNN, so the line is always valid metadata. */
static size_t put_arg(char *buf, const char *arg)
{
    size_t n = 0, len = strlen(arg);
    int quote = arg[0] == '\0' || strpbrk(arg, " \t'\"\\$`;&|<>*?()") != NULL;
    if (quote)
        buf[n++] = '\'';
    for (size_t i = 0; i < len;) {
        unsigned char ch = (unsigned char)arg[i];
        size_t seq = pv_utf8_seq((const unsigned char *)arg + i, len - i);
        if (ch < 0x20 || ch == 0x7F) {
            buf[n++] = ' ';
            i++;
        } else if (seq == 0) {
            n += (size_t)sprintf(buf + n, "\\x%02X", ch);
            i++;
        } else if (quote && ch == '\'') {
            memcpy(buf + n, "'\\''", 4);
            n += 4;
            i++;
        } else {
            memcpy(buf + n, arg + i, seq);
            n += seq;
            i += seq;
        }
    }
    if (quote)
        buf[n++] = '\'';
    return n;
}

int pv_frame_add_history_resolved(pv_frame *f, const char *tool, int argc, char **argv,
                                  const char *resolved)
{
    size_t cap = strlen(tool) + strlen(PV_VERSION) + 2;
    for (int i = 1; i < argc; i++)
        cap += 4 * strlen(argv[i]) + 3;
    char *s = malloc(cap + 1);
    if (!s) {
        pv_meta_mark_failed(&f->meta, "history");
        return -1;
    }
    size_t n = (size_t)sprintf(s, "%s %s", tool, PV_VERSION);
    for (int i = 1; i < argc; i++) {
        s[n++] = ' ';
        n += put_arg(s + n, argv[i]);
    }
    s[n] = '\0';
    int rc = pv_meta_add(&f->meta, "history", "%s", s);
    free(s);
    if (resolved) {
        /* the resolved parameters may hold file names that are not UTF-8 */
        char *r = malloc(4 * strlen(resolved) + 3);
        if (!r) {
            pv_meta_mark_failed(&f->meta, "history.resolved");
            return -1;
        }
        /* already quoted by pv_args_summary where needed: escape bytes only */
        size_t m = 0, len = strlen(resolved);
        for (size_t i = 0; i < len;) {
            unsigned char ch = (unsigned char)resolved[i];
            size_t seq = pv_utf8_seq((const unsigned char *)resolved + i, len - i);
            if (ch < 0x20 || ch == 0x7F || seq == 0) {
                m += (size_t)sprintf(r + m, "\\x%02X", ch);
                i++;
            } else {
                memcpy(r + m, resolved + i, seq);
                m += seq;
                i += seq;
            }
        }
        r[m] = '\0';
        rc |= pv_meta_add(&f->meta, "history.resolved", "%s %s", tool, r);
        free(r);
    }
    return rc;
}

int pv_frame_add_history(pv_frame *f, const char *tool, int argc, char **argv)
{
    return pv_frame_add_history_resolved(f, tool, argc, argv, NULL);
}

int pv_meta_is_history_key(const char *key)
{
    return strcmp(key, "history") == 0 || strcmp(key, "history.resolved") == 0;
}

int pv_frame_expect_kind(const pv_frame *f, pv_kind kind, const char *tool, pv_err *err)
{
    if ((int)f->kind == (int)kind)
        return 0;
    return pv_fail(err, PV_ERR_FORMAT, "%s needs a '%s' frame, got a '%s' frame", tool,
                   pv_kind_name(kind), pv_kind_name(f->kind));
}
