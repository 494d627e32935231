/* Rail roughness spectra (roughness.h; sources in docs/ROUGHNESS.md). */
#include "roughness.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "textfile.h"
#include "units.h"

#define BAND_HALF 1.122462048309373 /* 2^(1/6) */

/* ISO 3095:2013 Fig. 2, the reference track's limit (the TSI's), wavelengths
 * 40 .. 0.315 cm */
static const double iso_lambda_cm[] = {40, 31.5, 25, 20, 16, 12.5, 10, 8, 6.3, 5, 4,
                                       3.15, 2.5, 2, 1.6, 1.25, 1, 0.8, 0.63, 0.5, 0.4, 0.315};
static const double iso_level[] = {17.1, 15.0, 13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2,
                                   -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0};
/* CNOSSOS-EU rail roughness, table G-1b as replaced by (EU) 2021/1226:
 * E (well maintained, very smooth) and M (normally maintained), 2000 .. 0.8 mm */
static const double cn_lambda_mm[] = {2000, 1600, 1250, 1000, 800, 630, 500, 400, 315, 250, 200, 160,
                                      125,  100,  80,   63,   50,  40,  31.5, 25, 20,  16,  12.5, 10,
                                      8,    6.3,  5,    4,    3.15, 2.5, 2,   1.6, 1.25, 1,  0.8};
static const double cn_e[] = {17.1, 17.1, 17.1, 17.1, 17.1, 17.1, 17.1, 17.1, 15.0, 13.0, 11.0, 9.0,
                              7.0,  4.9,  2.9,  0.9,  -1.1, -3.2, -5.0, -5.6, -6.2, -6.8, -7.4, -8.0,
                              -8.6, -9.2, -9.8, -10.4, -11.0, -11.6, -12.2, -12.8, -13.4, -14.0, -14.0};
static const double cn_m[] = {35.0, 31.0, 28.0, 25.0, 23.0, 20.0, 17.0, 13.5, 10.5, 9.0,  6.5,  5.5,
                              5.0,  3.5,  2.0,  0.1,  -0.2, -0.3, -0.8, -3.0, -5.0, -7.0, -8.0, -9.0,
                              -10.0, -12.0, -13.0, -14.0, -15.0, -16.0, -17.0, -18.0, -19.0, -19.0, -19.0};
/* FRA classes 1..6: A_v in cm^2 rad/m (Hamid & Yang 1981) */
static const double fra_Av[6] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
#define FRA_K 0.25
#define FRA_WC 0.8245     /* rad/m */
#define FRA_LMIN 1.524    /* m */
#define FRA_LMAX 304.8    /* m */

const char *pv_roughness_preset_names(void) { return PV_ROUGHNESS_PRESETS; }

static void table_part(pv_rough_part *p, const char *name, const double *lambda, double scale, const double *L,
                       size_t n)
{
    memset(p, 0, sizeof *p);
    snprintf(p->name, sizeof p->name, "%s", name);
    p->nb = n;
    for (size_t i = 0; i < n; i++) {
        p->lambda[i] = lambda[i] * scale;
        p->level[i] = L[i];
    }
}

typedef struct {
    pv_rough_part *p;
} band_reading;

static int band_line(char *line, void *ctx, pv_err *err)
{
    pv_rough_part *p = ((band_reading *)ctx)->p;
    char *save = NULL, *w1 = strtok_r(line, " \t\r", &save), *w2 = strtok_r(NULL, " \t\r", &save);
    if (!w2 || strtok_r(NULL, " \t\r", &save))
        return pv_fail(err, PV_ERR_USAGE, "a line is 'wavelength level' (e.g. 31.5cm -5.0)");
    double lam, L;
    if (pv_parse_quantity(w1, PV_U_LENGTH, &lam, err) || pv_parse_quantity(w2, PV_U_NONE, &L, err))
        return -1;
    if (!(lam > 1e-4 && lam <= 1000))
        return pv_fail(err, PV_ERR_USAGE, "wavelength %s: must lie in (0.1 mm, 1000 m]", w1);
    if (!(L > -100 && L < 100))
        return pv_fail(err, PV_ERR_USAGE, "level %s: dB re 1 um in (-100, 100)", w2);
    if (p->nb == PV_ROUGH_BANDS)
        return pv_fail(err, PV_ERR_USAGE, "more than %d bands", PV_ROUGH_BANDS);
    for (size_t i = 0; i < p->nb; i++)
        if (fabs(p->lambda[i] / lam - 1) < 0.05)
            return pv_fail(err, PV_ERR_USAGE, "wavelength %s: the band of %g m again", w1, p->lambda[i]);
    p->lambda[p->nb] = lam;
    p->level[p->nb++] = L;
    return 0;
}

int pv_roughness_parse_bands(const char *text, const char *name, pv_rough_part *p, pv_err *err)
{
    memset(p, 0, sizeof *p);
    snprintf(p->name, sizeof p->name, "%.63s", name);
    band_reading r = {p};
    if (pv_text_each_line(text, name, band_line, &r, err))
        return -1;
    if (p->nb == 0)
        return pv_fail(err, PV_ERR_USAGE, "%s: no bands", name);
    for (size_t i = 1; i < p->nb; i++) /* longest wavelength first */
        for (size_t j = i; j > 0 && p->lambda[j] > p->lambda[j - 1]; j--) {
            double t = p->lambda[j];
            p->lambda[j] = p->lambda[j - 1];
            p->lambda[j - 1] = t;
            t = p->level[j];
            p->level[j] = p->level[j - 1];
            p->level[j - 1] = t;
        }
    for (size_t i = 1; i < p->nb; i++)
        if (p->lambda[i - 1] / p->lambda[i] > 1.3)
            return pv_fail(err, PV_ERR_USAGE, "%s: a gap between the bands at %g m and %g m (one-third octaves, "
                                              "ratio 1.26, please)", name, p->lambda[i - 1], p->lambda[i]);
    return 0;
}

static int get_part(const char *word, pv_rough_part *p, pv_err *err)
{
    memset(p, 0, sizeof *p);
    if (!strcmp(word, "iso3095")) {
        table_part(p, word, iso_lambda_cm, 0.01, iso_level, sizeof iso_level / sizeof iso_level[0]);
        return 0;
    }
    if (!strcmp(word, "cnossos-e") || !strcmp(word, "cnossos-m")) {
        table_part(p, word, cn_lambda_mm, 0.001, word[8] == 'e' ? cn_e : cn_m, sizeof cn_e / sizeof cn_e[0]);
        return 0;
    }
    if (!strncmp(word, "fra", 3) && word[3] >= '1' && word[3] <= '6' && !word[4]) {
        p->fra_class = word[3] - '0';
        snprintf(p->name, sizeof p->name, "%s", word);
        return 0;
    }
    char *text;
    if (pv_text_file_read(word, word, &text, err)) {
        if (err->cls == PV_ERR_USAGE && !strchr(word, '/') && !strchr(word, '.'))
            pv_fail(err, PV_ERR_USAGE, "roughness=%s: unknown preset (%s) or file", word, pv_roughness_preset_names());
        return -1;
    }
    int rc = pv_roughness_parse_bands(text, word, p, err);
    free(text);
    return rc;
}

int pv_roughness_get(const char *spec, pv_roughness *r, pv_err *err)
{
    memset(r, 0, sizeof *r);
    if (!spec || !*spec)
        return pv_fail(err, PV_ERR_USAGE, "roughness= is empty (%s, a band file, or parts joined by '+')",
                       pv_roughness_preset_names());
    char buf[1024];
    if (strlen(spec) >= sizeof buf)
        return pv_fail(err, PV_ERR_USAGE, "roughness=: too long");
    snprintf(buf, sizeof buf, "%s", spec);
    char *save = NULL;
    for (char *w = strtok_r(buf, "+", &save); w; w = strtok_r(NULL, "+", &save)) {
        if (r->np == PV_ROUGH_PARTS)
            return pv_fail(err, PV_ERR_USAGE, "roughness=: more than %d parts", PV_ROUGH_PARTS);
        if (get_part(w, &r->part[r->np], err))
            return -1;
        r->np++;
    }
    if (r->np == 0)
        return pv_fail(err, PV_ERR_USAGE, "roughness=%s names nothing", spec);
    return 0;
}

static double part_psd(const pv_rough_part *p, double kappa)
{
    double lam = 2 * M_PI / kappa;
    if (p->fra_class) {
        if (lam < FRA_LMIN || lam > FRA_LMAX)
            return NAN;
        double W2 = kappa * kappa, Wc2 = FRA_WC * FRA_WC;
        return 1e-4 * FRA_K * fra_Av[p->fra_class - 1] * Wc2 / (W2 * (W2 + Wc2)); /* cm^2 -> m^2 */
    }
    for (size_t i = 0; i < p->nb; i++) {
        /* the bands tile the wavelengths: edges at the geometric means of
         * neighbouring (nominal) centres, 2^(+-1/6) at the table's ends */
        double hi = i == 0 ? p->lambda[0] * BAND_HALF : sqrt(p->lambda[i - 1] * p->lambda[i]);
        double lo = i + 1 == p->nb ? p->lambda[i] / BAND_HALF : sqrt(p->lambda[i] * p->lambda[i + 1]);
        if (lam <= hi && lam > lo) {
            double r2 = 1e-12 * pow(10, p->level[i] / 10), dk = 2 * M_PI * (1 / lo - 1 / hi);
            return r2 / dk;
        }
    }
    return NAN;
}

double pv_roughness_psd(const pv_roughness *r, double kappa)
{
    if (!(kappa > 0))
        return NAN;
    for (size_t i = 0; i < r->np; i++) { /* the first part that covers the wavelength gives it */
        double v = part_psd(&r->part[i], kappa);
        if (!isnan(v))
            return v;
    }
    return NAN;
}

void pv_roughness_range(const pv_roughness *r, double *lambda_min, double *lambda_max)
{
    double lo = INFINITY, hi = 0;
    for (size_t i = 0; i < r->np; i++) {
        const pv_rough_part *p = &r->part[i];
        double a = p->fra_class ? FRA_LMIN : p->lambda[p->nb - 1] / BAND_HALF;
        double b = p->fra_class ? FRA_LMAX : p->lambda[0] * BAND_HALF;
        lo = fmin(lo, a);
        hi = fmax(hi, b);
    }
    *lambda_min = lo;
    *lambda_max = hi;
}

double pv_contact_filter2(double kappa, double a)
{
    double u = fabs(kappa * a);
    /* below 1e-2 the series 1 - u^2/10 + u^4/280 (the closed form cancels) */
    double H = u < 1e-2 ? 1 - u * u / 10 + u * u * u * u / 280 : 3 * (sin(u) - u * cos(u)) / (u * u * u);
    return H * H;
}

int pv_roughness_grid_weights(const pv_roughness *r, const char *spec, const double *omega, size_t n, double V,
                              double patch, double *w, pv_err *err)
{
    for (size_t j = 1; j < n; j++)
        if (fabs(omega[j] - omega[j - 1]) <= 1e-9 * fmax(fabs(omega[j]), fabs(omega[j - 1])))
            return pv_fail(err, PV_ERR_USAGE, "two inputs at f0 = %g Hz", omega[j] / (2 * M_PI));
    if (n && omega[0] <= 0)
        return pv_fail(err, PV_ERR_USAGE, "an input at f0 = %g Hz: the grid is of frequencies > 0",
                       omega[0] / (2 * M_PI));
    for (size_t j = 0; j < n; j++) {
        double lo = j ? omega[j - 1] : omega[j], hi = j + 1 < n ? omega[j + 1] : omega[j];
        double dW = 0.5 * (hi - lo);
        double S = pv_roughness_psd(r, omega[j] / V);
        if (isnan(S)) {
            double lmin, lmax;
            pv_roughness_range(r, &lmin, &lmax);
            return pv_fail(err, PV_ERR_USAGE, "roughness=%s covers wavelengths %g-%g m; f0 = %g Hz at %g m/s needs "
                           "%g m", spec, lmin, lmax, omega[j] / (2 * M_PI), V, 2 * M_PI * V / omega[j]);
        }
        w[j] = S * dW / V;
        if (patch > 0) w[j] *= pv_contact_filter2(omega[j] / V, patch);
    }
    return 0;
}
