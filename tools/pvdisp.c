/* pvdisp: dispersion curves of the ground (a homogeneous soil or a layered
 * site): the surface waves' phase velocity and attenuation against
 * frequency, read from the peaks of the surface's vertical compliance
 * |u_z / t_z|(k) along real wave numbers, and the critical speed estimate
 * of Madshus & Kaynia: the smallest phase velocity of the fundamental mode.
 * docs/SITES.md ("Dispersion curves") says how and how well. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "layered.h"
#include "sitefile.h"
#include "tool.h"

static const pv_param params[] = {
    {"soil", PV_P_STRING, "paper", PV_U_NONE, 1, 0, NULL,
     "soil preset, layered site preset (site-paper, crust, mezher2016, ledsgard) or site file (docs/SITES.md)"},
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
        "its attenuation the peak's half-power half-width in k (1/m). Mode 1 is the slowest\n"
        "(the fundamental). The critical speed estimate is the smallest c of mode 1 over the\n"
        "frequencies (Madshus & Kaynia). Text: one row per frequency, f, then c and\n"
        "attenuation of each mode (nan where it is not found); the estimate in the header.",
    .example = "pvdisp soil=crust fmax=40 | gnuplot -e \"plot '-' u 1:2 w l\"",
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

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start(&tool, argc, argv);
    pv_err err = {0};
    pv_site site; /* a homogeneous soil is a site of no layers */
    if (pv_site_named(pv_get_string(a, "soil"), &site, &err) < 0) pv_tool_die(&tool, &err);
    int emb = pv_get_choice(a, "embankment");
    if (emb) { /* a dry layer on top, as wide as the ground: where the track's own stiffness enters */
        if (site.nl == PV_SITE_LAYERS_MAX)
            pv_tool_fail(&tool, PV_ERR_USAGE, "embankment= needs room for one more layer (at most %d)",
                         PV_SITE_LAYERS_MAX);
        memmove(site.h + 1, site.h, (size_t)site.nl * sizeof site.h[0]);
        memmove(site.layer + 1, site.layer, (size_t)site.nl * sizeof site.layer[0]);
        double mu = emb == 2 ? 54e6 : 5.4e6, nu = 0.3;
        site.layer[0] = (pv_soil){.mu = mu, .lambda = 2 * mu * nu / (1 - 2 * nu), .rho = 1800, .delta = 0.03,
                                  .elastic = 1};
        site.h[0] = pv_get_double(a, "d");
        site.nl++;
        if (pv_site_check(&site, &err)) pv_tool_die(&tool, &err);
    }
    double fmin = pv_get_double(a, "fmin"), fmax = pv_get_double(a, "fmax");
    if (!(fmax >= fmin)) pv_tool_fail(&tool, PV_ERR_USAGE, "fmax=%g Hz is below fmin=%g Hz", fmax, fmin);
    int nf = (int)pv_get_int(a, "nf"), nk = (int)pv_get_int(a, "nk"), maxm = (int)pv_get_int(a, "modes");
    double cmin = pv_get_double(a, "cmin"), cmax = pv_get_double(a, "cmax");
    if (cmin == 0) cmin = 0.5 * slowest_cs(&site, 0);
    if (cmax == 0) cmax = slowest_cs(&site, 1);
    if (!(cmax > cmin)) pv_tool_fail(&tool, PV_ERR_USAGE, "cmax=%g m/s must exceed cmin=%g m/s", cmax, cmin);
    pv_hydraulic hyd = pv_get_choice(a, "hydraulic") ? PV_HYD_IMPERMEABLE : PV_HYD_PERMEABLE;
    int text = pv_get_choice(a, "format") == 0;
    if (!text) pv_tool_refuse_terminal_output(&tool);
    double *g = pv_tool_alloc(&tool, (size_t)nk, sizeof *g), *kk = pv_tool_alloc(&tool, (size_t)nk, sizeof *kk);
    double *res = pv_tool_alloc(&tool, (size_t)nf * 2 * maxm, sizeof *res); /* [f][c, att][mode] */
    double *fs = pv_tool_alloc(&tool, (size_t)nf, sizeof *fs);
    mode *ms = pv_tool_alloc(&tool, (size_t)maxm, sizeof *ms);
    double ccrit = INFINITY, fcrit = NAN;
    for (int i = 0; i < nf; i++) {
        double f = nf > 1 ? fmin + (fmax - fmin) * i / (nf - 1) : fmin, w = 2 * M_PI * f;
        fs[i] = f;
        pv_ground_freq hf;
        pv_layers_freq L;
        if (pv_layers_freq_init(&L, &site, w, &hf, &err)) pv_tool_die(&tool, &err);
        int n = find_modes(&hf, hyd, w / cmax, w / cmin, nk, maxm, g, kk, ms);
        for (int m = 0; m < maxm; m++) {
            res[((size_t)i * 2 + 0) * maxm + m] = m < n ? w / ms[m].k : NAN;
            res[((size_t)i * 2 + 1) * maxm + m] = m < n ? ms[m].att : NAN;
        }
        if (n > 0 && w / ms[0].k < ccrit) {
            ccrit = w / ms[0].k;
            fcrit = f;
        }
        pv_tool_progress(&tool, 0, (size_t)i + 1, (size_t)nf);
    }
    if (text) {
        printf("# pvdisp soil=%s%s%s: surface-wave modes from the peaks of |u_z/t_z|(k), %s surface\n",
               pv_get_string(a, "soil"), emb ? " under embankment=" : "",
               emb ? pv_get_string(a, "embankment") : "", hyd == PV_HYD_PERMEABLE ? "permeable" : "impermeable");
        if (isfinite(ccrit))
            printf("# critical speed estimate: %.6g m/s = %.6g km/h (the slowest mode-1 phase "
                          "velocity, at %.4g Hz)\n", ccrit, ccrit * 3.6, fcrit);
        else
            printf("# critical speed estimate: no mode found between %g and %g m/s\n", cmin, cmax);
        printf("# f[Hz]");
        for (int m = 1; m <= maxm; m++) printf(" c%d[m/s] att%d[1/m]", m, m);
        printf("\n");
        for (int i = 0; i < nf; i++) {
            printf("%.6g", fs[i]);
            for (int m = 0; m < maxm; m++)
                printf(" %.8g %.6g", res[((size_t)i * 2 + 0) * maxm + m],
                              res[((size_t)i * 2 + 1) * maxm + m]);
            printf("\n");
        }
    } else {
        pv_frame fr;
        if (pv_frame_init(&fr, PV_KIND_STAT, PV_F64, (uint64_t)nf * 2 * maxm, &err)) pv_tool_die(&tool, &err);
        char **mn = pv_tool_alloc(&tool, (size_t)maxm, sizeof *mn), *buf = pv_tool_alloc(&tool, (size_t)maxm, 16);
        for (int m = 0; m < maxm; m++) {
            mn[m] = buf + 16 * m;
            snprintf(mn[m], 16, "mode%d", m + 1);
        }
        static const char *const qn[] = {"c", "attenuation"};
        /* axis 1 fastest: mode, then quantity, then frequency */
        if (pv_frame_set_axis_labels(&fr, 1, "mode", (size_t)maxm, (const char *const *)mn) ||
            pv_frame_set_axis_labels(&fr, 2, "quantity", 2, qn) ||
            pv_frame_set_axis_coords(&fr, 3, "frequency", (size_t)nf, fs, "Hz"))
            pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
        memcpy(fr.data, res, (size_t)nf * 2 * maxm * sizeof *res);
        pv_meta_set(&fr.meta, "disp.units", "c: m/s; attenuation: 1/m (half-power half-width in k)");
        pv_meta_set(&fr.meta, "disp.critical_speed", "%.17g", isfinite(ccrit) ? ccrit : -1.0);
        pv_meta_set(&fr.meta, PV_META_NONFINITE, "nan: the mode was not found at that frequency");
        pv_tool_history(&tool, &fr);
        pv_writer *wr = pv_writer_new(stdout, "<stdout>", 0);
        if (!wr || pv_write(wr, &fr, &err) || pv_writer_close(wr, &err)) pv_tool_die(&tool, &err);
        pv_frame_free(&fr);
        free(mn);
        free(buf);
    }
    free(g); free(kk); free(res); free(fs); free(ms);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
