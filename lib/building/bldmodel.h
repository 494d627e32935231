/* The physical path into a building (docs/BUILDING.md): the free field at
 * the footprint -> the rigid foundation (the along-track passage average,
 * its mass on the ground's compliance) -> a floor (a resonator and the
 * storeys' attenuation), as one transfer per frequency and direction, and
 * the filtering of a history by it. Convention exp(-i w t) (foundation.h). */
#ifndef PV_BLDMODEL_H
#define PV_BLDMODEL_H

#include <complex.h>
#include <stddef.h>

#include "foundation.h"
#include "layered.h"
#include "vibmeasure.h"

/* The foundation's compliance on a grid of frequencies (24 a decade from
 * 0.5 Hz to fmax), per hydraulic case, interpolated in lg f (Catmull-Rom)
 * and held at the grid's ends. */
typedef struct {
    pv_foundation F;
    int nh;
    pv_hydraulic hyd[PV_HYD_COUNT];
    size_t nf;
    double *f;             /* nf */
    double complex *C;     /* [h][j][3] */
} pv_bld_ground;

/* site NULL: the homogeneous soil; else the layered site (soil unused). */
int pv_bld_ground_init(pv_bld_ground *g, const pv_soil *soil, const pv_site *site, const pv_foundation *F,
                       int nh, const pv_hydraulic *hyd, double fmax, pv_err *err);
void pv_bld_ground_free(pv_bld_ground *g);
void pv_bld_ground_compliance(const pv_bld_ground *g, int h, double f, double complex C[3]);

typedef struct {
    const pv_bld_ground *g; /* NULL: no foundation (a point at the free field) */
    double V;               /* > 0: the along-track passage average J0(w a / V) */
    int floor;              /* < 0: the foundation; k >= 0: floor k above the ground floor */
    double f0, zeta;        /* the floor's resonance (f0 = 0: none) */
    double storey, storey_high; /* dB per storey (bldfloor.h) */
} pv_bld_phys;

/* The transfer free field -> foundation or floor in direction dir (0 x, 1 y,
 * 2 z; the floor's resonance is vertical) for hydraulic case h at f >= 0 Hz. */
double complex pv_bld_phys_transfer(const pv_bld_phys *m, int dir, int h, double f);

/* How a finite record is extended for filtering: anti-periodic (pvifft's
 * records of constant loads, c(t + T) = -c(t), exact), periodic, or at
 * rest outside the record (zeros). */
typedef enum { PV_EXT_ANTI = 0, PV_EXT_PERIODIC = 1, PV_EXT_ZERO = 2 } pv_extension;

/* out (n) = x (n) filtered by H (a response in the project's exp(-i w t)
 * convention; the real filter's response to exp(+i w t) is conj(H)); w2 a
 * workspace of 2 n samples. */
typedef double complex (*pv_bld_response)(double f, const void *ctx);
void pv_bld_filter(pv_rfft *w2, const double *x, size_t n, double dt, pv_extension ext, pv_bld_response H,
                   const void *ctx, double *out, double *scratch);

#endif
