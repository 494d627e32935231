/* The study file's parser (studyfile.h, docs/STUDIES.md). */
#include "studyfile.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "axisvalues.h"
#include "textfile.h"

typedef struct {
    pv_study *s;
    int call;       /* content lines seen so far (the line's number follows from it) */
    const char *text;
    int has_samples, has_combine;
} parse_ctx;

/* The number of the call-th line with content, as pv_text_each_line counts. */
static int content_line(const char *text, int call)
{
    int lineno = 0, seen = 0;
    for (const char *p = text; *p;) {
        const char *e = strchr(p, '\n');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        lineno++;
        const char *q = p;
        while (q < p + n && *q != '#' && isspace((unsigned char)*q))
            q++;
        if (q < p + n && *q != '#' && ++seen == call)
            return lineno;
        p += n + (e != NULL);
    }
    return lineno;
}

static char *trim(char *p)
{
    while (isspace((unsigned char)*p))
        p++;
    size_t n = strlen(p);
    while (n && isspace((unsigned char)p[n - 1]))
        p[--n] = 0;
    return p;
}

static int valid_name(const char *n)
{
    if (!(isalpha((unsigned char)*n) || *n == '_') || strlen(n) >= PV_STUDY_NAME_MAX)
        return 0;
    for (const char *p = n; *p; p++)
        if (!(isalnum((unsigned char)*p) || *p == '_'))
            return 0;
    return strcmp(n, "here") && strcmp(n, "sample") && strcmp(n, "case");
}

/* "NAME = REST": splits at the first '='; checks the name. */
static int split_assign(char *rest, char **name, char **value, const char *what, pv_err *err)
{
    char *eq = strchr(rest, '=');
    if (!eq)
        return pv_fail(err, PV_ERR_USAGE, "%s needs 'NAME = ...'", what);
    *eq = 0;
    *name = trim(rest);
    *value = trim(eq + 1);
    return 0;
}

static int new_var(parse_ctx *c, const char *name, pv_var_kind kind, pv_var **v, pv_err *err)
{
    pv_study *s = c->s;
    if (!valid_name(name))
        return pv_fail(err, PV_ERR_USAGE, "'%s' is not a valid name (letters, digits, _; not here, sample, case; "
                       "at most %d characters)", name, PV_STUDY_NAME_MAX - 1);
    if (pv_study_find(s, name) >= 0)
        return pv_fail(err, PV_ERR_USAGE, "'%s' is defined twice", name);
    if (s->nvar >= PV_STUDY_VARS_MAX)
        return pv_fail(err, PV_ERR_USAGE, "more than %d axes and parameters", PV_STUDY_VARS_MAX);
    *v = &s->var[s->nvar++];
    memset(*v, 0, sizeof **v);
    snprintf((*v)->name, sizeof (*v)->name, "%s", name);
    (*v)->kind = kind;
    (*v)->line = content_line(c->text, c->call);
    return 0;
}

static int kw_axis(parse_ctx *c, char *rest, pv_err *err)
{
    char *name = NULL, *val = NULL;
    pv_var *v;
    if (split_assign(rest, &name, &val, "axis", err) || new_var(c, name, PV_VAR_AXIS, &v, err))
        return -1;
    if (!strncmp(val, "file ", 5)) {
        char *path = trim(val + 5);
        char full[8192];
        snprintf(full, sizeof full, "%s%s%s", path[0] == '/' ? "" : c->s->here, path[0] == '/' ? "" : "/", path);
        return pv_axis_values_file(full, path, &v->values, &v->nvalues, err);
    }
    return pv_axis_values_parse(val, &v->values, &v->nvalues, err);
}

static int kw_set(parse_ctx *c, char *rest, pv_err *err)
{
    char *name = NULL, *val = NULL;
    pv_var *v;
    if (split_assign(rest, &name, &val, "set", err) || new_var(c, name, PV_VAR_SET, &v, err))
        return -1;
    if (!*val)
        return pv_fail(err, PV_ERR_USAGE, "set %s has no value", name);
    v->values = calloc(1, sizeof *v->values);
    if (!v->values || !(v->values[0].text = strdup(val)))
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    v->nvalues = 1;
    v->values[0].num = NAN;
    return 0;
}

static int kw_random(parse_ctx *c, char *rest, pv_err *err)
{
    char *name = NULL, *val = NULL;
    pv_var *v;
    if (split_assign(rest, &name, &val, "random", err) || new_var(c, name, PV_VAR_RANDOM, &v, err))
        return -1;
    return pv_dist_parse(val, &v->dist, err);
}

/* correlate A B [C ...] = RHO: every pair of the names gets RHO. */
static int kw_correlate(parse_ctx *c, char *rest, pv_err *err)
{
    char *names = NULL, *val = NULL;
    if (split_assign(rest, &names, &val, "correlate", err))
        return -1;
    double rho;
    if (pv_study_quantity(val, &rho, err) || !(rho > -1 && rho < 1))
        return pv_fail(err, PV_ERR_USAGE, "a correlation must be a number in (-1, 1), not '%s'", val);
    pv_study *s = c->s;
    size_t nr = pv_study_nrandom(s);
    int idx[PV_STUDY_VARS_MAX], n = 0;
    for (char *w = strtok(names, " \t"); w; w = strtok(NULL, " \t")) {
        int i = pv_study_find(s, w);
        if (i < 0 || s->var[i].kind != PV_VAR_RANDOM)
            return pv_fail(err, PV_ERR_USAGE, "correlate: '%s' is not a random axis defined above", w);
        int j = 0;
        while (pv_study_random_var(s, (size_t)j) != i)
            j++;
        for (int k = 0; k < n; k++)
            if (idx[k] == j)
                return pv_fail(err, PV_ERR_USAGE, "correlate: '%s' named twice", w);
        idx[n++] = j;
    }
    if (n < 2)
        return pv_fail(err, PV_ERR_USAGE, "correlate needs two or more random axes");
    if (!s->corr) {
        s->corr = calloc(PV_STUDY_VARS_MAX * PV_STUDY_VARS_MAX, sizeof *s->corr);
        if (!s->corr)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    (void)nr;
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++)
            if (a != b)
                s->corr[idx[a] * PV_STUDY_VARS_MAX + idx[b]] = rho;
    return 0;
}

/* samples N [mc|lhs] [seed=S] */
static int kw_samples(parse_ctx *c, char *rest, pv_err *err)
{
    pv_study *s = c->s;
    if (c->has_samples)
        return pv_fail(err, PV_ERR_USAGE, "samples given twice");
    c->has_samples = 1;
    s->sampling = PV_SAMPLING_MC;
    s->seed = 1;
    int nwords = 0;
    for (char *w = strtok(rest, " \t"); w; w = strtok(NULL, " \t"), nwords++) {
        char *end;
        if (nwords == 0) {
            long long n = strtoll(w, &end, 10);
            if (*end || n < 1 || n > PV_STUDY_SAMPLES_MAX)
                return pv_fail(err, PV_ERR_USAGE, "samples: '%s' is not a count in 1..%d", w, PV_STUDY_SAMPLES_MAX);
            s->nsamples = (size_t)n;
        } else if (!strcmp(w, "mc") || !strcmp(w, "lhs")) {
            s->sampling = w[0] == 'l' ? PV_SAMPLING_LHS : PV_SAMPLING_MC;
        } else if (!strncmp(w, "seed=", 5)) {
            if (!isdigit((unsigned char)w[5]))
                return pv_fail(err, PV_ERR_USAGE, "samples: '%s' needs a non-negative integer", w);
            s->seed = strtoull(w + 5, &end, 10);
            if (*end || s->seed == UINT64_MAX)
                return pv_fail(err, PV_ERR_USAGE, "samples: '%s' needs a non-negative integer", w);
        } else {
            return pv_fail(err, PV_ERR_USAGE, "samples: unknown word '%s' (N, mc or lhs, seed=S)", w);
        }
    }
    return nwords ? 0 : pv_fail(err, PV_ERR_USAGE, "samples needs a count");
}

static int kw_combine(parse_ctx *c, char *rest, pv_err *err)
{
    if (c->has_combine)
        return pv_fail(err, PV_ERR_USAGE, "combine given twice");
    c->has_combine = 1;
    if (strcmp(rest, "product") && strcmp(rest, "zip"))
        return pv_fail(err, PV_ERR_USAGE, "combine is 'product' or 'zip', not '%s'", rest);
    c->s->zip = rest[0] == 'z';
    return 0;
}

static int kw_threads(parse_ctx *c, char *rest, pv_err *err)
{
    char *end;
    long n = strtol(rest, &end, 10);
    if (!*rest || *end || n < 1 || n > 256)
        return pv_fail(err, PV_ERR_USAGE, "threads: '%s' is not a count in 1..256", rest);
    c->s->threads = (int)n;
    return 0;
}

static int kw_name(parse_ctx *c, char *rest, pv_err *err)
{
    if (!valid_name(rest) && strchr(rest, '-') == NULL)
        return pv_fail(err, PV_ERR_USAGE, "name: '%s' is not a name", rest);
    for (const char *p = rest; *p; p++)
        if (!(isalnum((unsigned char)*p) || *p == '_' || *p == '-') || p - rest >= PV_STUDY_NAME_MAX - 1)
            return pv_fail(err, PV_ERR_USAGE, "name: '%s' is not a name (letters, digits, _ and -)", rest);
    snprintf(c->s->name, sizeof c->s->name, "%s", rest);
    return 0;
}

static int add_line(parse_ctx *c, pv_study_line *set, size_t *n, const char *names, const char *text,
                    const char *what, pv_err *err)
{
    if (*n >= PV_STUDY_LINES_MAX)
        return pv_fail(err, PV_ERR_USAGE, "more than %d %s lines", PV_STUDY_LINES_MAX, what);
    if (!*text)
        return pv_fail(err, PV_ERR_USAGE, "%s needs a command", what);
    pv_study_line *l = &set[(*n)++];
    l->names = strdup(names ? names : "");
    l->text = strdup(text);
    l->line = content_line(c->text, c->call);
    if (!l->names || !l->text)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    return 0;
}

/* result NAME [NAME ...] = COMMAND: the command prints one number per name */
static int kw_result(parse_ctx *c, char *rest, pv_err *err)
{
    char *names = NULL, *cmd = NULL;
    if (split_assign(rest, &names, &cmd, "result", err))
        return -1;
    char buf[1024] = "";
    int n = 0;
    for (char *w = strtok(names, " \t"); w; w = strtok(NULL, " \t"), n++) {
        if (!valid_name(w))
            return pv_fail(err, PV_ERR_USAGE, "result: '%s' is not a valid name", w);
        if (pv_study_find(c->s, w) >= 0 || pv_word_in(buf, w))
            return pv_fail(err, PV_ERR_USAGE, "result: '%s' is already a name", w);
        for (size_t i = 0; i < c->s->nresult; i++)
            if (pv_word_in(c->s->result[i].names, w))
                return pv_fail(err, PV_ERR_USAGE, "result: '%s' is already a name", w);
        if (strlen(buf) + strlen(w) + 2 > sizeof buf)
            return pv_fail(err, PV_ERR_USAGE, "result: too many names");
        strcat(strcat(buf, n ? " " : ""), w);
    }
    if (!n)
        return pv_fail(err, PV_ERR_USAGE, "result needs a name");
    return add_line(c, c->s->result, &c->s->nresult, buf, cmd, "result", err);
}

/* file NAME = TEMPLATE: the case's NAME is TEMPLATE with ${...} substituted */
static int kw_file(parse_ctx *c, char *rest, pv_err *err)
{
    char *name = NULL, *tmpl = NULL;
    if (split_assign(rest, &name, &tmpl, "file", err))
        return -1;
    if (!*name || strchr(name, '/') || name[0] == '.' || strpbrk(name, " \t"))
        return pv_fail(err, PV_ERR_USAGE, "file: '%s' must be a plain file name", name);
    if (!*tmpl)
        return pv_fail(err, PV_ERR_USAGE, "file %s needs a template", name);
    return add_line(c, c->s->file, &c->s->nfile, name, tmpl, "file", err);
}

static int kw_discard(parse_ctx *c, char *rest, pv_err *err)
{
    for (const char *p = rest; *p; p++)
        if (*p == '/' || *p == '*' || *p == '?')
            return pv_fail(err, PV_ERR_USAGE, "discard takes plain file names of the case, not '%s'", rest);
    size_t old = c->s->discard ? strlen(c->s->discard) : 0;
    char *d = realloc(c->s->discard, old + strlen(rest) + 2);
    if (!d)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    sprintf(d + old, "%s%s", old ? " " : "", rest);
    c->s->discard = d;
    return 0;
}

static int one_line(char *line, void *ctx, pv_err *err)
{
    static const struct {
        const char *kw;
        int (*fn)(parse_ctx *, char *, pv_err *);
    } kws[] = {{"axis", kw_axis},     {"random", kw_random},   {"correlate", kw_correlate},
               {"samples", kw_samples}, {"combine", kw_combine}, {"set", kw_set},
               {"threads", kw_threads}, {"name", kw_name},       {"result", kw_result},
               {"file", kw_file},       {"discard", kw_discard}};
    parse_ctx *c = ctx;
    c->call++;
    char *rest = line;
    while (*rest && !isspace((unsigned char)*rest))
        rest++;
    size_t kwlen = (size_t)(rest - line);
    rest = trim(rest);
    if (kwlen == 3 && !strncmp(line, "run", 3))
        return add_line(c, c->s->run, &c->s->nrun, NULL, rest, "run", err);
    for (size_t i = 0; i < sizeof kws / sizeof kws[0]; i++)
        if (strlen(kws[i].kw) == kwlen && !strncmp(line, kws[i].kw, kwlen))
            return kws[i].fn(c, rest, err);
    line[kwlen] = 0;
    return pv_fail(err, PV_ERR_USAGE, "unknown keyword '%.40s' (axis, random, correlate, samples, combine, set, "
                   "threads, name, run, result, file, discard)", line);
}

/* The correlation matrix of the random axes, compacted and checked. */
static int finish_correlation(pv_study *s, const char *name, pv_err *err)
{
    size_t nr = pv_study_nrandom(s);
    if (!s->corr || s->corr_ready)
        return 0;
    s->corr_ready = 1;
    double *c = calloc(nr * nr, sizeof *c), *l = calloc(nr * nr, sizeof *l);
    if (!c || !l) {
        free(c);
        free(l);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    for (size_t i = 0; i < nr; i++)
        for (size_t j = 0; j < nr; j++)
            c[i * nr + j] = l[i * nr + j] = i == j ? 1 : s->corr[i * PV_STUDY_VARS_MAX + j];
    free(s->corr);
    s->corr = c;
    int bad = pv_cholesky(l, nr);
    free(l);
    return bad ? pv_fail(err, PV_ERR_USAGE, "%s: the correlations given are not a valid correlation matrix "
                         "(not positive definite)", name) : 0;
}

/* Checks that need the whole file. */
static int finish(pv_study *s, const parse_ctx *c, const char *name, pv_err *err)
{
    size_t nr = pv_study_nrandom(s), nax = 0, len = 0, cases = 1;
    if (!s->nrun || !s->nresult)
        return pv_fail(err, PV_ERR_USAGE, "%s: a study needs at least one run line and one result line", name);
    if (nr && !c->has_samples)
        return pv_fail(err, PV_ERR_USAGE, "%s:%d: random axis '%s' but no 'samples N' line", name,
                       s->var[pv_study_random_var(s, 0)].line, s->var[pv_study_random_var(s, 0)].name);
    if (!nr && c->has_samples)
        return pv_fail(err, PV_ERR_USAGE, "%s: 'samples' but no random axis", name);
    for (size_t i = 0; i < s->nvar; i++) {
        const pv_var *v = &s->var[i];
        if (v->kind != PV_VAR_AXIS)
            continue;
        if (s->zip && nax && v->nvalues != len)
            return pv_fail(err, PV_ERR_USAGE, "%s:%d: combine zip needs axes of one length: '%s' has %zu values, "
                           "the first axis %zu", name, v->line, v->name, v->nvalues, len);
        len = v->nvalues;
        nax++;
        if (!s->zip && (cases *= v->nvalues) > PV_STUDY_SAMPLES_MAX)
            return pv_fail(err, PV_ERR_USAGE, "%s: more than %d cases", name, PV_STUDY_SAMPLES_MAX);
    }
    if (s->zip)
        cases = nax ? len : 1;
    if (s->nsamples && (double)cases * (double)s->nsamples > PV_STUDY_SAMPLES_MAX)
        return pv_fail(err, PV_ERR_USAGE, "%s: more than %d cases (axes times samples)", name, PV_STUDY_SAMPLES_MAX);
    return finish_correlation(s, name, err);
}

int pv_study_parse(const char *text, const char *name, const char *here, pv_study *s, pv_err *err)
{
    memset(s, 0, sizeof *s);
    snprintf(s->path, sizeof s->path, "%s", name);
    snprintf(s->here, sizeof s->here, "%s", here);
    s->threads = 1;
    snprintf(s->name, sizeof s->name, "study");
    parse_ctx c = {s, 0, text, 0, 0};
    if (pv_text_each_line(text, name, one_line, &c, err) || finish(s, &c, name, err)) {
        pv_study_free(s);
        return -1;
    }
    return 0;
}

int pv_study_read(const char *path, pv_study *s, pv_err *err)
{
    char *text;
    if (pv_text_file_read(path, path, &text, err))
        return -1;
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash)
        *(slash == dir ? slash + 1 : slash) = 0;
    else
        snprintf(dir, sizeof dir, ".");
    char here[4096]; /* PATH_MAX on Linux; <limits.h> is base/limits.h here */
    if (!realpath(dir, here)) {
        free(text);
        return pv_fail(err, PV_ERR_USAGE, "%s: cannot resolve its folder", path);
    }
    int rc = pv_study_parse(text, path, here, s, err);
    free(text);
    if (rc == 0 && !strcmp(s->name, "study")) { /* no name line: the file's name without its extension */
        const char *b = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
        size_t n = strcspn(b, ".");
        if (n && n < sizeof s->name)
            snprintf(s->name, sizeof s->name, "%.*s", (int)n, b);
    }
    return rc;
}

static void free_lines(pv_study_line *l, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        free(l[i].names);
        free(l[i].text);
    }
}

void pv_study_free(pv_study *s)
{
    for (size_t i = 0; i < s->nvar; i++) {
        for (size_t j = 0; j < s->var[i].nvalues; j++)
            free(s->var[i].values[j].text);
        free(s->var[i].values);
    }
    free_lines(s->run, s->nrun);
    free_lines(s->result, s->nresult);
    free_lines(s->file, s->nfile);
    free(s->corr);
    free(s->discard);
    s->nvar = s->nrun = s->nresult = s->nfile = 0;
    s->corr = NULL;
    s->discard = NULL;
}

int pv_study_find(const pv_study *s, const char *name)
{
    for (size_t i = 0; i < s->nvar; i++)
        if (!strcmp(s->var[i].name, name))
            return (int)i;
    return -1;
}

size_t pv_study_nrandom(const pv_study *s)
{
    size_t n = 0;
    for (size_t i = 0; i < s->nvar; i++)
        n += s->var[i].kind == PV_VAR_RANDOM;
    return n;
}

int pv_study_random_var(const pv_study *s, size_t j)
{
    for (size_t i = 0; i < s->nvar; i++)
        if (s->var[i].kind == PV_VAR_RANDOM && j-- == 0)
            return (int)i;
    return -1;
}

size_t pv_study_nmeasures(const pv_study *s)
{
    size_t n = 0;
    for (size_t i = 0; i < s->nresult; i++)
        n += pv_word_count(s->result[i].names);
    return n;
}

const char *pv_study_measure(const pv_study *s, size_t k, char *buf, size_t len)
{
    for (size_t i = 0; i < s->nresult; i++) {
        size_t n = pv_word_count(s->result[i].names);
        if (k < n)
            return pv_word_at(s->result[i].names, k, buf, len);
        k -= n;
    }
    return NULL;
}

/* One NAME=VALUES of an override. */
static int override_one(pv_study *s, char *item, pv_err *err)
{
    char *eq = strchr(item, '=');
    if (!eq)
        return pv_fail(err, PV_ERR_USAGE, "'%.60s' is not NAME=VALUES", item);
    *eq = 0;
    char *name = trim(item), *val = trim(eq + 1), *end;
    if (!strcmp(name, "samples")) { /* the sample count of the random axes */
        long long n = strtoll(val, &end, 10);
        if (!s->nsamples || *end || !*val || n < 1 || n > PV_STUDY_SAMPLES_MAX)
            return pv_fail(err, PV_ERR_USAGE, s->nsamples ? "samples=%s is not a count in 1..%d"
                           : "samples=%s: the study has no random axes", val, PV_STUDY_SAMPLES_MAX);
        s->nsamples = (size_t)n;
        return 0;
    }
    int i = pv_study_find(s, name);
    if (i < 0 || s->var[i].kind == PV_VAR_RANDOM)
        return pv_fail(err, PV_ERR_USAGE, "'%s' is not an axis or set parameter of the study", name);
    pv_var *v = &s->var[i];
    pv_value *nv = NULL;
    size_t n = 0;
    if (v->kind == PV_VAR_AXIS) {
        if (pv_axis_values_parse(val, &nv, &n, err))
            return -1;
    } else {
        if (!*val || !(nv = calloc(1, sizeof *nv)) || !(nv->text = strdup(val))) {
            free(nv);
            return pv_fail(err, *val ? PV_ERR_RUNTIME : PV_ERR_USAGE, *val ? "out of memory" : "%s= needs a value", name);
        }
        nv->num = NAN;
        n = 1;
    }
    for (size_t j = 0; j < v->nvalues; j++)
        free(v->values[j].text);
    free(v->values);
    v->values = nv;
    v->nvalues = n;
    return 0;
}

int pv_study_override(pv_study *s, const char *text, const char *what, pv_err *err)
{
    char *copy = strdup(text), *save = NULL;
    if (!copy)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    int rc = 0;
    for (char *item = strtok_r(copy, ";", &save); item && !rc; item = strtok_r(NULL, ";", &save))
        rc = override_one(s, item, err);
    free(copy);
    parse_ctx c = {s, 0, "", s->nsamples > 0, 0};
    if (!rc)
        rc = finish(s, &c, s->path, err);
    if (rc) {
        char msg[sizeof err->msg];
        snprintf(msg, sizeof msg, "%s", err->msg);
        pv_fail(err, PV_ERR_USAGE, "%s: %s", what, msg);
    }
    return rc;
}
