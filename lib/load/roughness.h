/* Rail roughness spectra as users have them (docs/ROUGHNESS.md): the one-sided
 * wavenumber PSD S(kappa) of the vertical roughness, m^2 / (rad/m), kappa =
 * 2 pi / lambda, so that the roughness variance is int_0^inf S dkappa.
 *
 * - one-third-octave band tables in wavelength, levels L in dB re 1 um (EN
 *   15610, ISO 3095): the band's variance r^2 = (1e-6 m)^2 10^(L/10), spread
 *   evenly over its wavenumber band (edges at the geometric means of the
 *   neighbouring nominal centres, lambda_c 2^(+-1/6) at the table's ends), so
 *   every band's energy is exactly its level's; presets iso3095 (ISO 3095:2013's
 *   limit, 40-0.315 cm), cnossos-e and cnossos-m (CNOSSOS-EU rail classes,
 *   2000-0.8 mm), or a file of "wavelength level" lines;
 * - the US FRA track classes 1-6 (fra1 .. fra6): S = k A_v W_c^2 /
 *   (W^2 (W^2 + W_c^2)), k = 0.25, W_c = 0.8245 rad/m, A_v per class (cm^2
 *   rad/m), W the wavenumber in rad/m, for wavelengths 1.524-304.8 m;
 * - parts joined by '+' ("fra6+cnossos-m"): at each wavelength the first
 *   part that covers it gives the PSD; none covering it is NaN (the caller
 *   names what is missing). */
#ifndef PV_ROUGHNESS_H
#define PV_ROUGHNESS_H

#include <stddef.h>

#include "pv_common.h"

#define PV_ROUGH_PARTS 4
#define PV_ROUGH_BANDS 64

typedef struct {
    int fra_class;           /* 1..6, or 0 for a band table */
    size_t nb;               /* bands, sorted by wavelength, longest first */
    double lambda[PV_ROUGH_BANDS], level[PV_ROUGH_BANDS];
    char name[64];
} pv_rough_part;

typedef struct {
    size_t np;
    pv_rough_part part[PV_ROUGH_PARTS];
} pv_roughness;

/* "iso3095", "cnossos-e", "cnossos-m", "fra1".."fra6", a band file, or parts
 * joined by '+'. */
int pv_roughness_get(const char *spec, pv_roughness *r, pv_err *err);
/* A band file's text: "wavelength level" per line (wavelength with a length
 * unit, level dB re 1 um), '#' comments; errors name FILE:LINE. */
int pv_roughness_parse_bands(const char *text, const char *name, pv_rough_part *p, pv_err *err);
/* the preset names (a spectrum is one, a band file, or parts joined by '+') */
#define PV_ROUGHNESS_PRESETS "iso3095|cnossos-e|cnossos-m|fra1|fra2|fra3|fra4|fra5|fra6"
const char *pv_roughness_preset_names(void); /* PV_ROUGHNESS_PRESETS */

/* S(kappa), m^2/(rad/m); NaN where no part covers 2 pi / kappa. */
double pv_roughness_psd(const pv_roughness *r, double kappa);
/* The wavelengths covered, m (the union's extent). */
void pv_roughness_range(const pv_roughness *r, double *lambda_min, double *lambda_max);

/* The contact filter |H(kappa a)|^2 of a Hertzian contact of semi-length a
 * (m) in the rolling direction, the roughness correlated across its width:
 * the elliptical pressure integrated over the width weighs the roughness
 * by (1 - x^2/a^2) along the patch, whose normalised transform is
 * H(u) = 3 (sin u - u cos u) / u^3, u = kappa a (1 at u = 0). */
double pv_contact_filter2(double kappa, double a);

/* A grid of load frequencies omega[0 .. n-1] (sorted) at speed V as a sum
 * over the spectrum: w[j] = S(omega_j / V) |H|^2 dOmega_j / V, the trapezoid
 * weights dOmega_j = (omega_{j+1} - omega_{j-1}) / 2 (halved at the ends),
 * |H|^2 the contact filter of semi-length patch (0: none). Refuses (err,
 * naming spec) two equal frequencies, one <= 0, and a wavelength no part
 * covers. */
int pv_roughness_grid_weights(const pv_roughness *r, const char *spec, const double *omega, size_t n, double V,
                              double patch, double *w, pv_err *err);

#endif
