/* ${...} substitution and the small expression language of the study file
 * (plan.h, docs/STUDIES.md "Substitution"). */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "axisvalues.h"
#include "plan.h"
#include "units.h"

#define DEPTH_MAX 16 /* set parameters referring to set parameters (each may double the text) */

typedef struct {
    char *b;
    size_t n, cap;
} strbuf;

static int sb_add(strbuf *s, const char *t, size_t n)
{
    if (s->n + n + 1 > s->cap) {
        size_t c = s->cap ? s->cap : 256;
        while (c < s->n + n + 1)
            c *= 2;
        char *nb = realloc(s->b, c);
        if (!nb)
            return -1;
        s->b = nb;
        s->cap = c;
    }
    memcpy(s->b + s->n, t, n);
    s->n += n;
    s->b[s->n] = 0;
    return 0;
}

typedef struct {
    const pv_plan *p;
    size_t c;
    const char *here_word;
    int depth;
    int stack[DEPTH_MAX]; /* the set parameters being substituted: a loop is one of them again */
    const char *s; /* the expression, at the parse position */
    pv_err *err;
} evaluator;

static int subst(evaluator *ev, const char *text, strbuf *out);

/* The text of name in the case: axes, samples, set parameters (substituted). */
static int name_text(evaluator *ev, const char *name, strbuf *out, double *num)
{
    const pv_plan *p = ev->p;
    char buf[64];
    *num = NAN;
    if (!strcmp(name, "here")) {
        const char *h = ev->here_word ? ev->here_word : p->s->here;
        return sb_add(out, h, strlen(h)) ? pv_fail(ev->err, PV_ERR_RUNTIME, "out of memory") : 0;
    }
    if (!strcmp(name, "sample")) {
        snprintf(buf, sizeof buf, "%zu", pv_plan_sample(p, ev->c));
        *num = (double)pv_plan_sample(p, ev->c);
        return sb_add(out, buf, strlen(buf)) ? pv_fail(ev->err, PV_ERR_RUNTIME, "out of memory") : 0;
    }
    int v = pv_study_find(p->s, name);
    if (v < 0)
        return pv_fail(ev->err, PV_ERR_USAGE, "${%s}: no axis or parameter of that name", name);
    if (p->s->var[v].kind == PV_VAR_SET) {
        for (int i = 0; i < ev->depth; i++)
            if (ev->stack[i] == v)
                return pv_fail(ev->err, PV_ERR_USAGE, "${%s}: parameters refer to each other in a loop", name);
        if (ev->depth >= DEPTH_MAX)
            return pv_fail(ev->err, PV_ERR_USAGE, "${%s}: set parameters nested more than %d deep", name, DEPTH_MAX);
        size_t start = out->n;
        ev->stack[ev->depth++] = v;
        int rc = subst(ev, p->s->var[v].values[0].text, out);
        ev->depth--;
        pv_err e2;
        if (!rc && pv_study_quantity(out->b + start, num, &e2))
            *num = NAN;
        return rc;
    }
    const char *t = pv_plan_value(p, ev->c, (size_t)v, num, buf, sizeof buf);
    return sb_add(out, t, strlen(t)) ? pv_fail(ev->err, PV_ERR_RUNTIME, "out of memory") : 0;
}

static int expr(evaluator *ev, double *x);

static void skip_blanks(evaluator *ev)
{
    while (*ev->s == ' ' || *ev->s == '\t')
        ev->s++;
}

static int primary(evaluator *ev, double *x)
{
    skip_blanks(ev);
    size_t n = pv_number_span(ev->s);
    if (n) {
        *x = strtod(ev->s, NULL);
        ev->s += n;
        return 0;
    }
    if (*ev->s == '(') {
        ev->s++;
        if (expr(ev, x))
            return -1;
        skip_blanks(ev);
        if (*ev->s != ')')
            return pv_fail(ev->err, PV_ERR_USAGE, "a ')' is missing");
        ev->s++;
        return 0;
    }
    char name[PV_STUDY_NAME_MAX];
    size_t l = 0;
    while ((isalnum((unsigned char)ev->s[l]) || ev->s[l] == '_') && l < sizeof name - 1)
        l++;
    if (!l || isalnum((unsigned char)ev->s[l]) || ev->s[l] == '_')
        return pv_fail(ev->err, PV_ERR_USAGE, "'%.20s': a number, a name or '(' expected", ev->s);
    memcpy(name, ev->s, l);
    name[l] = 0;
    ev->s += l;
    skip_blanks(ev);
    static const struct { const char *f; double (*fn)(double); } fns[] = {
        {"sqrt", sqrt}, {"exp", exp}, {"log", log}, {"abs", fabs}};
    for (size_t i = 0; i < sizeof fns / sizeof fns[0]; i++)
        if (!strcmp(name, fns[i].f) && *ev->s == '(') {
            if (primary(ev, x))
                return -1;
            *x = fns[i].fn(*x);
            return 0;
        }
    strbuf tmp = {0};
    int rc = name_text(ev, name, &tmp, x);
    free(tmp.b);
    if (!rc && isnan(*x))
        return pv_fail(ev->err, PV_ERR_USAGE, "'%s' is not a number in an expression", name);
    return rc;
}

static int power(evaluator *ev, double *x)
{
    int neg = 0;
    skip_blanks(ev);
    while (*ev->s == '-' || *ev->s == '+') {
        neg ^= *ev->s == '-';
        ev->s++;
        skip_blanks(ev);
    }
    if (primary(ev, x))
        return -1;
    skip_blanks(ev);
    if (*ev->s == '^') {
        double y;
        ev->s++;
        if (power(ev, &y))
            return -1;
        *x = pow(*x, y);
    }
    if (neg)
        *x = -*x;
    return 0;
}

static int term(evaluator *ev, double *x)
{
    if (power(ev, x))
        return -1;
    for (;;) {
        skip_blanks(ev);
        char op = *ev->s;
        if (op != '*' && op != '/')
            return 0;
        ev->s++;
        double y;
        if (power(ev, &y))
            return -1;
        *x = op == '*' ? *x * y : *x / y;
    }
}

static int expr(evaluator *ev, double *x)
{
    if (term(ev, x))
        return -1;
    for (;;) {
        skip_blanks(ev);
        char op = *ev->s;
        if (op != '+' && op != '-')
            return 0;
        ev->s++;
        double y;
        if (term(ev, &y))
            return -1;
        *x = op == '+' ? *x + y : *x - y;
    }
}

static int is_bare_name(const char *s)
{
    if (!(isalpha((unsigned char)*s) || *s == '_'))
        return 0;
    for (; *s; s++)
        if (!(isalnum((unsigned char)*s) || *s == '_'))
            return 0;
    return 1;
}

/* One ${inner}: a name's text, or an expression's exact number. */
static int one_substitution(evaluator *ev, const char *inner, strbuf *out)
{
    double x;
    if (is_bare_name(inner))
        return name_text(ev, inner, out, &x);
    const char *save = ev->s;
    ev->s = inner;
    int rc = expr(ev, &x);
    skip_blanks(ev);
    if (!rc && *ev->s)
        rc = pv_fail(ev->err, PV_ERR_USAGE, "${%s}: unexpected '%.20s'", inner, ev->s);
    ev->s = save;
    if (!rc && !isfinite(x))
        rc = pv_fail(ev->err, PV_ERR_USAGE, "${%s} is not a finite number in case %zu", inner, ev->c);
    if (rc)
        return -1;
    char buf[32];
    pv_fmt_exact(buf, sizeof buf, x);
    return sb_add(out, buf, strlen(buf)) ? pv_fail(ev->err, PV_ERR_RUNTIME, "out of memory") : 0;
}

static int subst(evaluator *ev, const char *text, strbuf *out)
{
    for (const char *t = text; *t;) {
        if (t[0] == '$' && t[1] == '$' && t[2] == '{') {
            if (sb_add(out, "${", 2))
                return pv_fail(ev->err, PV_ERR_RUNTIME, "out of memory");
            t += 3;
            continue;
        }
        if (t[0] != '$' || t[1] != '{') {
            size_t n = strcspn(t + 1, "$") + 1;
            if (sb_add(out, t, n))
                return pv_fail(ev->err, PV_ERR_RUNTIME, "out of memory");
            t += n;
            continue;
        }
        const char *close = strchr(t + 2, '}');
        if (!close)
            return pv_fail(ev->err, PV_ERR_USAGE, "'${' without its '}'");
        char inner[256];
        size_t n = (size_t)(close - t - 2);
        if (n >= sizeof inner || n == 0)
            return pv_fail(ev->err, PV_ERR_USAGE, "'${...}' is empty or longer than %zu characters", sizeof inner - 1);
        memcpy(inner, t + 2, n);
        inner[n] = 0;
        if (one_substitution(ev, inner, out))
            return -1;
        t = close + 1;
    }
    return 0;
}

int pv_plan_subst(const pv_plan *p, size_t c, const char *text, const char *here_word, char **out, pv_err *err)
{
    evaluator ev = {p, c, here_word, 0, {0}, NULL, err};
    strbuf sb = {0};
    *out = NULL;
    if (sb_add(&sb, "", 0))
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    if (subst(&ev, text, &sb)) {
        free(sb.b);
        return -1;
    }
    *out = sb.b;
    return 0;
}
