/* Track-embankment-ground coupling for one q and one hydraulic case: the
 * layer's modal stiffness, the track operator on its top and the ground's
 * footprint compliance under its base, solved together (docs/THEORY.md 5,
 * 6: the layer and the coupling). */
#ifndef PV_COUPLE_H
#define PV_COUPLE_H

#include <complex.h>

#include "layer.h"
#include "track.h"

typedef struct {
    pv_layer layer;
    pv_track track;
    double a; /* embankment half-width a_e, m */
    int M;    /* modes used (<= the kernel's) */
} pv_embankment;

typedef struct {
    double complex *u_top, *u_bot; /* 3M modal displacement amplitudes (x, y, z modes) */
    double complex *Tg;            /* 3M modal tractions on the ground */
    double complex Fz_ground;      /* vertical force transmitted to the ground, N per N */
    double rcond;                  /* reciprocal condition estimate of the row-equilibrated system */
    double complex w_rail;         /* the rail's vertical displacement, m per N */
    double complex top0[3];        /* the embankment top at y = 0 (ux, uy = 0, uz): the modes;
                                      mortar: ux with the tail, uz the plate's w_p(0); m per N */
    /* PV_SLEEPER_MORTAR (else nplate = nrail = 0); see track.h for the functions */
    int nplate, nrail;                /* plate functions, rail-foot functions per direction */
    double complex wp[PV_PLATE_MAX];  /* plate deflection coefficients w_j, m per N */
    double complex lam[PV_PLATE_MAX]; /* plate contact traction l_k, Pa per N */
    double complex lam_x[PV_RAIL_MAX], lam_y[PV_RAIL_MAX]; /* rail-foot tractions x_k, y_k, Pa per N */
    double complex rail_x, rail_y;    /* the right rail's foot displacements U_R, V_R, m per N */
} pv_couple_out;

int pv_embankment_check(const pv_embankment *E, pv_err *err);

/* C is the kernel's compliance of this case, 3Mk x 3Mk with Mk >= E->M. The
 * outputs (allocated by the caller, 3M each) are per unit axle load (1 N).
 * Unknowns: u_top, u_bot (3M each) and, for the mortar form, the contact
 * tractions (nI), the plate coefficients (np) and the rail feet U_R, V_R. */
int pv_couple_solve(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                    pv_couple_out *out, pv_err *err);

/* Mortar form: the layer modes m >= M that the coupled system leaves out,
 * loaded by the contact tractions alone (their horizontal response to the
 * rails and their own ground response are dropped): for modes M <= m < Mt
 * (pv_mortar_tail_modes, at least PV_MORTAR_TAIL M) and an asymptotic
 * remainder beyond,
 *   Ft[I nI + J] = sum_{m >= M} B_Im F_m[c_I][c_J] B_Jm / a_e   (nI x nI)
 *   t0[c nI + J] = sum_{m >= M} F_m[c][c_J] B_Jm / a_e          (3 x nI)
 * with F_m the top's 3x3 flexibility of layer mode m on its base support
 * (pv_tail_kind: the ground's diagonal block of mode M - 1 scaled by
 * k_{M-1} / k_m, or rigid): the tail's displacement in the contact conditions
 * and, t0, at y = 0 (pv_couple_solve uses its x row). nI = np + 2 nr
 * (pv_mortar_sizes). */
#define PV_MORTAR_TAIL 16
#define PV_MORTAR_TAIL_MAX 4096 /* tail modes of the mortar form at most */
int pv_mortar_tail_modes(const pv_embankment *E);
int pv_mortar_tail(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                   double complex *Ft, double complex *t0, pv_err *err);

/* Norm of the mode functions over |y| < a: 2a for cos m = 0, a otherwise. */
static inline double pv_mode_norm(int comp, int m, double a)
{
    return (comp != 1 && m == 0) ? 2 * a : a;
}

#endif
