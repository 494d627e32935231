/* One case across combined inputs (casecheck.h). */
#include "casecheck.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "chainkeys.h"
#include "qstream.h"

const char *const PV_CASE_ACCURACY[] = {
    PV_KEY_Q_COUNT, PV_KEY_Q_DQ, PV_KEY_TOL, "error.", "kernel.interp", "footprint.modes", "footprint.accuracy",
    "couple.modes", PV_KEY_HALF_MODES, "track.plate_n", "track.rail_n", NULL,
};

const char *const PV_CASE_GRID_DIFFER[] = {PV_KEY_LOAD_OMEGA, PV_KEY_HARMONIC_OMEGA, NULL};

const char *const PV_CASE_PASSAGE_DIFFER[] = {"load.", "train.", "harmonic.", "ifft.", "rough.", PV_KEY_Q_HALF,
                                              NULL};

static int listed(const char *const *list, const char *key)
{
    for (size_t i = 0; list && list[i]; i++) {
        size_t n = strlen(list[i]);
        if (n && list[i][n - 1] == '.' ? strncmp(key, list[i], n) == 0 : strcmp(key, list[i]) == 0)
            return 1;
    }
    return 0;
}

static int compared(const char *key, const char *const *differ)
{
    return !pv_meta_is_axis_key(key) && !pv_meta_is_history_key(key) && !pv_meta_is_frame_key(key) &&
           !listed(PV_CASE_ACCURACY, key) && !listed(differ, key);
}

/* The first key of a that b lacks or holds with another value; NULL if none. */
static const pv_kv *first_difference(const pv_meta *a, const pv_meta *b, const char *const *differ)
{
    for (size_t i = 0; i < a->n; i++) {
        const pv_kv *kv = &a->kv[i];
        if (!compared(kv->key, differ))
            continue;
        const char *v = pv_meta_get(b, kv->key);
        if (!v || strcmp(v, kv->val))
            return kv;
    }
    return NULL;
}

int pv_case_check(const pv_meta *ref, const char *refname, const pv_meta *m, const char *name,
                  const char *const *differ, pv_err *err)
{
    const pv_kv *d = first_difference(m, ref, differ);
    const pv_meta *other = ref;
    const char *dname = name, *oname = refname;
    if (!d) {
        d = first_difference(ref, m, differ);
        other = m;
        dname = refname;
        oname = name;
    }
    if (!d)
        return 0;
    const char *ov = pv_meta_get(other, d->key);
    if (!ov)
        return pv_fail(err, PV_ERR_USAGE, "%s: not the case of %s: %s=%.60s%s there, %s has no %s", name, refname,
                       d->key, d->val, strlen(d->val) > 60 ? "..." : "", oname, d->key);
    return pv_fail(err, PV_ERR_USAGE, "%s: not the case of %s: %s=%.60s%s in %s, %.60s%s in %s", name, refname,
                   d->key, d->val, strlen(d->val) > 60 ? "..." : "", dname, ov, strlen(ov) > 60 ? "..." : "",
                   oname);
}

/* label is name, or the first word of name (up to a blank, ':' or ','), case aside. */
static int names_train(const char *label, const char *name)
{
    size_t n = strlen(label);
    return strncasecmp(label, name, n) == 0 && (name[n] == 0 || strchr(" \t:,;(", name[n]));
}

int pv_case_check_labels(const pv_meta *m, const char *name, const char *where, const char *train, double speed,
                         pv_err *err)
{
    const char *tn = pv_meta_get(m, "train.name");
    double V;
    if (!tn || pv_meta_get_double(m, PV_KEY_LOAD_SPEED, &V))
        return pv_fail(err, PV_ERR_USAGE, "%s: %s carries no train.name or load.speed to check train=%s speed= "
                       "against (a history of pvload and pvifft is wanted)", where, name, train);
    if (!names_train(train, tn))
        return pv_fail(err, PV_ERR_USAGE, "%s: train=%s, but %s is the train '%s'", where, train, name, tn);
    if (!(fabs(V - speed) <= 1e-6 * speed))
        return pv_fail(err, PV_ERR_USAGE, "%s: speed=%.6g km/h, but %s is at %.6g km/h (load.speed %.17g m/s)",
                       where, speed * 3.6, name, V * 3.6, V);
    return 0;
}
