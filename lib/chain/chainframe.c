/* Frame helpers for pvload, pvifft and pvstat (chainframe.h). */
#include "chainframe.h"
#include "qstream.h"

#include <math.h>
#include <string.h>

int pv_chain_axes_get(const pv_frame *f, const char *const *labels, const char *what,
                      pv_chain_axes *ca, pv_err *err)
{
    memset(ca, 0, sizeof *ca);
    int want = 0;
    while (labels[want])
        want++;
    if (pv_frame_check_axes(f, err) != 0) {
        char m[sizeof err->msg];
        snprintf(m, sizeof m, "%s", err->msg);
        return pv_fail(err, PV_ERR_FORMAT, "%s: %s", what, m);
    }
    int k = pv_frame_naxes(f);
    char expect[160] = "";
    for (int i = 0; i < want; i++) {
        size_t l = strlen(expect);
        snprintf(expect + l, sizeof expect - l, "%s%s", i ? ", " : "", labels[i]);
    }
    if (k != want || want > PV_CHAIN_MAX_AXES)
        return pv_fail(err, PV_ERR_FORMAT, "%s: %d axes, expected %d (%s)", what, k, want, expect);
    for (int i = 0; i < want; i++) {
        if (pv_frame_axis(f, i + 1, &ca->ax[i], err) != 0) {
            ca->n = i;
            pv_chain_axes_free(ca);
            return -1;
        }
        ca->n = i + 1;
        if (strcmp(ca->ax[i].label, labels[i]) != 0) {
            pv_err e;
            pv_fail(&e, PV_ERR_FORMAT, "%s: axis %d is '%s', expected '%s' (axes %s)", what, i + 1,
                    ca->ax[i].label, labels[i], expect);
            pv_chain_axes_free(ca);
            *err = e;
            return -1;
        }
        /* every axis but a leading t or f is categorical */
        int numeric = strcmp(labels[i], "t") == 0 || strcmp(labels[i], "f") == 0 ||
                      strcmp(labels[i], "z") == 0;
        if (!numeric && !ca->ax[i].labels) {
            pv_err e;
            pv_fail(&e, PV_ERR_FORMAT, "%s: axis %d (%s) has no names (labels%d)", what, i + 1,
                    labels[i], i + 1);
            pv_chain_axes_free(ca);
            *err = e;
            return -1;
        }
    }
    return 0;
}

void pv_chain_axes_free(pv_chain_axes *ca)
{
    for (int i = 0; i < ca->n; i++)
        pv_axis_free(&ca->ax[i]);
    ca->n = 0;
}

int pv_axis_same_labels(const pv_axis *a, const pv_axis *b)
{
    if (a->n != b->n || !a->labels || !b->labels)
        return 0;
    for (size_t j = 0; j < a->n; j++)
        if (strcmp(a->labels[j], b->labels[j]) != 0)
            return 0;
    return 1;
}

void pv_axis_join(const pv_axis *a, char *buf, size_t cap)
{
    size_t len = 0;
    buf[0] = '\0';
    for (size_t j = 0; a->labels && j < a->n; j++) {
        size_t need = strlen(a->labels[j]) + 1;
        if (len + need + 5 > cap) { /* room for ",..." and the NUL */
            if (len + 5 <= cap)
                snprintf(buf + len, cap - len, ",...");
            return;
        }
        len += (size_t)snprintf(buf + len, cap - len, "%s%s", j ? "," : "", a->labels[j]);
    }
}

int pv_meta_copy_case(pv_meta *dst, const pv_meta *src, const char *const *drop, int history)
{
    for (size_t e = 0; e < src->n; e++) {
        const char *k = src->kv[e].key;
        if (pv_meta_is_axis_key(k))
            continue;
        if ((!history && pv_meta_is_history_key(k)) || strcmp(k, PV_META_CASE_ID) == 0)
            continue; /* the case id is stamped anew on the frame written */
        int skip = 0;
        for (size_t d = 0; drop && drop[d]; d++)
            if (strcmp(drop[d], k) == 0)
                skip = 1;
        if (skip)
            continue;
        int rc = pv_meta_is_history_key(k) ? pv_meta_add(dst, k, "%s", src->kv[e].val)
                                           : pv_meta_set(dst, k, "%s", src->kv[e].val);
        if (rc)
            return -1;
    }
    return 0;
}

int pv_same_number(double a, double b, double rtol)
{
    return isfinite(a) && isfinite(b) && fabs(a - b) <= rtol * fmax(fabs(a), fabs(b));
}
