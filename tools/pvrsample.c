/* pvrsample: sample time histories of the ground vibration that a random rail
 * roughness excites, as random-phase realisations over a grid of load
 * frequencies (the loaded streams pvrlevels takes), for the time-domain
 * measures (pvstat measure=passage: KB_F, running rms, VDV; pvassess).
 * docs/ROUGHNESS.md ("Sample histories"). */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "casemeta.h"
#include "chainframe.h"
#include "chainkeys.h"
#include "dynrun.h"
#include "qstream.h"
#include "roughness.h"
#include "timeseries.h"
#include "tool.h"

static const pv_param params[] = {
    {"roughness", PV_P_FILE, "fra6", PV_U_NONE, 1, 0, PV_ROUGHNESS_PRESETS,
     "rail roughness: a preset spectrum, a band file, or parts joined by + (docs/ROUGHNESS.md)"},
    {"patch", PV_P_DOUBLE, "0", PV_U_LENGTH, 0, 0.1, NULL,
     "contact filter: the Hertzian patch's semi-length in the rolling direction (0: no filter; 5-7 mm typical)"},
    {"components", PV_P_STRING, "vz", PV_U_NONE, 1, 0, NULL,
     "outputs: ux uy uz (m), vx vy vz (m/s), ax ay az (m/s^2), pf (Pa); comma list"},
    {"realisations", PV_P_INT, "1", PV_U_NONE, 1, 10000, NULL, "random-phase realisations: one frame each"},
    {"seed", PV_P_INT, "1", PV_U_NONE, 0, 1L << 40, NULL, "the phases' seed: the same seed, the same histories"},
    {"align", PV_P_CHOICE, "train", PV_U_NONE, 1, 0, "first|train",
     "window from -T/2 (first axle at its centre) or centred on the whole train's passage (as pvifft)"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the output (0: store)"},
};

static const pv_tool tool = {
    .name = "pvrsample",
    .purpose = "sample histories of roughness-excited ground vibration (random-phase realisations)",
    .synopsis = "pvrsample [key=value ...] loaded_f1.pv loaded_f2.pv ... > samples.pv",
    .details =
        "Each input is the loaded stream of one load frequency Omega_j (pvrough's forces\n"
        "through pvload forces=), c_j(t) its history per m of a roughness exp(-i Omega_j x/V).\n"
        "A realisation of a roughness of one-sided PSD S is r(x) = sum_j A_j cos(Omega_j x/V\n"
        "+ phi_j), A_j = sqrt(2 S(Omega_j/V) dOmega_j/V) (the grid's trapezoid weights, as\n"
        "pvrlevels), phi_j uniform from seed=; the response is u(t) = sum_j A_j Re(exp(-i\n"
        "phi_j) c_j(t)), on one time grid for all j (window T = 2 pi/(dq V), the inputs'\n"
        "common dq; dt from the highest receiver frequency of the grid, 8 samples per\n"
        "period at least). Its expected energy in each band is pvrlevels' E. Writes one\n"
        "history frame per realisation, as pvifft's, for pvstat measure=passage.",
    .example = "pvrsample roughness=fra6+cnossos-m realisations=20 components=vz rl_*.pv | pvstat measure=passage",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 4096,
    .reads_frames = 1,
};

typedef struct {
    char name[4];
    int src;   /* index on the inputs' component axis */
    int deriv; /* 0 u, 1 v, 2 a */
} outcomp;

static size_t parse_components(const char *text, const pv_axis *in, outcomp *oc, size_t cap)
{
    char buf[256];
    if (strlen(text) >= sizeof buf)
        pv_tool_fail(&tool, PV_ERR_USAGE, "components= is too long");
    strcpy(buf, text);
    size_t n = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        int ok = strlen(tok) == 2 && (strchr("uva", tok[0]) && strchr("xyz", tok[1]));
        int pf = strcmp(tok, "pf") == 0;
        if (!ok && !pf)
            pv_tool_fail(&tool, PV_ERR_USAGE, "components=%s: '%s' is not one of ux uy uz vx vy vz ax ay az pf",
                         text, tok);
        if (n == cap)
            pv_tool_fail(&tool, PV_ERR_USAGE, "components=%s: at most %zu", text, cap);
        for (size_t i = 0; i < n; i++)
            if (!strcmp(oc[i].name, tok))
                pv_tool_fail(&tool, PV_ERR_USAGE, "components=%s: '%s' twice", text, tok);
        char src[3] = {pf ? 'p' : 'u', pf ? 'f' : tok[1], 0};
        int c = pv_axis_find_label(in, src);
        if (c < 0)
            pv_tool_fail(&tool, PV_ERR_USAGE, "components=%s: the inputs have no %s", text, src);
        snprintf(oc[n].name, sizeof oc[n].name, "%s", tok);
        oc[n].src = c;
        oc[n].deriv = pf ? 0 : (int)(strchr("uva", tok[0]) - "uva");
        n++;
    }
    if (!n)
        pv_tool_fail(&tool, PV_ERR_USAGE, "components= is empty");
    return n;
}

/* The phase of realisation r at grid frequency j: splitmix64 of (seed, r, j),
 * so a realisation does not depend on how many were asked. */
static double phase(uint64_t seed, uint64_t r, uint64_t j)
{
    uint64_t x = seed * 0x9E3779B97F4A7C15ULL ^ (r + 1) * 0xBF58476D1CE4E5B9ULL ^ (j + 1) * 0x94D049BB133111EBULL;
    for (int k = 0; k < 2; k++) {
        x += 0x9E3779B97F4A7C15ULL;
        x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
        x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
        x ^= x >> 31;
    }
    return 2 * M_PI * (double)(x >> 11) * 0x1.0p-53;
}

static int by_omega(const void *a, const void *b)
{
    double x = ((const pv_dyn_run *)a)->omega, y = ((const pv_dyn_run *)b)->omega;
    return x < y ? -1 : x > y;
}

static size_t gcd(size_t a, size_t b)
{
    while (b) {
        size_t t = a % b;
        a = b;
        b = t;
    }
    return a;
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_err err = {0};
    pv_roughness rough;
    if (pv_roughness_get(pv_get_string(a, "roughness"), &rough, &err))
        pv_tool_die(&tool, &err);
    size_t nf = pv_args_nfiles(a);
    if (nf < 2)
        pv_tool_fail(&tool, PV_ERR_USAGE, "give the loaded streams of the frequency grid as files (at least two)");
    pv_tool_refuse_terminal_output(&tool);
    pv_dyn_run *R = pv_tool_alloc(&tool, nf, sizeof *R);
    for (size_t i = 0; i < nf; i++) {
        const char *name;
        FILE *fp;
        pv_reader *rd = pv_tool_open_reader(&tool, pv_args_file(a, i), &name, &fp);
        if (pv_dyn_run_read(rd, name, tool.name, &R[i], &err))
            pv_tool_die(&tool, &err);
        pv_tool_close_reader(rd, fp);
        if (i && pv_dyn_run_same_layout(&R[0], &R[i], name, &err))
            pv_tool_die(&tool, &err);
        if (!(R[i].dq > 0))
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s holds an explicit q list: a uniform grid (q.dq) is needed", name);
        if (i && !pv_same_number(R[i].dq, R[0].dq, 1e-9))
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s: q.dq=%g where the first input has %g: the same window= for "
                         "every load frequency, please", name, R[i].dq, R[0].dq);
    }
    qsort(R, nf, sizeof *R, by_omega);
    double V = R[0].V, dq = R[0].dq, T = 2 * M_PI / (dq * V);
    double *om = pv_tool_alloc(&tool, nf, sizeof *om), *wj = pv_tool_alloc(&tool, nf, sizeof *wj);
    for (size_t j = 0; j < nf; j++)
        om[j] = R[j].omega;
    if (pv_roughness_grid_weights(&rough, pv_get_string(a, "roughness"), om, nf, V, pv_get_double(a, "patch"), wj,
                                  &err))
        pv_tool_die(&tool, &err);
    /* one time grid: N a multiple of every nq, with 8 samples per period of the
     * highest receiver frequency max_j (|Omega_j| + max |q| V) */
    double wmax = 0;
    size_t L = 1;
    for (size_t j = 0; j < nf; j++) {
        wmax = fmax(wmax, fabs(R[j].omega) + 0.5 * (double)R[j].nq * dq * V);
        size_t n = (size_t)R[j].nq;
        L = L / gcd(L, n) * n;
        if (L > ((size_t)1 << 26))
            pv_tool_fail(&tool, PV_ERR_USAGE, "the inputs' q counts have no common multiple below 2^26: give every "
                         "load frequency a power-of-two nq");
    }
    double need = 8 * wmax / (2 * M_PI) * T; /* samples in the window */
    size_t N = L;
    while ((double)N < need)
        N *= 2;
    if (N > ((size_t)1 << 26))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%zu samples per history: too many (window %g s, %g Hz)", N, T,
                     wmax / (2 * M_PI));
    double t0 = pv_get_choice(a, "align") == 1 ? R[0].length / (2 * V) - T / 2 : -T / 2;

    outcomp oc[16];
    size_t noc = parse_components(pv_get_string(a, "components"), &R[0].ca.ax[0], oc, 16);
    size_t nr = R[0].ca.ax[1].n, nh = R[0].ca.ax[2].n, nser = noc * nr * nh;
    pv_ifft **P = pv_tool_alloc(&tool, nf, sizeof *P);
    for (size_t j = 0; j < nf; j++)
        if (!(P[j] = pv_ifft_new((size_t)R[j].nq, N / (size_t)R[j].nq, R[j].q[0], dq, V, t0, &err)))
            pv_tool_die(&tool, &err);
    double complex *c = pv_tool_alloc(&tool, N, sizeof *c);
    pv_writer *wr = pv_writer_new(stdout, "<stdout>", (int)pv_get_int(a, "compress"));
    if (!wr)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    long nreal = pv_get_int(a, "realisations");
    uint64_t seed = (uint64_t)pv_get_int(a, "seed");
    const char *names[16];
    for (size_t i = 0; i < noc; i++)
        names[i] = oc[i].name;
    for (long r = 0; r < nreal; r++) {
        pv_frame out;
        if (pv_frame_init(&out, PV_KIND_HISTORY, PV_F64, (uint64_t)N * nser, &err))
            pv_tool_die(&tool, &err);
        double *u = out.data;
        memset(u, 0, N * nser * sizeof *u);
        /* c_j(t) is transformed again for each realisation: keeping every one
         * (load frequencies x series x N) would make memory grow with the
         * grid, where this holds one output frame */
        for (size_t j = 0; j < nf; j++) {
            double Aj = sqrt(2 * wj[j]);
            double complex e = Aj * cexp(-I * phase(seed, (uint64_t)r, j));
            for (size_t h = 0; h < nh; h++)
                for (size_t ir = 0; ir < nr; ir++)
                    for (size_t k = 0; k < noc; k++) {
                        const double complex *Lj = pv_dyn_run_series(&R[j], (size_t)oc[k].src, ir, h);
                        pv_ifft_apply(P[j], Lj, R[j].nval, R[j].omega, oc[k].deriv, c);
                        double *x = u + N * (k + noc * (ir + nr * h));
                        for (size_t i = 0; i < N; i++)
                            x[i] += creal(e * c[i]);
                    }
        }
        static const char *const drop[] = {"q", "omega", "q.index", "q.shard", "units", "part", "load.omega", NULL};
        if (pv_meta_copy_case(&out.meta, &R[0].first.meta, drop, 1))
            pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
        pv_frame_set_axis(&out, 1, "t", N, t0, T / (double)N, "s");
        pv_frame_set_axis_labels(&out, 2, "component", noc, names);
        pv_frame_set_axis_labels(&out, 3, "receiver", nr, (const char *const *)R[0].ca.ax[1].labels);
        pv_frame_set_axis_labels(&out, 4, "hydraulic", nh, (const char *const *)R[0].ca.ax[2].labels);
        pv_meta_set(&out.meta, "units", "ux uy uz: m, vx vy vz: m/s, ax ay az: m/s^2, pf: Pa");
        pv_meta_set(&out.meta, "rough.spectrum", "%s", pv_get_string(a, "roughness"));
        pv_meta_set(&out.meta, "rough.grid", "%zu load frequencies, %g-%g Hz", nf, om[0] / (2 * M_PI),
                    om[nf - 1] / (2 * M_PI));
        pv_meta_set(&out.meta, "rough.realisation", "%ld", r);
        pv_meta_set(&out.meta, "rough.seed", "%llu", (unsigned long long)seed);
        pv_meta_set(&out.meta, "ifft.window", "%.17g", T);
        pv_meta_set(&out.meta, "ifft.t0", "%.17g", t0);
        pv_meta_set(&out.meta, "ifft.real_part", "the dynamic part only: sum_j A_j Re(exp(-i phi_j) c_j(t))");
        pv_tool_history(&tool, &out);
        pv_case_stamp(&out.meta);
        if (pv_write(wr, &out, &err))
            pv_tool_die(&tool, &err);
        pv_frame_free(&out);
        pv_tool_progress(&tool, 0, (size_t)r + 1, (size_t)nreal);
    }
    if (pv_writer_close(wr, &err))
        pv_tool_die(&tool, &err);
    for (size_t j = 0; j < nf; j++) {
        pv_ifft_free(P[j]);
        pv_dyn_run_free(&R[j]);
    }
    free(P);
    free(R);
    free(c);
    free(om);
    free(wj);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
