/* Command-line parsing driven by a tool's parameter table (cli.h): key=value
 * words, par= files, positional input files, units, ranges, suggestions. */
#include "cli.h"
#include "cli_priv.h"
#include "textfile.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define PAR_DEPTH_MAX 4
#define LIST_MAX 1000000

size_t pv_edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    size_t *row = malloc((lb + 1) * sizeof *row);
    if (!row)
        return la > lb ? la : lb;
    for (size_t j = 0; j <= lb; j++)
        row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            size_t best = diag + (a[i - 1] != b[j - 1]);
            if (up + 1 < best)
                best = up + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    size_t d = row[lb];
    free(row);
    return d;
}

static const char *nearest(const char *word, const char *const *cands, size_t n)
{
    /* A unique candidate that the word abbreviates is the best guess. */
    const char *prefixed = NULL;
    size_t np = 0, wl = strlen(word);
    for (size_t i = 0; i < n && wl >= 2; i++)
        if (strncmp(cands[i], word, wl) == 0)
            prefixed = cands[i], np++;
    if (np == 1)
        return prefixed;
    const char *best = NULL;
    size_t bd = (size_t)-1;
    for (size_t i = 0; i < n; i++) {
        size_t d = pv_edit_distance(word, cands[i]);
        if (d < bd) {
            bd = d;
            best = cands[i];
        }
    }
    size_t len = strlen(word), limit = len / 3 > 2 ? len / 3 : 2;
    return bd <= limit ? best : NULL;
}

static int find_param(const pv_tool *t, const char *name)
{
    for (size_t i = 0; i < t->nparams; i++)
        if (strcmp(t->params[i].name, name) == 0)
            return (int)i;
    return -1;
}

static int unknown_key(const pv_tool *t, const char *key, const char *origin, pv_err *err)
{
    const char *names[256];
    size_t n = t->nparams < 255 ? t->nparams : 255;
    for (size_t i = 0; i < n; i++)
        names[i] = t->params[i].name;
    names[n++] = "par";
    const char *s = nearest(key, names, n);
    char where[300] = "";
    if (origin)
        snprintf(where, sizeof where, "%s: ", origin);
    if (s)
        return pv_fail(err, PV_ERR_USAGE, "%sunknown parameter '%s'; did you mean '%s'?", where,
                       key, s);
    return pv_fail(err, PV_ERR_USAGE, "%sunknown parameter '%s' (%s -h lists the parameters)",
                   where, key, t->name);
}

static int add_file(pv_args *a, const char *word)
{
    char **f = realloc(a->files, (a->nfiles + 1) * sizeof *f);
    if (!f)
        return -1;
    a->files = f;
    if (!(a->files[a->nfiles] = strdup(word)))
        return -1;
    a->nfiles++;
    return 0;
}

static int read_par_file(pv_args *a, const char *path, int depth, pv_err *err);

/* One word: key=value, par=FILE, or a positional file. origin NULL: command line. */
static int take_word(pv_args *a, const char *word, const char *origin, int depth, pv_err *err)
{
    const char *eq = strchr(word, '=');
    /* "dir/a=b.pv" is a file: parameter names never hold a '/' */
    if (eq && !origin && memchr(word, '/', (size_t)(eq - word)))
        eq = NULL;
    char where[300] = "";
    if (origin)
        snprintf(where, sizeof where, "%s: ", origin);
    if (!eq) {
        if (origin)
            return pv_fail(err, PV_ERR_USAGE, "%s'%s' is not key=value", where, word);
        if (word[0] == '-' && word[1] != '\0')
            return pv_fail(err, PV_ERR_USAGE,
                           "unknown option '%s'; parameters are key=value (%s -h lists them)",
                           word, a->t->name);
        return add_file(a, word) == 0 ? 0 : pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    size_t kl = (size_t)(eq - word);
    char key[128];
    if (kl == 0 || kl >= sizeof key)
        return pv_fail(err, PV_ERR_USAGE, "%s'%s' has no valid parameter name", where, word);
    memcpy(key, word, kl);
    key[kl] = '\0';
    if (strcmp(key, "par") == 0) {
        if (depth >= PAR_DEPTH_MAX)
            return pv_fail(err, PV_ERR_USAGE, "%spar= files nested deeper than %d", where,
                           PAR_DEPTH_MAX);
        return read_par_file(a, eq + 1, depth + 1, err);
    }
    int i = find_param(a->t, key);
    if (i < 0)
        return unknown_key(a->t, key, origin, err);
    pval *v = &a->v[i];
    char *text = strdup(eq + 1), *org = strdup(origin ? origin : "command line");
    if (!text || !org) {
        free(text);
        free(org);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    free(v->text);
    free(v->origin);
    v->text = text;
    v->origin = org;
    v->given = 1;
    return 0;
}

/* Splits a par-file line into words (double quotes group blanks; '#' starts a
 * comment at the start of a word) and takes each. */
static int take_line(pv_args *a, char *line, const char *origin, int depth, pv_err *err)
{
    char *p = line;
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == '\r')
            p++;
        if (*p == '\0' || *p == '#')
            return 0;
        char *out = p, *w = p;
        int quoted = 0;
        while (*p && (quoted || (*p != ' ' && *p != '\t' && *p != '\r'))) {
            if (*p == '"')
                quoted = !quoted;
            else
                *out++ = *p;
            p++;
        }
        if (quoted)
            return pv_fail(err, PV_ERR_USAGE, "%s: unbalanced double quote", origin);
        int end = *p == '\0';
        *out = '\0';
        if (!end)
            p++;
        if (take_word(a, w, origin, depth, err) != 0)
            return -1;
        if (end)
            return 0;
    }
}

static int read_par_file(pv_args *a, const char *path, int depth, pv_err *err)
{
    char what[300], *buf;
    snprintf(what, sizeof what, "par=%s", path);
    if (pv_text_file_read(path, what, &buf, err))
        return -1;
    int rc = 0;
    size_t lineno = 1;
    for (char *line = buf; line && rc == 0; lineno++) {
        char *nl = strchr(line, '\n');
        if (nl)
            *nl = '\0';
        char origin[300];
        snprintf(origin, sizeof origin, "%s:%zu", path, lineno);
        rc = take_line(a, line, origin, depth, err);
        line = nl ? nl + 1 : NULL;
    }
    free(buf);
    return rc;
}

/* ---- values ---- */

/* "[0, 300]" or ">= 0" of a parameter's range in SI; "" when unchecked. */
void pv_param_range_text(const pv_param *p, char *buf, size_t len)
{
    /* Integers in full (a %g bound of 1.67772e+07 would hide the real one). */
    const char *fmt = p->type == PV_P_INT ? "%.0f" : "%g";
    char lo[40], hi[40];
    snprintf(lo, sizeof lo, fmt, p->min);
    snprintf(hi, sizeof hi, fmt, p->max);
    buf[0] = '\0';
    if (p->min > p->max || (p->type != PV_P_DOUBLE && p->type != PV_P_INT &&
                            p->type != PV_P_LIST) ||
        (isinf(p->max) && isinf(p->min)))
        return;
    if (isinf(p->max))
        snprintf(buf, len, ">= %s", lo);
    else if (isinf(p->min))
        snprintf(buf, len, "<= %s", hi);
    else
        snprintf(buf, len, "[%s, %s]", lo, hi);
}

static int check_range(const pv_param *p, const char *text, double v, pv_err *err)
{
    if (p->min > p->max || (v >= p->min && v <= p->max))
        return 0;
    char range[80], si[64] = "";
    pv_param_range_text(p, range, sizeof range);
    const char *unit = pv_unit_si(p->unit);
    char plain[64];
    snprintf(plain, sizeof plain, "%g", v);
    if (strcmp(plain, text) != 0)
        snprintf(si, sizeof si, " (%g%s%s)", v, *unit ? " " : "", unit);
    return pv_fail(err, PV_ERR_USAGE, "%s=%s%s is outside the range %s%s%s", p->name, text, si,
                   range, *unit ? " " : "", unit);
}

static int parse_long(const char *s, long *out) { return pv_parse_integer(s, out); }

static int parse_bool(const char *s, int *out)
{
    static const char *const yes[] = {"y", "yes", "1", "true"}, *const no[] = {"n", "no", "0",
                                                                                "false"};
    for (int i = 0; i < 4; i++) {
        if (strcasecmp(s, yes[i]) == 0)
            return *out = 1, 0;
        if (strcasecmp(s, no[i]) == 0)
            return *out = 0, 0;
    }
    return -1;
}

/* Index of s among "a|b|c", or -1. */
static int choice_index(const char *choices, const char *s)
{
    int idx = 0;
    size_t sl = strlen(s);
    for (const char *c = choices; c && *c; idx++) {
        size_t len = strcspn(c, "|");
        if (len == sl && strncmp(c, s, len) == 0)
            return idx;
        c += len + (c[len] == '|');
    }
    return -1;
}

static int bad_choice(const pv_param *p, const char *s, pv_err *err)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", p->choices ? p->choices : "");
    const char *names[64];
    size_t n = 0;
    for (char *tok = strtok(buf, "|"); tok && n < 64; tok = strtok(NULL, "|"))
        names[n++] = tok;
    const char *near = nearest(s, names, n);
    char list[600];
    size_t ll = 0;
    list[0] = '\0';
    for (size_t i = 0; i < n && ll < sizeof list; i++)
        ll += (size_t)snprintf(list + ll, sizeof list - ll, "%s%s", i ? ", " : "", names[i]);
    if (near)
        return pv_fail(err, PV_ERR_USAGE, "%s=%s: not one of %s; did you mean '%s'?", p->name,
                       s, list, near);
    return pv_fail(err, PV_ERR_USAGE, "%s=%s: not one of %s", p->name, s, list);
}

/* One list element; unit is the suffix to assume when the element has none. */
static int list_elem(const pv_param *p, const char *elem, const char *unit, double *out,
                     pv_err *err)
{
    char buf[128];
    size_t n = pv_number_span(elem);
    if (n && elem[n] == '\0' && *unit) {
        snprintf(buf, sizeof buf, "%s%s", elem, unit);
        elem = buf;
    }
    pv_err e;
    if (pv_parse_quantity(elem, p->unit, out, &e) != 0)
        return pv_fail(err, PV_ERR_USAGE, "%s: element '%s': %s", p->name, elem, e.msg);
    return 0;
}

/* "a:b:n" in copy (s as written): n points from a to b inclusive into
 * *vals (malloc'd), *n their count. */
static int parse_range(const pv_param *p, const char *s, char *copy, double **vals, size_t *n, pv_err *err)
{
    char *items[3], *colon = strchr(copy, ':');
    items[0] = copy;
    *colon = '\0';
    items[1] = colon + 1;
    char *c2 = strchr(items[1], ':');
    long cnt;
    if (!c2 || strchr(c2 + 1, ':'))
        return pv_fail(err, PV_ERR_USAGE, "%s=%s: a range is first:last:count", p->name, s);
    *c2 = '\0';
    items[2] = c2 + 1;
    if (parse_long(items[2], &cnt) != 0 || cnt < 1 || cnt > LIST_MAX)
        return pv_fail(err, PV_ERR_USAGE, "%s=%s: count '%s' is not an integer in 1..%d", p->name, s, items[2],
                       LIST_MAX);
    const char *unit = items[1] + pv_number_span(items[1]);
    double a, b;
    if (list_elem(p, items[0], unit, &a, err) || list_elem(p, items[1], "", &b, err))
        return -1;
    if (!(*vals = malloc((size_t)cnt * sizeof **vals)))
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    for (long j = 0; j < cnt; j++)
        (*vals)[j] = cnt == 1 ? a : j == cnt - 1 ? b : a + (b - a) * (double)j / (double)(cnt - 1);
    *n = (size_t)cnt;
    return 0;
}

/* "x,y,z" in copy (s as written), n elements, into *vals (malloc'd); a
 * unit on the last applies to those without one. */
static int parse_elements(const pv_param *p, const char *s, char *copy, size_t n, double **vals, pv_err *err)
{
    if (!(*vals = malloc(n * sizeof **vals)))
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    const char *last = strrchr(copy, ',');
    last = last ? last + 1 : copy;
    const char *unit = last + pv_number_span(last);
    char *tok = copy;
    for (size_t j = 0; j < n; j++) {
        char *comma = strchr(tok, ',');
        if (comma)
            *comma = '\0';
        if (!*tok)
            return pv_fail(err, PV_ERR_USAGE, "%s=%s: empty element %zu", p->name, s, j + 1);
        if (list_elem(p, tok, unit, &(*vals)[j], err))
            return -1;
        tok = comma ? comma + 1 : tok + strlen(tok);
    }
    return 0;
}

static int parse_list(const pv_param *p, const char *s, pval *v, pv_err *err)
{
    if (!*s)
        return pv_fail(err, PV_ERR_USAGE, "%s=: empty list", p->name);
    size_t n = 1;
    for (const char *c = s; *c; c++)
        n += *c == ',';
    if (n > LIST_MAX)
        return pv_fail(err, PV_ERR_USAGE, "%s: more than %d values", p->name, LIST_MAX);
    char *copy = strdup(s);
    if (!copy)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    double *vals = NULL;
    int rc = n == 1 && strchr(copy, ':') ? parse_range(p, s, copy, &vals, &n, err)
                                         : parse_elements(p, s, copy, n, &vals, err);
    for (size_t j = 0; rc == 0 && j < n; j++) {
        char txt[64];
        if (!isfinite(vals[j])) { /* a range whose step overflows: -1e308:1e308:3 */
            rc = pv_fail(err, PV_ERR_USAGE, "%s=%s: value %zu is out of the range of a double", p->name, s, j + 1);
            break;
        }
        snprintf(txt, sizeof txt, "%g", vals[j]);
        rc = check_range(p, txt, vals[j], err);
    }
    if (rc == 0) {
        v->list = vals;
        v->nlist = n;
        vals = NULL;
    }
    free(vals);
    free(copy);
    return rc;
}

static int parse_value(const pv_param *p, pval *v, pv_err *err)
{
    const char *s = v->text;
    pv_err e;
    switch (p->type) {
    case PV_P_DOUBLE:
        if (!*s)
            return pv_fail(err, PV_ERR_USAGE, "%s=: empty value", p->name);
        if (pv_parse_quantity(s, p->unit, &v->d, &e) != 0)
            return pv_fail(err, PV_ERR_USAGE, "%s=%s: %s", p->name, s, e.msg);
        return check_range(p, s, v->d, err);
    case PV_P_INT:
        if (parse_long(s, &v->l) != 0)
            return pv_fail(err, PV_ERR_USAGE, "%s=%s: not an integer", p->name, s);
        return check_range(p, s, (double)v->l, err);
    case PV_P_STRING:
    case PV_P_FILE:
        return 0;
    case PV_P_CHOICE:
        v->choice = choice_index(p->choices, s);
        return v->choice < 0 ? bad_choice(p, s, err) : 0;
    case PV_P_BOOL:
        if (parse_bool(s, &v->choice) != 0)
            return pv_fail(err, PV_ERR_USAGE, "%s=%s: not a yes/no value (y/n, yes/no, 1/0, "
                           "true/false)", p->name, s);
        return 0;
    case PV_P_LIST:
        return parse_list(p, s, v, err);
    }
    return pv_fail(err, PV_ERR_USAGE, "%s: internal error: unknown parameter type", p->name);
}

void pv_args_free(pv_args *a)
{
    if (!a)
        return;
    if (a->v)
        for (size_t i = 0; i < a->t->nparams; i++) {
            free(a->v[i].text);
            free(a->v[i].origin);
            free(a->v[i].list);
        }
    free(a->v);
    for (size_t i = 0; i < a->nfiles; i++)
        free(a->files[i]);
    free(a->files);
    free(a->summary);
    free(a);
}

pv_args *pv_args_parse(const pv_tool *t, int argc, char **argv, pv_err *err)
{
    pv_args *a = calloc(1, sizeof *a);
    if (!a || !(a->v = calloc(t->nparams ? t->nparams : 1, sizeof *a->v))) {
        free(a);
        pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        return NULL;
    }
    a->t = t;
    for (int i = 1; i < argc; i++)
        if (take_word(a, argv[i], NULL, 0, err) != 0)
            goto fail;
    if (a->nfiles > (size_t)(t->max_files > 0 ? t->max_files : 0)) {
        if (t->max_files <= 0)
            pv_fail(err, PV_ERR_USAGE, "'%s' is not key=value (%s reads no input files)",
                    a->files[0], t->name);
        else
            pv_fail(err, PV_ERR_USAGE, "too many input files ('%s'): %s takes at most %d",
                    a->files[t->max_files], t->name, t->max_files);
        goto fail;
    }
    for (size_t i = 0; i < t->nparams; i++) {
        const pv_param *p = &t->params[i];
        pval *v = &a->v[i];
        v->choice = -1;
        v->d = NAN;
        if (!v->given) {
            if (!p->def) {
                const char *unit = pv_unit_si(p->unit);
                pv_fail(err, PV_ERR_USAGE, "missing required parameter '%s' (%s%s%s)", p->name,
                        p->doc ? p->doc : "", *unit ? ", in " : "", unit);
                goto fail;
            }
            if (!*p->def)
                continue; /* unset */
            if (!(v->text = strdup(p->def))) {
                pv_fail(err, PV_ERR_RUNTIME, "out of memory");
                goto fail;
            }
        }
        if (parse_value(p, v, err) != 0) {
            if (v->given && v->origin && strcmp(v->origin, "command line") != 0) {
                char msg[sizeof err->msg];
                snprintf(msg, sizeof msg, "%s", err->msg);
                pv_fail(err, PV_ERR_USAGE, "%s: %s", v->origin, msg);
            }
            goto fail;
        }
        v->have = 1;
    }
    return a;
fail:
    pv_args_free(a);
    return NULL;
}

/* ---- getters ---- */

static const pval *lookup(const pv_args *a, const char *name, pv_ptype type)
{
    int i = find_param(a->t, name);
    if (i < 0 || a->t->params[i].type != type || !a->v[i].have)
        return NULL;
    return &a->v[i];
}

double pv_get_double(const pv_args *a, const char *name)
{
    const pval *v = lookup(a, name, PV_P_DOUBLE);
    return v ? v->d : NAN;
}

long pv_get_int(const pv_args *a, const char *name)
{
    const pval *v = lookup(a, name, PV_P_INT);
    return v ? v->l : 0;
}

const char *pv_get_string(const pv_args *a, const char *name)
{
    int i = find_param(a->t, name);
    if (i < 0 || !a->v[i].text)
        return NULL;
    return a->v[i].text;
}

int pv_get_choice(const pv_args *a, const char *name)
{
    const pval *v = lookup(a, name, PV_P_CHOICE);
    return v ? v->choice : -1;
}

int pv_get_bool(const pv_args *a, const char *name)
{
    const pval *v = lookup(a, name, PV_P_BOOL);
    return v ? v->choice : 0;
}

size_t pv_get_list(const pv_args *a, const char *name, const double **out)
{
    const pval *v = lookup(a, name, PV_P_LIST);
    *out = v ? v->list : NULL;
    return v ? v->nlist : 0;
}

int pv_args_resolve(pv_args *a, const char *name, double value)
{
    int i = find_param(a->t, name);
    if (i < 0 || a->v[i].given) return -1;
    const pv_param *p = &a->t->params[i];
    if (p->type == PV_P_INT) a->v[i].l = (long)value;
    else if (p->type == PV_P_DOUBLE) a->v[i].d = value;
    else return -1;
    a->v[i].have = 1;
    return 0;
}

int pv_is_set(const pv_args *a, const char *name)
{
    int i = find_param(a->t, name);
    return i >= 0 && a->v[i].given;
}

size_t pv_args_nfiles(const pv_args *a)
{
    return a->nfiles;
}

const char *pv_args_file(const pv_args *a, size_t i)
{
    return i < a->nfiles ? a->files[i] : NULL;
}
