/* pvkernel: transfer functions of the saturated poroelastic (or elastic)
 * half-space for a moving load, projected onto the embankment footprint. */
#include <math.h>
#include <pthread.h>
#include <sys/resource.h>
#include <stdlib.h>
#include <string.h>

#include "blas.h"
#include "casemeta.h"
#include "chainkeys.h"
#include "ground.h"
#include "mixed.h"
#include "sitefile.h"
#include "limits.h"
#include "qstream.h"
#include "resolution.h"
#include "tool.h"

/* The soil's ranges are the one table of every soil (soil.h), which site files use too. */
static const pv_param params[] = {
    {"soil", PV_P_FILE, "paper", PV_U_NONE, 1, 0, PV_SOIL_PRESETS "|" PV_SITE_PRESETS,
     "soil preset, layered site preset (from site-paper on) or site file (docs/SITES.md)"},
    {"mu", PV_P_DOUBLE, "", PV_U_STRESS, PV_SOIL_MU_MIN, PV_SOIL_MU_MAX, NULL, "shear modulus of the skeleton (preset)"},
    {"E", PV_P_DOUBLE, "", PV_U_STRESS, PV_SOIL_E_MIN, PV_SOIL_E_MAX, NULL,
     "Young's modulus of the skeleton, with nu= (mu = E / (2 (1 + nu)); not with mu=)"},
    {"nu", PV_P_DOUBLE, "", PV_U_NONE, PV_SOIL_NU_MIN, PV_SOIL_NU_MAX, NULL, "drained Poisson's ratio (preset)"},
    {"rho", PV_P_DOUBLE, "", PV_U_DENSITY, PV_SOIL_RHO_MIN, PV_SOIL_RHO_MAX, NULL, "soil density, read as rho_reading says (preset)"},
    {"rho_reading", PV_P_CHOICE, "whole", PV_U_NONE, 1, 0, "whole|grains",
     "rho is the saturated soil's (whole) or the grains' (then rho = n rho_f + (1-n) rho)"},
    {"porosity", PV_P_DOUBLE, "0.4", PV_U_NONE, 1e-6, 0.999999, NULL, "porosity n (rho_reading=grains)"},
    {"rho_f", PV_P_DOUBLE, "", PV_U_DENSITY, PV_SOIL_RHO_F_MIN, PV_SOIL_RHO_F_MAX, NULL, "pore-fluid density (preset)"},
    {"m1", PV_P_DOUBLE, "", PV_U_DENSITY, PV_SOIL_M1_MIN, PV_SOIL_M1_MAX, NULL, "density-like parameter m1 (preset)"},
    {"alpha", PV_P_DOUBLE, "", PV_U_NONE, PV_SOIL_ALPHA_MIN, PV_SOIL_ALPHA_MAX, NULL, "Biot coefficient (preset)"},
    {"biotM", PV_P_DOUBLE, "", PV_U_STRESS, PV_SOIL_BIOTM_MIN, PV_SOIL_BIOTM_MAX, NULL, "Biot modulus M (preset)"},
    {"b", PV_P_DOUBLE, "", PV_U_VISCOUS, PV_SOIL_B_MIN, PV_SOIL_B_MAX, NULL, "b = eta / k, N s/m^4 (preset)"},
    {"delta", PV_P_DOUBLE, "", PV_U_NONE, PV_SOIL_DELTA_MIN, PV_SOIL_DELTA_MAX, NULL, "hysteretic damping ratio (preset)"},
    {"elastic", PV_P_BOOL, "", PV_U_NONE, 1, 0, NULL, "single-phase soil: ignore the fluid (preset)"},
    {"chi", PV_P_DOUBLE, "", PV_U_NONE, 0, 1e30, NULL,
     "leaky, mixed: the surface's conductance, m/(Pa s): outflow velocity per pore pressure (mixed: on "
     "the footprint; unset: 0, sealed)"},
    {"speed", PV_P_DOUBLE, "250km/h", PV_U_SPEED, PV_SPEED_MIN, PV_SPEED_MAX, NULL, "train speed V"},
    {"f0", PV_P_DOUBLE, "0", PV_U_FREQ, -PV_LOAD_FREQ_MAX, PV_LOAD_FREQ_MAX, NULL,
     "load frequency (0: constant load); w = 2 pi f0 + q V"},
    {"tol", PV_P_DOUBLE, "5e-3", PV_U_NONE, PV_TOL_MIN, PV_TOL_MAX, NULL,
     "relative accuracy asked: sets modes, accuracy, window and the q extent not given (docs/ACCURACY.md)"},
    {"window", PV_P_DOUBLE, "0", PV_U_TIME, 0, 1e5, NULL,
     "time window T: dq = 2 pi / (V T); 0: from tol (a 150 m train and its decay)"},
    {"fmax", PV_P_DOUBLE, "", PV_U_FREQ, 1e-3, 1e5, NULL,
     "receiver frequencies covered around f0 (q grid: |q| < 2 pi fmax / V, nq a power of two); unset: from tol"},
    {"nq", PV_P_INT, "0", PV_U_NONE, 0, PV_NQ_MAX, NULL, "q samples (0: from window and the q extent)"},
    {"q", PV_P_LIST, "", PV_U_WAVENUMBER, -1e6, 1e6, NULL, "explicit q values instead of the grid"},
    {"symmetry", PV_P_CHOICE, "auto", PV_U_NONE, 1, 0, "auto|none",
     "auto: a constant load (f0 = 0) on the grid computes and carries q > 0 only (H(-q) = conj H(q)); none: every q"},
    {"shard", PV_P_INT, "0", PV_U_NONE, 0, 1 << 20, NULL, "this process's block of the q grid (0-based)"},
    {"shards", PV_P_INT, "1", PV_U_NONE, 1, 1 << 20, NULL, "number of contiguous q blocks"},
    {"ae", PV_P_DOUBLE, "4", PV_U_LENGTH, 1e-3, 1e4, NULL, "embankment half-width a_e (footprint |y| < a_e)"},
    {"modes", PV_P_INT, "", PV_U_NONE, 1, 1024, NULL, "transverse modes m = 0..modes-1 (unset: from tol, 8 at 3e-3)"},
    {"accuracy", PV_P_INT, "", PV_U_NONE, 1, 4, NULL,
     "p quadrature level (1: ~1e-5, 2: ~1e-9 of max |C|; unset: from tol)"},
    {"interp", PV_P_DOUBLE, "1e-12", PV_U_NONE, 0, 1e-4, NULL,
     "relative tolerance of G tabulated in p per q (0: exact at every node; docs/THEORY.md)"},
    {"hydraulic", PV_P_STRING, "permeable,impermeable", PV_U_NONE, 1, 0, NULL,
     "cases: permeable, impermeable (w_z = 0), impermeable-dpdz (paper), leaky (chi=), mixed (drained "
     "beside the footprint, chi= on it), all (the paper's three)"},
    {"pressure_functions", PV_P_INT, "", PV_U_NONE, 1, PV_PFUN_MAX, NULL,
     "mixed: functions of the footprint's pore pressure (unset: half the modes, at least 8)"},
    {"y", PV_P_LIST, "0", PV_U_LENGTH, -1e4, 1e4, NULL, "surface receiver offsets from the centre line"},
    {"z", PV_P_LIST, "", PV_U_LENGTH, 0, 1e4, NULL, "receiver depths under the centre line"},
    {"py", PV_P_LIST, "", PV_U_LENGTH, -1e4, 1e4, NULL, "receivers at any (y, z): their offsets (paired with pz)"},
    {"pz", PV_P_LIST, "", PV_U_LENGTH, 0, 1e4, NULL, "receivers at any (y, z): their depths (paired with py)"},
    {"raw", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "emit unprojected G(q, p, z) instead"},
    {"p", PV_P_LIST, "0:10:101", PV_U_WAVENUMBER, -1e6, 1e6, NULL, "raw: transverse wave numbers"},
    {"zraw", PV_P_LIST, "0", PV_U_LENGTH, 0, 1e4, NULL, "raw: depths"},
    {"freq", PV_P_DOUBLE, "", PV_U_FREQ, -1e5, 1e5, NULL, "raw: fixed frequency instead of w = 2 pi f0 + q V"},
    {"threads", PV_P_INT, "2", PV_U_NONE, 1, 256, NULL, "worker threads over q"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the frames (0: store)"},
    {"verbose", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "progress on stderr even when it is not a terminal"},
};

static const pv_tool tool = {
    .name = "pvkernel",
    .purpose = "ground transfer functions of a saturated (Biot) or elastic half-space",
    .synopsis = "pvkernel [key=value ...] > ground.pv",
    .details =
        "For each q of the grid (w = 2 pi f0 + q V) writes two 'ground' frames: the\n"
        "compliance of the footprint |y| < ae projected on the modes cos(p_m y), sin(p_m y)\n"
        "(part=compliance, 3 modes x 3 modes per case) and the receiver functions\n"
        "(part=receivers: ux, uy, uz, pf at each receiver per unit modal traction).\n"
        "raw=y writes 'kernel' frames of G(q, p, z) instead (16 components: response\n"
        "ux, uy, uz, pf to tractions tx, ty, tz and the hydraulic input h).\n"
        "For a constant load (f0 = 0) only q > 0 is computed and carried (q.half=conj):\n"
        "the q < 0 half is the complex conjugate, rebuilt by pvifft (symmetry=none: all q).\n"
        "Convention: exp(i(q x + p y - w t)), z down; see docs/THEORY.md.",
    .example = "pvkernel speed=250km/h modes=16 z=1:20:20 | pvinfo brief=y",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 0,
    .reads_frames = 0,
};

typedef struct {
    pv_ground_case gc;
    pv_site site;  /* a layered site (gc.site points here), or unused */
    const char *soil_name;
    int raw;
    const double *praw, *zraw;
    size_t np, nz;
    int fixed_freq;
    double freq_w;
    double *qs;    /* the q values of the whole grid (owned) */
    size_t nq;
    double dq;     /* grid spacing; 0 for an explicit q list */
    double tol;
    pv_resolution res; /* what tol asks for */
    double quad_err;   /* error.quadrature: the sampled q at accuracy + 1 (-1: not estimated) */
    int half;      /* qs holds the q > 0 half of the grid (q.half=conj) */
    size_t shard, shards, q_lo, q_hi; /* this process's block [q_lo, q_hi) */
} job;

typedef struct {
    const job *jb;
    double q;
    double complex *C, *R; /* projected: compliance, receivers; raw: R holds G */
    pv_ground_stats st; /* what the q cost (quadrature nodes, the layered table) */
    pv_err err;
    int rc;
} work;

static int compute_raw(const job *jb, double q, double complex *out, pv_err *err)
{
    const pv_ground_case *gc = &jb->gc;
    double w = jb->fixed_freq ? jb->freq_w : gc->Omega + q * gc->V;
    pv_ground_freq hf;
    pv_layers_freq lay;
    if (gc->site ? pv_layers_freq_init(&lay, gc->site, w, &hf, err) : pv_halfspace_init(&hf, &gc->soil, w, err))
        return -1;
    double complex (*A)[3][3] = malloc(jb->nz * sizeof *A);
    double complex *sh = malloc(jb->nz * sizeof *sh);
    if (!A || !sh) {
        free(A);
        free(sh);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    /* layout: component (16) fastest, then p, then z, then hydraulic case */
    for (int h = 0; h < gc->nhyd; h++)
        for (size_t ip = 0; ip < jb->np; ip++) {
            double p = jb->praw[ip];
            pv_green_rotated_depths(&hf, gc->hyd[h], hypot(q, p), jb->nz, jb->zraw, A, sh);
            for (size_t iz = 0; iz < jb->nz; iz++) {
                double complex G[4][4];
                pv_green_rotate(q, p, (const double complex(*)[3])A[iz], sh[iz], G);
                double complex *o = out + 16 * (ip + jb->np * (iz + jb->nz * h));
                for (int i = 0; i < 4; i++)
                    for (int j = 0; j < 4; j++) o[4 * i + j] = G[i][j];
            }
        }
    free(A);
    free(sh);
    return 0;
}

static void *run_one(void *arg)
{
    work *wk = arg;
    if (wk->jb->raw) wk->rc = compute_raw(wk->jb, wk->q, wk->R, &wk->err);
    else wk->rc = pv_ground_at(&wk->jb->gc, wk->q, wk->C, wk->R, &wk->st, &wk->err);
    return NULL;
}

static const char *const comp16[16] = {"ux.tx", "ux.ty", "ux.tz", "ux.h", "uy.tx", "uy.ty",
                                       "uy.tz", "uy.h",  "uz.tx", "uz.ty", "uz.tz", "uz.h",
                                       "pf.tx", "pf.ty", "pf.tz", "pf.h"};

static void put_common(pv_frame *f, const job *jb, double q, size_t iq)
{
    pv_meta_put_soil(&f->meta, &jb->gc.soil, jb->soil_name);
    pv_meta_put_case(&f->meta, &jb->gc);
    pv_qframe qf = {.q = q, .omega = jb->fixed_freq ? jb->freq_w : jb->gc.Omega + q * jb->gc.V,
                    .dq = jb->dq, .index = (long)iq, .count = (long)jb->nq,
                    .shard = (long)jb->shard, .shards = (long)jb->shards, .half = jb->half};
    pv_meta_put_qframe(&f->meta, &qf);
    pv_meta_set(&f->meta, "convention", "exp(i(qx+py-wt)), z down, tractions on the ground");
    pv_meta_set(&f->meta, PV_KEY_TOL, "%.17g", jb->tol);
    if (jb->quad_err >= 0) pv_meta_set(&f->meta, PV_KEY_ERROR_QUADRATURE, "%.3g", jb->quad_err);
    pv_tool_history(&tool, f);
    pv_case_stamp(&f->meta);
}

static void set_hyd_axis(pv_frame *f, int axis, const pv_ground_case *gc)
{
    const char *names[PV_HYD_COUNT];
    for (int h = 0; h < gc->nhyd; h++) names[h] = pv_hydraulic_name(gc->hyd[h]);
    pv_frame_set_axis_labels(f, axis, "hydraulic", gc->nhyd, names);
}

static void set_mode_axis(pv_frame *f, int axis, const char *label, int M)
{
    size_t n = 3 * (size_t)M;
    char **names = pv_tool_alloc(&tool, n, sizeof *names);
    char *buf = pv_tool_alloc(&tool, n, 16);
    for (size_t i = 0; i < n; i++) {
        names[i] = buf + 16 * i;
        snprintf(names[i], 16, "%c%d", "xyz"[i / M], (int)(i % M));
    }
    pv_frame_set_axis_labels(f, axis, label, n, (const char *const *)names);
    free(names);
    free(buf);
}

/* Frames whose size the parameters fix are checked before any work: a limit
 * met after hours of computing is a limit that should have been named first. */
static void check_sizes(const job *jb)
{
    const pv_ground_case *gc = &jb->gc;
    double N = 3.0 * gc->proj.M, nh = gc->nhyd, lim = (double)PV_PAYLOAD_MAX_BYTES;
    double lists = 0; /* numbers in comma lists of the metadata, ~25 bytes each, twice (history) */
    if (jb->raw) {
        double bytes = 16.0 * 16 * (double)jb->np * (double)jb->nz * nh;
        if (bytes > lim)
            pv_tool_fail(&tool, PV_ERR_USAGE, "raw=y with %zu p x %zu zraw x %d cases makes frames of "
                         "%.3g bytes, above the %.3g-byte frame limit: shorten p= or zraw=",
                         jb->np, jb->nz, gc->nhyd, bytes, lim);
        lists = (double)(jb->np + jb->nz);
    } else {
        double bytes = 16.0 * nh * (double)gc->nr * 4 * N;
        if (16.0 * nh * N * N > lim || bytes > lim)
            pv_tool_fail(&tool, PV_ERR_USAGE, "modes=%d with %zu receivers and %d cases makes frames "
                         "of %.3g bytes, above the %.3g-byte frame limit: fewer modes or receivers",
                         gc->proj.M, gc->nr, gc->nhyd, fmax(16.0 * nh * N * N, bytes), lim);
        lists = 3.0 * (double)gc->nr;
    }
    double meta = 8192 + 2 * 25 * lists;
    if (meta > PV_META_MAX_BYTES)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%.0f listed numbers (receivers or raw p/zraw) make frame "
                     "metadata of about %.3g bytes, above the limit of %u: list fewer", lists, meta,
                     PV_META_MAX_BYTES);
}

/* Each worker thread costs address space the tool does not allocate itself:
 * OpenBLAS's packing buffer (128 MiB), a malloc arena (64 MiB) and a stack.
 * Under an address-space limit (ulimit -v) OpenBLAS spins for ever waiting for
 * a buffer it cannot get, so the limit is checked before the threads start. */
#define WORKER_AS_BYTES (208.0 * 1024 * 1024)
static void check_address_space(int nth, size_t lenC, size_t lenR)
{
    struct rlimit rl;
    if (nth < 2 || getrlimit(RLIMIT_AS, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY) return;
    double need = 256.0 * 1024 * 1024 + nth * (WORKER_AS_BYTES + 16.0 * (double)(lenC + lenR));
    if (need > (double)rl.rlim_cur)
        pv_tool_fail(&tool, PV_ERR_USAGE,
                     "threads=%d needs about %.0f MiB of address space, above the limit of %.0f MiB "
                     "(ulimit -v): lower threads= (threads=1 needs no extra)", nth,
                     need / 1048576.0, (double)rl.rlim_cur / 1048576.0);
}

static const char *const soil_keys[] = {"elastic", "mu", "E", "nu", "rho", "rho_f", "rho_reading", "m1",
                                        "alpha", "biotM", "b", "delta"};

/* soil= names a layered site (a site preset or a file): its top layer is
 * gc->soil, the site jb->site. Returns 1 for a site, 0 for a homogeneous soil. */
static int site_from_args(const pv_args *a, job *jb, pv_err *err)
{
    const char *name = pv_get_string(a, "soil");
    int r = pv_site_named(name, &jb->site, err);
    if (r != 0) return r < 0 ? -1 : 0; /* a soil preset: soil_from_args reads it with its keys */
    for (size_t i = 0; i < sizeof soil_keys / sizeof soil_keys[0]; i++)
        if (pv_is_set(a, soil_keys[i]))
            return pv_fail(err, PV_ERR_USAGE, "%s= changes a homogeneous soil; soil=%s is a layered site: "
                           "set its media in a site file (docs/SITES.md)", soil_keys[i], name);
    pv_soil *top = jb->site.nl ? &jb->site.layer[0] : &jb->site.half;
    if (pv_is_set(a, "chi")) top->chi = pv_get_double(a, "chi");
    jb->gc.site = &jb->site;
    jb->gc.soil = *top;
    jb->soil_name = name;
    return 1;
}

static int soil_from_args(const pv_args *a, pv_soil *s, const char **name, pv_err *err)
{
    *name = pv_get_string(a, "soil");
    if (pv_soil_preset(*name, s))
        return pv_fail(err, PV_ERR_USAGE, "unknown soil preset '%s' (%s)", *name, pv_soil_preset_names());
    if (pv_is_set(a, "elastic")) s->elastic = pv_get_bool(a, "elastic");
    double mu = s->mu, nu = s->lambda / (2 * (s->lambda + s->mu));
    if (pv_is_set(a, "mu")) mu = pv_get_double(a, "mu");
    if (pv_is_set(a, "nu")) nu = pv_get_double(a, "nu");
    if (pv_is_set(a, "E")) {
        if (pv_is_set(a, "mu")) return pv_fail(err, PV_ERR_USAGE, "E= and mu= together: give one (with nu=)");
        mu = pv_soil_mu_of_E(pv_get_double(a, "E"), nu);
        if (pv_soil_range_check("mu", NULL, mu, err)) {
            char msg[sizeof err->msg];
            snprintf(msg, sizeof msg, "%s", err->msg);
            return pv_fail(err, PV_ERR_USAGE, "E=%s with nu=%g gives %s", pv_get_string(a, "E"), nu, msg);
        }
    }
    s->mu = mu;
    s->lambda = 2 * mu * nu / (1 - 2 * nu);
    if (pv_is_set(a, "rho")) s->rho = pv_get_double(a, "rho");
    if (pv_is_set(a, "rho_f")) s->rho_f = pv_get_double(a, "rho_f");
    if (pv_get_choice(a, "rho_reading") == 1) {
        double n = pv_get_double(a, "porosity");
        s->rho = n * s->rho_f + (1 - n) * s->rho;
    }
    if (pv_is_set(a, "m1")) s->m = pv_get_double(a, "m1");
    if (pv_is_set(a, "alpha")) s->alpha = pv_get_double(a, "alpha");
    if (pv_is_set(a, "biotM")) s->M = pv_get_double(a, "biotM");
    if (pv_is_set(a, "b")) s->b = pv_get_double(a, "b");
    if (pv_is_set(a, "delta")) s->delta = pv_get_double(a, "delta");
    if (pv_is_set(a, "chi")) s->chi = pv_get_double(a, "chi");
    return pv_soil_check(s, err);
}

/* The case: soil, load, footprint, hydraulic cases, raw mode. */
static void parse_case(const pv_args *a, job *jb)
{
    pv_err err = {0};
    pv_ground_case *gc = &jb->gc;
    int layered = site_from_args(a, jb, &err);
    if (layered < 0 || (!layered && soil_from_args(a, &gc->soil, &jb->soil_name, &err))) pv_tool_die(&tool, &err);
    gc->V = pv_get_double(a, "speed");
    gc->Omega = 2 * M_PI * pv_get_double(a, "f0");
    gc->proj.a = pv_get_double(a, "ae");
    jb->tol = pv_get_double(a, "tol");
    /* tol's rules follow the slowest waves: a layered site's softest medium */
    const pv_soil *slow = &gc->soil;
    for (int i = 0; gc->site && i <= gc->site->nl; i++) {
        const pv_soil *m = i < gc->site->nl ? &gc->site->layer[i] : &gc->site->half;
        if (pv_rayleigh_speed(m) < pv_rayleigh_speed(slow)) slow = m;
    }
    pv_resolution_for(jb->tol, slow, gc->V, gc->Omega, pv_get_double(a, "ae"), &jb->res);
    gc->proj.M = pv_is_set(a, "modes") ? (int)pv_get_int(a, "modes") : jb->res.modes;
    gc->proj.accuracy = pv_is_set(a, "accuracy") ? (int)pv_get_int(a, "accuracy") : jb->res.accuracy;
    /* what tol chose goes into history.resolved with the rest */
    pv_args_resolve((pv_args *)a, "modes", gc->proj.M);
    pv_args_resolve((pv_args *)a, "accuracy", gc->proj.accuracy);
    gc->interp = pv_get_double(a, "interp");
    if (pv_parse_hydraulic_list(pv_get_string(a, "hydraulic"), gc->hyd, &gc->nhyd, &err))
        pv_tool_die(&tool, &err);
    int leaky = 0, mixed = 0;
    for (int h = 0; h < gc->nhyd; h++) {
        leaky |= gc->hyd[h] == PV_HYD_LEAKY;
        mixed |= gc->hyd[h] == PV_HYD_MIXED;
    }
    if (leaky && !pv_is_set(a, "chi"))
        pv_tool_fail(&tool, PV_ERR_USAGE, "hydraulic=leaky needs chi= (the surface's conductance, m/(Pa s))");
    if (!leaky && !mixed && pv_is_set(a, "chi"))
        pv_tool_fail(&tool, PV_ERR_USAGE, "chi= is the conductance of the leaky or mixed surface: add one to hydraulic=");
    if ((leaky || mixed) && gc->soil.elastic)
        pv_tool_fail(&tool, PV_ERR_USAGE, "hydraulic=%s needs a saturated soil (%s)", leaky ? "leaky" : "mixed",
                     gc->site ? "this site's top layer is dry" : "this one is elastic");
    if (pv_is_set(a, "pressure_functions") && !mixed)
        pv_tool_fail(&tool, PV_ERR_USAGE, "pressure_functions= belongs to the mixed surface: add mixed to hydraulic=");
    if (mixed) {
        /* half the modes, at least 8: the projections on the modes converge to
         * ~1e-3 or better (docs/THEORY.md, "The mixed surface") */
        int K = gc->proj.M / 2 < 8 ? 8 : gc->proj.M / 2 > PV_PFUN_MAX ? PV_PFUN_MAX : gc->proj.M / 2;
        gc->proj.pfun = pv_is_set(a, "pressure_functions") ? (int)pv_get_int(a, "pressure_functions") : K;
        pv_args_resolve((pv_args *)a, "pressure_functions", gc->proj.pfun);
    }
    jb->raw = pv_get_bool(a, "raw");
    if (pv_is_set(a, "freq")) {
        jb->fixed_freq = 1;
        jb->freq_w = 2 * M_PI * pv_get_double(a, "freq");
    }
    if (jb->raw) {
        jb->np = pv_get_list(a, "p", &jb->praw);
        jb->nz = pv_get_list(a, "zraw", &jb->zraw);
        if (!jb->np || !jb->nz) pv_tool_fail(&tool, PV_ERR_USAGE, "raw=y needs p and zraw lists");
        if (mixed)
            pv_tool_fail(&tool, PV_ERR_USAGE, "raw=y emits the half-space's G, which the mixed surface "
                                              "(a footprint condition) does not have: drop mixed or raw");
    }
}

/* Receivers: surface offsets, then depths under the centre line, then (py, pz)
 * pairs; each once, since downstream tools tell them apart by name. */
static pv_receiver *parse_receivers(const pv_args *a, size_t *nr)
{
    const double *ys, *zs, *pys, *pzs;
    size_t ny = pv_get_list(a, "y", &ys), nz = pv_get_list(a, "z", &zs);
    size_t npy = pv_get_list(a, "py", &pys), npz = pv_get_list(a, "pz", &pzs);
    if (npy != npz)
        pv_tool_fail(&tool, PV_ERR_USAGE, "py has %zu values and pz %zu: they pair up", npy, npz);
    size_t n = ny + nz + npy;
    if (n > PV_RECEIVERS_MAX)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%zu receivers (y=, z=, py=/pz= together): at most %d", n,
                     PV_RECEIVERS_MAX);
    pv_receiver *rc = pv_tool_alloc(&tool, n + 1, sizeof *rc);
    for (size_t i = 0; i < ny; i++) rc[i] = (pv_receiver){ys[i], 0.0};
    for (size_t i = 0; i < nz; i++) rc[ny + i] = (pv_receiver){0.0, zs[i]};
    for (size_t i = 0; i < npy; i++) rc[ny + nz + i] = (pv_receiver){pys[i], pzs[i]};
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n; j++)
            if (rc[i].y == rc[j].y && rc[i].z == rc[j].z)
                pv_tool_fail(&tool, PV_ERR_USAGE,
                             "receiver (y=%.17g, z=%.17g) is given twice (y=, z=, py=/pz= together)",
                             rc[i].y, rc[i].z);
    *nr = n;
    return rc;
}

/* The q values: an explicit list or the grid; refuses the singular static
 * point; then this shard's block. */
static void make_grid(const pv_args *a, job *jb)
{
    pv_err err = {0};
    const pv_ground_case *gc = &jb->gc;
    const double *qlist;
    size_t nq = pv_get_list(a, "q", &qlist);
    if (nq) {
        jb->qs = pv_tool_alloc(&tool, nq, sizeof *jb->qs);
        memcpy(jb->qs, qlist, nq * sizeof *jb->qs);
    } else {
        pv_qgrid grid = {0};
        double T = pv_get_double(a, "window");
        if (T == 0) T = jb->res.window;
        if (pv_is_set(a, "fmax")) {
            if (pv_qgrid_default(gc->V, T, pv_get_double(a, "fmax"), &grid, &err)) pv_tool_die(&tool, &err);
        } else { /* tol's q extent, on an FFT-friendly even count */
            grid.dq = 2 * M_PI / (gc->V * T);
            double need = 2 * jb->res.qmax / grid.dq;
            if (!(need <= (double)PV_NQ_MAX))
                pv_tool_fail(&tool, PV_ERR_USAGE, "window=%g s and |q| < %g 1/m need %.3g q samples, more "
                             "than the %ld allowed: shorten window or raise tol", T, jb->res.qmax, need,
                             (long)PV_NQ_MAX);
            grid.nq = pv_smooth_even((size_t)ceil(need));
        }
        if (pv_get_int(a, "nq") > 0) grid.nq = (size_t)pv_get_int(a, "nq");
        pv_args_resolve((pv_args *)a, "window", T);
        pv_args_resolve((pv_args *)a, "nq", (double)grid.nq);
        nq = grid.nq;
        jb->dq = grid.dq;
        /* a real signal: H(-q) = conj H(q), so the q > 0 half says everything
         * (an odd grid would hold q = 0, refused below for f0 = 0) */
        jb->half = pv_get_choice(a, "symmetry") == 0 && gc->Omega == 0 && !jb->raw && !jb->fixed_freq &&
                   nq % 2 == 0;
        size_t first = jb->half ? nq / 2 : 0;
        if (jb->half) nq /= 2;
        jb->qs = pv_tool_alloc(&tool, nq, sizeof *jb->qs);
        for (size_t i = 0; i < nq; i++) jb->qs[i] = pv_qgrid_at(&grid, first + i);
    }
    jb->nq = nq;
    /* w = 0 is a regular static point unless k = |(q, p)| = 0 as well */
    int p_zero = !jb->raw;
    for (size_t j = 0; jb->raw && j < jb->np; j++) p_zero |= jb->praw[j] == 0.0;
    for (size_t i = 0; i < nq; i++) {
        double w = jb->fixed_freq ? jb->freq_w : gc->Omega + jb->qs[i] * gc->V;
        if (w == 0.0 && jb->qs[i] == 0.0 && p_zero)
            pv_tool_fail(&tool, PV_ERR_USAGE,
                         "q[%zu] = 0 with w = 0: the static %s load is singular there; use a grid "
                         "that avoids q = 0", i, jb->raw ? "point" : "line");
    }
    jb->shards = (size_t)pv_get_int(a, "shards");
    jb->shard = (size_t)pv_get_int(a, "shard");
    if (jb->shard >= jb->shards)
        pv_tool_fail(&tool, PV_ERR_USAGE, "shard=%zu must be below shards=%zu", jb->shard, jb->shards);
    if (jb->shards > nq)
        pv_tool_fail(&tool, PV_ERR_USAGE, "shards=%zu exceeds the %zu q samples", jb->shards, nq);
    jb->q_lo = nq * jb->shard / jb->shards;
    jb->q_hi = nq * (jb->shard + 1) / jb->shards;
}

/* Receiver names, "y<y>:z<z>", as one block of strings. */
static void set_receiver_axis(pv_frame *f, int axis, const pv_ground_case *gc)
{
    char **names = pv_tool_alloc(&tool, gc->nr, sizeof *names);
    char *buf = pv_tool_alloc(&tool, gc->nr, PV_RECEIVER_NAME_MAX);
    for (size_t r = 0; r < gc->nr; r++) {
        names[r] = buf + PV_RECEIVER_NAME_MAX * r;
        pv_receiver_name(names[r], gc->rc[r].y, gc->rc[r].z);
    }
    pv_frame_set_axis_labels(f, axis, "receiver", gc->nr, (const char *const *)names);
    free(names);
    free(buf);
}

static void write_frame(pv_writer *wr, pv_frame *f)
{
    pv_err err = {0};
    if (pv_write(wr, f, &err)) pv_tool_die(&tool, &err);
    pv_frame_free(f);
}

/* raw=y: one kernel frame of G(q, p, z) per q. */
static void write_raw(pv_writer *wr, const job *jb, const work *wk, size_t iq, size_t len)
{
    pv_err err = {0};
    pv_frame f;
    if (pv_frame_init(&f, PV_KIND_KERNEL, PV_C128, len, &err)) pv_tool_die(&tool, &err);
    memcpy(f.data, wk->R, len * sizeof(double complex));
    pv_frame_set_axis_labels(&f, 1, "component", 16, comp16);
    pv_frame_set_axis_coords(&f, 2, "p", jb->np, jb->praw, "1/m");
    pv_frame_set_axis_coords(&f, 3, "z", jb->nz, jb->zraw, "m");
    set_hyd_axis(&f, 4, &jb->gc);
    put_common(&f, jb, wk->q, iq);
    pv_meta_set(&f.meta, PV_KEY_UNITS, "u: m per Pa of traction (m per m of w_z / Pa of p_f for h); pf: Pa per Pa");
    write_frame(wr, &f);
}

/* Projected: the compliance frame, then the receivers frame, of one q. */
static void write_ground(pv_writer *wr, const job *jb, const work *wk, size_t iq, size_t lenC,
                         size_t lenR)
{
    pv_err err = {0};
    const pv_ground_case *gc = &jb->gc;
    pv_frame f;
    if (pv_frame_init(&f, PV_KIND_GROUND, PV_C128, lenC, &err)) pv_tool_die(&tool, &err);
    memcpy(f.data, wk->C, lenC * sizeof(double complex));
    set_mode_axis(&f, 1, "input", gc->proj.M);
    set_mode_axis(&f, 2, "output", gc->proj.M);
    set_hyd_axis(&f, 3, gc);
    put_common(&f, jb, wk->q, iq);
    pv_meta_set(&f.meta, PV_KEY_PART, "compliance");
    pv_meta_set(&f.meta, "quadrature.nodes", "%zu", wk->st.nodes);
    if (wk->st.table_intervals || wk->st.table_evals) /* what the kernel table did at this q */
        pv_meta_set(&f.meta, "kernel.table", "%zu intervals, %zu exact evaluations", wk->st.table_intervals,
                    wk->st.table_evals);
    pv_meta_set(&f.meta, PV_KEY_UNITS, "m^2 per Pa: int u_i psi_m' dy per unit modal traction");
    write_frame(wr, &f);
    if (pv_frame_init(&f, PV_KIND_GROUND, PV_C128, lenR ? lenR : 1, &err)) pv_tool_die(&tool, &err);
    if (lenR) {
        static const char *const comp4[4] = {"ux", "uy", "uz", "pf"};
        memcpy(f.data, wk->R, lenR * sizeof(double complex));
        set_mode_axis(&f, 1, "input", gc->proj.M);
        pv_frame_set_axis_labels(&f, 2, "component", 4, comp4);
        set_receiver_axis(&f, 3, gc);
        set_hyd_axis(&f, 4, gc);
    } else {
        pv_frame_set_axis(&f, 1, "none", 1, 0, 1, "");
    }
    put_common(&f, jb, wk->q, iq);
    pv_meta_set(&f.meta, PV_KEY_PART, "receivers");
    pv_meta_set(&f.meta, PV_KEY_UNITS, "u: m per Pa, pf: Pa per Pa of modal traction");
    write_frame(wr, &f);
}

/* Runs nb workers on the q values from base, worker 0 on this thread; a
 * thread that cannot start is an error. */
static void run_block(work *wk, pthread_t *th, int nb, int nth, const job *jb, size_t base)
{
    int started = 0, ec = 0;
    for (int t = 0; t < nb; t++) wk[t].q = jb->qs[base + t];
    for (int t = 1; t < nb && !ec; t++)
        if ((ec = pthread_create(&th[t], NULL, run_one, &wk[t])) == 0) started = t;
    if (!ec) run_one(&wk[0]);
    for (int t = 1; t <= started; t++) pthread_join(th[t], NULL);
    if (ec)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "cannot start worker thread %d of threads=%d: %s "
                     "(lower threads=)", started + 1, nth, strerror(ec));
    for (int t = 0; t < nb; t++)
        if (wk[t].rc) pv_tool_die(&tool, &wk[t].err);
}

/* Largest |x - ref| and |ref| of n entries, accumulated into *d, *m. */
static void max_diff(const double complex *x, const double complex *ref, size_t n, double *d, double *m)
{
    for (size_t i = 0; i < n; i++) {
        *d = fmax(*d, cabs(x[i] - ref[i]));
        *m = fmax(*m, cabs(ref[i]));
    }
}

/* error.quadrature: three q of the whole grid (its ends and middle, the same
 * for every shard) at the next quadrature level; the largest difference of
 * the compliance, and of each receiver's functions, relative to its largest
 * entry over the three q (at the grid's ends a far receiver's functions are
 * exponentially small: relative to themselves their round-off would read as
 * an error of order one). Level 4, the finest, is not estimated (-1). */
static double estimate_quadrature(const job *jb, size_t lenC, size_t lenR)
{
    const pv_ground_case *gc = &jb->gc;
    if (gc->proj.accuracy >= 4) return -1;
    pv_ground_case fine = *gc;
    fine.proj.accuracy = gc->proj.accuracy + 1;
    double complex *C = pv_tool_alloc(&tool, 2 * lenC, sizeof *C), *R = pv_tool_alloc(&tool, 2 * lenR + 1, sizeof *R);
    size_t pick[3] = {0, jb->nq / 2, jb->nq - 1}, per = 4 * pv_proj_size(gc->proj.M), nrc = lenR / per;
    double *d = pv_tool_alloc(&tool, 2 * (nrc + 1), sizeof *d), *m = d + nrc + 1; /* [0]: the compliance */
    for (int i = 0; i < 3; i++) {
        if (i > 0 && pick[i] == pick[i - 1]) continue;
        pv_err err = {0};
        double q = jb->qs[pick[i]];
        if (pv_ground_at(gc, q, C, R, NULL, &err) || pv_ground_at(&fine, q, C + lenC, R + lenR, NULL, &err))
            pv_tool_die(&tool, &err);
        max_diff(C, C + lenC, lenC, &d[0], &m[0]);
        for (size_t r = 0; r < nrc; r++) /* per receiver and case */
            max_diff(R + r * per, R + lenR + r * per, per, &d[r + 1], &m[r + 1]);
    }
    double worst = 0;
    for (size_t r = 0; r <= nrc; r++)
        if (m[r] > 0) worst = fmax(worst, d[r] / m[r]);
    free(d);
    free(C);
    free(R);
    return worst;
}

/* Computes this shard's q block, nth at a time, writing each q's frames in order. */
static void run(const pv_args *a, const job *jb)
{
    pv_err err = {0};
    size_t lenC = jb->raw ? 0 : pv_ground_compliance_len(&jb->gc);
    size_t lenR = jb->raw ? 16 * jb->np * jb->nz * (size_t)jb->gc.nhyd : pv_ground_receivers_len(&jb->gc);
    size_t nblock = jb->q_hi - jb->q_lo;
    int nth = (int)pv_get_int(a, "threads");
    if ((size_t)nth > nblock) nth = nblock ? (int)nblock : 1; /* idle threads buy nothing */
    check_address_space(nth, lenC, lenR);
    ((job *)jb)->quad_err = jb->raw ? -1 : estimate_quadrature(jb, lenC, lenR);
    work *wk = pv_tool_alloc(&tool, (size_t)nth, sizeof *wk);
    for (int t = 0; t < nth; t++) {
        wk[t].jb = jb;
        wk[t].C = lenC ? pv_tool_alloc(&tool, lenC, sizeof(double complex)) : NULL;
        wk[t].R = lenR ? pv_tool_alloc(&tool, lenR, sizeof(double complex)) : NULL;
    }
    pthread_t *th = pv_tool_alloc(&tool, (size_t)nth, sizeof *th);
    pv_tool_refuse_terminal_output(&tool);
    pv_writer *wr = pv_writer_new(stdout, "<stdout>", (int)pv_get_int(a, "compress"));
    if (!wr) pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    int verbose = pv_get_bool(a, "verbose") ? 1 : 0;
    for (size_t base = jb->q_lo; base < jb->q_hi; base += (size_t)nth) {
        int nb = (int)((jb->q_hi - base) < (size_t)nth ? jb->q_hi - base : (size_t)nth);
        run_block(wk, th, nb, nth, jb, base);
        for (int t = 0; t < nb; t++) {
            if (jb->raw) write_raw(wr, jb, &wk[t], base + t, lenR);
            else write_ground(wr, jb, &wk[t], base + t, lenC, lenR);
            pv_tool_progress(&tool, verbose, base + t - jb->q_lo + 1, nblock);
        }
    }
    if (pv_writer_close(wr, &err)) pv_tool_die(&tool, &err);
    for (int t = 0; t < nth; t++) {
        free(wk[t].C);
        free(wk[t].R);
    }
    free(wk);
    free(th);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_blas_single_thread();
    job jb;
    memset(&jb, 0, sizeof jb);
    parse_case(a, &jb);
    pv_receiver *rc = parse_receivers(a, &jb.gc.nr);
    jb.gc.rc = rc;
    check_sizes(&jb);
    make_grid(a, &jb);
    run(a, &jb);
    free(jb.qs);
    free(rc);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
