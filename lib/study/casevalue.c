/* A case's values: its combination, its sample and the value of each
 * variable in it (plan.h). Below the substitution (subst.c), which reads
 * them, and the plan (plan.c), which substitutes: neither calls back. */
#include "plan.h"

#include <math.h>
#include <stdio.h>

#include "sample.h"

size_t pv_plan_combo(const pv_plan *p, size_t c) { return c / p->nsamples; }
size_t pv_plan_sample(const pv_plan *p, size_t c) { return c % p->nsamples; }

/* The value index of axis v in combination combo: the product runs with the
 * first axis slowest; zipped axes share the index. */
static size_t axis_index(const pv_plan *p, size_t combo, size_t v)
{
    const pv_study *s = p->s;
    if (s->zip)
        return combo;
    size_t stride = 1;
    for (size_t i = s->nvar; i-- > v + 1;)
        if (s->var[i].kind == PV_VAR_AXIS)
            stride *= s->var[i].nvalues;
    return combo / stride % s->var[v].nvalues;
}

const char *pv_plan_value(const pv_plan *p, size_t c, size_t v, double *num, char *buf, size_t len)
{
    const pv_var *var = &p->s->var[v];
    if (var->kind == PV_VAR_RANDOM) {
        size_t j = 0;
        for (size_t i = 0; i < v; i++)
            j += p->s->var[i].kind == PV_VAR_RANDOM;
        *num = p->rand[pv_plan_sample(p, c) * pv_study_nrandom(p->s) + j];
        pv_fmt_exact(buf, len, *num);
        return buf;
    }
    const pv_value *val = &var->values[var->kind == PV_VAR_AXIS ? axis_index(p, pv_plan_combo(p, c), v) : 0];
    *num = val->num;
    return val->text;
}
