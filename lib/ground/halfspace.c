/* The surface-loaded half-space (saturated Biot or elastic), one kind of
 * ground (halfspace.h).
 *
 * The problem is invariant under rotation about z, so it is solved in the
 * frame whose r axis is the horizontal wave vector (k = |(q, p)|): a P-SV
 * problem with pore fluid (fast P, slow P and S waves) and an SH problem.
 * The surface's boundary system is solved on the medium's wave basis
 * (waves.h), whose columns are free of cancellation; at w = 0 the drained
 * static closed form replaces it. docs/THEORY.md derives every entry. */
#include "halfspace.h"

#include <math.h>
#include <string.h>

#include "cnum.h"
#include "smallsolve.h"
#include "waves.h"

typedef pv_wave_column column;
typedef pv_wave_basis psv_basis;

static double complex hyd_row(const column *c, pv_hydraulic hyd, const pv_medium *hf)
{
    switch (hyd) {
    case PV_HYD_PERMEABLE:
    case PV_HYD_MIXED: return c->pf; /* its drained base: lib/ground/mixed.c adds the footprint */
    case PV_HYD_IMPERMEABLE: return c->wz;
    /* the upward relative flux velocity i w w_z leaks through at chi p_f */
    case PV_HYD_LEAKY: return I * hf->omega * c->wz - hf->chi * c->pf;
    default: return c->dpdz;
    }
}

/* Boundary solve: X maps the inputs (t_r, t_z, h) to basis coefficients. */
static int solve_boundary(const pv_medium *hf, pv_hydraulic hyd, const psv_basis *b,
                          double complex X[3][3])
{
    const column *col[3];
    pv_wave_basis_columns(b, col);
    int n = hf->elastic ? 2 : 3;
    double complex M[3][3] = {{0}};
    for (int j = 0; j < n; j++) {
        M[0][j] = col[j]->trz;
        M[1][j] = col[j]->tzz;
        if (n == 3) M[2][j] = hyd_row(col[j], hyd, hf);
    }
    memset(X, 0, 9 * sizeof X[0][0]);
    /* inputs: sigma_rz(0) = -t_r, sigma_zz(0) = -t_z, hydraulic row = h */
    X[0][0] = -1;
    X[1][1] = -1;
    X[2][2] = 1;
    pv_small_solve(n, &M[0][0], 3, n, &X[0][0], 3);
    return n;
}

static void respond(const psv_basis *b, int n, const double complex X[3][3], double z, int order,
                    double complex A[3][3])
{
    for (int j = 0; j < 3; j++) {
        double complex x[3] = {X[0][j], X[1][j], X[2][j]}, out[3];
        if (j == 2 && n == 2) {
            A[0][j] = A[1][j] = A[2][j] = 0;
            continue;
        }
        pv_wave_rows(b, n, x, z, order, 3, out);
        for (int i = 0; i < 3; i++) A[i][j] = out[i];
    }
}

/* w = 0. Drained static half-space by Papkovich-Neuber potentials
 * phi = A e^{-kz}, psi = B e^{-kz}: u_r = ik (A + B z) e^{-kz},
 * u_z = (-k A + B (4 nu - 3 - k z)) e^{-kz}, with
 *   B = (i t_r - t_z) / (2 mu k),  k A = -i t_r / (2 mu k) - (1 - 2 nu) B
 * (surface: u_z = (1 - nu) t_z / (mu k) - i (1 - 2 nu) t_r / (2 mu k), Boussinesq and
 * Cerruti). A surface pore pressure h (permeable) or gradient h (dpdz) gives
 * the harmonic p = P0 e^{-kz}, which loads the skeleton like a body force:
 * u = grad(C z e^{-kz}) with C = -alpha P0 / (2 k H) cancels it and leaves the
 * surface shear sigma_rz = -i mu alpha P0 / H, removed by a Cerruti load
 * t_r = -i mu alpha P0 / H. A static relative fluid displacement needs no
 * pressure: the impermeable h column vanishes. Each field is (a + b z) e^{-kz}. */
typedef struct {
    double complex a, b;
} lin_exp;

static double complex lin_exp_eval(lin_exp f, double k, double z, int order)
{
    double complex a = f.a, b = f.b;
    for (int o = 0; o < order; o++) { /* d/dz (a + b z) e^{-kz} = (b - k a - k b z) e^{-kz} */
        double complex na = b - k * a, nb = -k * b;
        a = na;
        b = nb;
    }
    return (a + b * z) * exp(-k * z);
}

static void static_traction(double complex mu, double nu, double k, double complex tr,
                            double complex tz, lin_exp *ur, lin_exp *uz)
{
    double complex B = (I * tr - tz) / (2.0 * mu * k);
    double complex kA = -I * tr / (2.0 * mu * k) - (1.0 - 2.0 * nu) * B;
    ur->a = I * kA;
    ur->b = I * k * B;
    uz->a = -kA + B * (4.0 * nu - 3.0);
    uz->b = -k * B;
}

static void static_response(const pv_medium *hf, pv_hydraulic hyd, double k, double z, int order,
                            double complex A[3][3], double complex *sh)
{
    double complex mu = hf->mu, H = hf->lambda + 2.0 * hf->mu;
    double nu = creal(hf->lambda) / (2.0 * creal(hf->lambda + hf->mu));
    lin_exp ur, uz;
    for (int j = 0; j < 2; j++) {
        static_traction(mu, nu, k, j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, &ur, &uz);
        A[0][j] = lin_exp_eval(ur, k, z, order);
        A[1][j] = lin_exp_eval(uz, k, z, order);
        A[2][j] = 0;
    }
    double complex P0 = 0;
    /* leaky at w = 0: steady seepage, the upward Darcy flux (1/b) dp/dz =
     * -k P0 / b at the surface minus chi P0 is h, so P0 = -1 / (chi + k / b) */
    if (!hf->elastic)
        P0 = hyd == PV_HYD_PERMEABLE || hyd == PV_HYD_MIXED ? 1.0 : hyd == PV_HYD_DPDZ ? -1.0 / k
           : hyd == PV_HYD_LEAKY && hf->b > 0 ? -1.0 / (hf->chi + k / hf->b) : 0.0;
    double complex C = -hf->alpha * P0 / (2.0 * k * H);
    static_traction(mu, nu, k, -I * mu * hf->alpha * P0 / H, 0.0, &ur, &uz);
    lin_exp pr = {0.0, I * k * C}, pz = {C, -k * C}, pp = {P0, 0};
    ur.a += pr.a;
    ur.b += pr.b;
    uz.a += pz.a;
    uz.b += pz.b;
    A[0][2] = lin_exp_eval(ur, k, z, order);
    A[1][2] = lin_exp_eval(uz, k, z, order);
    A[2][2] = lin_exp_eval(pp, k, z, order);
    if (sh) {
        lin_exp s = {1.0 / (mu * k), 0};
        *sh = lin_exp_eval(s, k, z, order);
    }
}

static void hs_depths(const pv_ground_freq *g, pv_hydraulic hyd, double k, size_t nz, const double *z,
                      double complex (*A)[3][3], double complex *sh)
{
    const pv_medium *hf = &g->top;
    if (hf->is_static) {
        for (size_t iz = 0; iz < nz; iz++) static_response(hf, hyd, k, z[iz], 0, A[iz], sh ? sh + iz : NULL);
        return;
    }
    psv_basis b;
    double complex X[3][3];
    pv_wave_basis_build(hf, k, &b);
    int n = solve_boundary(hf, hyd, &b, X);
    for (size_t iz = 0; iz < nz; iz++) {
        respond(&b, n, (const double complex(*)[3])X, z[iz], 0, A[iz]);
        /* SH: u_theta = t_theta exp(-gamma3 z) / (mu gamma3) */
        if (sh) sh[iz] = cexp(-b.g[2] * z[iz]) / (hf->mu * b.g[2]);
    }
}

static void hs_deriv(const pv_ground_freq *g, pv_hydraulic hyd, double k, double z, int order,
                     double complex A[3][3], double complex *sh)
{
    const pv_medium *hf = &g->top;
    if (hf->is_static) {
        static_response(hf, hyd, k, z, order, A, sh);
        return;
    }
    psv_basis b;
    double complex X[3][3];
    pv_wave_basis_build(hf, k, &b);
    int n = solve_boundary(hf, hyd, &b, X);
    respond(&b, n, (const double complex(*)[3])X, z, order, A);
    if (sh) sh[0] = cpow(-b.g[2], order) * cexp(-b.g[2] * z) / (hf->mu * b.g[2]);
}

/* The rotated-frame surface flux F = i w w_z(0) per (t_r, t_z, h) of a solved
 * basis: each column solve_boundary used carries its own w_z(0). */
static void surface_flux(const pv_medium *hf, const psv_basis *b, int n, const double complex X[3][3],
                         double complex Fr[3])
{
    Fr[0] = Fr[1] = Fr[2] = 0;
    if (n < 3) return;
    const column *col[3];
    pv_wave_basis_columns(b, col);
    for (int j = 0; j < 3; j++)
        for (int r = 0; r < 3; r++) Fr[j] += I * hf->omega * col[r]->wz * X[r][j];
}

/* w = 0: steady seepage, F = (1/b) dp/dz(0); the traction columns carry no pressure. */
static void static_surface_flux(const pv_medium *hf, pv_hydraulic hyd, double k, double complex Fr[3])
{
    double complex D[3][3];
    static_response(hf, hyd, k, 0.0, 1, D, NULL);
    for (int j = 0; j < 3; j++) Fr[j] = !hf->elastic && hf->b > 0 ? D[2][j] / hf->b : 0.0;
}

static void hs_cases(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double k, double z,
                     double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3])
{
    const pv_medium *hf = &g->top;
    if (hf->is_static) {
        for (int h = 0; h < nhyd; h++) {
            static_response(hf, hyd[h], k, z, 0, A[h], sh);
            if (Fr) static_surface_flux(hf, hyd[h], k, Fr[h]);
        }
        return;
    }
    /* the waves do not depend on the hydraulic case: build them once */
    psv_basis b;
    double complex X[3][3];
    pv_wave_basis_build(hf, k, &b);
    *sh = (z == 0.0 ? 1.0 : cexp(-b.g[2] * z)) / (hf->mu * b.g[2]);
    for (int h = 0; h < nhyd; h++) {
        int n = solve_boundary(hf, hyd[h], &b, X);
        respond(&b, n, (const double complex(*)[3])X, z, 0, A[h]);
        if (Fr) surface_flux(hf, &b, n, (const double complex(*)[3])X, Fr[h]);
    }
}

static int hs_media(const pv_ground_freq *g)
{
    (void)g;
    return 1;
}

static const pv_medium *hs_medium(const pv_ground_freq *g, int i)
{
    return i == 0 ? &g->top : NULL;
}

static const pv_ground_kind halfspace_kind = {"half-space", hs_media, hs_medium, hs_cases, hs_depths, hs_deriv};

int pv_halfspace_init(pv_ground_freq *g, const pv_soil *s, double omega, pv_err *err)
{
    memset(g, 0, sizeof *g);
    if (pv_medium_init(&g->top, s, omega, err)) return -1;
    g->kind = &halfspace_kind;
    return 0;
}
