/* pvload: a train's axle loads on the per-axle transfer functions: coupled
 * frames (one per q) in, loaded frames (one per q, harmonic axis) out. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "casecheck.h"
#include "casemeta.h"
#include "chainframe.h"
#include "chainkeys.h"
#include "limits.h"
#include "qstream.h"
#include "tool.h"
#include "train.h"

#define MAX_INPUTS 16

static const pv_param params[] = {
    {"train", PV_P_FILE, "paper5", PV_U_NONE, 1, 0, PV_TRAIN_PRESETS, "preset or a train file (docs/TRAINS.md)"},
    {"force", PV_P_DOUBLE, "", PV_U_FORCE, 0, PV_AXLE_LOAD_MAX, NULL,
     "set every axle load to this (default: the train's)"},
    {"amp", PV_P_LIST, "1", PV_U_NONE, -1e6, 1e6, NULL,
     "amplitude of each input's harmonic, relative to the axle loads"},
    {"phase", PV_P_LIST, "0", PV_U_NONE, -1e6, 1e6, NULL,
     "phase of each harmonic, degrees: force amp F cos(Omega t - phase)"},
    {"forces", PV_P_FILE, "", PV_U_NONE, 1, 0, NULL,
     "pvrough's frame: each axle's complex dynamic force per case instead of its static load"},
    {"speed", PV_P_DOUBLE, "", PV_U_SPEED, PV_SPEED_MIN, PV_SPEED_MAX, NULL,
     "check: must equal the streams' load.speed"},
    {"hydraulic", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "hydraulic cases to keep (default: those of the first input)"},
    {"print", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "print the train as a train file and exit"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the frames (0: store)"},
};

static const pv_tool tool = {
    .name = "pvload",
    .purpose = "multiply per-axle transfer functions by a train's axle sum (one input per load harmonic)",
    .synopsis = "pvload [key=value ...] [coupled.pv ...] > loaded.pv",
    .details =
        "Reads coupled frames (one per q; H(q) per unit axle load) from each input in\n"
        "lockstep, one q at a time, and writes loaded frames: L_h(q) = A_h S(q) H_h(q),\n"
        "S(q) = sum_k F_k exp(-i q x_k) with x_k = -position_k <= 0, A_h = amp_h exp(i phase_h).\n"
        "Each input is one harmonic at its own load.omega; all must share the q grid,\n"
        "load.speed, receivers, components and the hydraulic cases kept. The train\n"
        "file format and the presets' sources are in docs/TRAINS.md; print=y shows a\n"
        "train as a file. forces=FILE (pvrough's frame at the input's load.omega): the\n"
        "axles carry those complex forces (per m of roughness), S_h(q) = sum_k F_kh\n"
        "exp(i q pos_k) per hydraulic case; one input, amp=1, phase=0.",
    .example = "pvkernel speed=250km/h | pvcouple | pvload train=paper5 | pvifft > hist.pv\n"
               "    pvload train=ice3 amp=1,0.1 phase=0,90 static.pv f20.pv > loaded.pv\n"
               "    pvload train=thalys print=y",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = MAX_INPUTS,
    .reads_frames = 0, /* checked below: print=y reads nothing */
};

static const char *const in_axes[] = {"component", "receiver", "hydraulic", NULL};

/* forces=: pvrough's complex axle forces, per hydraulic case (NULL: the static loads). */
typedef struct {
    size_t n, nh;
    char **hyd;
    double complex *F; /* n x nh */
    double omega, V;
    char what[300];    /* "forces=FILE" */
    pv_frame f;        /* pvrough's frame, kept for its case (payload read into F) */
} dynamic_forces;

typedef struct {
    const char *name;
    FILE *fp;
    pv_reader *rd;
    pv_frame f;
    int have;
    double complex A;
    double omega;
    int hidx[PV_HYD_COUNT]; /* index on this input's hydraulic axis of each kept case */
    pv_qtrack track;
} input;

typedef struct {
    size_t nc, nr, nh;
    pv_axis comp, recv;
    const char *hyd[PV_HYD_COUNT];
    long qcount;
    int half; /* q.half=conj */
    double dq, V;
    char *ry, *rz; /* receivers.y, receivers.z of the first frame (owned) */
    long last_index;
} reference;

static double need_num(const pv_frame *f, const char *key, const char *what)
{
    double v;
    if (pv_meta_get_double(&f->meta, key, &v) != 0)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s lacks a numeric '%s'", what, key);
    return v;
}

static void check_speed(double V, const char *what)
{
    if (!(V >= PV_SPEED_MIN && V <= PV_SPEED_MAX))
        pv_tool_fail(&tool, PV_ERR_FORMAT,
                     "%s: speed %g m/s (%g km/h) is outside the range [%g, %g] m/s of every tool", what,
                     V, V * 3.6, PV_SPEED_MIN, PV_SPEED_MAX);
}

/* The kept hydraulic cases: asked for (hydraulic=), or all of the first input's axis ha. */
static size_t kept_cases(const char *hyd_arg, const pv_axis *ha, const char *what, const char *hyd[PV_HYD_COUNT])
{
    pv_err err = {0};
    pv_hydraulic hl[PV_HYD_COUNT];
    int nh = 0;
    if (hyd_arg) {
        if (pv_parse_hydraulic_list(hyd_arg, hl, &nh, &err))
            pv_tool_die(&tool, &err);
        for (int h = 0; h < nh; h++)
            hyd[h] = pv_hydraulic_name(hl[h]);
        return (size_t)nh;
    }
    if (ha->n > PV_HYD_COUNT)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: %zu hydraulic cases", what, ha->n);
    for (size_t h = 0; h < ha->n; h++) {
        int id = pv_hydraulic_from_name(ha->labels[h]);
        if (id < 0)
            pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: unknown hydraulic case '%s'", what, ha->labels[h]);
        hyd[nh++] = pv_hydraulic_name(id);
    }
    return (size_t)nh;
}

/* The first frame set fixes what every later frame must match. */
static void set_reference(reference *ref, input *in, const char *hyd_arg, const pv_args *a)
{
    char what[300];
    pv_err err = {0};
    pv_chain_axes ca;
    snprintf(what, sizeof what, "%s frame 0", in[0].name);
    if (pv_chain_axes_get(&in[0].f, in_axes, what, &ca, &err))
        pv_tool_die(&tool, &err);
    ref->comp = ca.ax[0];
    ref->recv = ca.ax[1];
    memset(&ca.ax[0], 0, sizeof ca.ax[0]);
    memset(&ca.ax[1], 0, sizeof ca.ax[1]);
    ref->nc = ref->comp.n;
    ref->nr = ref->recv.n;
    ref->nh = kept_cases(hyd_arg, &ca.ax[2], what, ref->hyd);
    pv_chain_axes_free(&ca);
    long qi;
    if (pv_meta_get_long(&in[0].f.meta, "q.count", &ref->qcount) || ref->qcount < 1)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s lacks a valid 'q.count'", what);
    if (pv_meta_get_long(&in[0].f.meta, "q.index", &qi))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s lacks 'q.index'", what);
    ref->dq = 0;
    pv_meta_get_double(&in[0].f.meta, "q.dq", &ref->dq);
    ref->half = pv_meta_get(&in[0].f.meta, PV_KEY_Q_HALF) != NULL;
    ref->V = need_num(&in[0].f, "load.speed", what);
    check_speed(ref->V, in[0].name);
    if (pv_is_set(a, "speed")) {
        double Vs = pv_get_double(a, "speed");
        if (!pv_same_number(Vs, ref->V, 1e-9))
            pv_tool_fail(&tool, PV_ERR_USAGE,
                         "speed=%g m/s (%g km/h) does not match the stream's load.speed = %g m/s "
                         "(%g km/h) in %s; the stream's speed is the one computed",
                         Vs, Vs * 3.6, ref->V, ref->V * 3.6, in[0].name);
    }
    const char *ry = pv_meta_get(&in[0].f.meta, "receivers.y");
    const char *rz = pv_meta_get(&in[0].f.meta, "receivers.z");
    ref->ry = pv_tool_strdup(&tool, ry ? ry : "");
    ref->rz = pv_tool_strdup(&tool, rz ? rz : "");
    ref->last_index = -1;
}

/* Checks one input's frame against the reference and finds its hydraulic cases. */
static void check_frame(const reference *ref, input *in, long frame_no, int first)
{
    char what[300];
    pv_err err = {0};
    snprintf(what, sizeof what, "%s frame %ld", in->name, frame_no);
    if (pv_frame_expect_kind(&in->f, PV_KIND_COUPLED, tool.name, &err) ||
        (in->f.dtype != PV_C128 &&
         pv_fail(&err, PV_ERR_FORMAT, "%s: coupled frames are complex128", what)))
        pv_tool_die(&tool, &err);
    pv_chain_axes ca;
    if (pv_chain_axes_get(&in->f, in_axes, what, &ca, &err))
        pv_tool_die(&tool, &err);
    if (!pv_axis_same_labels(&ca.ax[0], &ref->comp))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: components differ from the first input's", what);
    if (!pv_axis_same_labels(&ca.ax[1], &ref->recv))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: receivers differ from the first input's", what);
    for (size_t h = 0; h < ref->nh; h++) {
        int j = pv_axis_find_label(&ca.ax[2], ref->hyd[h]);
        if (j < 0) {
            char have[200];
            pv_axis_join(&ca.ax[2], have, sizeof have);
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no hydraulic case '%s' (it has: %s)", what,
                         ref->hyd[h], have);
        }
        if (!first && in->hidx[h] != j)
            pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: the hydraulic axis changed within the stream",
                         what);
        in->hidx[h] = j;
    }
    pv_chain_axes_free(&ca);
    double V = need_num(&in->f, "load.speed", what);
    if (!pv_same_number(V, ref->V, 1e-12))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: load.speed = %g m/s differs from %g m/s of %s",
                     what, V, ref->V, first ? "the first input" : "the first frame");
    double om = need_num(&in->f, "load.omega", what);
    if (first)
        in->omega = om;
    else if (!pv_same_number(om, in->omega, 1e-12) && !(om == 0 && in->omega == 0))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: load.omega changed within the stream", what);
    long qc;
    double dq = 0;
    int half = pv_meta_get(&in->f.meta, PV_KEY_Q_HALF) != NULL;
    if (half != ref->half)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s holds %s, the first input %s: not the same q grid; run "
                     "pvkernel symmetry=none for the constant load", what,
                     half ? "q > 0 only (q.half=conj)" : "every q", half ? "every q" : "q > 0 only (q.half=conj)");
    if (pv_meta_get_long(&in->f.meta, "q.count", &qc) || qc != ref->qcount)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: q.count differs (%ld, first input %ld): not the same q grid",
                     what, qc, ref->qcount);
    pv_meta_get_double(&in->f.meta, "q.dq", &dq);
    if (!(dq == ref->dq || pv_same_number(dq, ref->dq, 1e-12)))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: q.dq = %g differs from %g: not the same q grid",
                     what, dq, ref->dq);
    const char *ry = pv_meta_get(&in->f.meta, "receivers.y");
    const char *rz = pv_meta_get(&in->f.meta, "receivers.z");
    if (!ry || !rz || strcmp(ry, ref->ry) || strcmp(rz, ref->rz))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: receivers.y/receivers.z differ from the first input's",
                     what);
}

static int read_all(input *in, size_t nin, long frame_no)
{
    int ended = 0, got = 0;
    pv_err err = {0};
    for (size_t i = 0; i < nin; i++) {
        int rc = pv_read(in[i].rd, &in[i].f, &err);
        if (rc < 0)
            pv_tool_die(&tool, &err);
        in[i].have = rc;
        if (rc)
            got++;
        else
            ended++;
    }
    if (got && ended)
        for (size_t i = 0; i < nin; i++)
            if (!in[i].have)
                pv_tool_fail(&tool, PV_ERR_FORMAT,
                             "%s ended after %ld frames while other inputs go on: not the same q grid",
                             in[i].name, frame_no);
    return got > 0;
}

static void put_train_meta(pv_meta *m, const pv_train *t)
{
    pv_meta_set(m, "train.name", "%s", t->name);
    pv_meta_set(m, "train.source", "%s", t->source);
    pv_meta_set(m, "train.axles", "%zu", t->n);
    pv_meta_set(m, "train.length", "%.17g", pv_train_length(t));
    pv_meta_set(m, "train.total_load", "%.17g", pv_train_total_load(t));
    double *v = pv_tool_alloc(&tool, t->n, sizeof *v);
    for (size_t k = 0; k < t->n; k++)
        v[k] = t->ax[k].pos;
    pv_meta_put_list(m, "train.positions", v, t->n);
    for (size_t k = 0; k < t->n; k++)
        v[k] = t->ax[k].load;
    pv_meta_put_list(m, "train.loads", v, t->n);
    free(v);
}

/* The train, with force= applied; print=y prints it and ends the run. */
static void load_train(const pv_args *a, pv_train *train)
{
    pv_err err = {0};
    if (pv_train_get(pv_get_string(a, "train"), train, &err))
        pv_tool_die(&tool, &err);
    if (pv_is_set(a, "force")) {
        double F = pv_get_double(a, "force");
        if (!(F > 0))
            pv_tool_fail(&tool, PV_ERR_USAGE, "force=%g N: an axle load must be > 0", F);
        for (size_t k = 0; k < train->n; k++)
            train->ax[k].load = F;
    }
    if (pv_get_bool(a, "print")) {
        size_t need = pv_train_format(train, NULL, 0) + 1;
        char *buf = pv_tool_alloc(&tool, need, 1);
        pv_train_format(train, buf, need);
        fputs(buf, stdout);
        free(buf);
        pv_train_free(train);
        pv_tool_finish(&tool);
    }
}

/* One input per harmonic, each with its amplitude and phase; returns their number. */
static size_t open_inputs(const pv_args *a, int argc, input *in)
{
    size_t nin = pv_args_nfiles(a) ? pv_args_nfiles(a) : 1;
    if (pv_args_nfiles(a) == 0 && isatty(STDIN_FILENO) && argc == 1) {
        pv_usage(&tool, stderr); /* a bare call on a terminal: the help, as every tool */
        exit(PV_EXIT_USAGE);
    }
    if (pv_args_nfiles(a) == 0 && isatty(STDIN_FILENO))
        pv_tool_fail(&tool, PV_ERR_USAGE,
                     "standard input is a terminal; give coupled streams or pipe one (%s -h for help)",
                     tool.name);
    const double *amp, *phase;
    size_t namp = pv_get_list(a, "amp", &amp), nph = pv_get_list(a, "phase", &phase);
    if ((namp != nin || nph != nin) && !(nin == 1 && namp == 1 && nph == 1))
        pv_tool_fail(&tool, PV_ERR_USAGE,
                     "%zu input streams need %zu values in amp= and phase= (got %zu and %zu)", nin,
                     nin, namp, nph);
    int stdin_used = 0;
    for (size_t i = 0; i < nin; i++) {
        const char *path = pv_args_nfiles(a) ? pv_args_file(a, i) : NULL;
        in[i].fp = pv_tool_open_path(&tool, path, &in[i].name);
        if (in[i].fp == stdin && stdin_used++)
            pv_tool_fail(&tool, PV_ERR_USAGE, "standard input given twice");
        in[i].rd = pv_reader_new(in[i].fp, in[i].name);
        if (!in[i].rd)
            pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
        pv_qtrack_init(&in[i].track, in[i].name);
        double ph = phase[i] * M_PI / 180;
        in[i].A = amp[i] * (cos(ph) + I * sin(ph));
    }
    return nin;
}

/* What the harmonics' streams may hold otherwise than the first: their load
 * frequency and the cases kept by name (hydraulic=). */
static const char *const harmonic_differ[] = {PV_KEY_LOAD_OMEGA, PV_KEY_HYDRAULIC, NULL};

/* Checks that the inputs' frames of this step are one q of one grid; returns it. */
static double lockstep_q(reference *ref, input *in, size_t nin, long frame_no, double *om)
{
    pv_err err = {0};
    int first = frame_no == 0;
    long qi0 = -1;
    double q0 = 0;
    for (size_t i = 0; i < nin; i++) {
        check_frame(ref, &in[i], frame_no, first);
        char what[300];
        snprintf(what, sizeof what, "%s frame %ld", in[i].name, frame_no);
        if (first && i > 0 && pv_case_check(&in[0].f.meta, in[0].name, &in[i].f.meta, in[i].name, harmonic_differ,
                                            &err))
            pv_tool_die(&tool, &err); /* the harmonics of one train on one site */
        pv_qframe qf;
        if (pv_qtrack_add(&in[i].track, &in[i].f.meta, what, &qf, &err))
            pv_tool_die(&tool, &err);
        long qi = qf.index;
        double q = qf.q;
        if (i == 0) {
            if (qi <= ref->last_index)
                pv_tool_fail(&tool, PV_ERR_FORMAT,
                             "%s: q.index %ld after %ld: frames must come in increasing q.index", what,
                             qi, ref->last_index);
            qi0 = qi;
            q0 = q;
        } else if (qi != qi0 || !(q == q0 || pv_same_number(q, q0, 1e-12))) {
            pv_tool_fail(&tool, PV_ERR_FORMAT,
                         "%s: q.index %ld (q = %.10g) where %s has q.index %ld (q = %.10g): "
                         "not the same q grid", what, qi, q, in[0].name, qi0, q0);
        }
        om[i] = in[i].omega;
    }
    ref->last_index = qi0;
    return q0;
}

/* L_h(q) = A_h S(q) H_h(q) over the harmonics into out's payload. */
static void loaded_values(const reference *ref, const input *in, size_t nharm, const pv_train *train,
                          const dynamic_forces *dyn, const int *dyn_h, double q, double complex *o)
{
    size_t per = ref->nc * ref->nr;
    double complex S = pv_train_sum(train, q);
    for (size_t k = 0; k < nharm; k++) {
        const double complex *H = in[k].f.data;
        size_t nh_in = in[k].f.count / per;
        /* a constant load F cos(-phase) is a real signal: A real keeps
         * L(-q) = conj L(q), which a q.half=conj stream relies on */
        double complex A = in[k].omega == 0 ? creal(in[k].A) : in[k].A;
        for (size_t h = 0; h < ref->nh; h++) {
            size_t hs = (size_t)in[k].hidx[h];
            if (hs >= nh_in)
                pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: payload too short", in[k].name);
            if (dyn) { /* each axle's own complex force, for this case */
                S = 0;
                for (size_t i = 0; i < train->n; i++)
                    S += dyn->F[i + dyn->n * (size_t)dyn_h[h]] * cexp(I * q * train->ax[i].pos);
            }
            for (size_t e = 0; e < per; e++)
                o[e + per * (h + ref->nh * k)] = A * S * H[e + per * hs];
        }
    }
}

/* The harmonic axis h0, h1, ... and the harmonics' metadata. */
static void harmonic_meta(pv_frame *out, size_t nharm, const double *om, const pv_args *a)
{
    char **hn = pv_tool_alloc(&tool, nharm, sizeof *hn);
    char *hb = pv_tool_alloc(&tool, nharm, 24);
    for (size_t k = 0; k < nharm; k++) {
        hn[k] = hb + 24 * k;
        snprintf(hn[k], 24, "h%zu", k);
    }
    pv_frame_set_axis_labels(out, 4, "harmonic", nharm, (const char *const *)hn);
    free(hn);
    free(hb);
    const double *amp, *phase;
    pv_get_list(a, "amp", &amp);
    pv_get_list(a, "phase", &phase);
    pv_meta_put_list(&out->meta, PV_KEY_HARMONIC_OMEGA, om, nharm);
    pv_meta_put_list(&out->meta, "harmonic.amplitude", amp, nharm);
    pv_meta_put_list(&out->meta, "harmonic.phase", phase, nharm);
    pv_meta_set(&out->meta, "harmonic.convention",
                "force amplitude F_k amp cos(Omega t - phase), phase in degrees");
}

/* What of pvrough's frame the loaded stream carries on: its wheel, so that a
 * grid of load frequencies can check it has one vehicle. */
static const char *const forces_keys[] = {"rough.vehicle", "rough.vehicle.source", "rough.cross", NULL};

/* The loaded frame of this q, with the case, the harmonics and the train. */
static void loaded_frame(const reference *ref, input *in, size_t nharm, const pv_train *train,
                         const dynamic_forces *dyn, const int *dyn_h, double q, const double *om, const pv_args *a,
                         pv_frame *out)
{
    pv_err err = {0};
    if (pv_frame_init(out, PV_KIND_LOADED, PV_C128, ref->nc * ref->nr * ref->nh * nharm, &err))
        pv_tool_die(&tool, &err);
    loaded_values(ref, in, nharm, train, dyn, dyn_h, q, out->data);
    static const char *const drop[] = {PV_KEY_UNITS, NULL};
    if (pv_meta_copy_case(&out->meta, &in[0].f.meta, drop, 1))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    pv_frame_set_axis_labels(out, 1, "component", ref->nc, (const char *const *)ref->comp.labels);
    pv_frame_set_axis_labels(out, 2, "receiver", ref->nr, (const char *const *)ref->recv.labels);
    pv_frame_set_axis_labels(out, 3, "hydraulic", ref->nh, ref->hyd);
    char hyd[128] = "";
    for (size_t h = 0; h < ref->nh; h++) {
        strcat(hyd, h ? "," : "");
        strcat(hyd, ref->hyd[h]);
    }
    pv_meta_set(&out->meta, PV_KEY_HYDRAULIC, "%s", hyd);
    harmonic_meta(out, nharm, om, a);
    put_train_meta(&out->meta, train);
    if (dyn) {
        pv_meta_set(&out->meta, "load.dynamic", "pvrough's contact forces per m of roughness (forces=)");
        for (size_t i = 0; forces_keys[i]; i++) {
            const char *v = pv_meta_get(&dyn->f.meta, forces_keys[i]);
            if (v)
                pv_meta_set(&out->meta, forces_keys[i], "%s", v);
        }
        pv_meta_set(&out->meta, PV_KEY_UNITS, "m (displacements), Pa (pf) per 1/m of q, per m of roughness");
    } else {
        pv_meta_set(&out->meta, PV_KEY_UNITS, "m (displacements), Pa (pf) per 1/m of q");
    }
    pv_tool_history(&tool, out);
    pv_case_stamp(&out->meta);
}

/* forces=: reads pvrough's frame (axes quantity F_re/F_im/F_abs, axle, hydraulic). */
static void read_forces(const char *path, const pv_train *train, dynamic_forces *d)
{
    pv_err err = {0};
    snprintf(d->what, sizeof d->what, "forces=%s", path);
    const char *what = d->what;
    pv_tool_read_one_frame(&tool, path, what, &d->f);
    static const char *const ax[] = {"quantity", "axle", "hydraulic", NULL};
    pv_chain_axes ca;
    const char *meas = pv_meta_get(&d->f.meta, "stat.measure");
    if (d->f.kind != PV_KIND_STAT || d->f.dtype != PV_F64 || !meas || strcmp(meas, "forces"))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s is not pvrough's forces frame", what);
    if (pv_chain_axes_get(&d->f, ax, what, &ca, &err))
        pv_tool_die(&tool, &err);
    if (ca.ax[0].n != 3 || strcmp(ca.ax[0].labels[0], "F_re") || strcmp(ca.ax[0].labels[1], "F_im"))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: the quantity axis is not F_re, F_im, F_abs", what);
    if (ca.ax[1].n != train->n)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s holds %zu axles; the train %s has %zu", what, ca.ax[1].n, train->name,
                     train->n);
    double *pos = NULL;
    size_t np = 0;
    if (pv_meta_get_list(&d->f.meta, "train.positions", &pos, &np, &err) || np != train->n)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s lacks the train's %zu axle positions", what, train->n);
    for (size_t i = 0; i < np; i++)
        if (fabs(pos[i] - train->ax[i].pos) > 1e-9 * (1 + fabs(pos[i])))
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s: axle %zu at %g m, the train's at %g m: not this train's forces",
                         what, i, pos[i], train->ax[i].pos);
    free(pos);
    const char *tn = pv_meta_get(&d->f.meta, "train.name");
    if (!tn || strcmp(tn, train->name))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s are the forces of the train '%s', not of %s (its loads set the "
                     "contact spring)", what, tn ? tn : "(none)", train->name);
    if (pv_meta_get_double(&d->f.meta, PV_KEY_LOAD_OMEGA, &d->omega) ||
        pv_meta_get_double(&d->f.meta, PV_KEY_LOAD_SPEED, &d->V))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s lacks load.omega or load.speed", what);
    d->n = train->n;
    d->nh = ca.ax[2].n;
    d->hyd = pv_tool_alloc(&tool, d->nh, sizeof *d->hyd);
    d->F = pv_tool_alloc(&tool, d->n * d->nh, sizeof *d->F);
    const double *v = d->f.data;
    for (size_t h = 0; h < d->nh; h++) {
        d->hyd[h] = pv_tool_strdup(&tool, ca.ax[2].labels[h]);
        for (size_t i = 0; i < d->n; i++)
            d->F[i + d->n * h] = v[3 * (i + d->n * h)] + I * v[3 * (i + d->n * h) + 1];
    }
    pv_chain_axes_free(&ca);
}

/* What pvrough's frame may hold otherwise than the stream it is loaded on:
 * speed and frequency (checked to a tolerance), the cases (found by name),
 * the grid's size (pvrough drops it) and what pvrough adds. */
static const char *const forces_differ[] = {PV_KEY_LOAD_SPEED, PV_KEY_LOAD_OMEGA, PV_KEY_HYDRAULIC, "rough.", "stat.",
                                            "train.", NULL};

/* The forces= frame fits the stream: its speed, load frequency, cases and case. */
static void match_forces(const dynamic_forces *d, const reference *ref, const input *in, int *dyn_h)
{
    pv_err err = {0};
    if (!pv_same_number(d->V, ref->V, 1e-9) || !pv_same_number(d->omega, in[0].omega, 1e-9))
        pv_tool_fail(&tool, PV_ERR_USAGE, "forces= were computed at %g m/s and %g Hz; %s is at %g m/s and %g Hz",
                     d->V, d->omega / (2 * M_PI), in[0].name, ref->V, in[0].omega / (2 * M_PI));
    if (pv_case_check(&in[0].f.meta, in[0].name, &d->f.meta, d->what, forces_differ, &err))
        pv_tool_die(&tool, &err);
    for (size_t h = 0; h < ref->nh; h++) {
        dyn_h[h] = -1;
        for (size_t j = 0; j < d->nh; j++)
            if (!strcmp(d->hyd[j], ref->hyd[h]))
                dyn_h[h] = (int)j;
        if (dyn_h[h] < 0)
            pv_tool_fail(&tool, PV_ERR_USAGE, "forces= has no hydraulic case '%s'", ref->hyd[h]);
    }
}

/* Every input's q stream is whole (shards each whole) at its end. */
static void close_inputs(input *in, size_t nin)
{
    pv_err err = {0};
    for (size_t i = 0; i < nin; i++) {
        if (pv_qtrack_finish(&in[i].track, 0, &err))
            pv_tool_die(&tool, &err);
        pv_qtrack_free(&in[i].track);
        pv_reader_free(in[i].rd);
        if (in[i].fp != stdin)
            fclose(in[i].fp);
    }
}

/* forces=: pvrough's frame in place of the static loads (one input, no amp=, phase=, force=). */
static int open_forces(const pv_args *a, size_t nin, const pv_train *train, dynamic_forces *dyn)
{
    memset(dyn, 0, sizeof *dyn);
    if (!pv_is_set(a, "forces"))
        return 0;
    if (nin != 1 || pv_is_set(a, "amp") || pv_is_set(a, "phase") || pv_is_set(a, "force"))
        pv_tool_fail(&tool, PV_ERR_USAGE, "forces= takes one input and no amp=, phase= or force=");
    read_forces(pv_get_string(a, "forces"), train, dyn);
    return 1;
}

/* The first step's frames fix the reference. */
static void first_step(reference *ref, input *in, const pv_args *a)
{
    pv_err err = {0};
    if (pv_frame_expect_kind(&in[0].f, PV_KIND_COUPLED, tool.name, &err))
        pv_tool_die(&tool, &err);
    set_reference(ref, in, pv_is_set(a, "hydraulic") ? pv_get_string(a, "hydraulic") : NULL, a);
}

static void free_all(reference *ref, dynamic_forces *dyn, double *om)
{
    free(om);
    for (size_t h = 0; h < dyn->nh; h++)
        free(dyn->hyd[h]);
    free(dyn->hyd);
    free(dyn->F);
    pv_frame_free(&dyn->f);
    pv_axis_free(&ref->comp);
    pv_axis_free(&ref->recv);
    free(ref->ry);
    free(ref->rz);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_err err = {0};
    pv_train train;
    load_train(a, &train);
    input in[MAX_INPUTS];
    memset(in, 0, sizeof in);
    size_t nin = open_inputs(a, argc, in);
    pv_tool_refuse_terminal_output(&tool);
    pv_writer *wr = pv_writer_new(stdout, "<stdout>", (int)pv_get_int(a, "compress"));
    if (!wr)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    reference ref;
    memset(&ref, 0, sizeof ref);
    double *om = pv_tool_alloc(&tool, nin, sizeof *om);
    dynamic_forces dyn;
    int have_dyn = open_forces(a, nin, &train, &dyn), dyn_h[PV_HYD_COUNT];
    long frame_no = 0;
    for (; read_all(in, nin, frame_no); frame_no++) {
        if (frame_no == 0)
            first_step(&ref, in, a);
        double q = lockstep_q(&ref, in, nin, frame_no, om);
        if (frame_no == 0 && have_dyn) {
            if (ref.half)
                pv_tool_fail(&tool, PV_ERR_USAGE, "forces= needs a harmonic load's stream (every q), not a constant "
                             "load's q > 0 half");
            match_forces(&dyn, &ref, in, dyn_h);
        }
        pv_frame out;
        loaded_frame(&ref, in, nin, &train, have_dyn ? &dyn : NULL, dyn_h, q, om, a, &out);
        if (pv_write(wr, &out, &err))
            pv_tool_die(&tool, &err);
        pv_frame_free(&out);
        for (size_t i = 0; i < nin; i++)
            pv_frame_free(&in[i].f);
    }
    if (frame_no == 0)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: no frames (an empty stream)", in[0].name);
    close_inputs(in, nin);
    if (pv_writer_close(wr, &err))
        pv_tool_die(&tool, &err);
    free_all(&ref, &dyn, om);
    pv_train_free(&train);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
