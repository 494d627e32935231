/* pvbuild: from the free field into a building. Reads history frames
 * (pvifft, pvrsample) and writes the histories of a rigid foundation on the
 * same ground, or of a floor above it, as history frames that pvstat and
 * pvassess read like any other; or applies the manuals' empirical factors.
 * docs/BUILDING.md. */
#include <complex.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bldmodel.h"
#include "bldtransfer.h"
#include "casemeta.h"
#include "chainframe.h"
#include "history.h"
#include "sitefile.h"
#include "textfile.h"
#include "tool.h"

static const pv_param params[] = {
    {"model", PV_P_CHOICE, "physical", PV_U_NONE, 1, 0, "physical|empirical",
     "the rigid foundation on the stream's ground and a floor resonator, or a building file's factors"},
    {"at", PV_P_CHOICE, "floor", PV_U_NONE, 1, 0, "foundation|floor", "the foundation's motion or a floor's"},
    {"floor", PV_P_INT, "0", PV_U_NONE, 0, 99, NULL, "the floor: 0 the ground floor, k the k-th above it"},
    {"storeys", PV_P_INT, "1", PV_U_NONE, 1, 100, NULL, "the building's storeys above ground (floor < storeys)"},
    {"building", PV_P_STRING, "fta-masonry", PV_U_NONE, 1, 0, NULL,
     "model=empirical: a building file or a preset (none, fta-wood, fta-commercial, fta-masonry, ...)"},
    {"show", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "print building='s file (a preset's text to edit) and exit"},
    {"length", PV_P_DOUBLE, "10", PV_U_LENGTH, 0.1, 500, NULL, "the foundation's length along the track, m"},
    {"width", PV_P_DOUBLE, "10", PV_U_LENGTH, 0.1, 500, NULL,
     "its width across the track, m; the input's receivers are its Gauss-Chebyshev nodes"},
    {"y0", PV_P_DOUBLE, "", PV_U_LENGTH, -1e4, 1e4, NULL,
     "the footprint's centre across the track, m (unset: the mean of every surface receiver, all of them nodes)"},
    {"nodes", PV_P_INT, "3", PV_U_NONE, 1, 64, NULL, "with y0=: the Gauss-Chebyshev nodes to find among the receivers"},
    {"mass", PV_P_DOUBLE, "0", PV_U_NONE, 0, 1e10, NULL, "the building's mass on the foundation, kg (0: massless)"},
    {"passage", PV_P_CHOICE, "auto", PV_U_NONE, 1, 0, "auto|on|off",
     "the along-track average J0(w a/V) (auto: on for a constant-load stream, load.omega = 0)"},
    {"soil", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "the ground: a soil or site preset or a site file (empty: the stream's own)"},
    {"f0", PV_P_DOUBLE, "20", PV_U_FREQ, 0, 500, NULL, "the floor's natural frequency, Hz (0: no resonance)"},
    {"zeta", PV_P_DOUBLE, "0.05", PV_U_NONE, 0.001, 0.9, NULL, "the floor's damping ratio"},
    {"storey", PV_P_DOUBLE, "-2", PV_U_NONE, -20, 10, NULL, "dB per storey, floors 1-5 (FTA: -2, from memory)"},
    {"storey_high", PV_P_DOUBLE, "-1", PV_U_NONE, -20, 10, NULL, "dB per storey above the fifth (FTA: -1)"},
    {"fmax", PV_P_DOUBLE, "400", PV_U_FREQ, 2, 1e4, NULL,
     "the top of the compliance's frequency grid, Hz (held above it, where the mass dominates)"},
    {"wrap", PV_P_CHOICE, "auto", PV_U_NONE, 1, 0, "auto|anti|periodic|zero",
     "the record's extension for filtering (auto: anti-periodic for load.omega = 0, else zeros)"},
    {"print", PV_P_CHOICE, "histories", PV_U_NONE, 1, 0, "histories|bands",
     "bands: a table per one-third octave of the physical transfer (foundation, floor) beside building='s, dB"},
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the output (0: store)"},
};

static const pv_tool tool = {
    .name = "pvbuild",
    .purpose = "free field -> rigid foundation -> floor histories (or the manuals' empirical factors)",
    .synopsis = "pvbuild [key=value ...] [history.pv] > building.pv",
    .details =
        "model=physical: the input's receivers, at the surface, are the n Gauss-Chebyshev\n"
        "nodes y0 + (width/2) cos((2j-1) pi/2n) across the footprint (pvkernel receivers=);\n"
        "their mean, the along-track average J0(w a/V) (a = length/2) and the inertial\n"
        "transfer 1/(1 - w^2 mass C(w)) give the foundation's motion at (y0, 0), C the\n"
        "compliance of the rigid disc of the footprint's area on the stream's ground (its\n"
        "Green's functions, foundation.h). at=floor adds the floor's resonance (vertical)\n"
        "and the storeys' attenuation. model=empirical: each receiver's history times the\n"
        "building file's band factors (one-third octaves 4-315 Hz, ideal bands).\n"
        "Output: history frames as pvifft's, for pvstat and pvassess.",
    .example = "pvkernel speed=100km/h y=16 | pvcouple | pvload train=ice3 | pvifft components=vz | "
               "pvbuild width=8 length=12 mass=4e5 at=floor f0=18 | pvstat measure=kbf",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 1,
    .reads_frames = 1,
};

typedef struct {
    const pv_args *a;
    int physical, floor, passage_req, wrap_req;
    pv_bld_emp emp;
    pv_foundation F;
    pv_bld_ground g;
    int have_ground;
    double fmax_built;
    char grade;
} job;

static void parse_job(job *jb, const pv_args *a)
{
    memset(jb, 0, sizeof *jb);
    pv_err err = {0};
    jb->a = a;
    jb->physical = pv_get_choice(a, "model") == 0;
    jb->floor = pv_get_choice(a, "at") == 0 ? -1 : (int)pv_get_int(a, "floor");
    if (jb->floor >= pv_get_int(a, "storeys"))
        pv_tool_fail(&tool, PV_ERR_USAGE, "floor=%d: a building of storeys=%ld has floors 0 .. %ld", jb->floor,
                     pv_get_int(a, "storeys"), pv_get_int(a, "storeys") - 1);
    jb->passage_req = pv_get_choice(a, "passage");
    jb->wrap_req = pv_get_choice(a, "wrap");
    int table = pv_get_choice(a, "print") == 1;
    if ((table || !jb->physical) && pv_bld_emp_get(pv_get_string(a, "building"), &jb->emp, &err))
        pv_tool_die(&tool, &err);
    jb->F.a = pv_get_double(a, "length") / 2;
    jb->F.b = pv_get_double(a, "width") / 2;
    jb->F.mass = pv_get_double(a, "mass");
    jb->grade = jb->physical ? 'S' : pv_bld_emp_grade(&jb->emp, jb->floor);
}

/* The ground under the foundation: soil= or the stream's own (a layered
 * site by its soil.name, checked against the stream's layers). */
static int ground_of(const pv_history *h, const char *soil_arg, pv_soil *soil, pv_site *site, pv_err *err)
{
    long nl = 0;
    const char *name = soil_arg && soil_arg[0] ? soil_arg : pv_meta_get(&h->f.meta, "soil.name");
    if (pv_meta_get_long(&h->f.meta, "site.layers", &nl))
        nl = 0;
    if (!(soil_arg && soil_arg[0]) && nl == 0)
        return pv_meta_get_soil(&h->f.meta, soil, err) ? -1 : 0;
    if (!name)
        return pv_fail(err, PV_ERR_USAGE, "%s names no soil (soil.name): give soil=", h->where);
    int r = pv_site_named(name, site, err);
    if (r < 0)
        return -1;
    if (!(soil_arg && soil_arg[0]) && site->nl != nl)
        return pv_fail(err, PV_ERR_USAGE, "%s: soil.name=%s has %d layers where the stream has %ld: give soil=",
                       h->where, name, site->nl, nl);
    if (r == 1) { /* a homogeneous preset */
        *soil = site->half;
        return 0;
    }
    return 1;
}

static void hydraulic_cases(const pv_history *h, pv_hydraulic *hyd)
{
    for (size_t k = 0; k < h->nh; k++) {
        int c = pv_hydraulic_from_name(h->ca.ax[3].labels[k]);
        if (c < 0 || h->nh > PV_HYD_COUNT)
            pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: hydraulic case '%s' is not one pvbuild knows", h->where,
                         h->ca.ax[3].labels[k]);
        hyd[k] = (pv_hydraulic)c;
    }
}

/* The foundation's compliance grid to the record's Nyquist frequency, built
 * for the first frame and again only for a frame that reaches higher. */
static void build_ground(job *jb, const pv_history *h)
{
    double fmax = fmin(1 / (2 * h->dt), pv_get_double(jb->a, "fmax"));
    fmax = fmax > 2 ? fmax : 2;
    if (jb->have_ground && fmax <= jb->fmax_built)
        return;
    if (jb->have_ground)
        pv_bld_ground_free(&jb->g);
    pv_err err = {0};
    pv_soil soil;
    pv_site site;
    int layered = ground_of(h, pv_get_string(jb->a, "soil"), &soil, &site, &err);
    pv_hydraulic hyd[PV_HYD_COUNT];
    hydraulic_cases(h, hyd);
    if (layered < 0 || pv_bld_ground_init(&jb->g, &soil, layered ? &site : NULL, &jb->F, (int)h->nh, hyd, fmax,
                                          &err))
        pv_tool_die(&tool, &err);
    jb->have_ground = 1;
    jb->fmax_built = fmax;
}

/* The receiver at the surface at y (1e-6 m), or -1. */
static long surface_receiver(const pv_history *h, double y, double b)
{
    for (size_t r = 0; r < h->nr; r++)
        if (h->z[r] == 0 && fabs(h->y[r] - y) <= 1e-6 * fmax(1, b))
            return (long)r;
    return -1;
}

/* The footprint's nodes among the receivers: with y0= the nodes= Gauss-
 * Chebyshev nodes about it (other receivers left aside), else every surface
 * receiver (z = 0; the track's and depth receivers aside), which must then
 * be the nodes about their mean. Returns their count (indices in sel). */
static size_t footprint_nodes(const job *jb, const pv_history *h, size_t *sel, double *y0)
{
    size_t n = 0;
    double b = jb->F.b;
    if (pv_is_set(jb->a, "y0")) {
        *y0 = pv_get_double(jb->a, "y0");
        n = (size_t)pv_get_int(jb->a, "nodes");
    } else {
        *y0 = 0;
        for (size_t r = 0; r < h->nr; r++)
            if (h->z[r] == 0)
                *y0 += h->y[r], n++;
        if (!n)
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s has no receiver at the surface (z = 0) for the foundation",
                         h->where);
        *y0 /= (double)n;
    }
    double *want = pv_tool_alloc(&tool, n, sizeof *want);
    pv_foundation_nodes(*y0, b, (int)n, want);
    for (size_t i = 0; i < n; i++) {
        long r = surface_receiver(h, want[i], b);
        if (r < 0) {
            char list[1024] = "";
            for (size_t s = 0; s < n && strlen(list) < sizeof list - 40; s++)
                snprintf(list + strlen(list), sizeof list - strlen(list), "%s%.16g", s ? "," : "", want[s]);
            pv_tool_fail(&tool, PV_ERR_USAGE, "%s: the surface receivers are not the %zu Gauss-Chebyshev nodes of "
                         "width=%g m about y0 = %g m: give pvkernel y=%s", h->where, n, 2 * b, *y0, list);
        }
        sel[i] = (size_t)r;
    }
    if (!pv_is_set(jb->a, "y0"))
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < i; j++)
                if (sel[i] == sel[j])
                    pv_tool_fail(&tool, PV_ERR_USAGE, "%s: two nodes on one receiver", h->where);
    free(want);
    return n;
}

typedef struct {
    const job *jb;
    const pv_bld_phys *m;
    int dir, h;
} response_ctx;

static double complex response(double f, const void *vctx)
{
    const response_ctx *c = vctx;
    if (c->m)
        return pv_bld_phys_transfer(c->m, c->dir, c->h, f);
    return pow(10, pv_bld_emp_db(&c->jb->emp, pv_bld_band_of(f), c->jb->floor) / 20);
}

static int direction(const pv_history *h, size_t c)
{
    const char *l = h->ca.ax[1].labels[c];
    if (strlen(l) != 2 || !strchr("uva", l[0]) || !strchr("xyz", l[1]))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: component '%s' has no building transfer (displacements, "
                     "velocities and accelerations ux .. az only)", h->where, l);
    return l[1] - 'x';
}

/* Whether the stream is of constant loads (load.omega = 0): the passage
 * average and the anti-periodic record need it. */
static int constant_loads(const pv_history *h)
{
    double om;
    return pv_meta_get_double(&h->f.meta, "load.omega", &om) == 0 && om == 0;
}

static void set_model(const job *jb, const pv_history *h, pv_bld_phys *m, double *V)
{
    const pv_args *a = jb->a;
    memset(m, 0, sizeof *m);
    m->g = &jb->g;
    m->floor = jb->floor;
    m->f0 = pv_get_double(a, "f0");
    m->zeta = pv_get_double(a, "zeta");
    m->storey = pv_get_double(a, "storey");
    m->storey_high = pv_get_double(a, "storey_high");
    int pass = jb->passage_req == 1 || (jb->passage_req == 0 && constant_loads(h));
    if (pass && !constant_loads(h))
        pv_tool_fail(&tool, PV_ERR_USAGE, "%s: passage=on needs a stream of constant loads (load.omega = 0): "
                     "the free field is then u(x - V t)", h->where);
    if (pass && (pv_meta_get_double(&h->f.meta, "load.speed", V) || !(*V > 0)))
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s lacks a positive load.speed for the passage average", h->where);
    m->V = pass ? *V : 0;
}

/* One output series: the receivers' mean (the physical foundation) or
 * receiver r alone (empirical), filtered by the transfer. */
static void series_out(const job *jb, const pv_history *h, const pv_bld_phys *m, size_t c, size_t r, size_t k,
                       const size_t *sel, size_t nsel, pv_rfft *w2, double *buf, double *out)
{
    size_t N = h->N, n = m ? nsel : 1;
    double *x = buf + 2 * N;
    memset(x, 0, N * sizeof *x);
    for (size_t s = 0; s < n; s++) {
        const double *v = pv_history_series(h, c, m ? sel[s] : r, k);
        for (size_t i = 0; i < N; i++)
            x[i] += v[i] / (double)n;
    }
    int wrap = jb->wrap_req ? jb->wrap_req - 1 : constant_loads(h) ? PV_EXT_ANTI : PV_EXT_ZERO;
    response_ctx ctx = {jb, m, direction(h, c), (int)k};
    pv_bld_filter(w2, x, N, h->dt, (pv_extension)wrap, response, &ctx, out, buf);
}

static void stamp(const job *jb, const pv_history *h, const pv_bld_phys *m, pv_frame *out)
{
    const pv_args *a = jb->a;
    pv_meta *mt = &out->meta;
    int wrap = jb->wrap_req ? jb->wrap_req - 1 : constant_loads(h) ? PV_EXT_ANTI : PV_EXT_ZERO;
    static const char *const wraps[] = {"anti-periodic", "periodic", "zeros"};
    pv_meta_set(mt, "building.model", "%s", m ? "physical" : "empirical");
    pv_meta_set(mt, "building.at", jb->floor < 0 ? "foundation" : "floor %d", jb->floor);
    pv_meta_set(mt, "building.grade", "%c", jb->grade);
    pv_meta_set(mt, "building.wrap", "%s", wraps[wrap]);
    if (!m) {
        pv_meta_set(mt, "building.file", "%s", jb->emp.name);
        return;
    }
    pv_meta_set(mt, "building.foundation", "length %.17g width %.17g mass %.17g (disc a = %.17g)",
                2 * jb->F.a, 2 * jb->F.b, jb->F.mass, pv_foundation_radius(&jb->F));
    pv_meta_set(mt, "building.passage", m->V > 0 ? "J0(w a/V), V = %.17g" : "off", m->V);
    if (jb->floor >= 0)
        pv_meta_set(mt, "building.floor", "f0 %.17g zeta %.17g storey %.17g storey_high %.17g",
                    pv_get_double(a, "f0"), pv_get_double(a, "zeta"), m->storey, m->storey_high);
}

static void write_frame(job *jb, pv_history *h, pv_writer *wr)
{
    pv_err err = {0};
    pv_bld_phys m;
    double V = 0, y0 = 0;
    size_t *sel = pv_tool_alloc(&tool, h->nr + 64, sizeof *sel), nsel = 0;
    if (jb->physical) {
        nsel = footprint_nodes(jb, h, sel, &y0);
        build_ground(jb, h);
        set_model(jb, h, &m, &V);
    }
    size_t N = h->N, nr = jb->physical ? 1 : h->nr, nser = h->nc * nr * h->nh;
    pv_frame out;
    if (pv_frame_init(&out, PV_KIND_HISTORY, PV_F64, (uint64_t)N * nser, &err))
        pv_tool_die(&tool, &err);
    pv_rfft *w2 = pv_rfft_new(2 * N, &err);
    if (!w2)
        pv_tool_die(&tool, &err);
    double *buf = pv_tool_alloc(&tool, 3 * N, sizeof *buf), *u = out.data;
    for (size_t k = 0; k < h->nh; k++)
        for (size_t r = 0; r < nr; r++)
            for (size_t c = 0; c < h->nc; c++)
                series_out(jb, h, jb->physical ? &m : NULL, c, r, k, sel, nsel, w2, buf,
                           u + N * (c + h->nc * (r + nr * k)));
    static const char *const drop[] = {"receivers.y", "receivers.z", "error.estimate", NULL};
    if (pv_meta_copy_case(&out.meta, &h->f.meta, jb->physical ? drop : drop + 3, 1))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    pv_frame_set_axis(&out, 1, "t", N, h->t0, h->dt, "s");
    pv_frame_set_axis_labels(&out, 2, "component", h->nc, (const char *const *)h->ca.ax[1].labels);
    char rname[PV_RECEIVER_NAME_MAX];
    const char *one[1] = {rname};
    pv_receiver_name(rname, y0, 0);
    pv_frame_set_axis_labels(&out, 3, "receiver", nr, jb->physical ? one : (const char *const *)h->ca.ax[2].labels);
    pv_frame_set_axis_labels(&out, 4, "hydraulic", h->nh, (const char *const *)h->ca.ax[3].labels);
    double zero = 0;
    if (jb->physical && (pv_meta_put_list(&out.meta, "receivers.y", &y0, 1) ||
                         pv_meta_put_list(&out.meta, "receivers.z", &zero, 1)))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    stamp(jb, h, jb->physical ? &m : NULL, &out);
    pv_tool_history(&tool, &out);
    if (pv_write(wr, &out, &err))
        pv_tool_die(&tool, &err);
    pv_frame_free(&out);
    pv_rfft_free(w2);
    free(buf);
    free(sel);
}

/* The band's energy mean of |H|^2 as dB (64 points in lg f). */
static double band_db(const pv_bld_phys *m, int dir, int h, int b)
{
    double lo = pv_band_lo(b), r = log(pv_band_hi(b) / lo), s = 0, wsum = 0;
    for (int i = 0; i < 64; i++) {
        double f = lo * exp(r * (i + 0.5) / 64), x = cabs(pv_bld_phys_transfer(m, dir, h, f));
        s += x * x * f;
        wsum += f;
    }
    return 10 * log10(s / wsum);
}

/* print=bands: the physical transfer of the first frame's ground and load
 * beside the building file's, per band, for the first hydraulic case. */
static void print_bands(job *jb, pv_history *h)
{
    pv_bld_phys m;
    double V = 0, y0;
    size_t *sel = pv_tool_alloc(&tool, h->nr + 64, sizeof *sel);
    footprint_nodes(jb, h, sel, &y0);
    free(sel);
    build_ground(jb, h);
    set_model(jb, h, &m, &V);
    int floor = jb->floor < 0 ? 0 : jb->floor;
    printf("# pvbuild print=bands: transfer from the free field (uniform across the footprint), dB; vertical\n"
           "# physical: length %g width %g mass %g, passage %s, floor %d (f0 %g Hz, zeta %g), hydraulic %s%s; "
           "empirical: %s (grade %c)\n"
           "# f[Hz] f_nominal[Hz] physical_foundation physical_floor empirical_foundation empirical_floor\n",
           2 * jb->F.a, 2 * jb->F.b, jb->F.mass, m.V > 0 ? "J0(w a/V)" : "off", floor, m.f0, m.zeta,
           h->ca.ax[3].labels[0], h->nh > 1 ? " (the first of the stream's cases)" : "", jb->emp.name,
           pv_bld_emp_grade(&jb->emp, floor));
    for (int b = 0; b < PV_NBANDS; b++) {
        m.floor = -1;
        double fd = band_db(&m, 2, 0, b);
        m.floor = floor;
        double fl = band_db(&m, 2, 0, b);
        printf("%.10g %s %.4f %.4f %.4f %.4f\n", pv_band_centre(b), pv_band_nominal(b), fd, fl,
               pv_bld_emp_db(&jb->emp, b, -1), pv_bld_emp_db(&jb->emp, b, floor));
    }
    if (fflush(stdout) || ferror(stdout))
        pv_tool_write_error(&tool, errno, "<stdout>");
}

static void show_building(const pv_args *a)
{
    pv_err err = {0};
    const char *name = pv_get_string(a, "building");
    const char *t = pv_bld_emp_preset_text(name);
    char *text = NULL, what[1024];
    snprintf(what, sizeof what, "building=%s (a file, or a preset: %s)", name, pv_bld_emp_preset_names());
    if (!t && pv_text_file_read(name, what, &text, &err))
        pv_tool_die(&tool, &err);
    if (fputs(t ? t : text, stdout) == EOF || fflush(stdout))
        pv_tool_write_error(&tool, errno, "<stdout>");
    free(text);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    if (pv_get_bool(a, "show")) {
        show_building(a);
        return 0;
    }
    job jb;
    parse_job(&jb, a);
    int table = pv_get_choice(a, "print") == 1;
    if (!table)
        pv_tool_refuse_terminal_output(&tool);
    pv_err err = {0};
    const char *name;
    FILE *fp;
    pv_reader *rd = pv_tool_open_reader(&tool, pv_args_nfiles(a) ? pv_args_file(a, 0) : NULL, &name, &fp);
    pv_writer *wr = table ? NULL : pv_writer_new(stdout, "<stdout>", (int)pv_get_int(a, "compress"));
    if (!table && !wr)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    pv_history h;
    memset(&h, 0, sizeof h);
    int rc;
    long k = 0;
    while ((rc = pv_read(rd, &h.f, &err)) == 1) {
        snprintf(h.where, sizeof h.where, "%s frame %ld", name, k++);
        if (pv_history_load(&h, h.where, &err)) /* a frame of another kind: "FILE frame K needs ..." */
            pv_tool_die(&tool, &err);
        if (table) {
            print_bands(&jb, &h);
            pv_history_clear(&h);
            break;
        }
        write_frame(&jb, &h, wr);
        pv_history_clear(&h);
    }
    if (rc < 0)
        pv_tool_die(&tool, &err);
    if (k == 0)
        pv_tool_fail(&tool, PV_ERR_FORMAT, "%s: no frames (an empty stream)", name);
    if (wr && pv_writer_close(wr, &err))
        pv_tool_die(&tool, &err);
    pv_tool_close_reader(rd, fp);
    if (jb.have_ground)
        pv_bld_ground_free(&jb.g);
    return 0;
}
