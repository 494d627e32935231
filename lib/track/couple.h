/* Track-embankment-ground coupling for one q and one hydraulic case: the
 * layer's modal stiffness, the track operator on its top (track.h; the
 * mortar form's block: mortar.h) and the ground's footprint compliance under
 * its base, solved together (docs/THEORY.md 5, 6: the layer and the
 * coupling), with a plan built once per stream. */
#ifndef PV_COUPLE_H
#define PV_COUPLE_H

#include <complex.h>

#include "layer.h"
#include "mortar.h"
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
    /* PV_SLEEPER_MORTAR (else nplate = nrail = 0); mortar.h: pv_mortar_out, the functions */
    int nplate, nrail;                /* plate functions, rail-foot functions per direction */
    double complex wp[PV_PLATE_MAX];  /* plate deflection coefficients w_j, m per N */
    double complex lam[PV_PLATE_MAX]; /* plate contact traction l_k, Pa per N */
    double complex lam_x[PV_RAIL_MAX], lam_y[PV_RAIL_MAX]; /* rail-foot tractions x_k, y_k, Pa per N */
    double complex rail_x, rail_y;    /* the right rail's foot displacements U_R, V_R, m per N */
} pv_couple_out;

int pv_embankment_check(const pv_embankment *E, pv_err *err);

/* A solve's workspace, built once per stream like an FFTW plan: for the
 * embankment E (checked: pv_embankment_check) over a kernel of Mk >= E->M
 * modes, every size, buffer and table that does not depend on q. One plan
 * per thread; NULL on failure (err says why). */
typedef struct pv_couple_plan pv_couple_plan;
pv_couple_plan *pv_couple_plan_new(const pv_embankment *E, int Mk, pv_err *err);
void pv_couple_plan_free(pv_couple_plan *p);
/* The size of the plan's LU (for the benchmark's flop count): the condensed
 * system's when it condenses, else the whole system's (pv_couple_plan_size). */
size_t pv_couple_plan_unknowns(const pv_couple_plan *p);
size_t pv_couple_plan_size(const pv_couple_plan *p);

/* Where the track operator is zero (sleeper=mortar, track=none, strip) a
 * plan condenses: u_top is eliminated mode by mode and the LU works on u_bot
 * and the mortar's block (condense.h); each solution's componentwise
 * backward error on the whole system is checked, and above
 * PV_COUPLE_BERR_MAX the whole system is solved instead. on = 0 solves the
 * whole system always (the reference of tests/unit/test_couple_plan.c). */
#define PV_COUPLE_BERR_MAX 1e-12
void pv_couple_plan_condense(pv_couple_plan *p, int on);
typedef struct {
    int condensed; /* the last solve was the condensed one */
    int fell_back; /* it was meant to be and the whole system was solved instead */
    double berr;   /* the condensed solution's backward error (0 when not computed) */
} pv_couple_stats;
pv_couple_stats pv_couple_plan_stats(const pv_couple_plan *p);

/* C is the kernel's compliance of this case, 3Mk x 3Mk. The outputs
 * (allocated by the caller, 3M each) are per unit axle load (1 N).
 * Unknowns: u_top, u_bot (3M each) and, for the mortar form, the contact
 * tractions (nI), the plate coefficients (np) and the rail feet U_R, V_R.
 * The steps: assemble, equilibrate, factor (zgetrf, zgecon, zgetrs), extract;
 * a failure returns -1 with err naming the step and q. */
int pv_couple_solve_plan(pv_couple_plan *p, double q, double omega, const double complex *C, pv_couple_out *out,
                         pv_err *err);

/* The same without a plan kept: plan, solve, free. */
int pv_couple_solve(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                    pv_couple_out *out, pv_err *err);

/* A LAPACK routine's info after the solve's step: 0 when it is 0, else -1
 * with err saying "coupling at q=Q, STEP: ROUTINE info N: ..." (zgetrf's
 * positive info: the exactly zero pivot). */
int pv_couple_lapack_check(int info, const char *routine, const char *step, double q, pv_err *err);

/* The mortar form's tail (mortar.h, pv_mortar_tail_at) for the embankment E
 * (its layer, track, a_e and M): Ft (nI x nI) and t0 (3 x nI). */
int pv_mortar_tail(const pv_embankment *E, double q, double omega, const double complex *C, int Mk,
                   double complex *Ft, double complex *t0, pv_err *err);

/* Norm of the mode functions over |y| < a: 2a for cos m = 0, a otherwise. */
static inline double pv_mode_norm(int comp, int m, double a)
{
    return (comp != 1 && m == 0) ? 2 * a : a;
}

#endif
