/* The track on the embankment top: two rails (Euler-Bernoulli beams in z and
 * y, rods in x) on strips of width c at y = +-b_R, and the sleepers as an
 * orthotropic Kirchhoff plate over |y| < b_s, stiff across the track only.
 * docs/THEORY.md section 6 gives the model and the paper's (9)-(11), (58)-(64).
 * Here: the parameters, what all sleeper forms share and the weak and literal
 * forms' operator on the modes; the mortar form is mortar.h. */
#ifndef PV_TRACK_H
#define PV_TRACK_H

#include <complex.h>

#include "pv_common.h"

typedef enum {
    PV_TRACK_FULL = 0,  /* rails and sleepers */
    PV_TRACK_NONE = 1,  /* the wheel loads as pressures on the rail strips, no track */
    PV_TRACK_STRIP = 2  /* the axle load as a pressure on |y| < strip_b, no track */
} pv_track_kind;

typedef enum {
    PV_SLEEPER_WEAK = 0,    /* Galerkin form of the free plate: symmetric, conserves force */
    PV_SLEEPER_LITERAL = 1, /* the paper's (58): strong form p_m^4 Delta_{m m'} */
    PV_SLEEPER_MORTAR = 2   /* the plate and the rail feet with their own unknowns, tied to the
                               top by contact tractions with a punch's edge singularity (below) */
} pv_sleeper_form;

/* Mortar form: the layer modes beyond the M solved for, as seen by the
 * contact traction (mortar.h, pv_mortar_tail_at). */
typedef enum {
    PV_TAIL_GROUND = 0, /* layer modes on the ground's last diagonal block, scaled like 1/k */
    PV_TAIL_NONE = 1,   /* none: the plain truncation, error ~ 1/M */
    PV_TAIL_RIGID = 2   /* layer modes on a rigid base */
} pv_tail_kind;

/* Most plate functions (and as many plate multipliers) and most multipliers
 * per rail foot and direction of the mortar form (plate_n, rail_n below;
 * the form itself: mortar.h). */
#define PV_PLATE_MAX 16
#define PV_RAIL_MAX 8

typedef struct {
    pv_track_kind kind;
    pv_sleeper_form sleeper;
    double A_R;      /* rail cross-section, m^2 */
    double E_R;      /* rail Young's modulus, Pa */
    double rho_R;    /* rail density, kg/m^3 */
    double I_yR;     /* rail second moment about y (vertical bending), m^4 */
    double I_zR;     /* rail second moment about z (lateral bending), m^4 */
    double b_R;      /* half distance between the rails, m */
    double c;        /* rail-sleeper contact width, m (not in the paper) */
    double E_Sk;     /* sleeper Young's modulus across the track, Pa */
    double rho_S;    /* sleeper density, kg/m^3 */
    double b_s;      /* sleeper half-length, m */
    double h_s;      /* sleeper height, m */
    double strip_b;  /* PV_TRACK_STRIP: half-width of the loaded strip, m */
    /* PV_SLEEPER_MORTAR only: */
    int plate_n;       /* plate functions (and plate multipliers), 0 = automatic */
    int rail_n;        /* multipliers per rail foot and direction, 0 = automatic */
    pv_tail_kind tail; /* the modes beyond M */
} pv_track;

/* The paper's Table 2 with c = 0.15 m (a rail foot's width); the mortar sleeper form
 * with automatic sizes and the ground tail. */
void pv_track_paper(pv_track *t);
/* Ranges and geometry against the footprint half-width a_e. */
int pv_track_check(const pv_track *t, double a_e, pv_err *err);

/* int over the two strips of cos(p_m y) cos(p_n y) (Gamma) and sin sin (Omega),
 * and over |y| < b of cos cos (Delta), with p_m = m pi / a. */
double pv_strip_cc(int m, int n, double a, double centre, double width);
double pv_strip_ss(int m, int n, double a, double centre, double width);
double pv_interval_cc(int m, int n, double a, double lo, double hi);
double pv_interval_c(int m, double a, double lo, double hi); /* int cos(p_m y) dy */

/* The rails' (61) per unit strip width and the sleeper plate's constants at
 * (q, omega): shared by the track operator below and the mortar's plate. */
typedef struct {
    double w2;            /* omega^2 */
    double KxR, KyR, KzR; /* (61) */
    double J1, Dy;        /* the plate's mass rho_S h_s per area, its stiffness E_Sk h_s^3 / 12 */
} pv_track_k;
void pv_track_k_at(const pv_track *t, double q, double omega, pv_track_k *k);

/* Projected track operator KT (3M x 3M, same ordering as the compliance: x
 * modes, y modes, z modes) so that int t_top psi_m' dy = f_m' - (KT u_top)_m',
 * and the load vector f for a unit axle load (1 N, shared by the two rails).
 * PV_SLEEPER_MORTAR: KT = 0, f = 0: the track acts on the top through the
 * contact tractions of the plate and the rail feet instead (mortar.h). */
void pv_track_operator(const pv_track *t, double a, int M, double q, double omega,
                       double complex *KT, double complex *f);

/* The rail's vertical displacement: the mean of w_top over the rail strip,
 * as weights on the z modes (length M). Not for PV_SLEEPER_MORTAR, whose rail
 * rests on the plate: pv_plate_rail_weights (mortar.h). */
void pv_track_rail_weights(const pv_track *t, double a, int M, double *w);

/* What pv_track_operator and pv_track_rail_weights compute that does not
 * depend on q, tabulated once for M modes: the load f (3M), the rail's
 * weights (M) and, where KT is not zero (track=full, sleeper weak or
 * literal), the strip and sleeper integrals (62)-(64) and the plate's
 * curvature products per mode pair. pv_track_kt gives KT's entries from
 * them, bit for bit those of pv_track_operator. */
typedef struct {
    int M;
    double *f;   /* f[c M + m] */
    double *wr;  /* wr[m] */
    double *geo; /* [(mo M + mi) 4 + 0..3]: Gamma, Omega, Delta, curvature; NULL when KT = 0 */
} pv_track_tab;
int pv_track_tab_init(pv_track_tab *T, const pv_track *t, double a, int M, pv_err *err);
void pv_track_tab_free(pv_track_tab *T);
/* KT[c M + mo][c M + mi] (the operator's blocks are diagonal in the
 * component) at the coefficients k; T->geo must be set. */
double complex pv_track_kt(const pv_track_k *k, const pv_track_tab *T, int c, int mo, int mi);

#endif
