/* A layered site: dry (elastic) and saturated (Biot) layers over a
 * half-space, loaded on its surface: one kind of ground (groundfreq.h),
 * built on the media's wave basis (waves.h) and knowing nothing of the
 * half-space's own solution (halfspace.h). docs/THEORY.md ("The layered ground")
 * derives the formulation.
 *
 * Interfaces: between saturated media the whole state (u, total tractions,
 * p_f, w_z) is continuous; where a dry medium meets a saturated one (the
 * water table, or a saturated layer over a dry one) u and the total
 * tractions are continuous and the saturated side is drained, p_f = 0. The
 * surface conditions are medium.h's when the top layer is saturated; a dry
 * top has no hydraulic input (its h column is zero).
 *
 * Numerics: in every medium the down-going waves are referred to its top and
 * the up-going ones (their mirror images) to its bottom, each set in the
 * cancellation-free basis (waves.h), so every exponential decays across
 * its layer, for any thickness, wave number and w != 0. A recursion from
 * the half-space up (R, T and the top state Y per layer, 6x6 solves at
 * most, smallsolve.h) per (k, w). */
#ifndef PV_LAYERED_H
#define PV_LAYERED_H

#include <complex.h>
#include <stddef.h>

#include "green.h"

#define PV_SITE_LAYERS_MAX (PV_GROUND_MEDIA_MAX - 1)

typedef struct {
    int nl;                           /* layers above the half-space (0: a half-space) */
    double h[PV_SITE_LAYERS_MAX];     /* thicknesses from the top, m */
    pv_soil layer[PV_SITE_LAYERS_MAX];
    pv_soil half;
} pv_site;

/* Checks the thicknesses (finite, > 0, their sum below 1e4 m) and every soil. */
int pv_site_check(const pv_site *s, pv_err *err);

/* The site's media at one frequency: f[0 .. nl-1] the layers, f[nl] the
 * half-space; ztop[i] the depth of medium i's top. */
struct pv_layers_freq {
    int nl;
    double ztop[PV_SITE_LAYERS_MAX + 1];
    pv_medium f[PV_SITE_LAYERS_MAX + 1];
};
typedef struct pv_layers_freq pv_layers_freq;

/* w = 0 is refused: the static layered problem is not implemented. On
 * return g is the ground of the site (its top the top medium, its model L,
 * which must outlive g): every groundfreq.h and green.h function then
 * evaluates the layered site. */
int pv_layers_freq_init(pv_layers_freq *L, const pv_site *s, double omega, pv_ground_freq *g, pv_err *err);

/* The rotated-frame response (as pv_green_rotated_depths) at nz depths. */
void pv_layers_green_rotated(const pv_layers_freq *L, pv_hydraulic hyd, double k, size_t nz,
                             const double *z, double complex (*A)[3][3], double complex *sh);

/* The same at one depth for nhyd cases at once (the waves and the SH part
 * are shared): A[h], one sh, and if Fr is not NULL (z = 0) each case's upward
 * flux i w w_z(0) at the surface per input (t_r, t_z, h), Fr[h]. */
void pv_layers_green_cases(const pv_layers_freq *L, int nhyd, const pv_hydraulic *hyd, double k, double z,
                           double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3]);

#endif
