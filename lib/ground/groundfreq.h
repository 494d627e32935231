/* The ground at one frequency, as every consumer sees it (the projection,
 * the mixed surface, the kernel table, pvkernel raw=y, pvdisp): an
 * interface that each kind of ground implements, the half-space
 * (halfspace.h) and the layered site (layered.h), so that neither knows the
 * other and a new kind is one more implementation.
 *
 * A kind gives its media (for the wave numbers that place quadrature nodes
 * and table breakpoints) and its exact response in the frame rotated so
 * that the horizontal wave vector (length k) points along r: the P-SV-fluid
 * part A[i][j], i in {u_r, u_z, p_f}, j in {t_r, t_z, h}, and the SH
 * compliance u_theta / t_theta (medium.h has the convention). The functions
 * below are the one dispatch point; green.h turns the rotated response into
 * (x, y, z) components and consults the kernel table (greentable.h). */
#ifndef PV_GROUNDFREQ_H
#define PV_GROUNDFREQ_H

#include <complex.h>
#include <stddef.h>

#include "medium.h"

/* The most media a ground has (a layered site's 12 layers and its half-space). */
#define PV_GROUND_MEDIA_MAX 13

typedef struct pv_ground_freq pv_ground_freq;

/* What a kind implements (every entry set). */
typedef struct {
    const char *name;
    int (*media)(const pv_ground_freq *g);                      /* how many media, top first */
    const pv_medium *(*medium)(const pv_ground_freq *g, int i); /* medium i, 0 <= i < media */
    /* nhyd cases at depth z sharing the waves: A[h], one sh, and if Fr is not
     * NULL (z = 0) each case's upward surface flux i w w_z(0) per (t_r, t_z, h) */
    void (*cases)(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double k, double z,
                  double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3]);
    /* one case at nz depths sharing the surface solve: A[iz], sh[iz] (sh may be NULL) */
    void (*depths)(const pv_ground_freq *g, pv_hydraulic hyd, double k, size_t nz, const double *z,
                   double complex (*A)[3][3], double complex *sh);
    /* d^order/dz^order (0..2) at one depth (z < 0: the analytic continuation,
     * where the kind has one); a kind without derivatives gives NaN for order > 0 */
    void (*deriv)(const pv_ground_freq *g, pv_hydraulic hyd, double k, double z, int order,
                  double complex A[3][3], double complex *sh);
} pv_ground_kind;

struct pv_ground_freq {
    pv_medium top;               /* the top medium: the surface's own constants (w, chi, ...) */
    const pv_ground_kind *kind;  /* what implements the response */
    const void *model;           /* the kind's own data (a layered site's pv_layers_freq); may be NULL */
    const struct pv_green_table *tab; /* the ground's table at one q (greentable.h): where it
                                         serves, green.h interpolates G from it; NULL: exact */
};

/* The ground's media: how many, and medium i (top first; the last is the half-space). */
int pv_ground_media(const pv_ground_freq *g);
const pv_medium *pv_ground_medium(const pv_ground_freq *g, int i);

/* The rotated-frame response of nhyd cases at once at wave number k and
 * depth z (the waves shared), and if Fr is not NULL (z = 0) each case's
 * upward surface flux i w w_z(0) per (t_r, t_z, h). Always exact (no table). */
void pv_green_rotated_cases(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double k, double z,
                            double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3]);

/* One case at one depth. */
void pv_green_rotated(const pv_ground_freq *g, pv_hydraulic hyd, double k, double z, double complex A[3][3],
                      double complex *sh);

/* Several depths at once (the boundary solve is shared): A[iz], sh[iz]. */
void pv_green_rotated_depths(const pv_ground_freq *g, pv_hydraulic hyd, double k, size_t nz, const double *z,
                             double complex (*A)[3][3], double complex *sh);

/* d^order/dz^order (order 0..2) of the rotated response at depth z; z < 0
 * evaluates the analytic continuation (used by residual tests). */
void pv_green_rotated_deriv(const pv_ground_freq *g, pv_hydraulic hyd, double k, double z, int order,
                            double complex A[3][3], double complex *sh);

/* Rotates a rotated-frame response to (x, y, z) components: G[i][j] as in pv_green (green.h). */
void pv_green_rotate(double q, double p, const double complex A[3][3], double complex sh, double complex G[4][4]);

#endif
