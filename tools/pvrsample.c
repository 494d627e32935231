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
    {"verbose", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "progress on stderr even when it is not a terminal"},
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
    double x = (*(const pv_dyn_run *const *)a)->omega, y = (*(const pv_dyn_run *const *)b)->omega;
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

#define PV_SAMPLES_MAX ((size_t)1 << 26)

/* The grid: every input kept (each realisation sums them all), sorted by omega. */
typedef struct {
    size_t nf;
    pv_dyn_run first;  /* input 0 */
    pv_dyn_run **R;    /* by omega; R[j] == &first for input 0 */
    double V, dq, T, t0;
    size_t N;          /* samples per history */
    double *om, *wj;   /* load frequencies and their weights */
} grid;

static int keep_run(pv_dyn_run *D, size_t j, void *ctx, pv_err *err)
{
    grid *g = ctx;
    if (j && !pv_same_number(D->dq, g->first.dq, 1e-9))
        return pv_fail(err, PV_ERR_USAGE, "%s: q.dq=%g where the first input has %g: the same window= for every "
                       "load frequency, please", D->name, D->dq, g->first.dq);
    if (j == 0) {
        g->R[0] = D;
        return 0;
    }
    g->R[j] = pv_tool_alloc(&tool, 1, sizeof *g->R[j]);
    *g->R[j] = *D;
    memset(D, 0, sizeof *D);
    return 0;
}

/* One time grid: N a multiple of every nq, with 8 samples per period of the
 * highest receiver frequency max_j (|Omega_j| + max |q| V), N bounded before
 * it is formed (a window from a tiny dq would need more than 2^64). */
static void time_grid(grid *g, int align_train)
{
    double wmax = 0;
    size_t L = 1;
    for (size_t j = 0; j < g->nf; j++) {
        wmax = fmax(wmax, fabs(g->R[j]->omega) + 0.5 * (double)g->R[j]->nq * g->dq * g->V);
        size_t n = (size_t)g->R[j]->nq;
        L = L / gcd(L, n) * n;
        if (L > PV_SAMPLES_MAX)
            pv_tool_fail(&tool, PV_ERR_USAGE, "the inputs' q counts have no common multiple below 2^26: give every "
                         "load frequency a power-of-two nq");
    }
    double need = 8 * wmax / (2 * M_PI) * g->T; /* samples in the window */
    if (!(need <= (double)PV_SAMPLES_MAX))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%.3g samples per history: too many (window %g s, %g Hz)", need, g->T,
                     wmax / (2 * M_PI));
    size_t N = L;
    while ((double)N < need)
        N *= 2;
    if (N > PV_SAMPLES_MAX)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%zu samples per history: too many (window %g s, %g Hz)", N, g->T,
                     wmax / (2 * M_PI));
    g->N = N;
    g->t0 = align_train ? g->R[0]->length / (2 * g->V) - g->T / 2 : -g->T / 2;
}

/* Reads and checks the grid, its weights and its time grid. */
static void read_grid(const pv_args *a, grid *g)
{
    pv_err err = {0};
    pv_roughness rough;
    if (pv_roughness_get(pv_get_string(a, "roughness"), &rough, &err))
        pv_tool_die(&tool, &err);
    size_t nf = g->nf = pv_args_nfiles(a);
    if (nf < 2)
        pv_tool_fail(&tool, PV_ERR_USAGE, "give the loaded streams of the frequency grid as files (at least two)");
    pv_tool_refuse_terminal_output(&tool);
    const char **paths = pv_tool_alloc(&tool, nf, sizeof *paths);
    for (size_t i = 0; i < nf; i++)
        paths[i] = pv_args_file(a, i);
    g->R = pv_tool_alloc(&tool, nf, sizeof *g->R);
    if (pv_dyn_grid_read(paths, nf, tool.name, &g->first, keep_run, g, &err))
        pv_tool_die(&tool, &err);
    free(paths);
    qsort(g->R, nf, sizeof *g->R, by_omega);
    g->V = g->R[0]->V;
    g->dq = g->R[0]->dq;
    g->T = 2 * M_PI / (g->dq * g->V);
    g->om = pv_tool_alloc(&tool, nf, sizeof *g->om);
    g->wj = pv_tool_alloc(&tool, nf, sizeof *g->wj);
    for (size_t j = 0; j < nf; j++)
        g->om[j] = g->R[j]->omega;
    if (pv_roughness_grid_weights(&rough, pv_get_string(a, "roughness"), g->om, nf, g->V, pv_get_double(a, "patch"),
                                  g->wj, &err))
        pv_tool_die(&tool, &err);
    time_grid(g, pv_get_choice(a, "align") == 1);
}

/* Realisation r: u = sum_j A_j Re(exp(-i phi_j) c_j(t)) per series. c_j(t) is
 * transformed again for each realisation: keeping every one (load frequencies
 * x series x N) would make memory grow with the grid, where this holds one
 * output frame. */
static void realise(const grid *g, pv_ifft **P, const outcomp *oc, size_t noc, uint64_t seed, long r, double *u,
                    double complex *c)
{
    size_t N = g->N, nr = g->R[0]->ca.ax[1].n, nh = g->R[0]->ca.ax[2].n;
    memset(u, 0, N * noc * nr * nh * sizeof *u);
    for (size_t j = 0; j < g->nf; j++) {
        double Aj = sqrt(2 * g->wj[j]);
        double complex e = Aj * cexp(-I * phase(seed, (uint64_t)r, j));
        for (size_t h = 0; h < nh; h++)
            for (size_t ir = 0; ir < nr; ir++)
                for (size_t k = 0; k < noc; k++) {
                    const double complex *Lj = pv_dyn_run_series(g->R[j], (size_t)oc[k].src, ir, h);
                    pv_ifft_apply(P[j], Lj, g->R[j]->nval, g->R[j]->omega, oc[k].deriv, c);
                    double *x = u + N * (k + noc * (ir + nr * h));
                    for (size_t i = 0; i < N; i++)
                        x[i] += creal(e * c[i]);
                }
    }
}

/* The history frame's axes and metadata. */
static void sample_meta(pv_frame *out, const grid *g, const pv_args *a, const char *const *names, size_t noc, long r,
                        uint64_t seed)
{
    static const char *const drop[] = {"q", "omega", "q.index", "q.shard", "units", "part", "load.omega", NULL};
    if (pv_meta_copy_case(&out->meta, &g->R[0]->first.meta, drop, 1))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    const pv_chain_axes *ca = &g->R[0]->ca;
    pv_frame_set_axis(out, 1, "t", g->N, g->t0, g->T / (double)g->N, "s");
    pv_frame_set_axis_labels(out, 2, "component", noc, names);
    pv_frame_set_axis_labels(out, 3, "receiver", ca->ax[1].n, (const char *const *)ca->ax[1].labels);
    pv_frame_set_axis_labels(out, 4, "hydraulic", ca->ax[2].n, (const char *const *)ca->ax[2].labels);
    pv_meta_set(&out->meta, "units", "ux uy uz: m, vx vy vz: m/s, ax ay az: m/s^2, pf: Pa");
    pv_meta_set(&out->meta, "rough.spectrum", "%s", pv_get_string(a, "roughness"));
    pv_meta_set(&out->meta, "rough.grid", "%zu load frequencies, %g-%g Hz", g->nf, g->om[0] / (2 * M_PI),
                g->om[g->nf - 1] / (2 * M_PI));
    pv_meta_set(&out->meta, "rough.realisation", "%ld", r);
    pv_meta_set(&out->meta, "rough.seed", "%llu", (unsigned long long)seed);
    pv_meta_set(&out->meta, "ifft.window", "%.17g", g->T);
    pv_meta_set(&out->meta, "ifft.t0", "%.17g", g->t0);
    pv_meta_set(&out->meta, "ifft.real_part", "the dynamic part only: sum_j A_j Re(exp(-i phi_j) c_j(t))");
    pv_tool_history(&tool, out);
    pv_case_stamp(&out->meta);
}

static void free_grid(grid *g)
{
    for (size_t j = 0; j < g->nf; j++)
        if (g->R[j] != &g->first) {
            pv_dyn_run_free(g->R[j]);
            free(g->R[j]);
        }
    pv_dyn_run_free(&g->first);
    free(g->R);
    free(g->om);
    free(g->wj);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_err err = {0};
    grid g;
    memset(&g, 0, sizeof g);
    read_grid(a, &g);
    outcomp oc[16];
    size_t noc = parse_components(pv_get_string(a, "components"), &g.R[0]->ca.ax[0], oc, 16);
    size_t nser = noc * g.R[0]->ca.ax[1].n * g.R[0]->ca.ax[2].n;
    pv_ifft **P = pv_tool_alloc(&tool, g.nf, sizeof *P);
    for (size_t j = 0; j < g.nf; j++)
        if (!(P[j] = pv_ifft_new((size_t)g.R[j]->nq, g.N / (size_t)g.R[j]->nq, g.R[j]->q[0], g.dq, g.V, g.t0, &err)))
            pv_tool_die(&tool, &err);
    double complex *c = pv_tool_alloc(&tool, g.N, sizeof *c);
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
        if (pv_frame_init(&out, PV_KIND_HISTORY, PV_F64, (uint64_t)g.N * nser, &err))
            pv_tool_die(&tool, &err);
        realise(&g, P, oc, noc, seed, r, out.data, c);
        sample_meta(&out, &g, a, names, noc, r, seed);
        if (pv_write(wr, &out, &err))
            pv_tool_die(&tool, &err);
        pv_frame_free(&out);
        pv_tool_progress(&tool, pv_get_bool(a, "verbose") ? 1 : 0, (size_t)r + 1, (size_t)nreal);
    }
    if (pv_writer_close(wr, &err))
        pv_tool_die(&tool, &err);
    for (size_t j = 0; j < g.nf; j++)
        pv_ifft_free(P[j]);
    free(P);
    free(c);
    free_grid(&g);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
