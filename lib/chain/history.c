/* History frames for the measuring tools (history.h). */
#include "history.h"

#include <stdlib.h>
#include <stdio.h>

#include "casemeta.h"

static const char *const hist_axes[] = {"t", "component", "receiver", "hydraulic", NULL};

int pv_history_load(pv_history *h, const char *tool, pv_err *err)
{
    if (pv_frame_expect_kind(&h->f, PV_KIND_HISTORY, tool, err))
        return -1;
    if (h->f.dtype != PV_F64)
        return pv_fail(err, PV_ERR_FORMAT, "%s: history frames are float64", h->where);
    if (pv_chain_axes_get(&h->f, hist_axes, h->where, &h->ca, err))
        return -1;
    const pv_axis *t = &h->ca.ax[0];
    if (t->coords || !(t->d > 0) || t->n < 2)
        return pv_fail(err, PV_ERR_FORMAT, "%s: the t axis must be uniform with at least 2 samples", h->where);
    /* dt sets the measures' window counts (DIN's 30 s cycles, running rms): bounded before they are formed */
    if (!(t->d >= PV_HISTORY_DT_MIN && t->d <= PV_HISTORY_DT_MAX) || !(t->d * (double)t->n <= PV_HISTORY_T_MAX))
        return pv_fail(err, PV_ERR_FORMAT, "%s: the t axis (step %g s, %zu samples) lies outside steps [%g, %g] s "
                       "and %g s in all", h->where, t->d, t->n, PV_HISTORY_DT_MIN, PV_HISTORY_DT_MAX,
                       PV_HISTORY_T_MAX);
    h->N = t->n;
    h->dt = t->d;
    h->t0 = t->o;
    h->nc = h->ca.ax[1].n;
    h->nr = h->ca.ax[2].n;
    h->nh = h->ca.ax[3].n;
    size_t ny = 0, nz = 0;
    if (pv_meta_get_list(&h->f.meta, "receivers.y", &h->y, &ny, err) ||
        pv_meta_get_list(&h->f.meta, "receivers.z", &h->z, &nz, err)) {
        char msg[sizeof err->msg];
        snprintf(msg, sizeof msg, "%s", err->msg);
        return pv_fail(err, PV_ERR_FORMAT, "%s: %s", h->where, msg);
    }
    if (ny != h->nr || nz != h->nr)
        return pv_fail(err, PV_ERR_FORMAT, "%s: receivers.y/z list %zu/%zu receivers, the axis %zu", h->where, ny,
                       nz, h->nr);
    h->err = NULL;
    size_t ne = 0;
    if (pv_meta_get(&h->f.meta, "error.estimate")) {
        if (pv_meta_get_list(&h->f.meta, "error.estimate", &h->err, &ne, err)) {
            char msg[sizeof err->msg];
            snprintf(msg, sizeof msg, "%s", err->msg);
            return pv_fail(err, PV_ERR_FORMAT, "%s: %s", h->where, msg);
        }
        if (ne != h->nr)
            return pv_fail(err, PV_ERR_FORMAT, "%s: error.estimate lists %zu values, the receiver axis %zu",
                           h->where, ne, h->nr);
    }
    return 0;
}

void pv_history_clear(pv_history *h)
{
    pv_frame_free(&h->f);
    pv_chain_axes_free(&h->ca);
    free(h->y);
    free(h->z);
    free(h->err);
    h->y = h->z = h->err = NULL;
}
