/* The layered site's transfer functions (layered.h). */
#include "layered.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cnum.h"
#include "smallsolve.h"
#include "waves.h"

int pv_site_check(const pv_site *s, pv_err *err)
{
    if (s->nl < 0 || s->nl > PV_SITE_LAYERS_MAX)
        return pv_fail(err, PV_ERR_USAGE, "a site has 0 to %d layers over its half-space (got %d)",
                       PV_SITE_LAYERS_MAX, s->nl);
    double z = 0;
    for (int i = 0; i < s->nl; i++) {
        if (!(s->h[i] > 0 && isfinite(s->h[i])))
            return pv_fail(err, PV_ERR_USAGE, "layer %d: thickness %g m must be a finite number > 0", i + 1, s->h[i]);
        z += s->h[i];
        if (pv_soil_check(&s->layer[i], err)) return -1;
    }
    if (!(z < 1e4)) return pv_fail(err, PV_ERR_USAGE, "the layers are %g m thick together: at most 1e4 m", z);
    return pv_soil_check(&s->half, err);
}

static const pv_ground_kind layered_kind;

int pv_layers_freq_init(pv_layers_freq *L, const pv_site *s, double omega, pv_ground_freq *g, pv_err *err)
{
    if (pv_site_check(s, err)) return -1;
    if (omega == 0.0)
        return pv_fail(err, PV_ERR_USAGE, "a layered site at w = 0 (a static load) is not implemented: "
                                          "use a q grid that avoids w = 0");
    L->nl = s->nl;
    double z = 0;
    for (int i = 0; i <= s->nl; i++) {
        L->ztop[i] = z;
        if (pv_medium_init(&L->f[i], i < s->nl ? &s->layer[i] : &s->half, omega, err)) return -1;
        if (i < s->nl) z += s->h[i];
    }
    memset(g, 0, sizeof *g);
    g->top = L->f[0];
    g->kind = &layered_kind;
    g->model = L;
    return 0;
}

/* One medium's waves at wave number k, and what the recursion from the
 * half-space up gives it. */
typedef struct {
    pv_wave_basis b;
    int n;        /* P-SV columns per set: 3 Biot, 2 elastic */
    int sat;      /* saturated */
    double h;     /* thickness (layers), 0 for the half-space */
    /* the down-going columns' states at distance 0 and h from the top (the
     * up-going ones are their mirror images, from the bottom) */
    double complex at0[3][6], ath[3][6];
    double complex Y[3][6]; /* the state at the top per down-going amplitude */
    double complex R[3][3]; /* up-going amplitudes per down-going (layers) */
    double complex T[3][3]; /* the medium below's down-going amplitudes per these */
    double complex esh, rsh; /* SH: e^{-g h}, up-going per down-going amplitude */
    int bad;                 /* a singular interface system below or here */
} medium;

/* z -> -z: u_z, sigma_rz and w_z change sign (the up-going image). */
static inline double complex mirror(const double complex s[6], int comp)
{
    return comp == 1 || comp == 3 || comp == 5 ? -s[comp] : s[comp];
}

/* The medium that holds depth z (on an interface: the one below it). */
static int medium_at(const pv_layers_freq *L, double z)
{
    int i = 0;
    while (i < L->nl && z >= L->ztop[i + 1]) i++;
    return i;
}

/* One interface (medium i over medium i + 1): the rows, as (component of the
 * upper state, component of the lower one; -1 absent). Between saturated
 * media the whole state is continuous; otherwise u and the total tractions
 * are, and the saturated side is drained. */
static int interface_rows(int up_sat, int dn_sat, int cu[6], int cd[6])
{
    static const int solid[4] = {0, 1, 3, 4};
    int nr = 0;
    if (up_sat && dn_sat) {
        for (int c = 0; c < 6; c++, nr++) cu[nr] = cd[nr] = c;
        return nr;
    }
    for (int c = 0; c < 4; c++, nr++) cu[nr] = cd[nr] = solid[c];
    if (up_sat) { cu[nr] = 2; cd[nr] = -1; nr++; }
    if (dn_sat) { cu[nr] = -1; cd[nr] = 2; nr++; }
    return nr;
}

/* Layer md over the medium below (its Y known): the layer's up-going
 * amplitudes u = R d and the lower medium's d' = T d from the interface,
 *   [E_u Up(0), -E_d Y'] [u; d'] = -E_u Dn(h) d,
 * then the layer's top state Y = Dn(0) + Up(h) R. Every exponential in it
 * decays across the layer (Dn(h), Up(h)), so it is stable for any
 * thickness; the system is equilibrated and pivoted (pv_small_solve). */
static void layer_recursion(medium *md, const medium *below)
{
    int cu[6], cd[6];
    int nr = interface_rows(md->sat, below->sat, cu, cd), n = md->n, nb = below->n;
    double complex M[6][6], X[6][3];
    for (int r = 0; r < nr; r++) {
        for (int j = 0; j < n; j++) M[r][j] = cu[r] >= 0 ? mirror(md->at0[j], cu[r]) : 0;
        for (int j = 0; j < nb; j++) M[r][n + j] = cd[r] >= 0 ? -below->Y[j][cd[r]] : 0;
        for (int j = 0; j < n; j++) X[r][j] = cu[r] >= 0 ? -md->ath[j][cu[r]] : 0;
    }
    md->bad = below->bad || nr != n + nb || pv_small_solve(nr, &M[0][0], 6, n, &X[0][0], 3);
    for (int l = 0; l < n; l++)
        for (int j = 0; j < n; j++) md->R[l][j] = X[l][j];
    for (int l = 0; l < nb; l++)
        for (int j = 0; j < n; j++) md->T[l][j] = X[n + l][j];
    for (int j = 0; j < n; j++)
        for (int c = 0; c < 6; c++) {
            double complex v = md->at0[j][c];
            for (int l = 0; l < n; l++) v += mirror(md->ath[l], c) * md->R[l][j];
            md->Y[j][c] = v;
        }
}

/* SH, the same recursion with one wave: u = a e^{-g zeta} + b e^{-g (h - zeta)},
 * sigma_theta_z = mu du/dz; Z the top's sigma/u (the half-space's -mu g). */
static double complex sh_recursion(const pv_layers_freq *L, medium *md)
{
    int nl = L->nl;
    double complex Z = -L->f[nl].mu * md[nl].b.g[2];
    for (int i = nl - 1; i >= 0; i--) {
        double complex mg = L->f[i].mu * md[i].b.g[2], e = md[i].esh;
        md[i].rsh = e * (Z + mg) / (mg - Z); /* sigma = Z u at the bottom */
        Z = mg * (md[i].rsh * e - 1.0) / (1.0 + md[i].rsh * e);
    }
    return Z;
}

/* Every medium's waves at wave number k, and the recursion from the
 * half-space up (shared by the hydraulic cases and the depths); returns
 * the SH surface impedance. */
static double complex prepare_media(const pv_layers_freq *L, double k, medium *md)
{
    for (int i = 0; i <= L->nl; i++) {
        medium *m = &md[i];
        pv_wave_basis_build(&L->f[i], k, &m->b);
        m->n = pv_wave_count(&L->f[i]);
        m->sat = !L->f[i].elastic;
        m->h = i < L->nl ? L->ztop[i + 1] - L->ztop[i] : 0.0;
        pv_wave_state_columns(&m->b, m->n, 0.0, m->at0);
        if (m->h > 0) pv_wave_state_columns(&m->b, m->n, m->h, m->ath);
        m->esh = m->h > 0 ? cexp(-m->b.g[2] * m->h) : 0;
        m->rsh = 0;
    }
    medium *hs = &md[L->nl];
    memcpy(hs->Y, hs->at0, sizeof hs->Y);
    hs->bad = 0;
    for (int i = L->nl - 1; i >= 0; i--) layer_recursion(&md[i], &md[i + 1]);
    return sh_recursion(L, md);
}

/* The hydraulic row of the case on a state (medium.h's surface conditions;
 * mixed runs as its drained base). */
static double complex hyd_row_state(const pv_medium *top, pv_hydraulic hyd, const double complex s[6])
{
    switch (hyd) {
    case PV_HYD_IMPERMEABLE: return s[5];
    case PV_HYD_LEAKY: return I * top->omega * s[5] - top->chi * s[2]; /* i w w_z - chi p_f */
    case PV_HYD_DPDZ: return top->beta * s[5] + top->rho_f * top->omega * top->omega * s[1];
    default: return s[2];
    }
}

/* The state at depth z per input (t_r, t_z, h) of one hydraulic case, and if
 * Fr is not NULL the surface's upward flux i w w_z(0). */
static void solve_psv(const pv_layers_freq *L, const medium *md, pv_hydraulic hyd, size_t nz,
                      const double *z, double complex (*A)[3][3], double complex Fr[3])
{
    const pv_medium *top = &L->f[0];
    const medium *m0 = &md[0];
    int n0 = m0->n;
    /* surface: sigma_rz(0) = -t_r, sigma_zz(0) = -t_z, the hydraulic row = h */
    double complex S[6][6], X[6][3] = {{0}}, d[3][3] = {{0}};
    for (int j = 0; j < n0; j++) {
        S[0][j] = m0->Y[j][3];
        S[1][j] = m0->Y[j][4];
        if (n0 == 3) S[2][j] = hyd_row_state(top, hyd, m0->Y[j]);
    }
    X[0][0] = -1;
    X[1][1] = -1;
    if (n0 == 3) X[2][2] = 1; /* a dry top has no hydraulic input */
    int bad = m0->bad || pv_small_solve(n0, &S[0][0], 6, 3, &X[0][0], 3);
    for (int j = 0; j < n0; j++)
        for (int c = 0; c < 3; c++) d[j][c] = X[j][c];
    if (Fr)
        for (int c = 0; c < 3; c++) {
            double complex w = 0;
            for (int j = 0; m0->sat && j < n0; j++) w += m0->Y[j][5] * d[j][c];
            Fr[c] = bad ? NAN : I * top->omega * w;
        }
    /* down the media, depth by depth (sorted or not) */
    for (size_t iz = 0; iz < nz; iz++) {
        int i = medium_at(L, z[iz]);
        double complex di[3][3];
        memcpy(di, d, sizeof di);
        for (int l = 0; l < i; l++) { /* d' = T d */
            double complex t[3][3] = {{0}};
            for (int r = 0; r < md[l + 1].n; r++)
                for (int c = 0; c < 3; c++)
                    for (int j = 0; j < md[l].n; j++) t[r][c] += md[l].T[r][j] * di[j][c];
            memcpy(di, t, sizeof di);
        }
        const medium *m = &md[i];
        double dz = z[iz] - L->ztop[i];
        double complex dn[3][6], up[3][6], u[3][3] = {{0}};
        if (dz == 0.0) memcpy(dn, m->Y, sizeof dn); /* the top: Y carries both sets */
        else {
            pv_wave_state_columns(&m->b, m->n, dz, dn);
            if (m->h > 0) {
                pv_wave_state_columns(&m->b, m->n, m->h - dz, up);
                for (int l = 0; l < m->n; l++)
                    for (int c = 0; c < 3; c++)
                        for (int j = 0; j < m->n; j++) u[l][c] += m->R[l][j] * di[j][c];
            }
        }
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) {
                double complex v = 0;
                for (int j = 0; j < m->n; j++) {
                    v += dn[j][r] * di[j][c];
                    if (dz != 0.0 && m->h > 0) v += mirror(up[j], r) * u[j][c];
                }
                A[iz][r][c] = bad ? NAN : v;
            }
    }
}

/* SH at the depths: sigma_theta_z(0) = -t_theta, then the amplitudes down. */
static void solve_sh(const pv_layers_freq *L, const medium *md, double complex Z0, size_t nz, const double *z,
                     double complex *sh)
{
    for (size_t iz = 0; iz < nz; iz++) {
        int i = medium_at(L, z[iz]);
        double complex ut = -1.0 / Z0; /* the displacement at the top of medium l */
        for (int l = 0; l < i; l++) ut *= (md[l].esh + md[l].rsh) / (1.0 + md[l].rsh * md[l].esh);
        const medium *m = &md[i];
        double complex g = m->b.g[2], a = m->h > 0 ? ut / (1.0 + m->rsh * m->esh) : ut;
        double dz = z[iz] - L->ztop[i];
        double complex v = dz == 0.0 ? a : a * cexp(-g * dz);
        if (m->h > 0) v += a * m->rsh * (dz == 0.0 ? m->esh : cexp(-g * (m->h - dz)));
        sh[iz] = v;
    }
}

static void rotated_exact(const pv_layers_freq *L, pv_hydraulic hyd, double k, size_t nz, const double *z,
                          double complex (*A)[3][3], double complex *sh)
{
    medium md[PV_SITE_LAYERS_MAX + 1];
    double complex Z0 = prepare_media(L, k, md);
    solve_psv(L, md, hyd, nz, z, A, NULL);
    if (sh) solve_sh(L, md, Z0, nz, z, sh);
}

static void cases_exact(const pv_layers_freq *L, int nhyd, const pv_hydraulic *hyd, double k, double z,
                        double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3])
{
    medium md[PV_SITE_LAYERS_MAX + 1];
    double complex Z0 = prepare_media(L, k, md);
    for (int h = 0; h < nhyd; h++) solve_psv(L, md, hyd[h], 1, &z, A + h, Fr ? Fr[h] : NULL);
    solve_sh(L, md, Z0, 1, &z, sh);
}

/* Whether k is a layer's own wave number (medium.h), where the response is
 * evaluated by its limit. The half-space's own are branch points that the
 * wave basis evaluates itself. */
static int at_own_wave(const pv_layers_freq *L, double k)
{
    for (int i = 0; i < L->nl; i++)
        if (pv_medium_own_wave(&L->f[i], k)) return 1;
    return 0;
}

/* The limit's evaluations (medium.h): the layers at their own wave number
 * damped by s_n eps, weighted w_n: (4 M(eps) - M(2 eps)) / 3, M the mean of +-. */
#define LIMIT_N 4
static const double limit_s[LIMIT_N] = {1.0, -1.0, 2.0, -2.0};
static const double limit_w[LIMIT_N] = {2.0 / 3.0, 2.0 / 3.0, -1.0 / 6.0, -1.0 / 6.0};

static void limit_site(const pv_layers_freq *L, double k, double s, pv_layers_freq *P)
{
    *P = *L;
    for (int i = 0; i < L->nl; i++) {
        int wave = pv_medium_own_wave(&L->f[i], k);
        if (wave) pv_medium_damped(&L->f[i], s * pv_medium_limit_step(&L->f[i], wave, L->ztop[i + 1] - L->ztop[i]),
                                   &P->f[i]);
    }
}

static void accumulate(double complex *acc, const double complex *v, size_t n, double w, int first)
{
    for (size_t i = 0; i < n; i++) acc[i] = (first ? 0 : acc[i]) + w * v[i];
}

void pv_layers_green_rotated(const pv_layers_freq *L, pv_hydraulic hyd, double k, size_t nz,
                             const double *z, double complex (*A)[3][3], double complex *sh)
{
    if (!at_own_wave(L, k)) {
        rotated_exact(L, hyd, k, nz, z, A, sh);
        return;
    }
    pv_layers_freq P;
    for (size_t iz = 0; iz < nz; iz++)
        for (int n = 0; n < LIMIT_N; n++) {
            double complex An[1][3][3], shn;
            limit_site(L, k, limit_s[n], &P);
            rotated_exact(&P, hyd, k, 1, z + iz, An, &shn);
            accumulate(&A[iz][0][0], &An[0][0][0], 9, limit_w[n], n == 0);
            if (sh) accumulate(sh + iz, &shn, 1, limit_w[n], n == 0);
        }
}

void pv_layers_green_cases(const pv_layers_freq *L, int nhyd, const pv_hydraulic *hyd, double k, double z,
                           double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3])
{
    if (!at_own_wave(L, k)) {
        cases_exact(L, nhyd, hyd, k, z, A, sh, Fr);
        return;
    }
    pv_layers_freq P;
    for (int n = 0; n < LIMIT_N; n++) {
        double complex An[PV_HYD_COUNT][3][3], shn, Fn[PV_HYD_COUNT][3];
        limit_site(L, k, limit_s[n], &P);
        cases_exact(&P, nhyd, hyd, k, z, An, &shn, Fr ? Fn : NULL);
        accumulate(&A[0][0][0], &An[0][0][0], 9 * (size_t)nhyd, limit_w[n], n == 0);
        accumulate(sh, &shn, 1, limit_w[n], n == 0);
        if (Fr) accumulate(&Fr[0][0], &Fn[0][0], 3 * (size_t)nhyd, limit_w[n], n == 0);
    }
}

/* The layered site as a kind of ground (groundfreq.h). */
static const pv_layers_freq *site_of(const pv_ground_freq *g) { return g->model; }

static int ly_media(const pv_ground_freq *g) { return site_of(g)->nl + 1; }

static const pv_medium *ly_medium(const pv_ground_freq *g, int i)
{
    const pv_layers_freq *L = site_of(g);
    return i >= 0 && i <= L->nl ? &L->f[i] : NULL;
}

static void ly_cases(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double k, double z,
                     double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3])
{
    pv_layers_green_cases(site_of(g), nhyd, hyd, k, z, A, sh, Fr);
}

static void ly_depths(const pv_ground_freq *g, pv_hydraulic hyd, double k, size_t nz, const double *z,
                      double complex (*A)[3][3], double complex *sh)
{
    pv_layers_green_rotated(site_of(g), hyd, k, nz, z, A, sh);
}

/* The layered site has no derivatives: loud NaNs for order > 0. */
static void ly_deriv(const pv_ground_freq *g, pv_hydraulic hyd, double k, double z, int order,
                     double complex A[3][3], double complex *sh)
{
    pv_layers_green_rotated(site_of(g), hyd, k, 1, &z, (double complex(*)[3][3])A, sh);
    if (order > 0) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) A[i][j] = NAN;
        if (sh) *sh = NAN;
    }
}

static const pv_ground_kind layered_kind = {"layered", ly_media, ly_medium, ly_cases, ly_depths, ly_deriv};
