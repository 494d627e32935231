/* The track on the embankment top: two rails (Euler-Bernoulli beams in z and
 * y, rods in x) on strips of width c at y = +-b_R, and the sleepers as an
 * orthotropic Kirchhoff plate over |y| < b_s, stiff across the track only.
 * docs/THEORY.md section 6 gives the model and the paper's (9)-(11), (58)-(64). */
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
 * contact traction (couple.h, pv_mortar_tail). */
typedef enum {
    PV_TAIL_GROUND = 0, /* layer modes on the ground's last diagonal block, scaled like 1/k */
    PV_TAIL_NONE = 1,   /* none: the plain truncation, error ~ 1/M */
    PV_TAIL_RIGID = 2   /* layer modes on a rigid base */
} pv_tail_kind;

/* Most plate functions (and as many plate multipliers) of the mortar form. */
#define PV_PLATE_MAX 16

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

/* Projected track operator KT (3M x 3M, same ordering as the compliance: x
 * modes, y modes, z modes) so that int t_top psi_m' dy = f_m' - (KT u_top)_m',
 * and the load vector f for a unit axle load (1 N, shared by the two rails).
 * PV_SLEEPER_MORTAR: KT = 0, f = 0: the track acts on the top through the
 * contact tractions of the plate and the rail feet instead (below). */
void pv_track_operator(const pv_track *t, double a, int M, double q, double omega,
                       double complex *KT, double complex *f);

/* The rail's vertical displacement: the mean of w_top over the rail strip,
 * as weights on the z modes (length M). Not for PV_SLEEPER_MORTAR, whose rail
 * rests on the plate: pv_plate_rail_weights. */
void pv_track_rail_weights(const pv_track *t, double a, int M, double *w);

/* The mortar form (docs/THEORY.md section 6.4). Three bodies with
 * their own unknowns, each tied to the embankment top by a contact traction
 * with the inverse-square-root edge singularity of a rigid punch:
 *   the sleeper plate, |y| < b_s, s = y / b_s:
 *     deflection  w_p(y) = sum_j w_j P_2j(s)                  (Legendre, j < np)
 *     traction    l_z(y) = sum_k l_k T_2k(s) / sqrt(1 - s^2)   (Chebyshev, k < np)
 *   the rail feet, rigid across the strips |y - b_R| < c/2, s = (y - b_R) / (c/2):
 *     x: the rails move by U_R, traction l_x(y) = sum_k x_k T_k(s) / sqrt(1 - s^2),
 *        mirrored even onto the other strip;
 *     y: the right rail moves by V_R, the left by -V_R, traction l_y likewise,
 *        mirrored odd (k < nr for both).
 * The rails' vertical terms (bending, mass, the wheel loads) act on the plate
 * over the strips as in the other forms. Equations, with B the projections
 * of the contact functions on the modes of their component (pv_mortar_modes):
 *   embankment top, mode m of component c:  int t_top,c psi_m dy = sum_I B_Im l_I
 *   contact, I:   sum_m B_Im u_top,m + (tail)_I - (E u_body)_I = 0
 *                 (int (u_top - u_body) phi_I dy = 0 over the body's contact; the
 *                 tail, the modes m >= M, in couple.h: pv_mortar_tail)
 *   plate, test P_2i:  sum_j Kp_ij w_j + sum_k E_ki l_k = F_i
 *   rails:  k_x U_R + pi c x_0 = 0,  k_y V_R + pi c y_0 = 0  (k from pv_rail_feet)
 * with E_kj = int T_2k P_2j / sqrt(1 - s^2) dy (pv_mortar_plate) for the
 * plate and int_{both strips} phi_I dy = pi c delta_k0 for the rail feet. */
#define PV_RAIL_MAX 8

/* Plate functions np and rail-foot functions nr per direction used with M
 * modes over a (t->plate_n, t->rail_n if set). Returns np + 2 nr, the
 * number of contact functions, ordered plate (z), rail x, rail y. */
int pv_mortar_sizes(const pv_track *t, double a, int M, int *np, int *nr);
/* Component (0 x, 1 y, 2 z) of contact function fi. */
static inline int pv_mortar_comp(int fi, int np, int nr)
{
    return fi < np ? 2 : fi < np + nr ? 0 : 1;
}
/* B[I M + m] = int phi_I(y) psi_m(y) dy for m < M, psi the modes of phi_I's
 * component: pi b_s (-1)^k J_2k(p_m b_s) for the plate, c Re/Im of
 * pi i^k J_k(p_m c/2) e^{i p_m b_R} for the rail feet (x on cos, y on sin). */
void pv_mortar_modes(const pv_track *t, double a, int M, int np, int nr, double *B);
/* The same for one mode m >= 0 (B[I], all np + 2 nr functions). */
void pv_mortar_mode(const pv_track *t, double a, int m, int np, int nr, double *B);
/* E[k np + j] = int_{-b_s}^{b_s} T_2k(s) P_2j(s) / sqrt(1 - s^2) dy (zero for k > j). */
void pv_mortar_plate(const pv_track *t, int np, double *E);
/* Kp[i np + j] = int (D w'' v'' - omega^2 J1 w v) dy over the plate plus the rails'
 * (E_R I_yR q^4 - rho_R A_R omega^2)/c int w v over the strips, and F the rails'
 * unit axle load (half on each strip) tested with P_2i. */
void pv_plate_operator(const pv_track *t, int np, double q, double omega, double complex *Kp, double *F);
/* The two rails' dynamic stiffness as rigid feet: kx = 2 (E_R A_R q^2 - rho_R A_R omega^2),
 * ky = 2 (E_R I_zR q^4 - rho_R A_R omega^2), N/m^2 (force per length per displacement). */
void pv_rail_feet(const pv_track *t, double q, double omega, double complex *kx, double complex *ky);
/* The rail's vertical displacement, the mean of w_p over its strip: weights on w_j. */
void pv_plate_rail_weights(const pv_track *t, int np, double *w);
/* P_2j(y / b_s), j < np: the plate functions at y (|y| <= b_s). */
void pv_plate_functions(const pv_track *t, int np, double y, double *P);

#endif
