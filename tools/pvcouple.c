/* pvcouple: solves the track on the embankment on the ground for each q and
 * each hydraulic case of a pvkernel stream; writes the transfer functions per
 * unit axle load at the receivers, the rail and the embankment top. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "blas.h"
#include "casemeta.h"
#include "chainkeys.h"
#include "couple.h"
#include "qstream.h"
#include "tool.h"

static const pv_param params[] = {
    {"embankment", PV_P_CHOICE, "paper", PV_U_NONE, 1, 0, "paper|paper-stiff",
     "Table 3 as printed (mu_e = 5.4 MPa) or read as 54 MPa (stiffer than the ground)"},
    {"mu_e", PV_P_DOUBLE, "", PV_U_STRESS, 1e-3, 1e13, NULL, "embankment shear modulus (preset)"},
    {"nu_e", PV_P_DOUBLE, "0.3", PV_U_NONE, -0.999, 0.4999, NULL, "embankment Poisson's ratio"},
    {"rho_e", PV_P_DOUBLE, "1800", PV_U_DENSITY, 1e-3, 1e5, NULL, "embankment density"},
    {"delta_e", PV_P_DOUBLE, "0.03", PV_U_NONE, 0, 0.4999, NULL, "embankment hysteretic damping ratio"},
    {"d", PV_P_DOUBLE, "0.5", PV_U_LENGTH, 1e-9, 1e3, NULL, "embankment height"},
    {"ae", PV_P_DOUBLE, "", PV_U_LENGTH, 1e-3, 1e4, NULL, "embankment half-width (must match the kernel's)"},
    {"modes", PV_P_INT, "", PV_U_NONE, 1, 1024, NULL, "modes used (default: all the kernel's)"},
    {"track", PV_P_CHOICE, "full", PV_U_NONE, 1, 0, "full|none|strip",
     "rails and sleepers; none: wheel loads on the rail strips; strip: axle load on |y| < strip_b"},
    {"sleeper", PV_P_CHOICE, "mortar", PV_U_NONE, 1, 0, "weak|literal|mortar",
     "mortar: plate and rigid rail feet tied to the top by edge-singular contact tractions (fast in modes); "
     "weak: plate on the modes, Galerkin (~M^-0.6); literal: the paper's (58)"},
    {"strip_b", PV_P_DOUBLE, "0.75", PV_U_LENGTH, 1e-6, 1e4, NULL, "track=strip: half-width of the loaded strip"},
    {"c", PV_P_DOUBLE, "0.15", PV_U_LENGTH, 1e-6, 10, NULL, "rail-sleeper contact width, the rail foot (not in the paper)"},
    {"A_R", PV_P_DOUBLE, "76.87cm^2", PV_U_AREA, 1e-9, 1, NULL, "rail cross-section"},
    {"E_R", PV_P_DOUBLE, "210GPa", PV_U_STRESS, 1, 1e13, NULL, "rail Young's modulus"},
    {"rho_R", PV_P_DOUBLE, "7850", PV_U_DENSITY, 1e-3, 1e5, NULL, "rail density"},
    {"I_yR", PV_P_DOUBLE, "3055cm^4", PV_U_INERTIA, 1e-15, 1, NULL, "rail second moment, vertical bending"},
    {"I_zR", PV_P_DOUBLE, "516.4cm^4", PV_U_INERTIA, 1e-15, 1, NULL, "rail second moment, lateral bending"},
    {"b_R", PV_P_DOUBLE, "0.75", PV_U_LENGTH, 1e-6, 100, NULL, "half distance between the rails"},
    {"E_Sk", PV_P_DOUBLE, "38450MPa", PV_U_STRESS, 1, 1e13, NULL, "sleeper Young's modulus across the track"},
    {"rho_S", PV_P_DOUBLE, "635", PV_U_DENSITY, 1e-3, 1e5, NULL, "sleeper density"},
    {"b_s", PV_P_DOUBLE, "1.26", PV_U_LENGTH, 1e-6, 100, NULL, "sleeper half-length"},
    {"h_s", PV_P_DOUBLE, "0.233", PV_U_LENGTH, 1e-6, 10, NULL, "sleeper height"},
    {"check", PV_P_BOOL, "y", PV_U_NONE, 1, 0, NULL,
     "also solve with half the modes (components ux.half .. pf.half): pvifft's error.modes"},
    {"extrapolate", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL,
     "Richardson in 1/M: write 2 x(M) - x(M/2), and the .half components likewise from M/2 and M/4"},
    {"threads", PV_P_INT, "2", PV_U_NONE, 1, 64, NULL, "worker threads over q (each with its own plans)"},
    {"rcond_warn", PV_P_DOUBLE, "1e-13", PV_U_NONE, 0, 1, NULL, "warn when the system's condition estimate falls below"},
    {"verbose", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "progress on stderr even when it is not a terminal"},
};

static const pv_tool tool = {
    .name = "pvcouple",
    .purpose = "track-embankment-ground coupling per q and hydraulic case",
    .synopsis = "pvcouple [key=value ...] [ground.pv] > coupled.pv",
    .details =
        "Reads the ground frames of pvkernel (compliance and receivers for each q), solves\n"
        "the elastic embankment (modal layer stiffness), the track on its top and the\n"
        "ground under its base together, and writes one 'coupled' frame per q: ux, uy,\n"
        "uz, pf per unit axle load (1 N) at pvkernel's receivers, at the rail ('rail': its\n"
        "vertical displacement) and at the embankment top on the centre line ('top').\n"
        "The default sleeper=mortar gives the sleeper plate and the rail feet their own\n"
        "unknowns, tied to the top by contact tractions with the edge singularity\n"
        "(docs/THEORY.md 6.4): with 32 modes the rail and the centre line are\n"
        "within 0.3% of their converged values, against 2-8% with sleeper=weak.",
    .example = "pvkernel modes=16 nq=256 | pvcouple track=full | pvinfo brief=y",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 1,
    .reads_frames = 1,
};

static int read_pair(pv_reader *r, pv_frame *fc, pv_frame *fr, pv_err *err)
{
    int got = pv_read(r, fc, err);
    if (got <= 0) return got;
    if (pv_frame_expect_kind(fc, PV_KIND_GROUND, tool.name, err)) return -1;
    const char *p = pv_meta_get(&fc->meta, "part");
    if (!p || strcmp(p, "compliance") != 0)
        return pv_fail(err, PV_ERR_FORMAT, "frame %llu: expected a ground frame with part=compliance",
                       (unsigned long long)pv_reader_frames(r) - 1);
    got = pv_read(r, fr, err);
    if (got < 0) return -1;
    if (got == 0) return pv_fail(err, PV_ERR_FORMAT, "stream ends after a compliance frame: its receivers frame is missing");
    if (pv_frame_expect_kind(fr, PV_KIND_GROUND, tool.name, err)) return -1;
    p = pv_meta_get(&fr->meta, "part");
    if (!p || strcmp(p, "receivers") != 0)
        return pv_fail(err, PV_ERR_FORMAT, "frame %llu: expected part=receivers after a compliance frame",
                       (unsigned long long)pv_reader_frames(r) - 1);
    long ia, ib;
    if (pv_meta_get_long(&fc->meta, "q.index", &ia) || pv_meta_get_long(&fr->meta, "q.index", &ib) || ia != ib)
        return pv_fail(err, PV_ERR_FORMAT, "compliance and receivers frames of different q (q.index)");
    return 1;
}

static void copy_case_meta(pv_meta *dst, const pv_meta *src)
{
    static const char *const skip[] = {"part", "units", "quadrature.nodes", PV_META_CASE_ID};
    for (size_t i = 0; i < src->n; i++) {
        const char *k = src->kv[i].key;
        int drop = pv_meta_is_axis_key(k);
        for (size_t s = 0; s < sizeof skip / sizeof skip[0]; s++) drop |= strcmp(k, skip[s]) == 0;
        if (drop) continue;
        if (pv_meta_is_history_key(k)) pv_meta_add(dst, k, "%s", src->kv[i].val);
        else pv_meta_set(dst, k, "%s", src->kv[i].val);
    }
}

/* The embankment and track from the parameters; a_e and the modes come from
 * the kernel stream's first frame. */
static void parse_embankment(const pv_args *a, pv_embankment *E)
{
    memset(E, 0, sizeof *E);
    double mu_e = pv_get_choice(a, "embankment") == 1 ? 54e6 : 5.4e6;
    if (pv_is_set(a, "mu_e")) mu_e = pv_get_double(a, "mu_e");
    double nu_e = pv_get_double(a, "nu_e");
    E->layer.mu = mu_e;
    E->layer.lambda = 2 * mu_e * nu_e / (1 - 2 * nu_e);
    E->layer.rho = pv_get_double(a, "rho_e");
    E->layer.delta = pv_get_double(a, "delta_e");
    E->layer.d = pv_get_double(a, "d");
    pv_track_paper(&E->track);
    E->track.kind = (pv_track_kind)pv_get_choice(a, "track");
    E->track.sleeper = (pv_sleeper_form)pv_get_choice(a, "sleeper");
    E->track.strip_b = pv_get_double(a, "strip_b");
    E->track.c = pv_get_double(a, "c");
    E->track.A_R = pv_get_double(a, "A_R");
    E->track.E_R = pv_get_double(a, "E_R");
    E->track.rho_R = pv_get_double(a, "rho_R");
    E->track.I_yR = pv_get_double(a, "I_yR");
    E->track.I_zR = pv_get_double(a, "I_zR");
    E->track.b_R = pv_get_double(a, "b_R");
    E->track.E_Sk = pv_get_double(a, "E_Sk");
    E->track.rho_S = pv_get_double(a, "rho_S");
    E->track.b_s = pv_get_double(a, "b_s");
    E->track.h_s = pv_get_double(a, "h_s");
}

/* What stays the same over the stream: the case of its first frame, the
 * coupling plan, the work arrays, the writer. */
typedef struct {
    pv_embankment E;
    pv_ground_case gc0;
    pv_receiver *rc0;
    int Mk;
    size_t nr, nh;
    int Mc;    /* the half modes' solve (the check, the extrapolation); 0: none */
    int check; /* .half components written */
    int extra; /* Richardson in 1/M: x = 2 x(M) - x(M/2), and .half from M/2 and M/4 */
    int Mq;    /* the quarter modes' solve (extrapolated .half); 0: none */
    int nth;   /* workers */
    struct worker *wk;
    pv_writer *wr;
    double rwarn;
    int warned;
} stream;

/* One worker's plans (the solve, and with half the modes the check) and
 * buffers, and the q it solves: its two ground frames in, its coupled frame's
 * payload and diagnostics out. */
typedef struct worker {
    stream *S;
    pv_couple_plan *plan, *check, *quarter;
    double complex *ut, *ub, *Tg, *T;
    double complex *lo; /* extrapolation: a coarser solve's components (receivers x 4) */
    pv_frame fc, fr;
    pv_qframe qf;
    pv_frame fo;
    double fz[PV_HYD_COUNT], rcq[PV_HYD_COUNT];
} worker;

/* A plan for M modes of the stream's embankment (NULL for M = 0). */
static pv_couple_plan *plan_for(const stream *S, int M)
{
    pv_err err = {0};
    pv_embankment Ec = S->E;
    Ec.M = M;
    pv_couple_plan *p = M ? pv_couple_plan_new(&Ec, S->Mk, &err) : NULL;
    if (M && !p) pv_tool_die(&tool, &err);
    return p;
}

static void worker_init(worker *w, stream *S)
{
    memset(w, 0, sizeof *w);
    w->S = S;
    w->plan = plan_for(S, S->E.M);
    w->check = plan_for(S, S->Mc);
    w->quarter = plan_for(S, S->Mq);
    size_t n3 = 3 * (size_t)S->E.M, Nk = 3 * (size_t)S->Mk;
    w->ut = pv_tool_alloc(&tool, n3, sizeof *w->ut);
    w->ub = pv_tool_alloc(&tool, n3, sizeof *w->ub);
    w->Tg = pv_tool_alloc(&tool, Nk, sizeof *w->Tg);
    w->T = pv_tool_alloc(&tool, Nk, sizeof *w->T);
    if (S->extra) w->lo = pv_tool_alloc(&tool, 4 * (S->nr + 2), sizeof *w->lo);
}

static void worker_free(worker *w)
{
    pv_couple_plan_free(w->plan);
    pv_couple_plan_free(w->check);
    pv_couple_plan_free(w->quarter);
    free(w->lo);
    free(w->ut);
    free(w->ub);
    free(w->Tg);
    free(w->T);
}

/* The first frame fixes the case: the footprint, the modes and the plan. */
static void start_stream(stream *S, const pv_args *a, const pv_ground_case *gc, pv_receiver *rcs)
{
    S->gc0 = *gc;
    S->rc0 = rcs;
    S->Mk = gc->proj.M;
    S->nr = gc->nr;
    S->nh = (size_t)gc->nhyd;
    if (pv_is_set(a, "ae") && fabs(pv_get_double(a, "ae") - gc->proj.a) > 1e-12 * gc->proj.a)
        pv_tool_fail(&tool, PV_ERR_USAGE,
                     "ae=%g differs from the kernel stream's footprint half-width %g: rerun "
                     "pvkernel with ae=%g", pv_get_double(a, "ae"), gc->proj.a, pv_get_double(a, "ae"));
    S->E.a = gc->proj.a;
    S->E.M = pv_is_set(a, "modes") ? (int)pv_get_int(a, "modes") : S->Mk;
    if (S->E.M > S->Mk)
        pv_tool_fail(&tool, PV_ERR_USAGE, "modes=%d exceeds the kernel stream's %d modes", S->E.M, S->Mk);
    /* the mode check: the same solve on the first M/2 modes (M >= 4) */
    S->extra = pv_get_bool(a, "extrapolate");
    S->check = pv_get_bool(a, "check") && S->E.M / 2 >= 2;
    if (S->extra && S->E.M / (pv_get_bool(a, "check") ? 4 : 2) < 2)
        pv_tool_fail(&tool, PV_ERR_USAGE, "extrapolate=y with %d modes: needs M/%d >= 2 modes (modes >= %d%s)", S->E.M,
                     pv_get_bool(a, "check") ? 4 : 2, pv_get_bool(a, "check") ? 8 : 4,
                     pv_get_bool(a, "check") ? ", or check=n" : "");
    S->Mc = S->check || S->extra ? S->E.M / 2 : 0;
    S->Mq = S->check && S->extra ? S->E.M / 4 : 0;
    S->nth = (int)pv_get_int(a, "threads");
    S->wk = pv_tool_alloc(&tool, (size_t)S->nth, sizeof *S->wk);
    for (int t = 0; t < S->nth; t++) worker_init(&S->wk[t], S);
    pv_tool_refuse_terminal_output(&tool);
    S->wr = pv_writer_new(stdout, "<stdout>", 0);
    if (!S->wr) pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
}

/* A later frame repeats the first one's layout; its payloads have the sizes it implies. */
static void check_frames(const stream *S, const pv_ground_case *gc, const pv_frame *fc,
                         const pv_frame *fr, const char *what)
{
    if (gc->proj.M != S->Mk || gc->proj.a != S->gc0.proj.a || (size_t)gc->nhyd != S->nh ||
        gc->nr != S->nr || gc->V != S->gc0.V || gc->Omega != S->gc0.Omega)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: the kernel stream changes its case "
                     "(footprint, modes, hydraulic cases, receivers or load) midway", what);
    size_t Nk = 3 * (size_t)S->Mk;
    if (fc->dtype != PV_C128 || fc->count != S->nh * Nk * Nk)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "compliance frame holds %llu values, expected %zu",
                     (unsigned long long)fc->count, S->nh * Nk * Nk);
    if (S->nr && (fr->dtype != PV_C128 || fr->count != S->nh * S->nr * 4 * Nk))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "receivers frame holds %llu values, expected %zu",
                     (unsigned long long)fr->count, S->nh * S->nr * 4 * Nk);
}

/* One hydraulic case h of one q with a plan of M modes: ux uy uz pf at the
 * receivers, the rail and the top into out[r * stride + i] (the rail's and
 * the top's other components stay as they are: zero in a new frame). */
static void solve_case(worker *W, pv_couple_plan *plan, int M, double q, double w, const pv_frame *fc,
                       const pv_frame *fr, size_t h, double complex *out, size_t stride, pv_couple_out *co)
{
    const stream *S = W->S;
    pv_err err = {0};
    size_t Nk = 3 * (size_t)S->Mk, nr = S->nr;
    const double complex *C = fc->data, *R = fr->data;
    *co = (pv_couple_out){.u_top = W->ut, .u_bot = W->ub, .Tg = W->Tg};
    if (pv_couple_solve_plan(plan, q, w, C + h * Nk * Nk, co, &err)) pv_tool_die(&tool, &err);
    /* co.Tg uses the M-mode layout; spread into the kernel's Mk layout */
    memset(W->T, 0, Nk * sizeof *W->T);
    for (int c = 0; c < 3; c++)
        for (int m = 0; m < M; m++) W->T[(size_t)c * S->Mk + m] = W->Tg[(size_t)c * M + m];
    for (size_t r = 0; r < nr; r++)
        for (int i = 0; i < 4; i++) {
            double complex v = 0;
            const double complex *Rr = R + ((h * nr + r) * 4 + i) * Nk;
            for (size_t j = 0; j < Nk; j++) v += Rr[j] * W->T[j];
            out[r * stride + (size_t)i] = v;
        }
    /* rail: its vertical displacement (the mean of w_top, or of the plate for
     * sleeper=mortar, over its strip); top: the centre line y = 0 */
    out[nr * stride + 2] = co->w_rail;
    out[(nr + 1) * stride + 0] = co->top0[0];
    out[(nr + 1) * stride + 2] = co->top0[2];
}

/* Components per receiver: ux uy uz pf, and with the mode check the same
 * from the solve with half the modes (ux.half ... pf.half). */
static size_t ncomp(const stream *S) { return S->check ? 8 : 4; }

/* Richardson in 1/M: x = 2 x - lo over the receivers' four components at
 * out (stride) from a solve with half the modes in lo (stride 4). */
static void richardson(const stream *S, double complex *out, size_t stride, const double complex *lo)
{
    for (size_t r = 0; r < S->nr + 2; r++)
        for (int i = 0; i < 4; i++) out[r * stride + (size_t)i] = 2 * out[r * stride + (size_t)i] - lo[r * 4 + (size_t)i];
}

/* Solves every hydraulic case of the worker's q: the receivers, the rail and
 * the top into its frame's payload; the force reaching the ground and the
 * condition into fz, rcq. */
static void *solve_q(void *arg)
{
    worker *W = arg;
    const stream *S = W->S;
    double q = W->qf.q, w = W->qf.omega;
    double complex *out = W->fo.data;
    size_t nrec = S->nr + 2, nc = ncomp(S);
    for (size_t h = 0; h < S->nh; h++) {
        pv_couple_out co;
        double complex *oh = out + h * nrec * nc;
        solve_case(W, W->plan, S->E.M, q, w, &W->fc, &W->fr, h, oh, nc, &co);
        W->fz[h] = creal(co.Fz_ground);
        W->rcq[h] = co.rcond;
        if (S->extra) { /* the M/2 solve extrapolates M's, and M/4 M/2's */
            memset(W->lo, 0, 4 * nrec * sizeof *W->lo);
            solve_case(W, W->check, S->Mc, q, w, &W->fc, &W->fr, h, W->lo, 4, &co);
            if (S->check) {
                for (size_t r = 0; r < nrec; r++) memcpy(oh + r * nc + 4, W->lo + r * 4, 4 * sizeof *oh);
                richardson(S, oh, nc, W->lo);
                memset(W->lo, 0, 4 * nrec * sizeof *W->lo);
                solve_case(W, W->quarter, S->Mq, q, w, &W->fc, &W->fr, h, W->lo, 4, &co);
                richardson(S, oh + 4, nc, W->lo);
            } else
                richardson(S, oh, nc, W->lo);
        } else if (S->check) /* the .half components, beside */
            solve_case(W, W->check, S->Mc, q, w, &W->fc, &W->fr, h, oh + 4, nc, &co);
    }
    return NULL;
}

/* The receivers of the kernel stream, then the rail head (its strip centre)
 * and the embankment top, both at z = -d. */
static void put_receivers(const stream *S, pv_frame *fo)
{
    size_t nr = S->nr, nrec = nr + 2;
    double *ys = pv_tool_alloc(&tool, nrec, sizeof *ys), *zs = pv_tool_alloc(&tool, nrec, sizeof *zs);
    char **names = pv_tool_alloc(&tool, nrec, sizeof *names);
    char *buf = pv_tool_alloc(&tool, nrec, PV_RECEIVER_NAME_MAX);
    for (size_t r = 0; r < nr; r++) {
        ys[r] = S->rc0[r].y;
        zs[r] = S->rc0[r].z;
    }
    ys[nr] = S->E.track.kind == PV_TRACK_STRIP ? 0.0 : S->E.track.b_R;
    ys[nr + 1] = 0.0;
    zs[nr] = zs[nr + 1] = -S->E.layer.d;
    pv_meta_put_list(&fo->meta, PV_KEY_RECEIVERS_Y, ys, nrec);
    pv_meta_put_list(&fo->meta, PV_KEY_RECEIVERS_Z, zs, nrec);
    static const char *const comp8[8] = {"ux", "uy", "uz", "pf", "ux.half", "uy.half", "uz.half", "pf.half"};
    pv_frame_set_axis_labels(fo, 1, "component", ncomp(S), comp8);
    for (size_t r = 0; r < nrec; r++) {
        names[r] = buf + PV_RECEIVER_NAME_MAX * r;
        if (r < nr) pv_receiver_name(names[r], S->rc0[r].y, S->rc0[r].z);
        else snprintf(names[r], PV_RECEIVER_NAME_MAX, "%s", r == nr ? "rail" : "top");
    }
    pv_frame_set_axis_labels(fo, 2, "receiver", nrec, (const char *const *)names);
    free(names);
    free(buf);
    free(ys);
    free(zs);
}

/* The coupled frame's metadata: the kernel's case, the receivers, the
 * embankment and track, and the per-q diagnostics of the solve. */
static void put_meta(const stream *S, const pv_frame *fc, const double *fz, const double *rcq, pv_frame *fo)
{
    const pv_embankment *E = &S->E;
    copy_case_meta(&fo->meta, &fc->meta);
    put_receivers(S, fo);
    const char *hn[PV_HYD_COUNT];
    for (size_t h = 0; h < S->nh; h++) hn[h] = pv_hydraulic_name(S->gc0.hyd[h]);
    pv_frame_set_axis_labels(fo, 3, "hydraulic", S->nh, hn);
    pv_meta_set(&fo->meta, "embankment.mu", "%.17g", E->layer.mu);
    pv_meta_set(&fo->meta, "embankment.lambda", "%.17g", E->layer.lambda);
    pv_meta_set(&fo->meta, "embankment.rho", "%.17g", E->layer.rho);
    pv_meta_set(&fo->meta, "embankment.delta", "%.17g", E->layer.delta);
    pv_meta_set(&fo->meta, "embankment.d", "%.17g", E->layer.d);
    pv_meta_set(&fo->meta, "couple.modes", "%d", E->M);
    /* per hydraulic case: Re of the vertical force reaching the ground per
     * newton of axle load, and the condition estimate of the solve */
    pv_meta_put_list(&fo->meta, "couple.fz_ground", fz, S->nh);
    pv_meta_put_list(&fo->meta, "couple.rcond", rcq, S->nh);
    if (S->check) /* the .half components: pvifft's error.modes (docs/ACCURACY.md) */
        pv_meta_set(&fo->meta, PV_KEY_HALF_MODES, "%d", S->Mc);
    if (S->extra) /* x = 2 x(M) - x(M/2), the .half components 2 x(M/2) - x(M/4) */
        pv_meta_set(&fo->meta, "couple.extrapolate", "richardson");
    pv_meta_set(&fo->meta, "track", "%s", (const char *[]){"full", "none", "strip"}[E->track.kind]);
    pv_meta_set(&fo->meta, "track.sleeper", "%s", (const char *[]){"weak", "literal", "mortar"}[E->track.sleeper]);
    if (E->track.kind == PV_TRACK_FULL && E->track.sleeper == PV_SLEEPER_MORTAR) {
        int np, nrf;
        pv_mortar_sizes(&E->track, E->a, E->M, &np, &nrf);
        pv_meta_set(&fo->meta, "track.plate_n", "%d", np);
        pv_meta_set(&fo->meta, "track.rail_n", "%d", nrf);
        pv_meta_set(&fo->meta, "track.mortar_tail", "%s", (const char *[]){"ground", "none", "rigid"}[E->track.tail]);
    }
    pv_meta_set(&fo->meta, PV_KEY_UNITS, "m per N of axle load (pf: Pa per N)");
    pv_tool_history(&tool, fo);
    pv_case_stamp(&fo->meta);
}

/* One q's frames, checked, given to a worker (whose frames they become). */
static void take_q(stream *S, const pv_args *a, pv_frame *fc, pv_frame *fr, pv_qtrack *track, const char *what,
                   int t)
{
    pv_err err = {0};
    pv_qframe qf;
    if (pv_qtrack_add(track, &fc->meta, what, &qf, &err)) pv_tool_die(&tool, &err);
    if (pv_case_fingerprint(&fr->meta) != pv_case_fingerprint(&fc->meta))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: the receivers frame after it describes another case", what);
    pv_ground_case gc;
    pv_receiver *rcs;
    if (pv_meta_get_case(&fc->meta, &gc, &rcs, &err)) pv_tool_die(&tool, &err);
    if (!S->wk) start_stream(S, a, &gc, rcs);
    else free(rcs);
    check_frames(S, &gc, fc, fr, what);
    worker *W = &S->wk[t];
    W->fc = *fc;
    W->fr = *fr;
    W->qf = qf;
    if (pv_frame_init(&W->fo, PV_KIND_COUPLED, PV_C128, ncomp(S) * (S->nr + 2) * S->nh, &err))
        pv_tool_die(&tool, &err);
}

/* Solves the n q the workers hold, on threads, and writes them in order. */
static void solve_block(stream *S, int n)
{
    pv_err err = {0};
    pthread_t th[64];
    int started = 0, ec = 0;
    for (int t = 1; t < n && !ec; t++)
        if ((ec = pthread_create(&th[t], NULL, solve_q, &S->wk[t])) == 0) started = t;
    if (!ec) solve_q(&S->wk[0]);
    for (int t = 1; t <= started; t++) pthread_join(th[t], NULL);
    if (ec)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "cannot start worker thread %d of threads=%d: %s (lower threads=)",
                     started + 1, S->nth, strerror(ec));
    for (int t = 0; t < n; t++) {
        worker *W = &S->wk[t];
        for (size_t h = 0; h < S->nh; h++)
            if (W->rcq[h] < S->rwarn && !S->warned) {
                fprintf(stderr, "pvcouple: warning: coupling system poorly conditioned at q=%g "
                                "(rcond %.2g); results there may be inaccurate\n", W->qf.q, W->rcq[h]);
                S->warned = 1;
            }
        put_meta(S, &W->fc, W->fz, W->rcq, &W->fo);
        if (pv_write(S->wr, &W->fo, &err)) pv_tool_die(&tool, &err);
        pv_frame_free(&W->fo);
        pv_frame_free(&W->fc);
        pv_frame_free(&W->fr);
    }
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_blas_single_thread();
    pv_err err = {0};
    const char *inname;
    FILE *in = pv_tool_open_input(&tool, a, &inname);
    pv_reader *rd = pv_reader_new(in, inname);
    if (!rd) pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    pv_qtrack track;
    pv_qtrack_init(&track, inname);
    stream S;
    memset(&S, 0, sizeof S);
    parse_embankment(a, &S.E);
    S.rwarn = pv_get_double(a, "rcond_warn");
    int verbose = pv_get_bool(a, "verbose") ? 1 : 0;
    pv_frame fc, fr;
    int got, held = 0;
    while ((got = read_pair(rd, &fc, &fr, &err)) == 1) {
        char what[300];
        snprintf(what, sizeof what, "%s frame %llu", inname, (unsigned long long)pv_reader_frames(rd) - 2);
        take_q(&S, a, &fc, &fr, &track, what, held++);
        if (held == S.nth) {
            solve_block(&S, held);
            held = 0;
            pv_tool_progress(&tool, verbose, (size_t)track.frames, (size_t)track.count + 1);
        }
    }
    if (got < 0) pv_tool_die(&tool, &err);
    if (held) solve_block(&S, held);
    pv_tool_progress(&tool, verbose, (size_t)track.frames, (size_t)track.frames); /* (a shard ends below q.count) */
    if (!S.wk) pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: no ground frames in the stream", inname);
    if (pv_qtrack_finish(&track, 0, &err)) pv_tool_die(&tool, &err);
    pv_qtrack_free(&track);
    if (pv_writer_close(S.wr, &err)) pv_tool_die(&tool, &err);
    for (int t = 0; t < S.nth; t++) worker_free(&S.wk[t]);
    free(S.wk);
    free(S.rc0);
    pv_reader_free(rd);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
