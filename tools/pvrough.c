/* pvrough: the dynamic wheel-rail forces that a harmonic rail roughness
 * excites, from the track's moving receptances in a coupled stream
 * (docs/ROUGHNESS.md). One coupled stream (pvkernel f0 = Omega / 2 pi, the
 * whole q grid) in; one stat frame of the axles' contact forces per metre of
 * roughness amplitude out, for pvload forces=. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "casemeta.h"
#include "chainframe.h"
#include "chainkeys.h"
#include "limits.h"
#include "qstream.h"
#include "tool.h"
#include "train.h"
#include "wheelrail.h"

static const pv_param params[] = {
    {"train", PV_P_FILE, "paper5", PV_U_NONE, 1, 0, PV_TRAIN_PRESETS, "preset or train file (its axle positions)"},
    {"vehicle", PV_P_STRING, "auto", PV_U_NONE, 1, 0, "auto|custom",
     "the wheel's model: auto (the train preset's, docs/TRAINS.md) or custom (the keys below)"},
    {"unsprung", PV_P_DOUBLE, "1800", PV_U_NONE, 1, 1e5, NULL, "unsprung mass per axle, kg"},
    {"k1", PV_P_DOUBLE, "0", PV_U_NONE, 0, 1e10, NULL, "primary suspension stiffness per axle, N/m (0: none)"},
    {"c1", PV_P_DOUBLE, "0", PV_U_NONE, 0, 1e8, NULL, "primary suspension damping per axle, N s/m"},
    {"bogie", PV_P_DOUBLE, "0", PV_U_NONE, 0, 1e6, NULL,
     "the bogie's mass per axle above the primary suspension, kg (0: the suspension ends on a fixed point)"},
    {"contact", PV_P_DOUBLE, "0", PV_U_NONE, 0, 1e12, NULL,
     "contact stiffness per axle, N/m (0: Hertz, two wheels under the static axle load)"},
    {"load", PV_P_DOUBLE, "", PV_U_FORCE, PV_AXLE_LOAD_PHYSICAL, PV_AXLE_LOAD_MAX, NULL,
     "the static axle load of the Hertz spring (default: the train's mean; a unit-load train needs it)"},
    {"rigid", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "rigid contact (no Hertz spring)"},
    {"radius", PV_P_DOUBLE, "0.46", PV_U_LENGTH, 0.2, 1.0, NULL, "wheel radius, for the Hertz stiffness"},
    {"cross", PV_P_BOOL, "y", PV_U_NONE, 1, 0, NULL, "couple the axles through the track (n: each axle alone)"},
    {"receiver", PV_P_STRING, "rail", PV_U_NONE, 1, 0, NULL, "the receiver that is the rail under the wheels"},
    {"verbose", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "progress on stderr even when it is not a terminal"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the frame (0: store)"},
};

static const pv_tool tool = {
    .name = "pvrough",
    .purpose = "dynamic axle forces from a harmonic rail roughness, through the track's moving receptances",
    .synopsis = "pvrough [key=value ...] [coupled.pv] > forces.pv",
    .details =
        "Reads a coupled stream at one load frequency f0 = Omega / 2 pi (pvkernel f0=, the\n"
        "whole q grid) and forms the track's moving receptances between the train's\n"
        "axles from the rail's u_z: A_kl = (1/2pi) sum_n H(q_n) exp(-i q_n (pos_k - pos_l)) dq.\n"
        "With the wheel (unsprung mass, optionally the primary suspension and the bogie's\n"
        "share) and the Hertz contact it solves (A + (a_w + 1/k_H) I) F = r for a roughness\n"
        "r(x) = exp(-i Omega x / V) m, r_k = exp(i Omega pos_k / V) under axle k, per\n"
        "hydraulic case. Writes the forces (N per m of roughness, exp(-i Omega t)) as a\n"
        "stat frame: axes quantity (F_re, F_im, F_abs), axle, hydraulic; pvload forces=\n"
        "loads the track with them. Sign convention and the wheel model: docs/ROUGHNESS.md.",
    .example = "pvkernel speed=100km/h f0=20 window=15 | pvcouple > c20.pv; pvrough train=ice3 c20.pv > f20.pv\n"
               "    pvload train=ice3 forces=f20.pv c20.pv | pvifft kind=spectrum > s20.pv",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 1,
    .reads_frames = 1,
};

static const char *const in_axes[] = {"component", "receiver", "hydraulic", NULL};

typedef struct {
    long nq;
    double V, omega, dq;
    size_t nh;
    char **hyd;
    double *q;          /* nq */
    double complex *H;  /* nq x nh: the rail's u_z per unit axle load */
    pv_frame first;
} rail_line;

typedef struct {
    rail_line *L;
    const char *recv;
} taking;

/* The rail's receiver and u_z component of one frame's axes. */
static void rail_series(const pv_chain_axes *ca, const char *recv, const char *what, int *c, int *r)
{
    *c = pv_axis_find_label(&ca->ax[0], "uz");
    *r = pv_axis_find_label(&ca->ax[1], recv);
    if (*c < 0)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s has no component uz", what);
    if (*r < 0) {
        char have[300];
        pv_axis_join(&ca->ax[1], have, sizeof have);
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no receiver '%s' (it has: %s): name the rail with receiver=",
                     what, recv, have);
    }
}

/* The first frame fixes the line's speed, load frequency and cases. */
static void start_line(rail_line *L, pv_frame *f, const pv_chain_axes *ca, const pv_qframe *qf, double V, double om,
                       const char *what)
{
    L->nq = qf->count;
    L->V = V;
    L->omega = om;
    if (!(qf->dq > 0))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: the q grid is not uniform (no q.dq)", what);
    if (om == 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: load.omega = 0 (a constant load): the dynamic forces need "
                     "pvkernel f0 != 0", what);
    L->nh = ca->ax[2].n;
    L->hyd = pv_tool_alloc(&tool, L->nh, sizeof *L->hyd);
    for (size_t h = 0; h < L->nh; h++)
        L->hyd[h] = pv_tool_strdup(&tool, ca->ax[2].labels[h]);
    L->q = pv_tool_alloc(&tool, (size_t)L->nq, sizeof *L->q);
    L->H = pv_tool_alloc(&tool, (size_t)L->nq * L->nh, sizeof *L->H);
    L->first = *f; /* kept for its case metadata; the caller's frame is emptied */
    memset(f, 0, sizeof *f);
}

/* One q frame of the coupled stream (pv_q_stream_read has checked its kind and q). */
static int take_frame(pv_frame *f, const char *what, const pv_qframe *qf, void *ctx, pv_err *e)
{
    rail_line *L = ((taking *)ctx)->L;
    if (f->dtype != PV_C128)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: coupled frames are complex128", what);
    if (qf->half)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s holds q > 0 only (a constant load, f0 = 0): the dynamic forces "
                     "need a harmonic load f0 != 0", what);
    pv_chain_axes ca;
    if (pv_chain_axes_get(f, in_axes, what, &ca, e))
        pv_tool_die(&tool, e);
    int c, r;
    rail_series(&ca, ((taking *)ctx)->recv, what, &c, &r);
    double V, om;
    if (pv_meta_get_double(&f->meta, PV_KEY_LOAD_SPEED, &V) || pv_meta_get_double(&f->meta, PV_KEY_LOAD_OMEGA, &om))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s lacks load.speed or load.omega", what);
    if (pv_check_load(V, om, what, e))
        pv_tool_die(&tool, e);
    if (!L->q) {
        start_line(L, f, &ca, qf, V, om, what);
        f = &L->first;
    } else if (!pv_same_number(om, L->omega, 1e-12) || !pv_same_number(V, L->V, 1e-12) || ca.ax[2].n != L->nh) {
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: load.omega, load.speed or the hydraulic cases changed within the "
                     "stream", what);
    }
    const double complex *d = f->data;
    size_t nc = ca.ax[0].n, nr = ca.ax[1].n;
    for (size_t h = 0; h < L->nh; h++)
        L->H[(size_t)qf->index + (size_t)L->nq * h] = d[(size_t)c + nc * ((size_t)r + nr * h)];
    L->q[qf->index] = qf->q;
    pv_chain_axes_free(&ca);
    return 0;
}

/* The wheel: the train preset's (vehicle=auto) or the command line's. */
static void read_vehicle(const pv_args *a, pv_vehicle *veh, const char **vsource)
{
    *veh = (pv_vehicle){pv_get_double(a, "unsprung"), pv_get_double(a, "k1"), pv_get_double(a, "c1"),
                        pv_get_double(a, "bogie"), pv_get_double(a, "contact")};
    *vsource = "custom (the command line)";
    const char *vname = pv_get_string(a, "vehicle"), *train = pv_get_string(a, "train");
    int custom_keys = pv_is_set(a, "unsprung") || pv_is_set(a, "k1") || pv_is_set(a, "c1") || pv_is_set(a, "bogie");
    if (!strcmp(vname, "auto")) {
        pv_vehicle p;
        if (pv_vehicle_preset(train, &p, vsource) == 0) {
            if (custom_keys)
                pv_tool_fail(&tool, PV_ERR_USAGE, "unsprung=, k1=, c1=, bogie= change the wheel: give vehicle=custom "
                             "(the train %s has its own, docs/TRAINS.md)", train);
            p.kH = veh->kH;
            *veh = p;
        } else if (!custom_keys) {
            pv_tool_fail(&tool, PV_ERR_USAGE, "the train %s has no vehicle preset: give vehicle=custom with unsprung= "
                         "(and k1=, c1=, bogie=)", train);
        }
    } else if (strcmp(vname, "custom")) {
        pv_tool_fail(&tool, PV_ERR_USAGE, "vehicle=%s: auto or custom", vname);
    }
    if (veh->k1 == 0 && (veh->c1 > 0 || veh->bogie > 0))
        pv_tool_fail(&tool, PV_ERR_USAGE, "c1= and bogie= need a primary suspension k1= > 0");
    if (pv_get_bool(a, "rigid") && pv_is_set(a, "contact"))
        pv_tool_fail(&tool, PV_ERR_USAGE, "rigid=y and contact= contradict each other");
}

/* The contact spring: contact=, rigid, or Hertz under a physical static axle
 * load (load=, else the train's mean): k_H follows P^(1/3), so a unit-load
 * train (single: 1 N) would make it 53 times too soft at 152 kN. */
static void contact_stiffness(const pv_args *a, const pv_train *train, pv_vehicle *veh)
{
    if (pv_is_set(a, "load") && (pv_is_set(a, "contact") || pv_get_bool(a, "rigid")))
        pv_tool_fail(&tool, PV_ERR_USAGE, "load= sets the Hertz spring that contact= or rigid=y replaces: give one");
    if (pv_get_bool(a, "rigid")) {
        veh->kH = 0;
        return;
    }
    if (veh->kH > 0)
        return;
    double P = pv_is_set(a, "load") ? pv_get_double(a, "load") : pv_train_total_load(train) / (double)train->n;
    if (!(P >= PV_AXLE_LOAD_PHYSICAL))
        pv_tool_fail(&tool, PV_ERR_USAGE, "the train %s carries %g N per axle, a unit load: the Hertz contact "
                     "stiffness follows the static axle load; give load= (e.g. load=152kN), contact= (N/m) or "
                     "rigid=y", train->name, P);
    veh->kH = 2 * pv_hertz_stiffness(0.5 * P, pv_get_double(a, "radius")); /* two wheels, each under P/2 */
}

typedef struct {
    int verbose;
    size_t h, nh; /* the case being summed, of nh */
} progress;

static void show_progress(size_t done, size_t total, void *ctx)
{
    const progress *p = ctx;
    pv_tool_progress(&tool, p->verbose, p->h * total + done, p->nh * total);
}

/* The axles' forces per case into out (quantity F_re, F_im, F_abs x axle x
 * hydraulic) and the point receptance A_00 per case into point. */
static void solve_forces(const rail_line *L, const pv_train *t, const pv_vehicle *veh, int cross, int verbose,
                         pv_frame *out, double complex *point)
{
    pv_err err = {0};
    size_t n = t->n, nh = L->nh;
    double complex *A = pv_tool_alloc(&tool, n * n, sizeof *A), *r = pv_tool_alloc(&tool, n, sizeof *r);
    double complex *F = pv_tool_alloc(&tool, n, sizeof *F);
    double *pos = pv_tool_alloc(&tool, n, sizeof *pos);
    for (size_t i = 0; i < n; i++) {
        pos[i] = t->ax[i].pos;
        r[i] = cexp(I * L->omega * pos[i] / L->V);
    }
    if (pv_frame_init(out, PV_KIND_STAT, PV_F64, 3 * n * nh, &err))
        pv_tool_die(&tool, &err);
    for (size_t h = 0; h < nh; h++) {
        progress pr = {verbose, h, nh};
        if (pv_receptances(n, pos, cross, L->nq, L->q[0], L->dq, L->H + (size_t)L->nq * h, A, show_progress, &pr,
                           &err) ||
            pv_wheelrail_forces(n, A, veh, L->omega, r, F, &err))
            pv_tool_die(&tool, &err);
        point[h] = A[0];
        for (size_t i = 0; i < n; i++) {
            double *d = (double *)out->data + 3 * (i + n * h);
            d[0] = creal(F[i]);
            d[1] = cimag(F[i]);
            d[2] = cabs(F[i]);
        }
    }
    free(A);
    free(r);
    free(F);
    free(pos);
}

/* The forces frame's axes and metadata: the coupled stream's case, the train, the wheel. */
static void forces_meta(pv_frame *out, const rail_line *L, const pv_train *t, const pv_vehicle *veh, int cross,
                        const char *vsource, const double complex *point)
{
    size_t n = t->n, nh = L->nh;
    static const char *const qs[] = {"F_re", "F_im", "F_abs"};
    pv_frame_set_axis_labels(out, 1, "quantity", 3, qs);
    char **ax = pv_tool_alloc(&tool, n, sizeof *ax), *buf = pv_tool_alloc(&tool, n, 24);
    for (size_t i = 0; i < n; i++)
        snprintf(ax[i] = buf + 24 * i, 24, "a%zu", i);
    pv_frame_set_axis_labels(out, 2, "axle", n, (const char *const *)ax);
    pv_frame_set_axis_labels(out, 3, "hydraulic", nh, (const char *const *)L->hyd);
    static const char *const drop[] = {"q", "omega", "q.index", "q.shard", "q.count", "q.dq", "units", "part", NULL};
    if (pv_meta_copy_case(&out->meta, &L->first.meta, drop, 1))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    double *pr = pv_tool_alloc(&tool, 2 * nh, sizeof *pr), *pos = pv_tool_alloc(&tool, n, sizeof *pos);
    for (size_t h = 0; h < nh; h++) {
        pr[h] = creal(point[h]);
        pr[nh + h] = cimag(point[h]);
    }
    for (size_t i = 0; i < n; i++)
        pos[i] = t->ax[i].pos;
    pv_meta_put_list(&out->meta, "rough.receptance_re", pr, nh);
    pv_meta_put_list(&out->meta, "rough.receptance_im", pr + nh, nh);
    pv_meta_put_list(&out->meta, "train.positions", pos, n);
    pv_meta_set(&out->meta, "train.name", "%s", t->name);
    pv_meta_set(&out->meta, "train.axles", "%zu", n);
    pv_meta_set(&out->meta, "rough.vehicle", "unsprung=%.17g k1=%.17g c1=%.17g bogie=%.17g contact=%.17g",
                veh->unsprung, veh->k1, veh->c1, veh->bogie, veh->kH);
    pv_meta_set(&out->meta, "rough.cross", "%s", cross ? "y" : "n");
    pv_meta_set(&out->meta, "rough.vehicle.source", "%s", vsource);
    pv_meta_set(&out->meta, "rough.definition",
                "F: contact force (compression) per m of roughness exp(-i Omega x / V), time exp(-i Omega t); "
                "receptance: the rail's A_00 (m/N)");
    pv_meta_set(&out->meta, "stat.measure", "forces");
    pv_meta_set(&out->meta, "stat.units", "N per m of roughness amplitude");
    free(ax);
    free(buf);
    free(pr);
    free(pos);
}

/* The receptance from the q grid is periodic in the axles' distance, with
 * period 2 pi / dq (the window's track length): a pair further apart than
 * half of it would be coupled through an image of a nearer one. */
static void check_period(const rail_line *L, const pv_train *t, const char *name, int cross)
{
    double P = 2 * M_PI / L->dq, len = pv_train_length(t);
    if (cross && !(len <= 0.5 * P))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: the q grid repeats the track every %.6g m (2 pi / q.dq), and the "
                     "train %s is %.6g m long: axles more than %.6g m apart would couple through an image; a window "
                     "of at least %.6g s (pvkernel window=), or cross=n", name, P, t->name, len, 0.5 * P,
                     2 * len / L->V);
}

static void free_line(rail_line *L)
{
    pv_frame_free(&L->first);
    for (size_t h = 0; h < L->nh; h++)
        free(L->hyd[h]);
    free(L->hyd);
    free(L->q);
    free(L->H);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_err err = {0};
    pv_train train;
    if (pv_train_get(pv_get_string(a, "train"), &train, &err))
        pv_tool_die(&tool, &err);
    int cross = pv_get_bool(a, "cross");
    if (cross && train.n > PV_ROUGH_AXLES_MAX)
        pv_tool_fail(&tool, PV_ERR_USAGE, "the train %s has %zu axles: pvrough couples at most %d through the track "
                     "(a dense system that grows as the cube; cross=n takes each axle alone)", train.name, train.n,
                     PV_ROUGH_AXLES_MAX);
    pv_vehicle veh;
    const char *vsource;
    read_vehicle(a, &veh, &vsource);
    contact_stiffness(a, &train, &veh);
    const char *name;
    FILE *fp;
    pv_reader *rd = pv_tool_open_input_reader(&tool, a, &name, &fp);
    rail_line L;
    memset(&L, 0, sizeof L);
    taking tk = {&L, pv_get_string(a, "receiver")};
    if (pv_q_stream_read(rd, name, PV_KIND_COUPLED, tool.name, take_frame, &tk, &L.dq, &err))
        pv_tool_die(&tool, &err);
    pv_tool_close_reader(rd, fp);
    check_period(&L, &train, name, cross);
    double complex *point = pv_tool_alloc(&tool, L.nh, sizeof *point);
    pv_frame out;
    solve_forces(&L, &train, &veh, cross, pv_get_bool(a, "verbose") ? 1 : 0, &out, point);
    forces_meta(&out, &L, &train, &veh, cross, vsource, point);
    pv_tool_history(&tool, &out);
    pv_case_stamp(&out.meta);
    pv_tool_write_one_frame(&tool, &out, (int)pv_get_int(a, "compress"));
    pv_frame_free(&out);
    free_line(&L);
    free(point);
    pv_train_free(&train);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
