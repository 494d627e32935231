/* One medium at one frequency (medium.h): its moduli and wave numbers. */
#include "medium.h"

#include <math.h>
#include <string.h>

static const char *const hyd_names[PV_HYD_COUNT] = {"permeable", "impermeable", "impermeable-dpdz",
                                                     "leaky", "mixed"};

const char *pv_hydraulic_name(pv_hydraulic h)
{
    return (unsigned)h < PV_HYD_COUNT ? hyd_names[h] : "unknown";
}

int pv_hydraulic_from_name(const char *name)
{
    for (int i = 0; i < PV_HYD_COUNT; i++)
        if (strcmp(name, hyd_names[i]) == 0) return i;
    return -1;
}

/* The medium of soil s at w with the damping ratio delta (the soil's own,
 * or perturbed by pv_medium_damped; any sign). */
static void medium_build(pv_medium *md, const pv_soil *s, double omega, double delta)
{
    memset(md, 0, sizeof *md);
    md->soil = *s;
    md->omega = omega;
    md->elastic = s->elastic;
    md->chi = s->chi;
    md->b = s->b;
    /* hysteretic damping mu (1 - 2 i delta sgn w): none at w = 0, where the static
     * response must be real (G(-q,-p,-w) = conj G at w = 0) */
    double sg = omega > 0 ? 1.0 : omega < 0 ? -1.0 : 0.0;
    double complex damp = 1.0 - 2.0 * I * delta * sg;
    md->mu = s->mu * damp;
    md->lambda = s->lambda * damp;
    double complex H = md->lambda + 2.0 * md->mu;
    double w2 = omega * omega;
    md->rho = s->rho;
    if (omega == 0.0) {
        /* steady state: the pore pressure has diffused away (drained skeleton) */
        md->is_static = 1;
        md->alpha = s->elastic ? 0.0 : s->alpha;
        return;
    }
    if (s->elastic) {
        md->L2[0] = s->rho * w2 / H;
        md->L2[2] = s->rho * w2 / md->mu;
        return;
    }
    md->alpha = s->alpha;
    md->M = s->M;
    md->rho_f = s->rho_f;
    /* beta = m w^2 + i b w; theta = rho_f w^2 / beta, written so w -> 0 is safe. */
    double complex mwib = s->m * omega + I * s->b;
    md->beta = omega * mwib;
    md->theta = s->rho_f * omega / mwib;
    double complex S2 = (s->rho - s->rho_f * md->theta) * w2;
    double complex am = s->alpha - md->theta;
    md->L2[2] = S2 / md->mu;
    /* P waves: H L^4 - B L^2 + C = 0 */
    double complex B = H * md->beta / s->M + S2 + am * am * md->beta;
    double complex C = S2 * md->beta / s->M;
    double complex sq = csqrt(B * B - 4.0 * H * C);
    double complex t = (cabs(B + sq) >= cabs(B - sq)) ? B + sq : B - sq;
    double sgn_t = (t == B + sq) ? 1.0 : -1.0;
    double complex big = t / (2.0 * H), small = 2.0 * C / t;
    /* fast wave = smaller wave number; L1^2 - L2^2 = small - big = -sgn_t sq / H */
    md->L2[0] = small;
    md->L2[1] = big;
    md->dL12 = -sgn_t * sq / H;
    if (cabs(small) > cabs(big)) {
        md->L2[0] = big;
        md->L2[1] = small;
        md->dL12 = -md->dL12;
    }
    /* Pore pressure per unit potential; of the two equivalent forms take the
     * one with less cancellation (form B fails for the slow wave when the
     * fluid is nearly absent, form A for the fast wave). */
    for (int j = 0; j < 2; j++) {
        double complex L2 = md->L2[j];
        double complex numA = S2 - H * L2, denB = md->beta - s->M * L2;
        double rA = cabs(numA) / (cabs(S2) + cabs(H * L2));
        double rB = cabs(denB) / (cabs(md->beta) + cabs(s->M * L2));
        md->Pi[j] = (rB >= rA) ? s->M * am * md->beta * L2 / denB : numA / am;
    }
}

int pv_medium_init(pv_medium *md, const pv_soil *s, double omega, pv_err *err)
{
    if (pv_soil_check(s, err)) return -1;
    if (!isfinite(omega)) return pv_fail(err, PV_ERR_USAGE, "frequency w=%g is not finite", omega);
    medium_build(md, s, omega, s->delta);
    return 0;
}

int pv_medium_own_wave(const pv_medium *m, double k)
{
    if (m->is_static) return 0;
    double complex k2 = k * k; /* as pv_wave_basis_build forms gamma^2 = k^2 - L^2 */
    for (int j = 0; j < 3; j++)
        if ((j != 1 || !m->elastic) && k2 - m->L2[j] == 0) return j + 1;
    return 0;
}

void pv_medium_damped(const pv_medium *m, double eps, pv_medium *out)
{
    medium_build(out, &m->soil, m->omega, m->soil.delta + eps);
}

double pv_medium_limit_step(const pv_medium *m, int wave, double h)
{
    /* damping eps moves gamma_j^2 by about 2 i eps L_j^2: |gamma_j h| = 1e-3 */
    double Lh2 = cabs(m->L2[wave - 1]) * h * h;
    return fmin(1e-4, 5e-7 / Lh2);
}
