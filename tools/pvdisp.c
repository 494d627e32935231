/* pvdisp: dispersion curves of the ground (a homogeneous soil or a layered
 * site): the surface waves' phase velocity and attenuation against
 * frequency, read from the peaks of the surface's vertical compliance
 * |u_z / t_z|(k) along real wave numbers, each peak named by the count of
 * the modes slower than it on an elastic site (dispersion.h), and the
 * critical speed estimate of Madshus & Kaynia: the first dip of the
 * fundamental mode's phase velocity. docs/SITES.md ("Dispersion curves")
 * says how and how well. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dispersion.h"
#include "layered.h"
#include "sitefile.h"
#include "tool.h"
#include "trackdisp.h"

static const pv_param params[] = {
    {"soil", PV_P_FILE, "paper", PV_U_NONE, 1, 0, PV_SOIL_PRESETS "|" PV_SITE_PRESETS,
     "soil preset, layered site preset (from site-paper on) or site file (docs/SITES.md)"},
    {"fmin", PV_P_DOUBLE, "1", PV_U_FREQ, 1e-3, 1e4, NULL, "lowest frequency"},
    {"fmax", PV_P_DOUBLE, "60", PV_U_FREQ, 1e-3, 1e4, NULL, "highest frequency"},
    {"nf", PV_P_INT, "60", PV_U_NONE, 1, 10000, NULL, "frequencies, evenly spaced from fmin to fmax"},
    {"cmin", PV_P_DOUBLE, "0", PV_U_SPEED, 0, 1e5, NULL,
     "slowest phase velocity searched (0: half the slowest medium's S speed)"},
    {"cmax", PV_P_DOUBLE, "0", PV_U_SPEED, 0, 1e5, NULL,
     "fastest phase velocity searched (0: the fastest medium's S speed)"},
    {"nk", PV_P_INT, "4000", PV_U_NONE, 100, 1000000, NULL, "wave numbers scanned per frequency (log-spaced)"},
    {"modes", PV_P_INT, "3", PV_U_NONE, 1, 20, NULL, "modes reported per frequency, from the slowest"},
    {"embankment", PV_P_CHOICE, "none", PV_U_NONE, 1, 0, "none|paper|paper-stiff",
     "the embankment as a surface layer over the whole width (pvcouple's presets: mu_e 5.4 or 54 MPa, "
     "nu 0.3, rho 1800, delta 0.03)"},
    {"d", PV_P_DOUBLE, "0.5", PV_U_LENGTH, 1e-3, 100, NULL, "embankment height (with embankment=)"},
    {"hydraulic", PV_P_CHOICE, "permeable", PV_U_NONE, 1, 0, "permeable|impermeable",
     "surface condition of a saturated top"},
    {"track", PV_P_CHOICE, "none", PV_U_NONE, 1, 0, "none|" PV_TRACK_BEAMS_PRESETS,
     "the track's own dispersion, beams on a foundation (docs/SITES.md): its first crossing with mode 1 "
     "is the critical speed estimate beside the dip; ballasted, slab, beam: presets of the keys below"},
    {"rail_EI", PV_P_DOUBLE, "", PV_U_NONE, 1e3, 1e12, NULL, "both rails' bending stiffness, N m^2 (preset)"},
    {"rail_m", PV_P_DOUBLE, "", PV_U_NONE, 1, 1e6, NULL, "both rails' mass, kg/m (preset)"},
    {"pad_k", PV_P_DOUBLE, "", PV_U_STRESS, 0, 1e13, NULL,
     "pad stiffness per metre of track, N/m^2 (0: the rails fixed to the sleepers; preset)"},
    {"sleeper_m", PV_P_DOUBLE, "", PV_U_NONE, 0, 1e6, NULL, "sleeper (or slab) mass per metre, kg/m (preset)"},
    {"slab_EI", PV_P_DOUBLE, "", PV_U_NONE, 0, 1e13, NULL, "slab bending stiffness, N m^2 (0: sleepers; preset)"},
    {"ballast_E", PV_P_DOUBLE, "", PV_U_STRESS, 1e3, 1e12, NULL, "ballast Young's modulus (preset)"},
    {"ballast_h", PV_P_DOUBLE, "", PV_U_LENGTH, 0, 10, NULL, "ballast thickness (0: none; preset)"},
    {"ballast_rho", PV_P_DOUBLE, "", PV_U_DENSITY, 1, 1e5, NULL, "ballast density (preset)"},
    {"ballast_w", PV_P_DOUBLE, "", PV_U_LENGTH, 1e-3, 100, NULL, "ballast width carrying the sleepers (preset)"},
    {"kf", PV_P_DOUBLE, "0", PV_U_STRESS, 0, 1e13, NULL,
     "Winkler foundation under the track, N/m^2 per metre (0: none, the track's own dispersion)"},
    {"format", PV_P_CHOICE, "text", PV_U_NONE, 1, 0, "text|frame",
     "text: a gnuplot table; frame: a stat frame (frequency x quantity x mode)"},
};

static const pv_tool tool = {
    .name = "pvdisp",
    .purpose = "dispersion curves and the critical speed of a (layered) ground",
    .synopsis = "pvdisp [key=value ...] > dispersion.txt",
    .details =
        "For each frequency f scans real wave numbers k between 2 pi f / cmax and 2 pi f / cmin\n"
        "and finds the peaks of the surface compliance |u_z/t_z|: each peak is a surface-wave\n"
        "mode, its phase velocity c = 2 pi f / k (refined by a parabola through the peak) and\n"
        "its attenuation the peak's half-power half-width in k (1/m). On a site of elastic\n"
        "media the modes are numbered by counting the undamped site's modes slower than each\n"
        "trial speed (Wittrick-Williams), so mode 1 is the fundamental even where the scan\n"
        "misses it (nan, and a warning: a branch not followed); an undamped site's modes are\n"
        "the count's roots. A saturated site's modes are its peaks from the slowest. The\n"
        "critical speed estimate is the first dip of mode 1 over the frequencies (its first\n"
        "local minimum, Madshus & Kaynia). With track=, the track's free-wave dispersion as\n"
        "undamped beams (rails on pads on sleepers or a slab on a ballast column on kf) and\n"
        "its first crossing with mode 1 over the frequencies, linear between them: the\n"
        "crossing estimate (Mezher et al. 2016), with its frequency, beside the dip. Text: one\n"
        "row per frequency, f, then c and attenuation of each mode (nan where it is not found),\n"
        "then the track's c with track=; the estimates in the header.",
    .example = "pvdisp soil=mezher2016 track=ballasted fmax=40 | gnuplot -e \"plot '-' u 1:2 w l\"",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 0,
    .reads_frames = 0,
};

static double slowest_cs(const pv_site *s, int fastest)
{
    double c = pv_soil_cs(&s->half);
    for (int i = 0; i < s->nl; i++) {
        double ci = pv_soil_cs(&s->layer[i]);
        c = fastest ? fmax(c, ci) : fmin(c, ci);
    }
    return c;
}

/* |u_z/t_z| at the surface for wave number k (rotated frame). */
static double compliance(const pv_ground_freq *hf, pv_hydraulic hyd, double k)
{
    double complex A[3][3], sh;
    pv_green_rotated(hf, hyd, k, 0.0, A, &sh);
    return cabs(A[1][1]);
}

typedef struct {
    double k, att, peak;
} mode;

/* The peaks of |G|(k) on the log grid, sorted from the slowest (largest k). */
static int find_modes(const pv_ground_freq *hf, pv_hydraulic hyd, double k0, double k1, int nk, int maxm,
                      double *g, double *kk, mode *out)
{
    double r = pow(k1 / k0, 1.0 / (nk - 1));
    for (int i = 0; i < nk; i++) {
        kk[i] = k0 * pow(r, i);
        g[i] = compliance(hf, hyd, kk[i]);
    }
    int n = 0;
    for (int i = nk - 2; i >= 1 && n < maxm; i--) {
        if (!(g[i] > g[i - 1] && g[i] >= g[i + 1])) continue;
        /* a parabola through the three samples in (log k, log |G|) */
        double y0 = log(g[i - 1]), y1 = log(g[i]), y2 = log(g[i + 1]);
        double den = y0 - 2 * y1 + y2, t = den < 0 ? 0.5 * (y0 - y2) / den : 0;
        mode m = {kk[i] * pow(r, t), NAN, g[i]};
        /* half-power points: |G|^2 = |G_peak|^2 / 2, linearly between samples */
        double half = g[i] / sqrt(2.0), kl = NAN, kr = NAN;
        for (int j = i; j > 0; j--)
            if (g[j - 1] <= half) {
                kl = kk[j - 1] + (half - g[j - 1]) / (g[j] - g[j - 1]) * (kk[j] - kk[j - 1]);
                break;
            } else if (g[j - 1] > g[j]) break; /* another peak first */
        for (int j = i; j < nk - 1; j++)
            if (g[j + 1] <= half) {
                kr = kk[j] + (g[j] - half) / (g[j] - g[j + 1]) * (kk[j + 1] - kk[j]);
                break;
            } else if (g[j + 1] > g[j]) break;
        m.att = 0.5 * (kr - kl);
        out[n++] = m;
    }
    return n;
}

/* Embankment= as a dry surface layer over the whole width: where the track's own stiffness enters. */
static void add_embankment(const pv_args *a, pv_site *site)
{
    int emb = pv_get_choice(a, "embankment");
    if (!emb) return;
    pv_err err = {0};
    if (site->nl == PV_SITE_LAYERS_MAX)
        pv_tool_fail(&tool, PV_ERR_USAGE, "embankment= needs room for one more layer (at most %d)", PV_SITE_LAYERS_MAX);
    memmove(site->h + 1, site->h, (size_t)site->nl * sizeof site->h[0]);
    memmove(site->layer + 1, site->layer, (size_t)site->nl * sizeof site->layer[0]);
    double mu = emb == 2 ? 54e6 : 5.4e6, nu = 0.3;
    site->layer[0] = (pv_soil){.mu = mu, .lambda = 2 * mu * nu / (1 - 2 * nu), .rho = 1800, .delta = 0.03, .elastic = 1};
    site->h[0] = pv_get_double(a, "d");
    site->nl++;
    if (pv_site_check(site, &err)) pv_tool_die(&tool, &err);
}

/* track=: the preset, then each key given. 0 for none. */
static int track_from_args(const pv_args *a, pv_track_beams *t)
{
    static const char *const keys[] = {"rail_EI", "rail_m", "pad_k", "sleeper_m", "slab_EI",
                                       "ballast_E", "ballast_h", "ballast_rho", "ballast_w", "kf"};
    if (!pv_get_choice(a, "track")) {
        for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
            if (pv_is_set(a, keys[i])) pv_tool_fail(&tool, PV_ERR_USAGE, "%s= needs track=", keys[i]);
        return 0;
    }
    pv_track_beams_preset(pv_get_string(a, "track"), t);
    double *v[] = {&t->EI_r, &t->m_r, &t->k_pad, &t->m_s, &t->EI_s, &t->E_b, &t->h_b, &t->rho_b, &t->w_b, &t->kf};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (pv_is_set(a, keys[i]) || i == 9) *v[i] = pv_get_double(a, keys[i]);
    pv_err err = {0};
    if (pv_track_beams_check(t, &err)) pv_tool_die(&tool, &err);
    return 1;
}

typedef struct {
    pv_site site, undamped; /* the site, and it without damping (the count's) */
    int countable, damped;  /* the modes are numbered by the count; some medium has delta > 0 */
    char why[80];           /* why not countable */
    double max_delta;
    pv_hydraulic hyd;
    double fmin, fmax, cmin, cmax;
    int nf, nk, maxm, npeaks;
    double *g, *kk, *res, *fs; /* scan buffers; res [f][c, att][mode]; fs the frequencies */
    mode *ms;
    size_t unfollowed;      /* (frequency, mode) pairs the count has and the scan missed */
    double first_unfollowed; /* its first frequency */
    int first_unfollowed_mode;
    int has_track;          /* track= */
    pv_track_beams track;
    double *ct;             /* the track's c per frequency */
    double fcross, ccross;  /* its first crossing with mode 1, NAN if none */
} disp_run;

static void setup(const pv_args *a, disp_run *r)
{
    pv_err err = {0};
    memset(r, 0, sizeof *r);
    if (pv_site_named(pv_get_string(a, "soil"), &r->site, &err) < 0) pv_tool_die(&tool, &err);
    add_embankment(a, &r->site);
    r->fmin = pv_get_double(a, "fmin");
    r->fmax = pv_get_double(a, "fmax");
    if (!(r->fmax >= r->fmin)) pv_tool_fail(&tool, PV_ERR_USAGE, "fmax=%g Hz is below fmin=%g Hz", r->fmax, r->fmin);
    r->nf = (int)pv_get_int(a, "nf");
    r->nk = (int)pv_get_int(a, "nk");
    r->maxm = (int)pv_get_int(a, "modes");
    r->cmin = pv_get_double(a, "cmin");
    r->cmax = pv_get_double(a, "cmax");
    if (r->cmin == 0) r->cmin = 0.5 * slowest_cs(&r->site, 0);
    if (r->cmax == 0) r->cmax = slowest_cs(&r->site, 1);
    if (!(r->cmax > r->cmin)) pv_tool_fail(&tool, PV_ERR_USAGE, "cmax=%g m/s must exceed cmin=%g m/s", r->cmax, r->cmin);
    r->hyd = pv_get_choice(a, "hydraulic") ? PV_HYD_IMPERMEABLE : PV_HYD_PERMEABLE;
    r->countable = pv_disp_countable(&r->site, r->why, sizeof r->why);
    r->undamped = r->site;
    for (int i = 0; i <= r->site.nl; i++) {
        pv_soil *m = i < r->site.nl ? &r->undamped.layer[i] : &r->undamped.half;
        r->max_delta = fmax(r->max_delta, m->delta);
        m->delta = 0;
    }
    r->damped = r->max_delta > 0;
    r->npeaks = r->countable ? 4 * r->maxm + 8 : r->maxm; /* every peak, to be named by the count */
    r->g = pv_tool_alloc(&tool, (size_t)r->nk, sizeof *r->g);
    r->kk = pv_tool_alloc(&tool, (size_t)r->nk, sizeof *r->kk);
    r->res = pv_tool_alloc(&tool, (size_t)r->nf * 2 * r->maxm, sizeof *r->res);
    r->fs = pv_tool_alloc(&tool, (size_t)r->nf, sizeof *r->fs);
    r->ms = pv_tool_alloc(&tool, (size_t)r->npeaks, sizeof *r->ms);
    r->has_track = track_from_args(a, &r->track);
    r->ct = pv_tool_alloc(&tool, (size_t)r->nf, sizeof *r->ct);
}

/* Mode j's peak among the scan's: the one nearest the count's root cj, if it
 * is nearer cj than the neighbouring roots and within the shift that the
 * damping can give a peak (4 delta, at least 1e-3); -1 if none. */
static int peak_of_root(const disp_run *r, double w, int n, const double *root, int j)
{
    int best = -1;
    double tol = fmax(4 * r->max_delta, 1e-3), bestd = INFINITY;
    for (int p = 0; p < n; p++) {
        double c = w / r->ms[p].k, d = fabs(c / root[j] - 1);
        int nearer = (j == 0 || isnan(root[j - 1]) || fabs(c - root[j]) < fabs(c - root[j - 1])) &&
                     (j + 1 >= r->maxm || isnan(root[j + 1]) || fabs(c - root[j]) < fabs(c - root[j + 1]));
        if (nearer && d < tol && d < bestd) bestd = d, best = p;
    }
    return best;
}

/* The modes at frequency f into c[], att[] (maxm each). */
static void modes_at(disp_run *r, double f, double *c, double *att)
{
    pv_err err = {0};
    double w = 2 * M_PI * f, root[64];
    pv_ground_freq hf;
    pv_layers_freq L;
    if (pv_layers_freq_init(&L, &r->site, w, &hf, &err)) pv_tool_die(&tool, &err);
    int n = find_modes(&hf, r->hyd, w / r->cmax, w / r->cmin, r->nk, r->npeaks, r->g, r->kk, r->ms);
    for (int m = 0; m < r->maxm; m++) {
        c[m] = att[m] = NAN;
        if (!r->countable) {
            if (m < n) c[m] = w / r->ms[m].k, att[m] = r->ms[m].att;
            continue;
        }
        root[m] = pv_disp_mode_speed(&r->undamped, w, m + 1, r->cmin, r->cmax);
    }
    for (int m = 0; r->countable && m < r->maxm && !isnan(root[m]); m++) {
        if (!r->damped) { /* undamped: the count's root itself, no attenuation */
            c[m] = root[m], att[m] = 0;
            continue;
        }
        int p = peak_of_root(r, w, n, root, m);
        if (p >= 0) {
            c[m] = w / r->ms[p].k, att[m] = r->ms[p].att;
        } else if (r->unfollowed++ == 0) {
            r->first_unfollowed = f;
            r->first_unfollowed_mode = m + 1;
        }
    }
}

/* The critical speed estimate: the first dip of mode 1, its first local
 * minimum in frequency order over the frequencies where it was found (at an
 * end of the range when it falls or rises throughout). */
static double first_dip(const disp_run *r, double *fcrit)
{
    int prev = -1;
    *fcrit = NAN;
    for (int i = 0; i < r->nf; i++) {
        double c = r->res[(size_t)i * 2 * r->maxm];
        if (isnan(c)) continue;
        int next = i + 1;
        while (next < r->nf && isnan(r->res[(size_t)next * 2 * r->maxm])) next++;
        double cp = prev < 0 ? INFINITY : r->res[(size_t)prev * 2 * r->maxm];
        double cn = next < r->nf ? r->res[(size_t)next * 2 * r->maxm] : INFINITY;
        if (c < cp && c <= cn) {
            *fcrit = r->fs[i];
            return c;
        }
        prev = i;
    }
    return INFINITY;
}

static const char *identification(const disp_run *r, char *buf, size_t len)
{
    if (!r->countable)
        snprintf(buf, len, "the peaks from the slowest (not counted: %s)", r->why);
    else
        snprintf(buf, len, "counted (the undamped site's modes slower than c, below the half-space's c_s = %.6g m/s)%s",
                 pv_disp_c_limit(&r->site), r->damped ? ", each named peak nearest its root" : ", the count's roots");
    return buf;
}

/* The track's curve and its first crossing with mode 1. */
static void track_crossing(disp_run *r)
{
    r->fcross = r->ccross = NAN;
    if (!r->has_track) return;
    double *cg = pv_tool_alloc(&tool, (size_t)r->nf, sizeof *cg);
    for (int i = 0; i < r->nf; i++) {
        r->ct[i] = pv_track_phase_speed(&r->track, 2 * M_PI * r->fs[i]);
        cg[i] = r->res[(size_t)i * 2 * r->maxm];
    }
    pv_track_crossing(r->fs, cg, r->ct, r->nf, &r->fcross, &r->ccross);
    free(cg);
}

static void print_track(const pv_args *a, const disp_run *r)
{
    const pv_track_beams *t = &r->track;
    printf("# track=%s: rails EI %.6g N m^2, m %.6g kg/m; pads %.6g N/m^2; sleepers/slab m %.6g kg/m, EI %.6g N m^2; "
           "ballast E %.6g Pa, h %.6g m, rho %.6g kg/m^3, w %.6g m; kf %.6g N/m^2\n", pv_get_string(a, "track"), t->EI_r,
           t->m_r, t->k_pad, t->m_s, t->EI_s, t->E_b, t->h_b, t->rho_b, t->w_b, t->kf);
    if (isfinite(r->ccross))
        printf("# critical speed estimate (track): %.6g m/s = %.6g km/h (the track's first crossing with mode 1, at "
               "%.6g Hz)\n", r->ccross, r->ccross * 3.6, r->fcross);
    else
        printf("# critical speed estimate (track): the track's curve does not cross mode 1 between %g and %g Hz\n",
               r->fmin, r->fmax);
}

static void print_text(const pv_args *a, const disp_run *r, double ccrit, double fcrit)
{
    int emb = pv_get_choice(a, "embankment");
    char idn[200];
    printf("# pvdisp soil=%s%s%s: surface-wave modes from the peaks of |u_z/t_z|(k), %s surface\n",
           pv_get_string(a, "soil"), emb ? " under embankment=" : "", emb ? pv_get_string(a, "embankment") : "",
           r->hyd == PV_HYD_PERMEABLE ? "permeable" : "impermeable");
    printf("# modes: %s\n", identification(r, idn, sizeof idn));
    if (r->unfollowed)
        printf("# not followed: %zu mode values without a peak near the count's root (first mode %d at %.4g Hz): nan\n",
               r->unfollowed, r->first_unfollowed_mode, r->first_unfollowed);
    if (isfinite(ccrit))
        printf("# critical speed estimate: %.6g m/s = %.6g km/h (the first dip of mode 1's phase velocity, at %.4g Hz)\n",
               ccrit, ccrit * 3.6, fcrit);
    else
        printf("# critical speed estimate: no mode found between %g and %g m/s\n", r->cmin, r->cmax);
    if (r->has_track) print_track(a, r);
    printf("# f[Hz]");
    for (int m = 1; m <= r->maxm; m++) printf(" c%d[m/s] att%d[1/m]", m, m);
    printf(r->has_track ? " ctrack[m/s]\n" : "\n");
    for (int i = 0; i < r->nf; i++) {
        printf("%.6g", r->fs[i]);
        for (int m = 0; m < r->maxm; m++)
            printf(" %.8g %.6g", r->res[((size_t)i * 2 + 0) * r->maxm + m], r->res[((size_t)i * 2 + 1) * r->maxm + m]);
        if (r->has_track) printf(" %.8g", r->ct[i]);
        printf("\n");
    }
}

static void write_frame(const disp_run *r, double ccrit)
{
    pv_err err = {0};
    pv_frame fr;
    int maxm = r->maxm;
    if (pv_frame_init(&fr, PV_KIND_STAT, PV_F64, (uint64_t)r->nf * 2 * maxm, &err)) pv_tool_die(&tool, &err);
    char **mn = pv_tool_alloc(&tool, (size_t)maxm, sizeof *mn), *buf = pv_tool_alloc(&tool, (size_t)maxm, 16), idn[200];
    for (int m = 0; m < maxm; m++) {
        mn[m] = buf + 16 * m;
        snprintf(mn[m], 16, "mode%d", m + 1);
    }
    static const char *const qn[] = {"c", "attenuation"};
    /* axis 1 fastest: mode, then quantity, then frequency */
    if (pv_frame_set_axis_labels(&fr, 1, "mode", (size_t)maxm, (const char *const *)mn) ||
        pv_frame_set_axis_labels(&fr, 2, "quantity", 2, qn) ||
        pv_frame_set_axis_coords(&fr, 3, "frequency", (size_t)r->nf, r->fs, "Hz"))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
    memcpy(fr.data, r->res, (size_t)r->nf * 2 * maxm * sizeof *r->res);
    pv_meta_set(&fr.meta, "disp.units", "c: m/s; attenuation: 1/m (half-power half-width in k)");
    pv_meta_set(&fr.meta, "disp.critical_speed", "%.17g", isfinite(ccrit) ? ccrit : -1.0);
    pv_meta_set(&fr.meta, "disp.modes", "%s", identification(r, idn, sizeof idn));
    pv_meta_set(&fr.meta, "disp.unfollowed", "%zu", r->unfollowed);
    if (r->has_track) {
        pv_meta_set(&fr.meta, "disp.track_crossing", "%.17g", isfinite(r->ccross) ? r->ccross : -1.0);
        pv_meta_set(&fr.meta, "disp.track_crossing_f", "%.17g", isfinite(r->fcross) ? r->fcross : -1.0);
    }
    pv_meta_set(&fr.meta, PV_META_NONFINITE, "nan: the mode was not found at that frequency");
    pv_tool_history(&tool, &fr);
    pv_writer *wr = pv_writer_new(stdout, "<stdout>", 0);
    if (!wr || pv_write(wr, &fr, &err) || pv_writer_close(wr, &err)) pv_tool_die(&tool, &err);
    pv_frame_free(&fr);
    free(mn);
    free(buf);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    static disp_run r;
    setup(a, &r);
    int text = pv_get_choice(a, "format") == 0;
    if (!text) pv_tool_refuse_terminal_output(&tool);
    double *c = pv_tool_alloc(&tool, (size_t)r.maxm, sizeof *c), *att = pv_tool_alloc(&tool, (size_t)r.maxm, sizeof *att);
    for (int i = 0; i < r.nf; i++) {
        double f = r.nf > 1 ? r.fmin + (r.fmax - r.fmin) * i / (r.nf - 1) : r.fmin;
        r.fs[i] = f;
        modes_at(&r, f, c, att);
        for (int m = 0; m < r.maxm; m++) {
            r.res[((size_t)i * 2 + 0) * r.maxm + m] = c[m];
            r.res[((size_t)i * 2 + 1) * r.maxm + m] = att[m];
        }
        pv_tool_progress(&tool, 0, (size_t)i + 1, (size_t)r.nf);
    }
    double fcrit, ccrit = first_dip(&r, &fcrit);
    track_crossing(&r);
    if (r.unfollowed)
        fprintf(stderr, "pvdisp: warning: %zu mode values not followed (first: mode %d at %.4g Hz): no compliance "
                        "peak near the count's root; they read nan\n", r.unfollowed, r.first_unfollowed_mode,
                r.first_unfollowed);
    if (text) print_text(a, &r, ccrit, fcrit);
    else write_frame(&r, ccrit);
    free(c); free(att); free(r.g); free(r.kk); free(r.res); free(r.fs); free(r.ms); free(r.ct);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
