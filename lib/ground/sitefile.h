/* Layered sites from presets and text files (docs/SITES.md).
 *
 * A site file lists the layers from the top, then the half-space, one per
 * line; '#' starts a comment:
 *   layer thickness=1.5m soil=paper-elastic rho=1416
 *   halfspace soil=paper
 * Each medium starts from a soil preset (soil=, default paper) and takes
 * pvkernel's own keys and units: mu, nu (lambda follows), rho, rho_f, m1,
 * alpha, biotM, b, delta, elastic=y|n; layers need thickness=. Errors name
 * FILE:LINE. */
#ifndef PV_SITEFILE_H
#define PV_SITEFILE_H

#include "layered.h"

int pv_site_preset(const char *name, pv_site *s); /* -1 if unknown */
#define PV_SITE_PRESETS "site-paper|crust|mezher2016|ledsgard" /* the preset names */
const char *pv_site_preset_names(void);                    /* PV_SITE_PRESETS */
int pv_site_parse(const char *text, const char *name, pv_site *s, pv_err *err);
int pv_site_load(const char *path, pv_site *s, pv_err *err);

/* What soil= names (pvkernel, pvdisp): a soil preset (returns 1; s is that
 * soil as a site of no layers), a site preset or a site file (returns 0), or
 * nothing (-1; a bare word gets a message listing the presets). */
int pv_site_named(const char *name, pv_site *s, pv_err *err);

#endif
