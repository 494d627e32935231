/* Loaded streams of the roughness chain (dynrun.h). */
#include "dynrun.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "casecheck.h"
#include "cnum.h"
#include "chainkeys.h"
#include "limits.h"

static const char *const in_axes[] = {"component", "receiver", "hydraulic", "harmonic", NULL};

typedef struct {
    pv_dyn_run *R;
    int kept; /* the first frame's metadata is in R->first */
} taking;

static int take_frame(pv_frame *f, const char *what, const pv_qframe *qf, void *ctx, pv_err *e)
{
    taking *tk = ctx;
    pv_dyn_run *R = tk->R;
    if (qf->half)
        return pv_fail(e, PV_ERR_USAGE, "%s holds q > 0 only (a constant load): the dynamic loads' streams "
                       "(pvload forces=) are wanted", what);
    if (!pv_meta_get(&f->meta, "load.dynamic"))
        return pv_fail(e, PV_ERR_USAGE, "%s is not loaded with pvrough's forces (pvload forces=)", what);
    double V, om;
    if (pv_meta_get_double(&f->meta, PV_KEY_LOAD_SPEED, &V) || pv_meta_get_double(&f->meta, PV_KEY_LOAD_OMEGA, &om))
        return pv_fail(e, PV_ERR_FORMAT, "%s lacks load.speed or load.omega", what);
    if (pv_check_load(V, om, what, e)) return -1;
    if (!R->L) {
        pv_chain_axes ca;
        if (pv_chain_axes_get(f, in_axes, what, &ca, e)) return -1;
        if (ca.ax[3].n != 1) {
            pv_chain_axes_free(&ca);
            return pv_fail(e, PV_ERR_FORMAT, "%s: %zu harmonics; one per stream, please", what, ca.ax[3].n);
        }
        R->ca = ca;
        R->omega = om;
        R->V = V;
        R->length = 0;
        pv_meta_get_double(&f->meta, "train.length", &R->length);
        if (!(R->length >= 0 && R->length <= PV_TRAIN_LENGTH_MAX))
            return pv_fail(e, PV_ERR_FORMAT, "%s: train.length = %g m lies outside [0, %g] m", what, R->length,
                           (double)PV_TRAIN_LENGTH_MAX);
        R->nq = qf->count;
        R->nval = ca.ax[0].n * ca.ax[1].n * ca.ax[2].n;
        R->q = calloc((size_t)R->nq, sizeof *R->q);
        R->L = calloc((size_t)R->nq * R->nval, sizeof *R->L);
        if (!R->q || !R->L) return pv_fail(e, PV_ERR_RUNTIME, "out of memory for %ld q of %s", R->nq, what);
    } else if (!pv_same_number(om, R->omega, 1e-12)) {
        return pv_fail(e, PV_ERR_FORMAT, "%s: load.omega changed within the stream", what);
    }
    if (f->count != R->nval)
        return pv_fail(e, PV_ERR_FORMAT, "%s holds %llu values where the first frame had %zu", what,
                       (unsigned long long)f->count, R->nval);
    R->q[qf->index] = qf->q;
    memcpy(R->L + (size_t)qf->index * R->nval, f->data, R->nval * sizeof *R->L);
    if (!tk->kept) { /* keep the first frame's metadata and axes, not its payload */
        R->first = *f;
        memset(f, 0, sizeof *f);
        free(R->first.data);
        R->first.data = NULL;
        R->first.count = 0;
        tk->kept = 1;
    }
    return 0;
}

double pv_third_octave_lo(int b) { return pow(10.0, b / 10.0 - 0.05); }
double pv_third_octave_hi(int b) { return pow(10.0, b / 10.0 + 0.05); }

void pv_dyn_run_band_energies(const pv_dyn_run *R, size_t c, int nb, double *E)
{
    size_t nr = R->ca.ax[1].n, nh = R->ca.ax[2].n;
    for (long n = 0; n < R->nq; n++) {
        double w = R->omega + R->q[n] * R->V, fr = fabs(w) / (2 * M_PI);
        if (!(fr >= pv_third_octave_lo(0) && fr < pv_third_octave_hi(nb - 1))) /* (no log of 0 made an int) */
            continue;
        int b = (int)floor(10 * log10(fr) + 0.5);
        if (b >= 0 && b < nb && fr >= pv_third_octave_lo(b) && fr < pv_third_octave_hi(b))
            for (size_t h = 0; h < nh; h++)
                for (size_t r = 0; r < nr; r++) {
                    double complex v = -I * w * pv_dyn_run_at(R, n, c, r, h);
                    E[b + nb * (r + nr * h)] += pv_cabs2(v) * R->dq / (2 * M_PI * R->V);
                }
    }
}

int pv_dyn_run_read(pv_reader *rd, const char *name, const char *tool, pv_dyn_run *R, pv_err *err)
{
    memset(R, 0, sizeof *R);
    snprintf(R->name, sizeof R->name, "%s", name);
    taking tk = {R, 0};
    if (pv_q_stream_read(rd, name, PV_KIND_LOADED, tool, take_frame, &tk, &R->dq, err)) return -1;
    return 0;
}

int pv_dyn_run_read_file(const char *path, const char *tool, pv_dyn_run *R, pv_err *err)
{
    int std = !path || !strcmp(path, "-");
    const char *name = std ? "<stdin>" : path;
    FILE *fp = std ? stdin : fopen(path, "rb");
    if (!fp) return pv_fail(err, PV_ERR_RUNTIME, "cannot open '%s': %s", path, strerror(errno));
    pv_reader *rd = pv_reader_new(fp, name);
    int rc = rd ? pv_dyn_run_read(rd, name, tool, R, err) : pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    pv_reader_free(rd);
    if (!std) fclose(fp);
    if (rc) pv_dyn_run_free(R);
    return rc;
}

void pv_dyn_run_free(pv_dyn_run *R)
{
    pv_frame_free(&R->first);
    pv_chain_axes_free(&R->ca);
    free(R->q);
    free(R->L);
    memset(R, 0, sizeof *R);
}

int pv_dyn_run_same_case(const pv_dyn_run *a, const pv_dyn_run *b, pv_err *err)
{
    if (!pv_axis_same_labels(&a->ca.ax[1], &b->ca.ax[1]) || !pv_axis_same_labels(&a->ca.ax[2], &b->ca.ax[2]) ||
        !pv_same_number(a->V, b->V, 1e-9))
        return pv_fail(err, PV_ERR_USAGE, "%s: other receivers, cases or speed than the first input", b->name);
    return pv_case_check(&a->first.meta, a->name, &b->first.meta, b->name, PV_CASE_GRID_DIFFER, err);
}

int pv_dyn_grid_read(const char *const *paths, size_t n, const char *tool, pv_dyn_run *first, pv_dyn_take_fn take,
                     void *ctx, pv_err *err)
{
    memset(first, 0, sizeof *first);
    if (pv_dyn_run_read_file(paths[0], tool, first, err) || take(first, 0, ctx, err))
        return -1;
    for (size_t j = 1; j < n; j++) {
        pv_dyn_run R;
        if (pv_dyn_run_read_file(paths[j], tool, &R, err))
            return -1;
        int rc = pv_dyn_run_same_case(first, &R, err) || take(&R, j, ctx, err);
        pv_dyn_run_free(&R);
        if (rc)
            return -1;
    }
    return 0;
}
