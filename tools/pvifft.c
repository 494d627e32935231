/* pvifft: loaded frames (one per q) to time histories at the receivers, or
 * to the receiver-frequency spectrum; one output frame for the stream. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "casemeta.h"
#include "errest.h"
#include "chainframe.h"
#include "chainkeys.h"
#include "limits.h"
#include "qstream.h"
#include "timeseries.h"
#include "vibmeasure.h"
#include "cnum.h"
#include "tool.h"

static const pv_param params[] = {
    {"components", PV_P_STRING, "uz,vz,az,pf", PV_U_NONE, 1, 0, NULL,
     "outputs: ux uy uz (m), vx vy vz (m/s), ax ay az (m/s^2), pf (Pa); comma list"},
    {"kind", PV_P_CHOICE, "history", PV_U_NONE, 1, 0, "history|spectrum|both|transfer",
     "time histories, the receiver spectrum, both (two frames), or the transfer per unit load"},
    {"pad", PV_P_INT, "0", PV_U_NONE, 0, 64, NULL,
     "zero padding factor in q: dt = T / (pad nq); 0: doubled from 2 until the peaks' sampling error < tol/4"},
    {"align", PV_P_CHOICE, "train", PV_U_NONE, 1, 0, "first|train",
     "window from -T/2 (first axle at its centre) or centred on the whole train's passage"},
    {"harmonic", PV_P_INT, "-1", PV_U_NONE, -1, 1000, NULL, "use only this harmonic (-1: sum all)"},
    {"edge", PV_P_DOUBLE, "0", PV_U_NONE, 0, 1, NULL,
     "warn when the wrap-around estimate (error.window) exceeds this fraction of the peak (0: tol / 2)"},
    {"warn", PV_P_BOOL, "y", PV_U_NONE, 1, 0, NULL, "print window warnings on stderr"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the output (0: store)"},
};

static const pv_tool tool = {
    .name = "pvifft",
    .purpose = "time histories (or receiver spectra) at the receivers from loaded frames",
    .synopsis = "pvifft [key=value ...] [loaded.pv] > history.pv",
    .details =
        "Collects every q frame of the stream (q.index 0 .. q.count-1, each once, uniform q)\n"
        "and writes one frame. history: u(t) = Re sum_h exp(-i Omega_h t) (1/2pi) sum_n\n"
        "L_h(q_n) exp(-i q_n V t) dq at x = 0, t relative to the first axle passing x = 0,\n"
        "dt = 2 pi / (pad nq dq V), window T = 2 pi / (dq V); velocities and accelerations\n"
        "multiply by -i w and -w^2, w = Omega + q V. For a constant load the imaginary part\n"
        "is round-off (ifft.imag_residue); for a harmonic load Re is the response to\n"
        "F cos(Omega t). spectrum: (1/V) L((w - Omega)/V) on f = w/2pi >= 0 (complex).\n"
        "transfer (a stat frame): the complex amplitude at x = 0 beside the load, P =\n"
        "(1/2pi) sum_n X(q_n) dq (for the rail: the moving receptance), and the line\n"
        "transfer sqrt((1/2pi) sum_n |X(q_n)|^2 dq) = sqrt(int |x(x)|^2 dx) as V -> 0\n"
        "(the FTA's line-source transfer mobility); per unit load with train=single force=1.",
    .example = "pvkernel speed=250km/h | pvcouple | pvload train=paper5 | pvifft components=vz,pf pad=4 > hist.pv",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 1,
    .reads_frames = 1,
};

static const char *const in_axes[] = {"component", "receiver", "hydraulic", "harmonic", NULL};

typedef struct {
    char name[8];
    int base;  /* index on the input component axis */
    int half;  /* index of the base's ".half" component (pvcouple check=y); -1: none */
    int deriv; /* 0, 1, 2 */
    char group; /* u, v, a, p: quantities of one unit */
} outcomp;

typedef struct {
    size_t nq, per, nc, nr, nh, nk;
    double V, dq;
    int half;          /* the stream held q > 0 only (q.half=conj) */
    double *q;
    unsigned char *seen;
    double complex *L; /* nq x per */
    double *omega;     /* nk */
    pv_frame first;    /* metadata source */
    pv_axis comp, recv, hyd;
    unsigned char *ground; /* per receiver: in the ground (receivers.z >= 0), not on the embankment */
} collected;

static double nan_max(double a, double b) { return isnan(a) || isnan(b) ? NAN : a > b ? a : b; }

/* The quantity of an output component: 0 u, 1 v, 2 a, 3 p (one unit each). */
static int group_of(const outcomp *o) { return (int)(strchr("uvap", o->group) - "uvap"); }

/* A series worth judging: its peak at least 1e-3 of its quantity's largest
 * (uy on the centre line is round-off). */
static int significant(const double *x, size_t N, const outcomp *o, const double *gpeak)
{
    return fabs(x[pv_argmax_abs(x, N)]) > 1e-3 * gpeak[group_of(o)];
}

/* Index into one q's values of input component base, receiver r, case h, harmonic k. */
static size_t lidx(const collected *c, int base, size_t r, size_t h, size_t k)
{
    return (size_t)base + c->nc * (r + c->nr * (h + c->nh * k));
}

static void fail_at(const char *name, long frame, const char *fmt, const char *detail)
{
    pv_tool_fail(&tool, PV_ERR_FORMAT, "%s frame %ld: %s%s", name, frame, fmt, detail ? detail : "");
}

static size_t parse_components(const char *text, const pv_axis *comp, outcomp *oc);

/* What one loaded frame says of its q, speed and harmonics. */
typedef struct {
    pv_chain_axes ca;
    long qi;
    int half;
    double q, V, dq;
    double *om; /* one Omega per harmonic (owned) */
} frame_info;

static void read_info(const pv_frame *f, const char *name, long k, pv_qtrack *track, frame_info *fi)
{
    pv_err err = {0};
    char what[300];
    snprintf(what, sizeof what, "%s frame %ld", name, k);
    if (pv_frame_expect_kind(f, PV_KIND_LOADED, tool.name, &err))
        pv_tool_die(&tool, &err);
    if (f->dtype != PV_C128)
        fail_at(name, k, "loaded frames are complex128", NULL);
    if (pv_chain_axes_get(f, in_axes, what, &fi->ca, &err))
        pv_tool_die(&tool, &err);
    pv_qframe qf;
    if (pv_qtrack_add(track, &f->meta, what, &qf, &err))
        pv_tool_die(&tool, &err);
    fi->qi = qf.index;
    fi->half = qf.half;
    fi->q = qf.q;
    fi->dq = qf.dq;
    if (pv_meta_get_double(&f->meta, PV_KEY_LOAD_SPEED, &fi->V))
        fail_at(name, k, "lacks 'load.speed'", NULL);
    size_t nom;
    if (pv_meta_get_list(&f->meta, PV_KEY_HARMONIC_OMEGA, &fi->om, &nom, &err))
        pv_tool_die(&tool, &err);
    if (nom != fi->ca.ax[3].n)
        fail_at(name, k, "harmonic.omega does not list one Omega per harmonic", NULL);
}

/* Frame 0 fixes the sizes and the axes; the parameters that depend on the
 * stream (components=, harmonic=) are checked here, before the rest is read. */
static void take_first(collected *c, pv_frame *f, frame_info *fi, long qcount, const char *name,
                       const pv_args *a, outcomp *oc, size_t *noc)
{
    c->nq = (size_t)qcount;
    c->nc = fi->ca.ax[0].n;
    c->nr = fi->ca.ax[1].n;
    c->nh = fi->ca.ax[2].n;
    c->nk = fi->ca.ax[3].n;
    c->per = c->nc * c->nr * c->nh * c->nk;
    c->V = fi->V;
    c->dq = fi->dq;
    c->half = fi->half;
    c->omega = fi->om;
    fi->om = NULL;
    if ((double)c->per * (double)c->nq * 16 > 8e9)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "%s: %zu q x %zu values do not fit in memory", name, c->nq,
                     c->per);
    c->comp = fi->ca.ax[0];
    *noc = parse_components(pv_get_string(a, "components"), &c->comp, oc);
    int hsel = (int)pv_get_int(a, "harmonic");
    if (hsel >= (int)c->nk)
        pv_tool_fail(&tool, PV_ERR_USAGE, "harmonic=%d: the stream has %zu harmonics (0 .. %zu)", hsel,
                     c->nk, c->nk - 1);
    c->q = pv_tool_alloc(&tool, c->nq, sizeof *c->q);
    c->L = pv_tool_alloc(&tool, c->nq * c->per, sizeof *c->L);
    c->recv = fi->ca.ax[1];
    c->hyd = fi->ca.ax[2];
    /* the warnings speak of the ground's receivers; the rail and the
     * embankment top (z < 0) get their estimates but no warning */
    c->ground = pv_tool_alloc(&tool, c->nr, 1);
    double *zs = NULL;
    size_t nz = 0;
    pv_err err = {0};
    int zok = pv_meta_get(&f->meta, PV_KEY_RECEIVERS_Z) &&
              !pv_meta_get_list(&f->meta, PV_KEY_RECEIVERS_Z, &zs, &nz, &err) && nz == c->nr;
    for (size_t r = 0; r < c->nr; r++)
        c->ground[r] = !zok || zs[r] >= 0;
    free(zs);
    memset(fi->ca.ax, 0, 3 * sizeof fi->ca.ax[0]);
    c->first = *f; /* its metadata is the output's source */
    memset(f, 0, sizeof *f);
}

/* A later frame must repeat frame 0's axes, speed, harmonics and spacing. */
static void check_same(const collected *c, const frame_info *fi, const char *name, long k)
{
    const pv_axis *ax = fi->ca.ax;
    if (!pv_axis_same_labels(&ax[0], &c->comp) || !pv_axis_same_labels(&ax[1], &c->recv) ||
        !pv_axis_same_labels(&ax[2], &c->hyd) || ax[3].n != c->nk)
        fail_at(name, k, "axes differ from frame 0's", NULL);
    if (!pv_same_number(fi->V, c->V, 1e-12))
        fail_at(name, k, "load.speed changed within the stream", NULL);
    for (size_t h = 0; h < c->nk; h++)
        if (!(fi->om[h] == c->omega[h] || pv_same_number(fi->om[h], c->omega[h], 1e-12)))
            fail_at(name, k, "harmonic.omega changed within the stream", NULL);
    if (!(fi->dq == c->dq || pv_same_number(fi->dq, c->dq, 1e-12)))
        fail_at(name, k, "q.dq changed within the stream", NULL);
}

/* The q values must form pvkernel's uniform grid q_n = q_0 + n dq (qstream.h). */
static void check_grid(collected *c, const char *name)
{
    pv_err err = {0};
    if (pv_q_grid_check(c->q, (long)c->nq, c->dq, c->half, name, &c->dq, &err))
        pv_tool_die(&tool, &err);
    if (!(c->V > 0))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: load.speed = %g m/s", name, c->V);
}

/* A q.half=conj stream holds q_n = (n + 1/2) dq, n < nq, of real signals:
 * the whole grid is q_{-n-1} = -q_n with L(-q) = conj L(q). */
static void unfold_half(collected *c, const char *name)
{
    for (size_t k = 0; k < c->nk; k++)
        if (c->omega[k] != 0)
            pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: q.half=conj with a harmonic load (harmonic.omega "
                         "= %g): only constant loads are real signals", name, c->omega[k]);
    size_t nq = c->nq, per = c->per;
    double *q = pv_tool_alloc(&tool, 2 * nq, sizeof *q);
    double complex *L = pv_tool_alloc(&tool, 2 * nq * per, sizeof *L);
    for (size_t n = 0; n < nq; n++) {
        q[nq + n] = c->q[n];
        q[nq - 1 - n] = -c->q[n];
        const double complex *src = c->L + n * per;
        memcpy(L + (nq + n) * per, src, per * sizeof *L);
        for (size_t j = 0; j < per; j++)
            L[(nq - 1 - n) * per + j] = conj(src[j]);
    }
    free(c->q);
    free(c->L);
    c->q = q;
    c->L = L;
    c->nq = 2 * nq;
}

/* Reads the whole stream into c: every q of the grid, each once. */
static void collect(FILE *fp, const char *name, const pv_args *a, collected *c, outcomp *oc,
                    size_t *noc)
{
    pv_err err = {0};
    pv_reader *rd = pv_reader_new(fp, name);
    if (!rd)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    pv_qtrack track;
    pv_qtrack_init(&track, name);
    pv_frame f;
    long k = 0;
    int rc;
    for (; (rc = pv_read(rd, &f, &err)) == 1; k++) {
        frame_info fi;
        read_info(&f, name, k, &track, &fi);
        if (k == 0)
            take_first(c, &f, &fi, track.count, name, a, oc, noc);
        else
            check_same(c, &fi, name, k);
        pv_chain_axes_free(&fi.ca);
        free(fi.om);
        c->q[fi.qi] = fi.q;
        memcpy(c->L + (size_t)fi.qi * c->per, k == 0 ? c->first.data : f.data, c->per * sizeof *c->L);
        if (k > 0)
            pv_frame_free(&f);
    }
    if (rc < 0)
        pv_tool_die(&tool, &err);
    pv_reader_free(rd);
    if (k == 0)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: no frames (an empty stream)", name);
    if (pv_qtrack_finish(&track, 1, &err))
        pv_tool_die(&tool, &err);
    pv_qtrack_free(&track);
    check_grid(c, name);
    if (c->half)
        unfold_half(c, name);
}

static size_t parse_components(const char *text, const pv_axis *comp, outcomp *oc)
{
    char buf[256];
    if (strlen(text) >= sizeof buf)
        pv_tool_fail(&tool, PV_ERR_USAGE, "components= is too long");
    strcpy(buf, text);
    size_t n = 0;
    for (char *t = strtok(buf, ","); t; t = strtok(NULL, ",")) {
        if (n == 32)
            pv_tool_fail(&tool, PV_ERR_USAGE, "too many components");
        outcomp *o = &oc[n];
        char base[8];
        if (strcmp(t, "pf") == 0) {
            strcpy(base, "pf");
            o->deriv = 0;
            o->group = 'p';
        } else if (strlen(t) == 2 && strchr("uva", t[0]) && strchr("xyz", t[1])) {
            snprintf(base, sizeof base, "u%c", t[1]);
            o->deriv = t[0] == 'u' ? 0 : t[0] == 'v' ? 1 : 2;
            o->group = t[0];
        } else {
            pv_tool_fail(&tool, PV_ERR_USAGE,
                         "unknown component '%s' (ux uy uz, vx vy vz, ax ay az, pf)", t);
        }
        snprintf(o->name, sizeof o->name, "%s", t);
        int b = pv_axis_find_label(comp, base);
        if (b < 0) {
            char have[128];
            pv_axis_join(comp, have, sizeof have);
            pv_tool_fail(&tool, PV_ERR_USAGE, "component '%s' needs '%s', which the stream lacks (it has: %s)",
                         t, base, have);
        }
        for (size_t j = 0; j < n; j++)
            if (strcmp(oc[j].name, t) == 0)
                pv_tool_fail(&tool, PV_ERR_USAGE, "component '%s' given twice", t);
        o->base = b;
        char hname[16];
        snprintf(hname, sizeof hname, "%s.half", base);
        o->half = pv_axis_find_label(comp, hname);
        n++;
    }
    if (n == 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "components= is empty");
    return n;
}

static void put_meta(pv_frame *out, const collected *c, int argc, char **argv)
{
    static const char *const drop[] = {"q", "omega", "q.index", "q.shard", "units", "part", NULL};
    if (pv_meta_copy_case(&out->meta, &c->first.meta, drop, 1))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    pv_meta_set(&out->meta, "ifft.dq", "%.17g", c->dq);
    pv_meta_set(&out->meta, "ifft.q0", "%.17g", c->q[0]);
    if (c->half) { /* the grid transformed is the whole one, rebuilt from q > 0 */
        pv_meta_del(&out->meta, PV_KEY_Q_HALF);
        pv_meta_set(&out->meta, PV_KEY_Q_COUNT, "%zu", c->nq);
        pv_meta_set(&out->meta, "ifft.q_half", "conj: the stream held q > 0, q < 0 rebuilt as conj");
    }
    pv_tool_history(&tool, out);
    pv_case_stamp(&out->meta);
    (void)argc;
    (void)argv;
}

static void set_common_axes(pv_frame *f, const collected *c, const outcomp *oc, size_t noc)
{
    const char *names[32];
    for (size_t i = 0; i < noc; i++)
        names[i] = oc[i].name;
    pv_frame_set_axis_labels(f, 2, "component", noc, names);
    pv_frame_set_axis_labels(f, 3, "receiver", c->nr, (const char *const *)c->recv.labels);
    pv_frame_set_axis_labels(f, 4, "hydraulic", c->nh, (const char *const *)c->hyd.labels);
}

/* Window warnings, one line at most: wrap-around at the edges and a train
 * passage that does not fit the middle 60 % of the window. */
static void warn_window(const double *u, size_t N, const outcomp *oc, size_t noc,
                        const collected *c, const double *gpeak, double edge, double t0, double T)
{
    double worst = 0;
    const char *wname = "";
    size_t wr = 0, wh = 0;
    size_t nser = noc * c->nr * c->nh;
    for (size_t s = 0; s < nser; s++) {
        const outcomp *o = &oc[s % noc];
        const double *x = u + N * s;
        if (!significant(x, N, o, gpeak) || !c->ground[(s / noc) % c->nr])
            continue; /* a series at round-off, or on the embankment */
        double r = pv_err_window(x, N);
        if (r > worst) {
            worst = r;
            wname = o->name;
            wr = (s / noc) % c->nr;
            wh = s / (noc * c->nr);
        }
    }
    double Ltrain = 0;
    pv_meta_get_double(&c->first.meta, "train.length", &Ltrain);
    double pass = Ltrain / c->V;
    int edge_bad = worst > edge, fit_bad = 0 < pass && (0 < t0 + 0.2 * T || pass > t0 + 0.8 * T);
    if (!edge_bad && !fit_bad)
        return;
    char msg[600] = "";
    size_t l = 0;
    if (edge_bad)
        l += (size_t)snprintf(msg + l, sizeof msg - l,
                              "the wrap-around at %s (%s) is estimated at %.2g of |%s|'s peak",
                              c->recv.labels[wr], c->hyd.labels[wh], worst, wname);
    if (fit_bad)
        l += (size_t)snprintf(msg + l, sizeof msg - l,
                              "%sthe train's passage (0 .. %.3g s) is not inside the middle 60%% of the "
                              "window (%.3g .. %.3g s)", l ? "; " : "", pass, t0, t0 + T);
    fprintf(stderr, "%s: warning: window T = %.4g s may be too short: %s; lengthen window= in "
                    "pvkernel%s\n", tool.name, T, msg, fit_bad ? " or use align=train" : "");
}

/* The complex history of one series from input component base: the
 * constant-load harmonics summed into c0, the others into ch. */
static void series_history(pv_ifft *p, const collected *c, int base, int deriv, size_t r, size_t h, int hsel,
                           double complex *c0, double complex *ch, double complex *tmp, size_t N)
{
    for (size_t j = 0; j < N; j++)
        c0[j] = ch[j] = 0;
    for (size_t k = 0; k < c->nk; k++) {
        if (hsel >= 0 && (size_t)hsel != k)
            continue;
        pv_ifft_apply(p, c->L + lidx(c, base, r, h, k), c->per, c->omega[k], deriv, tmp);
        double complex *acc = c->omega[k] == 0 ? c0 : ch;
        for (size_t j = 0; j < N; j++)
            acc[j] += tmp[j];
    }
}

/* The series u (c0 + ch, from series_history) against the same series from
 * the .half components: max over t of |u(t) - u_half(t)| returned, the
 * largest |u_half(t)| into *pk_half. */
static double half_distance(pv_ifft *p, const collected *c, const outcomp *o, size_t r, size_t h, int hsel,
                            const double complex *c0, const double complex *ch, double complex *tmp, size_t N,
                            double *pk_half)
{
    double complex *h0 = pv_tool_alloc(&tool, 2 * N, sizeof *h0), *hh = h0 + N;
    series_history(p, c, o->half, o->deriv, r, h, hsel, h0, hh, tmp, N);
    double d = 0, pk = 0;
    for (size_t j = 0; j < N; j++) {
        double uh = creal(h0[j]) + creal(hh[j]);
        d = fmax(d, fabs(creal(c0[j]) + creal(ch[j]) - uh));
        pk = fmax(pk, fabs(uh));
    }
    free(h0);
    *pk_half = pk;
    return d;
}

/* The series' q spectrum X(q_n) = sum_h L_h(q_n) (-i w)^k, w = Omega_h + q_n V. */
static void series_spectrum(const collected *c, const outcomp *o, size_t r, size_t h, int hsel,
                            double complex *X)
{
    for (size_t n = 0; n < c->nq; n++) {
        double complex v = 0;
        for (size_t k = 0; k < c->nk; k++) {
            if (hsel >= 0 && (size_t)hsel != k)
                continue;
            double complex x = c->L[n * c->per + lidx(c, o->base, r, h, k)];
            if (o->deriv > 0) {
                double complex m = -I * (c->omega[k] + c->q[n] * c->V);
                x *= o->deriv == 1 ? m : m * m;
            }
            v += x;
        }
        X[n] = v;
    }
}

/* The a-posteriori error estimates of each receiver (errest.h), the worst
 * over its components and cases (series at round-off, below 1e-3 of their
 * quantity's largest peak, aside), as metadata lists over the receiver axis;
 * a warning when their sum exceeds tol (NULL: no warning). */
static void estimate_errors(const collected *c, const outcomp *oc, size_t noc, int hsel, const double *u,
                            const double *dhalf, size_t N, const double *gpeak, const double *tol, pv_frame *out)
{
    enum { E_WIN, E_QMAX, E_SAMP, E_MODES, E_SUM, E_HIST, NE };
    static const char *const key[NE] = {"error.window", "error.qmax",     "error.sampling",
                                        "error.modes",  "error.estimate", "error.modes.history"};
    const size_t nser = noc * c->nr * c->nh;
    double quad = 0;
    const char *qtext = pv_meta_get(&c->first.meta, PV_KEY_ERROR_QUADRATURE);
    if (qtext && pv_meta_get_double(&c->first.meta, PV_KEY_ERROR_QUADRATURE, &quad))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "'%s' is not a number", PV_KEY_ERROR_QUADRATURE);
    double *e = pv_tool_alloc(&tool, NE * c->nr, sizeof *e);
    double complex *X = pv_tool_alloc(&tool, c->nq, sizeof *X);
    int have_modes = 1;
    for (size_t h = 0; h < c->nh; h++)
        for (size_t r = 0; r < c->nr; r++)
            for (size_t o = 0; o < noc; o++) {
                const double *x = u + N * (o + noc * (r + c->nr * h));
                if (!significant(x, N, &oc[o], gpeak))
                    continue;
                double pk = fabs(x[pv_argmax_abs(x, N)]);
                series_spectrum(c, &oc[o], r, h, hsel, X);
                size_t sr = o + noc * (r + c->nr * h);
                double dh = dhalf[sr], pkh = dhalf[nser + sr];
                have_modes &= dh >= 0;
                double v[NE] = {pv_err_window(x, N), pv_err_qmax(X, c->nq, c->dq, pk), pv_err_sampling(x, N),
                                dh >= 0 ? fabs(pk - pkh) / pk : 0, 0, dh >= 0 ? dh / pk : 0};
                for (int i = 0; i < NE; i++)
                    e[i * c->nr + r] = fmax(e[i * c->nr + r], v[i]);
            }
    size_t worst = c->nr;
    for (size_t r = 0; r < c->nr; r++) {
        double sum = quad;
        for (int i = 0; i < E_SUM; i++)
            sum += e[i * c->nr + r];
        e[E_SUM * c->nr + r] = sum;
        if (c->ground[r] && (worst == c->nr || sum > e[E_SUM * c->nr + worst]))
            worst = r;
    }
    for (int i = 0; i < NE; i++)
        if ((i != E_MODES && i != E_HIST) || have_modes)
            pv_meta_put_list(&out->meta, key[i], e + i * c->nr, c->nr);
    if (!have_modes)
        pv_meta_set(&out->meta, "error.modes", "unknown (no .half components in the stream: pvcouple check=n, "
                                               "or not pvcouple's)");
    pv_meta_set(&out->meta, "error.parts", "estimate = window + qmax + sampling%s%s (docs/ACCURACY.md)",
                have_modes ? " + modes" : "", qtext ? " + quadrature" : "");
    if (tol && worst < c->nr && e[E_SUM * c->nr + worst] > *tol)
        fprintf(stderr, "%s: warning: estimated error %.2g at %s exceeds tol=%g (window %.2g, qmax %.2g, "
                        "sampling %.2g, modes %.2g, quadrature %.2g)\n", tool.name, e[E_SUM * c->nr + worst],
                c->recv.labels[worst], *tol, e[E_WIN * c->nr + worst], e[E_QMAX * c->nr + worst],
                e[E_SAMP * c->nr + worst], e[E_MODES * c->nr + worst], quad);
    free(e);
    free(X);
}

/* Every series of the output at one padding: the frame's payload u, per
 * series the half-modes distance (dhalf), per quantity the peaks and the
 * constant part's imaginary residue. */
typedef struct {
    pv_ifft *p;
    size_t N;
    double *dhalf;
    double im_max[4], abs_max[4], peak[4];
} transformed;

static void transform_all(const collected *c, const outcomp *oc, size_t noc, int hsel, size_t pad, double t0,
                          pv_frame *out, transformed *tr)
{
    pv_err err = {0};
    memset(tr, 0, sizeof *tr);
    tr->p = pv_ifft_new(c->nq, pad, c->q[0], c->dq, c->V, t0, &err);
    if (!tr->p)
        pv_tool_die(&tool, &err);
    size_t N = tr->N = pv_ifft_len(tr->p);
    double complex *c0 = pv_tool_alloc(&tool, N, sizeof *c0), *ch = pv_tool_alloc(&tool, N, sizeof *ch),
                   *tmp = pv_tool_alloc(&tool, N, sizeof *tmp);
    if (pv_frame_init(out, PV_KIND_HISTORY, PV_F64, N * noc * c->nr * c->nh, &err))
        pv_tool_die(&tool, &err);
    double *u = out->data;
    /* per series: max |u - u_half| over time and the largest |u_half|, the
     * half-modes solution (-1: none) */
    size_t nser = noc * c->nr * c->nh;
    double *dhalf = tr->dhalf = pv_tool_alloc(&tool, 2 * nser, sizeof *dhalf);
    for (size_t h = 0; h < c->nh; h++)
        for (size_t r = 0; r < c->nr; r++)
            for (size_t o = 0; o < noc; o++) {
                series_history(tr->p, c, oc[o].base, oc[o].deriv, r, h, hsel, c0, ch, tmp, N);
                int g = group_of(&oc[o]);
                double *dst = u + N * (o + noc * (r + c->nr * h));
                size_t sr = o + noc * (r + c->nr * h);
                dhalf[sr] = dhalf[nser + sr] = -1;
                if (oc[o].half >= 0)
                    dhalf[sr] = half_distance(tr->p, c, &oc[o], r, h, hsel, c0, ch, tmp, N, &dhalf[nser + sr]);
                for (size_t j = 0; j < N; j++) {
                    dst[j] = creal(c0[j]) + creal(ch[j]);
                    /* maxima that keep a NaN (fmax drops it); pv_write refuses it then */
                    tr->im_max[g] = nan_max(tr->im_max[g], fabs(cimag(c0[j])));
                    tr->abs_max[g] = nan_max(tr->abs_max[g], cabs(c0[j]));
                    tr->peak[g] = nan_max(tr->peak[g], fabs(dst[j]));
                }
            }
    free(c0);
    free(ch);
    free(tmp);
}

/* The largest peak-sampling estimate over the series that are not round-off. */
static double worst_sampling(const collected *c, const outcomp *oc, size_t noc, const double *u, size_t N,
                             const double *gpeak)
{
    double w = 0;
    for (size_t s = 0; s < noc * c->nr * c->nh; s++) {
        const double *x = u + N * s;
        if (significant(x, N, &oc[s % noc], gpeak))
            w = fmax(w, pv_err_sampling(x, N));
    }
    return w;
}

/* pad=0 (auto): from 2, doubled (up to 64) while the peaks' sampling
 * estimate exceeds a tenth of the stream's tol (5e-3 without one). */
static void history(const collected *c, const outcomp *oc, size_t noc, int hsel,
                    const pv_args *a, pv_frame *out)
{
    size_t pad = (size_t)pv_get_int(a, "pad");
    int autopad = pad == 0;
    double T = 2 * M_PI / (c->dq * c->V);
    double Ltrain = 0;
    pv_meta_get_double(&c->first.meta, "train.length", &Ltrain);
    double t0 = pv_get_choice(a, "align") == 1 ? Ltrain / (2 * c->V) - T / 2 : -T / 2;
    double tol = 5e-3;
    int has_tol = pv_meta_get(&c->first.meta, PV_KEY_TOL) != NULL;
    if (has_tol && pv_meta_get_double(&c->first.meta, PV_KEY_TOL, &tol))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "'%s' is not a number", PV_KEY_TOL);
    transformed tr;
    for (pad = autopad ? 2 : pad;; pad *= 2) {
        transform_all(c, oc, noc, hsel, pad, t0, out, &tr);
        if (!autopad || pad >= 64 || worst_sampling(c, oc, noc, out->data, tr.N, tr.peak) <= tol / 10)
            break;
        pv_frame_free(out);
        pv_ifft_free(tr.p);
        free(tr.dhalf);
    }
    pv_ifft *p = tr.p;
    size_t N = tr.N;
    double *u = out->data, *dhalf = tr.dhalf, *im_max = tr.im_max, *abs_max = tr.abs_max, *peak = tr.peak;
    int have_const = 0, have_harm = 0;
    for (size_t k = 0; k < c->nk; k++)
        if (hsel < 0 || (size_t)hsel == k)
            *(c->omega[k] == 0 ? &have_const : &have_harm) = 1;
    pv_frame_set_axis(out, 1, "t", N, t0, pv_ifft_dt(p), "s");
    set_common_axes(out, c, oc, noc);
    double resid = 0;
    for (int g = 0; g < 4; g++)
        if (abs_max[g] > 0)
            resid = nan_max(resid, im_max[g] / abs_max[g]);
    if (have_const)
        pv_meta_set(&out->meta, "ifft.imag_residue", "%.3g", resid);
    else
        pv_meta_set(&out->meta, "ifft.imag_residue", "none (no constant-load harmonic)");
    pv_meta_set(&out->meta, "ifft.real_part",
                have_harm ? "Re of the response to F exp(-i Omega t): the response to F cos(Omega t); "
                            "the imaginary part (not kept) is the response to -F sin(Omega t)"
                          : "Re of the response to constant loads (imaginary part: round-off)");
    pv_meta_set(&out->meta, "ifft.window", "%.17g", T);
    pv_meta_set(&out->meta, "ifft.pad", "%zu", pad);
    pv_meta_set(&out->meta, "ifft.t0", "%.17g", t0);
    pv_meta_set(&out->meta, "ifft.harmonic", "%s", hsel < 0 ? "all" : "selected");
    if (hsel >= 0)
        pv_meta_set(&out->meta, "ifft.harmonic.index", "%d", hsel);
    pv_meta_set(&out->meta, "units", "ux uy uz: m, vx vy vz: m/s, ax ay az: m/s^2, pf: Pa");
    estimate_errors(c, oc, noc, hsel, u, dhalf, N, peak, pv_get_bool(a, "warn") && has_tol ? &tol : NULL, out);
    free(dhalf);
    if (pv_get_bool(a, "warn"))
        warn_window(u, N, oc, noc, c, peak, pv_get_double(a, "edge") > 0 ? pv_get_double(a, "edge") : tol / 2,
                    t0, T);
    pv_ifft_free(p);
}

/* Each harmonic's offset on the first one's frequency grid (off[k], in
 * steps df), and the grid's extent [lo, hi]; refuses harmonics that do not
 * share one grid or lie too far apart. */
static void harmonic_offsets(const collected *c, int hsel, double df, long *off, long *lo, long *hi)
{
    size_t k0 = hsel >= 0 ? (size_t)hsel : 0;
    *lo = 0, *hi = (long)c->nq - 1;
    for (size_t k = 0; k < c->nk; k++) {
        if (hsel >= 0 && (size_t)hsel != k)
            continue;
        double o = (c->omega[k] - c->omega[k0]) / (2 * M_PI * df);
        /* the offset becomes a loop count: bound it while it is still a double */
        if (!(fabs(o) <= (double)PV_NQ_MAX))
            pv_tool_fail(&tool, PV_ERR_USAGE,
                         "harmonics at %g and %g Hz lie %.3g frequency steps (df = %g Hz) apart, more "
                         "than one spectrum frame can hold (%ld): choose one with harmonic=",
                         c->omega[k0] / (2 * M_PI), c->omega[k] / (2 * M_PI), o, df, (long)PV_NQ_MAX);
        if (fabs(o - round(o)) > 1e-6)
            pv_tool_fail(&tool, PV_ERR_USAGE,
                         "harmonics at %g and %g Hz do not share one frequency grid (df = %g Hz): "
                         "choose one with harmonic=", c->omega[k0] / (2 * M_PI),
                         c->omega[k] / (2 * M_PI), df);
        off[k] = lround(o);
        if (off[k] < *lo)
            *lo = off[k];
        if (off[k] + (long)c->nq - 1 > *hi)
            *hi = off[k] + (long)c->nq - 1;
    }
}

/* Sums the harmonics of component oc at receiver r, case h, into dst (nf
 * frequencies from index first). */
static void spectrum_series(const collected *c, const outcomp *oc, size_t r, size_t h, int hsel, const long *off,
                            long first, size_t nf, double complex *dst)
{
    for (size_t k = 0; k < c->nk; k++) {
        if (hsel >= 0 && (size_t)hsel != k)
            continue;
        size_t e = lidx(c, oc->base, r, h, k);
        for (size_t n = 0; n < c->nq; n++) {
            long i = (long)n + off[k] - first;
            if (i < 0 || i >= (long)nf)
                continue;
            double w = c->omega[k] + c->q[n] * c->V;
            double complex v = c->L[n * c->per + e] / c->V;
            if (oc->deriv)
                v *= oc->deriv == 1 ? -I * w : -w * w;
            dst[i] += v;
        }
    }
}

/* The receiver spectrum (1/V) L_h((w - Omega_h)/V) (-i w)^k on f = w / 2 pi >= 0,
 * harmonics summed on one frequency grid. */
static void spectrum(const collected *c, const outcomp *oc, size_t noc, int hsel, pv_frame *out)
{
    pv_err err = {0};
    double df = c->dq * c->V / (2 * M_PI);
    size_t k0 = hsel >= 0 ? (size_t)hsel : 0;
    double fbase = (c->omega[k0] + c->q[0] * c->V) / (2 * M_PI);
    long lo, hi, *off = pv_tool_alloc(&tool, c->nk, sizeof *off);
    harmonic_offsets(c, hsel, df, off, &lo, &hi);
    long first = lo; /* the first index with f >= 0 */
    while (first <= hi && fbase + (double)first * df < -1e-9 * df)
        first++;
    if (first > hi)
        pv_tool_fail(&tool, PV_ERR_USAGE, "the spectrum has no frequencies >= 0");
    size_t nf = (size_t)(hi - first + 1);
    if (pv_frame_init(out, PV_KIND_SPECTRUM, PV_C128, nf * noc * c->nr * c->nh, &err))
        pv_tool_die(&tool, &err);
    double complex *S = out->data;
    for (size_t h = 0; h < c->nh; h++)
        for (size_t r = 0; r < c->nr; r++)
            for (size_t o = 0; o < noc; o++)
                spectrum_series(c, &oc[o], r, h, hsel, off, first, nf, S + nf * (o + noc * (r + c->nr * h)));
    pv_frame_set_axis(out, 1, "f", nf, fbase + (double)first * df, df, "Hz");
    set_common_axes(out, c, oc, noc);
    pv_meta_set(&out->meta, "units",
                "per rad/s of w: ux uy uz: m s, vx vy vz: m, ax ay az: m/s, pf: Pa s");
    pv_meta_set(&out->meta, "spectrum.definition",
                "u(w) = (1/V) L((w - Omega)/V), u(t) = (1/2pi) int u(w) exp(-i w t) dw; f = w/2pi >= 0 kept");
    free(off);
}

/* kind=transfer: axes quantity (point_re, point_im, point_abs, line) x
 * component x receiver x hydraulic. */
static void transfer(const collected *c, const outcomp *oc, size_t noc, int hsel, pv_frame *out)
{
    static const char *const qs[] = {"point_re", "point_im", "point_abs", "line"};
    pv_err err = {0};
    if (pv_frame_init(out, PV_KIND_STAT, PV_F64, 4 * noc * c->nr * c->nh, &err))
        pv_tool_die(&tool, &err);
    double complex *X = pv_tool_alloc(&tool, c->nq, sizeof *X);
    for (size_t h = 0; h < c->nh; h++)
        for (size_t r = 0; r < c->nr; r++)
            for (size_t o = 0; o < noc; o++) {
                series_spectrum(c, &oc[o], r, h, hsel, X);
                double complex P = 0;
                double e = 0;
                for (size_t n = 0; n < c->nq; n++) {
                    P += X[n];
                    e += pv_cabs2(X[n]);
                }
                P *= c->dq / (2 * M_PI);
                double *d = (double *)out->data + 4 * (o + noc * (r + c->nr * h));
                d[0] = creal(P);
                d[1] = cimag(P);
                d[2] = cabs(P);
                d[3] = sqrt(e * c->dq / (2 * M_PI));
                for (int i = 0; i < 4; i++)
                    if (!isfinite(d[i]))
                        pv_tool_fail(&tool, PV_ERR_RUNTIME, "the transfer of %s at %s is not finite", oc[o].name,
                                     c->recv.labels[r]);
            }
    free(X);
    pv_frame_set_axis_labels(out, 1, "quantity", 4, qs);
    set_common_axes(out, c, oc, noc);
    pv_meta_set(&out->meta, "stat.measure", "transfer");
    pv_meta_set(&out->meta, "units",
                "point: the component's unit per unit load (N); line: that times m^0.5 (per N/m^0.5)");
    pv_meta_set(&out->meta, "transfer.definition",
                "point = (1/2pi) sum X(q) dq at x = 0, t = 0; line = sqrt((1/2pi) sum |X(q)|^2 dq)");
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    const char *name;
    FILE *fp = pv_tool_open_input(&tool, a, &name);
    collected c;
    memset(&c, 0, sizeof c);
    outcomp oc[32];
    size_t noc = 0;
    collect(fp, name, a, &c, oc, &noc);
    if (fp != stdin)
        fclose(fp);
    int hsel = (int)pv_get_int(a, "harmonic");
    int kind = pv_get_choice(a, "kind");
    pv_frame fh, fs;
    memset(&fh, 0, sizeof fh);
    memset(&fs, 0, sizeof fs);
    /* both frames are complete before anything is written */
    if (kind == 0 || kind == 2) {
        history(&c, oc, noc, hsel, a, &fh);
        put_meta(&fh, &c, argc, argv);
    }
    if (kind == 1 || kind == 2) {
        spectrum(&c, oc, noc, hsel, &fs);
        put_meta(&fs, &c, argc, argv);
    }
    if (kind == 3) {
        transfer(&c, oc, noc, hsel, &fs);
        put_meta(&fs, &c, argc, argv);
    }
    pv_err err = {0};
    pv_tool_refuse_terminal_output(&tool);
    pv_writer *wr = pv_writer_new(stdout, "<stdout>", (int)pv_get_int(a, "compress"));
    if (!wr)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    if ((fh.data && pv_write(wr, &fh, &err)) || (fs.data && pv_write(wr, &fs, &err)) ||
        pv_writer_close(wr, &err))
        pv_tool_die(&tool, &err);
    pv_frame_free(&fh);
    pv_frame_free(&fs);
    pv_frame_free(&c.first);
    pv_axis_free(&c.comp);
    pv_axis_free(&c.recv);
    pv_axis_free(&c.hyd);
    free(c.q);
    free(c.L);
    free(c.ground);
    free(c.omega);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
