/* The wave basis of one medium (waves.h).
 *
 * Down-going waves ~ exp(i k r - gamma z), gamma_j = sqrt(k^2 - L_j^2):
 *   P wave j (potential 1): u_r = i k, u_z = -gamma_j, p_f = Pi_j
 *   S wave (psi = i):        u_r = i gamma_3, u_z = -k, p_f = 0
 * As k -> infinity or w -> 0 the three columns become parallel and the plain
 * 3x3 boundary system cancels catastrophically (the Rayleigh-denominator
 * problem). The basis is therefore {S, D1 = P1 - S, D2 = P2 - P1}, whose
 * entries are written with k - gamma_j = L_j^2 / (k + gamma_j) and
 * differences of exponentials through expm1, so no entry suffers
 * cancellation. A response R B^-1 does not depend on the basis.
 * docs/THEORY.md derives every entry. */
#include "waves.h"

#include <math.h>
#include <string.h>

#include "cnum.h"

/* exp(-ga z) - exp(-gb z), given dg = ga - gb computed without cancellation. */
static double complex expdiff(double complex ga, double complex gb, double complex dg, double z)
{
    if (z == 0.0) return 0.0;
    if (creal(dg) >= 0.0) return cexp(-gb * z) * pv_cexpm1(-dg * z);
    return -cexp(-ga * z) * pv_cexpm1(dg * z);
}

typedef pv_wave_column column;
typedef pv_wave_basis psv_basis;

void pv_wave_basis_build(const pv_medium *hf, double k, pv_wave_basis *b)
{
    double complex mu = hf->mu, k2 = k * k;
    double complex L1 = hf->L2[0], L3 = hf->L2[2];
    b->g[0] = pv_decay_root(k2 - L1, hf->omega);
    b->g[2] = pv_decay_root(k2 - L3, hf->omega);
    double complex g1 = b->g[0], g3 = b->g[2];
    double complex d1 = L1 / (k + g1), d3 = L3 / (k + g3); /* k - gamma */
    double complex twok2ks = 2.0 * k2 - L3;                 /* 2k^2 - k_s^2 */
    b->dg13 = (L3 - L1) / (g1 + g3);
    b->L1 = L1;
    b->L3 = L3;

    column *S = &b->S, *P1 = &b->P1, *D1 = &b->D1, *D2 = &b->D2;
    S->ur = I * g3;
    S->uz = -k;
    S->pf = 0;
    S->trz = -I * mu * twok2ks;
    S->tzz = 2.0 * mu * k * g3;
    S->wz = hf->theta * k;
    S->dpdz = 0;

    double complex Pi1 = hf->elastic ? 0 : hf->Pi[0];
    double complex bet = hf->beta;
    P1->ur = I * k;
    P1->uz = -g1;
    P1->pf = Pi1;
    P1->trz = -2.0 * I * mu * k * g1;
    P1->tzz = mu * twok2ks - hf->theta * Pi1;
    P1->wz = hf->elastic ? 0 : -g1 * (Pi1 / bet - hf->theta);
    P1->dpdz = -g1 * Pi1;

    D1->ur = I * d3;
    D1->uz = d1;
    D1->pf = Pi1;
    D1->trz = I * mu * (2.0 * k * d1 - L3);
    D1->tzz = mu * L3 * d3 / (k + g3) - hf->theta * Pi1;
    D1->wz = hf->elastic ? 0 : -g1 * Pi1 / bet - hf->theta * d1;
    D1->dpdz = -g1 * Pi1;

    /* A difference column only where its two waves are nearly alike. */
    b->bd1 = pv_cabs2(b->dg13) < 0.25 * fmax(pv_cabs2(g1), pv_cabs2(g3));
    if (hf->elastic) {
        memset(D2, 0, sizeof *D2);
        b->bd2 = 0;
        b->g[1] = 0;
        b->dg21 = 0;
        return;
    }
    double complex L2 = hf->L2[1];
    b->g[1] = pv_decay_root(k2 - L2, hf->omega);
    double complex g2 = b->g[1];
    double complex Pi2 = hf->Pi[1], dPi = Pi2 - Pi1;
    double complex dg21 = hf->dL12 / (g1 + g2); /* gamma2 - gamma1 = (L1^2 - L2^2)/(g1 + g2) */
    b->dg21 = dg21;
    b->dL12 = hf->dL12;
    column *P2 = &b->P2;
    P2->ur = I * k;
    P2->uz = -g2;
    P2->pf = Pi2;
    P2->trz = -2.0 * I * mu * k * g2;
    P2->tzz = mu * twok2ks - hf->theta * Pi2;
    P2->wz = -g2 * (Pi2 / bet - hf->theta);
    P2->dpdz = -g2 * Pi2;
    D2->ur = 0;
    D2->uz = -dg21;
    D2->pf = dPi;
    D2->trz = -2.0 * I * mu * k * dg21;
    D2->tzz = -hf->theta * dPi;
    D2->wz = -(g2 * dPi + dg21 * Pi1) / bet + hf->theta * dg21;
    D2->dpdz = -(g2 * dPi + dg21 * Pi1);
    b->bd2 = pv_cabs2(dg21) < 0.25 * fmax(pv_cabs2(g1), pv_cabs2(g2));
}

/* The exponentials of the basis at depth z, differentiated `order` times,
 * and the depth flags that pick a difference column or its plain wave. */
typedef struct {
    double complex e1, E1, E3, E13; /* E = f e with f = (-gamma)^order */
    double complex e2, f2, E21;     /* slow P (n == 3) */
    int d13, d21, sep13, sep21;
} wave_exps;

static void wave_exps_at(const psv_basis *b, int n, double z, int order, wave_exps *w)
{
    double complex g1 = b->g[0], g2 = b->g[1], g3 = b->g[2];
    double complex e1 = z == 0.0 ? 1.0 : cexp(-g1 * z), e3 = z == 0.0 ? 1.0 : cexp(-g3 * z);
    double complex f1 = 1, f3 = 1;
    if (order == 1) {
        f1 = -g1;
        f3 = -g3;
    } else if (order == 2) {
        f1 = g1 * g1;
        f3 = g3 * g3;
    }
    /* Per depth, keep a difference only while |dgamma z| < 1. With basis
     * flags bd and depth flags d the coefficients of the evaluated columns are
     *   a2 = x2, a1 = x1 - (bd2 && !d21) x2,
     *   aS = xS - (bd1 && !d13) x1 - (d13 && bd2 && !d21) x2,
     * so a subtraction only happens where the depth has separated the waves. */
    w->d13 = b->bd1 && pv_cabs2(b->dg13) * z * z < 1.0;
    w->d21 = n == 3 && b->bd2 && pv_cabs2(b->dg21) * z * z < 1.0;
    w->sep21 = n == 3 && b->bd2 && !w->d21;
    w->sep13 = b->bd1 && !w->d13;
    w->e1 = e1;
    w->E3 = f3 * e3;
    w->E1 = f1 * e1;
    w->E13 = 0;
    if (w->d13) {
        double complex e13 = expdiff(g1, g3, b->dg13, z);
        w->E13 = e13;
        if (order == 1) w->E13 = -g1 * e13 - b->dg13 * e3;
        else if (order == 2) w->E13 = g1 * g1 * e13 + (b->L3 - b->L1) * e3; /* g1^2 - g3^2 */
    }
    w->e2 = w->f2 = w->E21 = 0;
    if (n < 3) return;
    w->e2 = z == 0.0 ? 1.0 : cexp(-g2 * z);
    w->f2 = order == 1 ? -g2 : order == 2 ? g2 * g2 : 1;
    if (w->d21) {
        double complex e21 = expdiff(g2, g1, b->dg21, z);
        w->E21 = e21;
        if (order == 1) w->E21 = -g2 * e21 - b->dg21 * e1;
        else if (order == 2) w->E21 = g2 * g2 * e21 + b->dL12 * e1; /* g2^2 - g1^2 */
    }
}

#define ROWS(c) {(c).ur, (c).uz, (c).pf, (c).trz, (c).tzz, (c).wz}

/* The first nrow state rows (u_r, u_z, p_f, sigma_rz, sigma_zz, w_z) at
 * depth z, differentiated `order` times (0..2), for basis coefficients
 * x = (x_S, x_D1, x_D2). A difference column is only
 * worth it while its two waves are alike at this depth (|dgamma z| < 1);
 * deeper, the slower-decaying wave would be recovered from a cancelling
 * pair, so the coefficients are mapped back to the plain wave for that pair.
 * Derivatives of the exponential differences are rewritten so that they stay
 * free of cancellation too. */
void pv_wave_rows(const pv_wave_basis *b, int n, const double complex x[3], double z, int order, int nrow,
                  double complex *out)
{
    wave_exps w;
    wave_exps_at(b, n, z, order, &w);
    double complex xs = x[0], x1 = x[1], x2 = n == 3 ? x[2] : 0;
    double complex a1 = w.sep21 ? x1 - x2 : x1;
    double complex aS = xs - (w.sep13 ? x1 : 0) - ((w.d13 && w.sep21) ? x2 : 0);
    const double complex S[6] = ROWS(b->S), D1[6] = ROWS(b->D1), P1[6] = ROWS(b->P1);
    if (w.d13)
        for (int r = 0; r < nrow; r++) out[r] = aS * S[r] * w.E3 + a1 * (D1[r] * w.E1 + S[r] * w.E13);
    else
        for (int r = 0; r < nrow; r++) out[r] = aS * S[r] * w.E3 + a1 * P1[r] * w.E1;
    if (n < 3) return;
    if (w.d21) {
        const double complex D2[6] = ROWS(b->D2);
        for (int r = 0; r < nrow; r++) out[r] += x2 * (D2[r] * w.f2 * w.e2 + P1[r] * w.E21);
    } else {
        const double complex P2[6] = ROWS(b->P2);
        for (int r = 0; r < nrow; r++) out[r] += x2 * P2[r] * w.f2 * w.e2;
    }
}

void pv_wave_state_columns(const pv_wave_basis *b, int n, double z, double complex out[3][6])
{
    /* eval_rows for x = e_0, e_1, e_2 with the exponentials computed once:
     * column 0 is VS, column 1 V1 - sep13 VS, column 2 V2 - sep21 V1 - (d13 sep21) VS */
    wave_exps w;
    wave_exps_at(b, n, z, 0, &w);
    const double complex S[6] = ROWS(b->S), D1[6] = ROWS(b->D1), P1[6] = ROWS(b->P1);
    double complex VS[6], V1[6], V2[6] = {0};
    for (int r = 0; r < 6; r++) {
        VS[r] = S[r] * w.E3;
        V1[r] = w.d13 ? D1[r] * w.E1 + S[r] * w.E13 : P1[r] * w.E1;
    }
    if (n == 3) {
        const double complex D2[6] = ROWS(b->D2), P2[6] = ROWS(b->P2);
        for (int r = 0; r < 6; r++) V2[r] = w.d21 ? D2[r] * w.e2 + P1[r] * w.E21 : P2[r] * w.e2;
    }
    for (int r = 0; r < 6; r++) {
        out[0][r] = VS[r];
        out[1][r] = V1[r] - (w.sep13 ? VS[r] : 0);
        if (n == 3) out[2][r] = V2[r] - (w.sep21 ? V1[r] : 0) - ((w.d13 && w.sep21) ? VS[r] : 0);
    }
}
#undef ROWS

