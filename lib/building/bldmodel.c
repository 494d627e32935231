/* The physical path into a building (bldmodel.h). */
#include "bldmodel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bldfloor.h"

#define GRID_F0 0.5      /* Hz */
#define GRID_PER_DECADE 24

static int compliance_at(pv_bld_ground *g, const pv_soil *soil, const pv_site *site, size_t j, pv_err *err)
{
    pv_ground_freq hf;
    pv_layers_freq lay;
    double w = 2 * M_PI * g->f[j];
    if (site ? pv_layers_freq_init(&lay, site, w, &hf, err) : pv_halfspace_init(&hf, soil, w, err))
        return -1;
    for (int h = 0; h < g->nh; h++)
        if (pv_foundation_compliance(&hf, g->hyd[h], &g->F, 1e-7, g->C + 3 * (j + g->nf * (size_t)h), err))
            return -1;
    return 0;
}

int pv_bld_ground_init(pv_bld_ground *g, const pv_soil *soil, const pv_site *site, const pv_foundation *F,
                       int nh, const pv_hydraulic *hyd, double fmax, pv_err *err)
{
    memset(g, 0, sizeof *g);
    if (!(fmax > GRID_F0) || !isfinite(fmax) || nh < 1 || nh > PV_HYD_COUNT)
        return pv_fail(err, PV_ERR_USAGE, "the foundation's frequency grid needs fmax > %g Hz and 1..%d cases",
                       GRID_F0, PV_HYD_COUNT);
    g->F = *F;
    g->nh = nh;
    memcpy(g->hyd, hyd, (size_t)nh * sizeof *hyd);
    g->nf = (size_t)ceil(GRID_PER_DECADE * log10(fmax / GRID_F0)) + 1;
    g->f = malloc(g->nf * sizeof *g->f);
    g->C = malloc(g->nf * (size_t)nh * 3 * sizeof *g->C);
    if (!g->f || !g->C) {
        pv_bld_ground_free(g);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    for (size_t j = 0; j < g->nf; j++) {
        g->f[j] = GRID_F0 * pow(10, (double)j / GRID_PER_DECADE);
        if (compliance_at(g, soil, site, j, err)) {
            pv_bld_ground_free(g);
            return -1;
        }
    }
    return 0;
}

void pv_bld_ground_free(pv_bld_ground *g)
{
    free(g->f);
    free(g->C);
    g->f = NULL;
    g->C = NULL;
}

void pv_bld_ground_compliance(const pv_bld_ground *g, int h, double f, double complex C[3])
{
    const double complex *c = g->C + 3 * g->nf * (size_t)h;
    double x = f > GRID_F0 ? GRID_PER_DECADE * log10(f / GRID_F0) : 0;
    if (x >= (double)(g->nf - 1))
        x = (double)(g->nf - 1);
    size_t j = (size_t)x;
    if (j + 1 >= g->nf)
        j = g->nf - 2;
    double t = x - (double)j;
    /* Catmull-Rom in lg f (a one-sided end: linear there) */
    size_t jm = j ? j - 1 : j, jp = j + 2 < g->nf ? j + 2 : j + 1;
    for (int d = 0; d < 3; d++) {
        double complex p0 = c[3 * jm + d], p1 = c[3 * j + d], p2 = c[3 * (j + 1) + d], p3 = c[3 * jp + d];
        if (jm == j)
            p0 = 2 * p1 - p2;
        if (jp == j + 1)
            p3 = 2 * p2 - p1;
        C[d] = p1 + 0.5 * t * (p2 - p0 + t * (2 * p0 - 5 * p1 + 4 * p2 - p3 + t * (3 * (p1 - p2) + p3 - p0)));
    }
}

double complex pv_bld_phys_transfer(const pv_bld_phys *m, int dir, int h, double f)
{
    double w = 2 * M_PI * f;
    double complex H = 1;
    if (m->g) {
        double complex C[3];
        pv_bld_ground_compliance(m->g, h, f, C);
        if (m->V > 0)
            H *= pv_foundation_passage(w / m->V, m->g->F.a);
        H *= pv_foundation_inertial(C[dir], w, m->g->F.mass);
    }
    if (m->floor >= 0) {
        H *= pow(10, pv_storey_db(m->floor, m->storey, m->storey_high) / 20);
        if (dir == 2 && m->f0 > 0)
            H *= pv_floor_transfer(m->f0, m->zeta, f);
    }
    return H;
}

typedef struct {
    pv_bld_response H;
    const void *ctx;
} conj_ctx;

static double complex conj_response(double f, const void *ctx)
{
    const conj_ctx *c = ctx;
    return conj(c->H(f, c->ctx));
}

void pv_bld_filter(pv_rfft *w2, const double *x, size_t n, double dt, pv_extension ext, pv_bld_response H,
                   const void *ctx, double *out, double *scratch)
{
    for (size_t j = 0; j < n; j++) {
        scratch[j] = x[j];
        scratch[n + j] = ext == PV_EXT_ANTI ? -x[j] : ext == PV_EXT_PERIODIC ? x[j] : 0;
    }
    conj_ctx c = {H, ctx};
    pv_rfft_filter(w2, scratch, dt, conj_response, &c, scratch);
    memcpy(out, scratch, n * sizeof *out);
}
