/* pvrlevels: one-third-octave levels of the ground vibration that a random
 * rail roughness excites through the dynamic axle forces, from the loaded
 * streams of a grid of load frequencies (pvload forces=, one stream per
 * Omega) and a roughness spectrum (docs/ROUGHNESS.md). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "casecheck.h"
#include "casemeta.h"
#include "chainframe.h"
#include "chainkeys.h"
#include "dynrun.h"
#include "history.h"
#include "qstream.h"
#include "roughness.h"
#include "tool.h"
#include "vibmeasure.h"

#define NB 20 /* one-third octaves 1 .. 80 Hz */

static const char *const nominal[NB] = {"1",  "1.25", "1.6", "2",  "2.5", "3.15", "4",  "5",  "6.3", "8",
                                        "10", "12.5", "16",  "20", "25",  "31.5", "40", "50", "63",  "80"};
static double band_centre(int b) { return pow(10.0, b / 10.0); }
static double band_lo(int b) { return pv_third_octave_lo(b); }
static double band_hi(int b) { return pv_third_octave_hi(b); }

static const pv_param params[] = {
    {"roughness", PV_P_FILE, "fra6", PV_U_NONE, 1, 0, PV_ROUGHNESS_PRESETS,
     "rail roughness: a preset spectrum, a band file, or parts joined by + (docs/ROUGHNESS.md)"},
    {"patch", PV_P_DOUBLE, "0", PV_U_LENGTH, 0, 0.1, NULL,
     "contact filter: the Hertzian patch's semi-length in the rolling direction (0: no filter; 5-7 mm typical)"},
    {"component", PV_P_CHOICE, "vz", PV_U_NONE, 1, 0, "vx|vy|vz", "the velocity"},
    {"tpass", PV_P_DOUBLE, "0", PV_U_TIME, 0, 1e5, NULL,
     "averaging time of the levels, s (0: the train's length / V)"},
    {"static", PV_P_FILE, "", PV_U_NONE, 1, 0, NULL,
     "the quasi-static history (pvifft, f0 = 0): its band levels over the same time, and the total"},
    {"format", PV_P_CHOICE, "text", PV_U_NONE, 1, 0, "text|frames", "gnuplot table or a stat frame"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the frame (0: store)"},
};

static const pv_tool tool = {
    .name = "pvrlevels",
    .purpose = "one-third-octave ground vibration levels from rail roughness, over a grid of load frequencies",
    .synopsis = "pvrlevels [key=value ...] loaded_f1.pv loaded_f2.pv ... > levels.txt",
    .details =
        "Each input is the loaded stream of one load frequency Omega_j (pvrough's forces\n"
        "through pvload forces=: the response per m of a roughness exp(-i Omega_j x / V)).\n"
        "A random roughness of one-sided PSD S(kappa) gives the expected passage energy\n"
        "E = sum_j S(Omega_j / V) dOmega_j / V (1/2pi) sum_n |w_n L_j(q_n)|^2 dq / V at\n"
        "the receiver frequencies |w_n| = |Omega_j + q_n V|, into one-third-octave bands\n"
        "1-80 Hz (dOmega_j: the grid's trapezoid weights). Level: L = 10 lg(E / T / (1e-9\n"
        "m/s)^2), T = tpass (default the train's length / V). static= adds the quasi-\n"
        "static history's band levels over the same T and the total.",
    .example = "pvrlevels roughness=fra6+iso3095 static=hice.pv dyn_*.pv > levels.txt",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 4096,
    .reads_frames = 1,
};

/* One input's band energies per (receiver, case). */
typedef struct {
    double omega;
    double *E; /* NB x nr x nh: (1/2pi) sum |w L|^2 dq / V, per m^2 of roughness */
} run;

typedef struct {
    const char *comp; /* vx, vy or vz */
    run *R;           /* one per input, in the order given */
} taking;

/* One loaded stream's band energies (pv_dyn_grid_read has checked its case). */
static int band_energies(pv_dyn_run *D, size_t j, void *ctx, pv_err *err)
{
    const char *comp = ((taking *)ctx)->comp;
    run *R = &((taking *)ctx)->R[j];
    char uname[3] = {'u', comp[1], 0}; /* the displacement whose velocity is asked */
    int c = pv_axis_find_label(&D->ca.ax[0], uname);
    if (c < 0)
        return pv_fail(err, PV_ERR_FORMAT, "%s has no component %s", D->name, uname);
    R->omega = D->omega;
    R->E = pv_tool_alloc(&tool, NB * D->ca.ax[1].n * D->ca.ax[2].n, sizeof *R->E);
    pv_dyn_run_band_energies(D, (size_t)c, NB, R->E);
    return 0;
}

/* What a quasi-static history may hold otherwise than the grid's streams: the
 * load frequency, pvifft's choices, a q > 0 half, more receivers or cases
 * (they are found by name). */
static const char *const static_differ[] = {PV_KEY_LOAD_OMEGA, "load.dynamic", "harmonic.", "ifft.", "rough.",
                                            PV_KEY_Q_HALF, PV_KEY_HYDRAULIC, PV_KEY_RECEIVERS_Y,
                                            PV_KEY_RECEIVERS_Z, NULL};

/* The quasi-static history's band energies int v^2 dt, per (receiver, case). */
static void static_energies(const char *path, const char *comp, const pv_dyn_run *grid, double *Es)
{
    pv_err err = {0};
    pv_history h;
    memset(&h, 0, sizeof h);
    snprintf(h.where, sizeof h.where, "static=%s", path);
    pv_tool_read_one_frame(&tool, path, h.where, &h.f);
    if (pv_history_load(&h, tool.name, &err) ||
        pv_case_check(&grid->first.meta, grid->name, &h.f.meta, h.where, static_differ, &err))
        pv_tool_die(&tool, &err);
    int c = pv_axis_find_label(&h.ca.ax[1], comp);
    if (c < 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no component %s", h.where, comp);
    pv_rfft *w = pv_rfft_new(h.N, &err);
    if (!w)
        pv_tool_die(&tool, &err);
    const pv_axis *recv = &grid->ca.ax[1], *hyd = &grid->ca.ax[2];
    for (size_t r = 0; r < recv->n; r++) {
        int hr = pv_axis_find_label(&h.ca.ax[2], recv->labels[r]);
        for (size_t k = 0; k < hyd->n; k++) {
            int hk = pv_axis_find_label(&h.ca.ax[3], hyd->labels[k]);
            if (hr < 0 || hk < 0)
                pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no receiver '%s' or case '%s'", h.where, recv->labels[r],
                             hyd->labels[k]);
            const double *x = pv_history_series(&h, (size_t)c, (size_t)hr, (size_t)hk);
            for (int b = 0; b < NB; b++)
                Es[b + NB * (r + recv->n * k)] = pv_band_energy(w, x, h.N, h.dt, band_lo(b), band_hi(b));
        }
    }
    pv_rfft_free(w);
    pv_history_clear(&h);
}

static int by_omega(const void *a, const void *b)
{
    double x = ((const run *)a)->omega, y = ((const run *)b)->omega;
    return x < y ? -1 : x > y;
}

/* The levels of one run: the grid, its weights, the sums and the static part. */
typedef struct {
    size_t nf, nser;
    run *R;           /* sorted by omega */
    pv_dyn_run first; /* the first input: the layout */
    double T, V;
    double *E, *Es;   /* NB x nser; Es NULL without static= */
} levels;

/* Reads the grid, E = sum_j S(kappa_j) dkappa_j E_j with the grid's trapezoid weights. */
static void read_grid(const pv_args *a, const char *comp, levels *lv)
{
    pv_err err = {0};
    pv_roughness rough;
    if (pv_roughness_get(pv_get_string(a, "roughness"), &rough, &err))
        pv_tool_die(&tool, &err);
    size_t nf = lv->nf = pv_args_nfiles(a);
    const char **paths = pv_tool_alloc(&tool, nf, sizeof *paths);
    for (size_t i = 0; i < nf; i++)
        paths[i] = pv_args_file(a, i);
    taking tk = {comp, pv_tool_alloc(&tool, nf, sizeof(run))};
    if (pv_dyn_grid_read(paths, nf, tool.name, &lv->first, band_energies, &tk, &err))
        pv_tool_die(&tool, &err);
    free(paths);
    lv->R = tk.R;
    qsort(lv->R, nf, sizeof *lv->R, by_omega);
    lv->nser = lv->first.ca.ax[1].n * lv->first.ca.ax[2].n;
    lv->V = lv->first.V;
    lv->T = pv_get_double(a, "tpass");
    if (lv->T == 0)
        lv->T = lv->first.length / lv->V;
    if (!(lv->T > 0))
        pv_tool_fail(&tool, PV_ERR_USAGE, "tpass=0 and the streams carry no train.length: give tpass=");
    double *om = pv_tool_alloc(&tool, nf, sizeof *om), *wj = pv_tool_alloc(&tool, nf, sizeof *wj);
    for (size_t j = 0; j < nf; j++)
        om[j] = lv->R[j].omega;
    if (pv_roughness_grid_weights(&rough, pv_get_string(a, "roughness"), om, nf, lv->V, pv_get_double(a, "patch"),
                                  wj, &err))
        pv_tool_die(&tool, &err);
    lv->E = pv_tool_alloc(&tool, NB * lv->nser, sizeof *lv->E);
    for (size_t j = 0; j < nf; j++)
        for (size_t e = 0; e < NB * lv->nser; e++)
            lv->E[e] += wj[j] * lv->R[j].E[e];
    free(om);
    free(wj);
}

static const char *const parts[] = {"dynamic", "static", "total"};

/* The levels frame: f x part x receiver x hydraulic. */
static void levels_frame(const levels *lv, const pv_args *a, pv_frame *out)
{
    pv_err err = {0};
    int nq = lv->Es ? 3 : 1;
    double ref2 = 1e-18, T = lv->T;
    if (pv_frame_init(out, PV_KIND_STAT, PV_F64, (size_t)NB * nq * lv->nser, &err))
        pv_tool_die(&tool, &err);
    double *o = out->data;
    for (size_t s = 0; s < lv->nser; s++)
        for (int b = 0; b < NB; b++) {
            double ed = lv->E[b + NB * s];
            o[b + NB * (0 + nq * s)] = 10 * log10(ed / T / ref2);
            if (lv->Es) {
                o[b + NB * (1 + nq * s)] = 10 * log10(lv->Es[b + NB * s] / T / ref2);
                o[b + NB * (2 + nq * s)] = 10 * log10((ed + lv->Es[b + NB * s]) / T / ref2);
            }
        }
    double fc[NB];
    for (int b = 0; b < NB; b++)
        fc[b] = band_centre(b);
    const pv_axis *recv = &lv->first.ca.ax[1], *hyd = &lv->first.ca.ax[2];
    pv_frame_set_axis_coords(out, 1, "f", NB, fc, "Hz");
    pv_frame_set_axis_labels(out, 2, "part", (size_t)nq, parts);
    pv_frame_set_axis_labels(out, 3, "receiver", recv->n, (const char *const *)recv->labels);
    pv_frame_set_axis_labels(out, 4, "hydraulic", hyd->n, (const char *const *)hyd->labels);
    for (size_t e = 0; e < out->count; e++)
        if (!isfinite(o[e])) {
            pv_meta_set(&out->meta, PV_META_NONFINITE, "-inf: a band without energy");
            break;
        }
    pv_meta_set(&out->meta, "stat.measure", "roughness-levels");
    pv_meta_set(&out->meta, "stat.units", "dB re 1e-9 m/s, equivalent level over %.6g s", T);
    pv_meta_set(&out->meta, "rough.spectrum", "%s", pv_get_string(a, "roughness"));
    pv_meta_set(&out->meta, "rough.grid", "%zu load frequencies, %g-%g Hz", lv->nf, lv->R[0].omega / (2 * M_PI),
                lv->R[lv->nf - 1].omega / (2 * M_PI));
    pv_tool_history(&tool, out);
}

/* The gnuplot table of the levels frame. */
static void print_levels(const levels *lv, const pv_args *a, const char *comp, const pv_frame *out)
{
    const pv_axis *recv = &lv->first.ca.ax[1], *hyd = &lv->first.ca.ax[2];
    int nq = lv->Es ? 3 : 1;
    const double *o = out->data;
    size_t nr = recv->n, nf = lv->nf;
    printf("# pvrlevels: %s one-third-octave levels, dB re 1e-9 m/s, L_eq over %.4g s; roughness=%s; %zu load "
           "frequencies %.4g-%.4g Hz at %.4g km/h\n", comp, lv->T, pv_get_string(a, "roughness"), nf,
           lv->R[0].omega / (2 * M_PI), lv->R[nf - 1].omega / (2 * M_PI), lv->V * 3.6);
    printf("# f[Hz] f_nominal[Hz]");
    for (size_t s = 0; s < lv->nser; s++)
        for (int p = 0; p < nq; p++)
            printf(" %s@%s@%s[dB]", parts[p], recv->labels[s % nr], hyd->labels[s / nr]);
    printf("\n");
    for (int b = 0; b < NB; b++) {
        printf("%.10g %s", band_centre(b), nominal[b]);
        for (size_t s = 0; s < lv->nser; s++)
            for (int p = 0; p < nq; p++)
                printf(" %.6g", o[b + NB * (p + nq * s)]);
        printf("\n");
    }
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    static const char *const comps[] = {"vx", "vy", "vz"};
    const char *comp = comps[pv_get_choice(a, "component")];
    size_t nf = pv_args_nfiles(a);
    if (nf == 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "give the loaded streams of the frequency grid as files");
    if (nf == 1)
        pv_tool_fail(&tool, PV_ERR_USAGE, "one frequency is no grid: give at least two loaded streams");
    levels lv;
    memset(&lv, 0, sizeof lv);
    read_grid(a, comp, &lv);
    if (pv_is_set(a, "static")) {
        lv.Es = pv_tool_alloc(&tool, NB * lv.nser, sizeof *lv.Es);
        static_energies(pv_get_string(a, "static"), comp, &lv.first, lv.Es);
    }
    pv_frame out;
    levels_frame(&lv, a, &out);
    if (pv_get_choice(a, "format") == 0)
        print_levels(&lv, a, comp, &out);
    else
        pv_tool_write_one_frame(&tool, &out, (int)pv_get_int(a, "compress"));
    pv_frame_free(&out);
    for (size_t i = 0; i < nf; i++)
        free(lv.R[i].E);
    free(lv.R);
    free(lv.E);
    free(lv.Es);
    pv_dyn_run_free(&lv.first);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
