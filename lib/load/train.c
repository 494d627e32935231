/* Train files: parsing and validation, the axle sum S(q), and writing a train
 * back in the file format. The format is described in docs/TRAINS.md. */
#include "train.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "frame.h"
#include "limits.h"
#include "textfile.h"


void pv_train_free(pv_train *t)
{
    free(t->ax);
    t->ax = NULL;
    t->n = 0;
}

int pv_train_push(pv_train *t, double pos, double load, pv_err *err)
{
    if (t->n >= PV_TRAIN_AXLES_MAX)
        return pv_fail(err, PV_ERR_USAGE, "%s: more than %d axles", t->source, PV_TRAIN_AXLES_MAX);
    if ((t->n & (t->n - 1)) == 0) { /* grow at powers of two */
        size_t cap = t->n ? 2 * t->n : 8;
        pv_axle *a = realloc(t->ax, cap * sizeof *a);
        if (!a)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        t->ax = a;
    }
    t->ax[t->n++] = (pv_axle){pos, load};
    return 0;
}

int pv_train_check(const pv_train *t, pv_err *err)
{
    const char *w = t->name[0] ? t->name : t->source;
    if (t->n == 0)
        return pv_fail(err, PV_ERR_USAGE, "%s: the train has no axles", w);
    for (size_t k = 0; k < t->n; k++) {
        const pv_axle *a = &t->ax[k];
        if (!isfinite(a->pos) || !isfinite(a->load))
            return pv_fail(err, PV_ERR_USAGE, "%s: axle %zu is not finite", w, k + 1);
        if (!(a->load > 0) || a->load > PV_AXLE_LOAD_MAX)
            return pv_fail(err, PV_ERR_USAGE, "%s: axle %zu has load %g N (must be > 0 and <= %g N)",
                           w, k + 1, a->load, PV_AXLE_LOAD_MAX);
        if (a->pos > PV_TRAIN_LENGTH_MAX)
            return pv_fail(err, PV_ERR_USAGE, "%s: axle %zu at %g m: a train is at most %g m long", w,
                           k + 1, a->pos, PV_TRAIN_LENGTH_MAX);
        if (k == 0 && a->pos != 0)
            return pv_fail(err, PV_ERR_USAGE, "%s: the first axle is at %g m, not 0", w, a->pos);
        if (k > 0 && !(a->pos > t->ax[k - 1].pos))
            return pv_fail(err, PV_ERR_USAGE, "%s: axle %zu at %g m is not behind axle %zu at %g m",
                           w, k + 1, a->pos, k, t->ax[k - 1].pos);
    }
    return 0;
}

double pv_train_length(const pv_train *t)
{
    return t->n ? t->ax[t->n - 1].pos - t->ax[0].pos : 0.0;
}

double pv_train_total_load(const pv_train *t)
{
    double s = 0;
    for (size_t k = 0; k < t->n; k++)
        s += t->ax[k].load;
    return s;
}

double complex pv_train_sum(const pv_train *t, double q)
{
    double re = 0, im = 0;
    for (size_t k = 0; k < t->n; k++) {
        double ph = q * t->ax[k].pos;
        re += t->ax[k].load * cos(ph);
        im += t->ax[k].load * sin(ph);
    }
    return re + I * im;
}

size_t pv_train_format(const pv_train *t, char *buf, size_t cap)
{
    size_t n = 0;
#define PUT(...)                                                                    \
    do {                                                                            \
        int k_ = snprintf(buf ? buf + (n < cap ? n : cap) : NULL,                   \
                          buf && n < cap ? cap - n : 0, __VA_ARGS__);               \
        n += k_ > 0 ? (size_t)k_ : 0;                                               \
    } while (0)
    PUT("# porovib train file (docs/TRAINS.md): position behind the first axle, static axle load\n");
    PUT("name %s\n", t->name[0] ? t->name : "train");
    PUT("units kN\n");
    PUT("# %zu axles, %.6g m first to last, total %.6g kN\n", t->n, pv_train_length(t),
        pv_train_total_load(t) / 1e3);
    PUT("# position[m] load[kN]\n");
    for (size_t k = 0; k < t->n; k++)
        PUT("%.10g %.10g\n", t->ax[k].pos, t->ax[k].load / 1e3);
#undef PUT
    return n;
}

/* ---- parsing ---- */

typedef struct {
    const char *fname;
    int line;
    pv_err *err;
} where;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static int bad(const where *w, const char *fmt, ...)
{
    char what[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return pv_fail(w->err, PV_ERR_USAGE, "%s:%d: %s", w->fname, w->line, what);
}

/* Splits s at blanks into at most max words (modifies s); returns max + 1,
 * with words[0..max-1] set, when there are more. */
static int split(char *s, char **words, int max)
{
    int n = 0;
    for (char *p = s; *p;) {
        while (*p == ' ' || *p == '\t' || *p == '\r')
            *p++ = '\0';
        if (!*p)
            break;
        if (n == max)
            return max + 1;
        words[n++] = p;
        while (*p && *p != ' ' && *p != '\t' && *p != '\r')
            p++;
    }
    return n;
}

static int is_bare_number(const char *s, double *v) { return pv_parse_decimal(s, v) == PV_DEC_OK; }

static int parse_load(const where *w, const char *text, double unit, double *out)
{
    double v;
    if (is_bare_number(text, &v)) {
        if (unit <= 0)
            return bad(w, "axle load '%s' has no unit: write it as 152kN or 152000N, or add a "
                          "line 'units kN'", text);
        if (!isfinite(v * unit))
            return bad(w, "axle load '%s' (in units of %g N) is out of the range of a double",
                       text, unit);
        *out = v * unit;
        return 0;
    }
    pv_err e = {0};
    if (pv_parse_quantity(text, PV_U_FORCE, out, &e) != 0)
        return bad(w, "bad axle load '%s' (a force such as 152kN): %s", text, e.msg);
    return 0;
}

/* A train file being read: the train, where we are, the unit of bare
 * loads (N per number; 0: none given) and each axle's line. */
typedef struct {
    pv_train *t;
    where w;
    double unit;
    int *line_of;
    size_t cap_lines;
} train_reading;

/* "name ...": the rest of the line, words joined by one blank. */
static int name_line(train_reading *r, char *rest)
{
    pv_train *t = r->t;
    char *wd[8];
    int nn = split(rest, wd, 8), i;
    size_t l = 0;
    t->name[0] = '\0';
    for (i = 0; nn <= 8 && i < nn; i++) {
        if (l + strlen(wd[i]) + 2 > sizeof t->name)
            break;
        l += (size_t)snprintf(t->name + l, sizeof t->name - l, "%s%s", i ? " " : "", wd[i]);
    }
    if (nn == 0)
        return bad(&r->w, "'name' needs a value");
    if (nn > 8 || i < nn)
        return bad(&r->w, "the name is longer than %zu bytes or 8 words", sizeof t->name - 1);
    if (!pv_meta_valid_value(t->name))
        return bad(&r->w, "the name is not valid UTF-8 text");
    return 0;
}

static int units_line(train_reading *r, char **wd, int nw)
{
    if (nw != 2 || (strcmp(wd[1], "N") != 0 && strcmp(wd[1], "kN") != 0 && strcmp(wd[1], "MN") != 0))
        return bad(&r->w, "'units' must be N, kN or MN");
    r->unit = wd[1][0] == 'N' ? 1.0 : wd[1][0] == 'k' ? 1e3 : 1e6;
    return 0;
}

/* The axle at pos (written text) after those before it: the first at 0, no
 * two at one position, in order of increasing position. */
static int axle_in_order(const train_reading *r, double pos, const char *text)
{
    const pv_train *t = r->t;
    if (t->n == 0 && pos != 0)
        return bad(&r->w, "the first axle is at %s m; positions are measured from the first "
                          "axle, so it must be at 0", text);
    if (t->n == 0)
        return 0;
    double prev = t->ax[t->n - 1].pos;
    char msg[200];
    if (pos == prev) {
        snprintf(msg, sizeof msg, "duplicate axle at %g m (also on line %d)", pos, r->line_of[t->n - 1]);
        return bad(&r->w, "%s", msg);
    }
    if (pos < prev) {
        snprintf(msg, sizeof msg,
                 "axle at %g m is ahead of the previous one at %g m (line %d): "
                 "list the axles in order of increasing position", pos, prev, r->line_of[t->n - 1]);
        return bad(&r->w, "%s", msg);
    }
    return 0;
}

/* "position load" (the load may be two words: 152 kN). */
static int axle_line(train_reading *r, char **wd, int nw)
{
    double pos, load;
    if (!isdigit((unsigned char)wd[0][0]) && wd[0][0] != '-' && wd[0][0] != '+' && wd[0][0] != '.')
        return bad(&r->w, "unknown keyword '%s' (name, units, or an axle line 'position load')", wd[0]);
    if (nw < 2 || nw > 3)
        return bad(&r->w, "an axle line is 'position load' (e.g. 2.5 152kN)");
    char lt[96];
    if (strlen(wd[1]) + (nw == 3 ? strlen(wd[2]) : 0) >= sizeof lt)
        return bad(&r->w, "axle load '%s%s' is too long for a number with a unit", wd[1], nw == 3 ? wd[2] : "");
    snprintf(lt, sizeof lt, "%s%s", wd[1], nw == 3 ? wd[2] : "");
    pv_err e = {0};
    if (pv_parse_quantity(wd[0], PV_U_LENGTH, &pos, &e) != 0)
        return bad(&r->w, "bad axle position '%s' (metres behind the first axle)", wd[0]);
    if (parse_load(&r->w, lt, r->unit, &load) != 0)
        return -1;
    if (load < 0)
        return bad(&r->w, "axle load %s is negative", lt);
    if (load == 0)
        return bad(&r->w, "axle load %s is zero", lt);
    if (axle_in_order(r, pos, wd[0]) != 0)
        return -1;
    if (r->t->n >= r->cap_lines) {
        r->cap_lines = r->cap_lines ? 2 * r->cap_lines : 16;
        int *l = realloc(r->line_of, r->cap_lines * sizeof *l);
        if (!l)
            return pv_fail(r->w.err, PV_ERR_RUNTIME, "out of memory");
        r->line_of = l;
    }
    r->line_of[r->t->n] = r->w.line;
    return pv_train_push(r->t, pos, load, r->w.err);
}

/* One line, its comment cut off. */
static int train_line(train_reading *r, char *ln)
{
    char *hash = strchr(ln, '#');
    if (hash)
        *hash = '\0';
    char *wd[8], *lead = ln + strspn(ln, " \t\r");
    if (strncmp(lead, "name", 4) == 0 && (lead[4] == '\0' || strchr(" \t\r", lead[4])))
        return name_line(r, lead + 4);
    int nw = split(ln, wd, 6);
    if (nw == 0)
        return 0;
    if (strcmp(wd[0], "units") == 0)
        return units_line(r, wd, nw);
    return axle_line(r, wd, nw);
}

int pv_train_parse(const char *text, const char *fname, pv_train *t, pv_err *err)
{
    memset(t, 0, sizeof *t);
    snprintf(t->source, sizeof t->source, "%s", fname);
    char *copy = strdup(text);
    if (!copy)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    train_reading r = {t, {fname, 0, err}, 0, NULL, 0};
    int rc = 0;
    for (char *ln = copy, *next; ln && rc == 0; ln = next) {
        next = strchr(ln, '\n');
        if (next)
            *next++ = '\0';
        r.w.line++;
        rc = train_line(&r, ln);
    }
    free(copy);
    free(r.line_of);
    if (rc == 0 && t->n == 0)
        rc = pv_fail(err, PV_ERR_USAGE, "%s: no axles (an empty train)", fname);
    if (rc == 0 && !t->name[0])
        snprintf(t->name, sizeof t->name, "%s", fname);
    if (rc == 0)
        rc = pv_train_check(t, err);
    if (rc)
        pv_train_free(t);
    return rc;
}

int pv_train_read_file(const char *path, pv_train *t, pv_err *err)
{
    memset(t, 0, sizeof *t);
    char what[300], *buf;
    snprintf(what, sizeof what, "train file '%s'", path);
    if (pv_text_file_read(path, what, &buf, err))
        return -1;
    int rc = pv_train_parse(buf, path, t, err);
    free(buf);
    return rc;
}
