/* The mortar sleeper form (sleeper=mortar, docs/THEORY.md section 6.4): the
 * sleeper plate and the rail feet as bodies with their own unknowns, tied to
 * the embankment top by contact tractions, and the layer modes beyond the M
 * solved for condensed into the contact rows (the tail). Everything the
 * mortar form is lives here: its sizes, its bodies' operators, the contact
 * functions' projections on the modes, the tail, its rows and columns of the
 * coupled system and its outputs. lib/track.c keeps what all forms share
 * (the rails' and the plate's constants, the strip integrals, the track
 * operator of the weak and literal forms); lib/couple.c assembles the
 * system and calls pv_mortar_assemble / pv_mortar_extract for this form's
 * block, so that the coupling knows the mortar only through pv_mortar.
 *
 * Three bodies with their own unknowns, each tied to the embankment top by a
 * contact traction with the inverse-square-root edge singularity of a rigid
 * punch:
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
 *                 tail, the modes m >= M: pv_mortar_tail_at)
 *   plate, test P_2i:  sum_j Kp_ij w_j + sum_k E_ki l_k = F_i
 *   rails:  k_x U_R + pi c x_0 = 0,  k_y V_R + pi c y_0 = 0  (k from pv_rail_feet)
 * with E_kj = int T_2k P_2j / sqrt(1 - s^2) dy (pv_mortar_plate) for the
 * plate and int_{both strips} phi_I dy = pi c delta_k0 for the rail feet. */
#ifndef PV_MORTAR_H
#define PV_MORTAR_H

#include <complex.h>
#include <stddef.h>

#include "layer.h"
#include "track.h"

/* Contact functions at most: PV_PLATE_MAX plate, PV_RAIL_MAX per rail-foot direction. */
#define PV_MORTAR_NI_MAX (PV_PLATE_MAX + 2 * PV_RAIL_MAX)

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

/* The tail: the layer modes m >= M that the coupled system leaves out,
 * loaded by the contact tractions alone (their horizontal response to the
 * rails and their own ground response are dropped): for modes M <= m < Mt
 * (pv_mortar_tail_modes, at least PV_MORTAR_TAIL M) and an asymptotic
 * remainder beyond,
 *   Ft[I nI + J] = sum_{m >= M} B_Im F_m[c_I][c_J] B_Jm / a_e   (nI x nI)
 *   t0[c nI + J] = sum_{m >= M} F_m[c][c_J] B_Jm / a_e          (3 x nI)
 * with F_m the top's 3x3 flexibility of layer mode m on its base support
 * (pv_tail_kind: the ground's diagonal block of mode M - 1 scaled by
 * k_{M-1} / k_m, or rigid): the tail's displacement in the contact conditions
 * and, t0, at y = 0 (the centre line's u_x uses its x row). */
#define PV_MORTAR_TAIL 16
#define PV_MORTAR_TAIL_MAX 4096 /* tail modes of the mortar form at most */
int pv_mortar_tail_modes(const pv_track *t, double a, int M);
/* Refuses a footprint whose tail would need more than PV_MORTAR_TAIL_MAX modes. */
int pv_mortar_check(const pv_track *t, double a, pv_err *err);

/* ---- The mortar's block of the coupled system ----
 * A pv_mortar holds what does not depend on q (sizes, the contact functions'
 * projections on the solved and the tail modes, the plate's quadrature and
 * Legendre tables, E, the rail weights) and the last q's tail. Not shared
 * between threads: assemble and extract use its per-q part. */
typedef struct pv_mortar pv_mortar;

/* For the layer L under the track t, footprint half-width a, M modes. */
pv_mortar *pv_mortar_new(const pv_layer *L, const pv_track *t, double a, int M, pv_err *err);
void pv_mortar_free(pv_mortar *mo);
/* Unknowns of the block: the contact tractions (nI), the plate (np), U_R, V_R. */
size_t pv_mortar_unknowns(const pv_mortar *mo);

/* The tail at (q, omega) over the kernel's compliance C (3Mk x 3Mk): Ft and
 * t0 as above, nI x nI and 3 x nI. */
int pv_mortar_tail_at(pv_mortar *mo, double q, double omega, const double complex *C, int Mk,
                      double complex *Ft, double complex *t0, pv_err *err);
/* F_m is evaluated at pv_mortar_tail_nodes(mo) of the Mt - M tail modes and
 * interpolated between them (cubic in m; the weights of the products of the
 * contact functions are summed once, in pv_mortar_new). exact = 1 sums every
 * mode instead (the reference of tests/unit/test_couple_plan.c). */
void pv_mortar_tail_exact(pv_mortar *mo, int exact);
int pv_mortar_tail_nodes(const pv_mortar *mo);

/* Writes the block into the system A (column-major, leading dimension lda)
 * and its right-hand side b. The layout it assumes of the rest: row and
 * column c M + m (m < M, component c) are the top equation and u_top of
 * mode m; rows and columns [off, off + pv_mortar_unknowns) are the block's.
 * It writes every entry of its rows and columns: the rows [off, ...) of the
 * columns [0, off), the columns [off, ...) whole, and b[off, ...). */
int pv_mortar_assemble(pv_mortar *mo, double q, double omega, const double complex *C, int Mk,
                       double complex *A, size_t lda, size_t off, double complex *b, pv_err *err);

/* The mortar's outputs per unit axle load. */
typedef struct {
    int nplate, nrail;                /* plate functions, rail-foot functions per direction */
    double complex wp[PV_PLATE_MAX];  /* plate deflection coefficients w_j, m per N */
    double complex lam[PV_PLATE_MAX]; /* plate contact traction l_k, Pa per N */
    double complex lam_x[PV_RAIL_MAX], lam_y[PV_RAIL_MAX]; /* rail-foot tractions x_k, y_k, Pa per N */
    double complex rail_x, rail_y;    /* the right rail's foot displacements U_R, V_R, m per N */
    double complex w_rail;            /* the rail: the mean of w_p over its strip, m per N */
} pv_mortar_out;

/* From the block's part x of the solution (x[0] the first contact traction)
 * of the last pv_mortar_assemble: the outputs, and the centre line top0 (in:
 * the modes' sum; out: u_x with the tail added, u_z = w_p(0), the plate,
 * since the contact condition makes the top under the sleeper the plate). */
void pv_mortar_extract(const pv_mortar *mo, const double complex *x, double complex top0[3], pv_mortar_out *o);

#endif
