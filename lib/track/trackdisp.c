/* The track's dispersion as beams on a foundation (trackdisp.h). */
#include "trackdisp.h"

#include <math.h>
#include <string.h>

#include "track.h"

int pv_track_beams_preset(const char *name, pv_track_beams *t)
{
    pv_track p;
    pv_track_paper(&p);
    memset(t, 0, sizeof *t);
    /* the paper's two rails (Table 2) and its sleeper plate's mass per metre */
    t->EI_r = 2 * p.E_R * p.I_yR;
    t->m_r = 2 * p.rho_R * p.A_R;
    double sleepers = p.rho_S * p.h_s * 2 * p.b_s;
    if (strcmp(name, "ballasted") == 0) {
        /* pads, ballast: the values of the ballasted example of TrainCritSpeed
         * (Mezher et al. 2016's method), not a lib/track preset */
        t->k_pad = 5e8;
        t->m_s = sleepers;
        t->E_b = 130e6, t->h_b = 0.35, t->rho_b = 1700, t->w_b = 1.25;
        return 0;
    }
    if (strcmp(name, "slab") == 0) { /* a C30 slab 2.5 m x 0.3 m: E 30 GPa, 2500 kg/m^3 */
        t->k_pad = 5e8;
        t->EI_s = 30e9 * 2.5 * 0.3 * 0.3 * 0.3 / 12;
        t->m_s = 2500 * 2.5 * 0.3;
        return 0;
    }
    if (strcmp(name, "beam") == 0) {
        t->m_r += sleepers;
        return 0;
    }
    return -1;
}

int pv_track_beams_check(const pv_track_beams *t, pv_err *err)
{
    const double v[] = {t->EI_r, t->m_r, t->k_pad, t->EI_s, t->m_s, t->E_b, t->h_b, t->rho_b, t->w_b, t->kf};
    static const char *const name[] = {"rail_EI", "rail_m", "pad_k", "slab_EI", "sleeper_m",
                                       "ballast_E", "ballast_h", "ballast_rho", "ballast_w", "kf"};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!(isfinite(v[i]) && v[i] >= 0))
            return pv_fail(err, PV_ERR_USAGE, "track %s=%g must be a finite number >= 0", name[i], v[i]);
    if (!(t->EI_r + t->EI_s > 0 && t->m_r > 0))
        return pv_fail(err, PV_ERR_USAGE, "track: the rails need rail_EI > 0 and rail_m > 0");
    if (t->h_b > 0 && !(t->E_b > 0 && t->rho_b > 0 && t->w_b > 0))
        return pv_fail(err, PV_ERR_USAGE, "track: a ballast (ballast_h > 0) needs ballast_E, ballast_rho and "
                                          "ballast_w > 0");
    return 0;
}

/* The rod column of height h, axial stiffness EA = E w per metre, on kf:
 * its two-node dynamic stiffness S11 = S22 = EA kap cot(kap h),
 * S12 = -EA kap / sin(kap h), the bottom condensed onto kf:
 * S11 - S12^2 / (S11 + kf) = (S11 kf - (EA kap)^2) / (S11 + kf), as
 * S11^2 - S12^2 = -(EA kap)^2. With s = EA / h and x = kap h, S11 = s x cot x,
 * finite as x -> 0 (the static spring s in series with kf). */
double pv_track_ballast_stiffness(const pv_track_beams *t, double omega)
{
    if (!(t->h_b > 0)) return t->kf;
    double s = t->E_b * t->w_b / t->h_b, x = omega * sqrt(t->rho_b / t->E_b) * t->h_b;
    double xcot = x < 1e-4 ? 1 - x * x / 3 : x * cos(x) / sin(x);
    return (s * xcot * t->kf - s * s * x * x) / (s * xcot + t->kf);
}

/* The slowest branch's X = k^4 > 0 at omega, NAN if none. The rail row
 * (EI_r X + a) u_r = k_pad u_s, a = k_pad - m_r w^2, and the sleeper or slab
 * row (EI_s X + b) u_s = k_pad u_r, b = k_pad + K_b - m_s w^2, so
 * (EI_r X + a)(EI_s X + b) = k_pad^2. */
static double k4_at(const pv_track_beams *t, double omega)
{
    double w2 = omega * omega, Kb = pv_track_ballast_stiffness(t, omega);
    if (t->k_pad == 0) { /* one beam */
        double X = ((t->m_r + t->m_s) * w2 - Kb) / (t->EI_r + t->EI_s);
        return X > 0 ? X : NAN;
    }
    double a = t->k_pad - t->m_r * w2, b = t->k_pad + Kb - t->m_s * w2;
    if (t->EI_s == 0) {
        double X = (t->k_pad * t->k_pad / b - a) / t->EI_r;
        return X > 0 && isfinite(X) ? X : NAN;
    }
    /* EI_r EI_s X^2 + (EI_r b + EI_s a) X + a b - k_pad^2 = 0: the larger
     * positive root is the slower wave at this omega */
    double A = t->EI_r * t->EI_s, B = t->EI_r * b + t->EI_s * a, C = a * b - t->k_pad * t->k_pad;
    double disc = B * B - 4 * A * C;
    if (disc < 0) return NAN;
    double q = -0.5 * (B + copysign(sqrt(disc), B)), x1 = q / A, x2 = q != 0 ? C / q : -INFINITY;
    double X = fmax(x1, x2);
    return X > 0 ? X : NAN;
}

double pv_track_wavenumber(const pv_track_beams *t, double omega)
{
    return sqrt(sqrt(k4_at(t, omega)));
}

double pv_track_phase_speed(const pv_track_beams *t, double omega)
{
    return omega / pv_track_wavenumber(t, omega);
}

int pv_track_crossing(const double *f, const double *cg, const double *ct, int n, double *fc, double *cc)
{
    *fc = *cc = NAN;
    for (int i = 0; i + 1 < n; i++) {
        double d0 = ct[i] - cg[i], d1 = ct[i + 1] - cg[i + 1];
        if (!isfinite(d0) || !isfinite(d1)) continue;
        if (d0 == 0) {
            *fc = f[i], *cc = cg[i];
            return 0;
        }
        if ((d0 < 0) == (d1 < 0) && d1 != 0) continue;
        double s = d0 / (d0 - d1);
        *fc = f[i] + s * (f[i + 1] - f[i]);
        *cc = cg[i] + s * (cg[i + 1] - cg[i]);
        return 0;
    }
    return -1;
}
