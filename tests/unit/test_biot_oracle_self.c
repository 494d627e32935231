/* Self-checks of the numerical half-space oracle (tests/oracle/biot_ode.h):
 * Biot's dispersion relation and the numbers of the physics notes; the
 * decaying eigenvalues against the dispersion relation; the eigenmodes
 * against the governing equations in their original second-order u-w form
 * (not the rows of A); the surface conditions and ds/dz = A s on the
 * assembled solution (from the modes and by finite differences); rotation
 * invariance, G(-q,-p,-w) = conj G and continuity at k = 0; the elastic
 * variant against the classical closed-form (Lamb) half-space; the Biot
 * system with a vanishing fluid against the elastic variant.
 * Errors are measured on the dimensionless G (oracle_scales) relative to the
 * largest entry of each column. Does not need lib/halfspace.c. */
#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "../oracle/biot_ode.h"
#include "harness.h"

#define TWO_PI 6.283185307179586

static const oracle_soil soil_notes = {20e6, 10e6, 1990, 1000, 2500, 1.0, 5.625e9, 9.81e7, 0.0, 0, 0};
static const oracle_soil soil_paper6 = {14e6, 6e6, 1816, 1000, 2500, 0.97, 5e9, 1e6, 0.05, 0, 0};
static const oracle_soil soil_paper9 = {14e6, 6e6, 1816, 1000, 2500, 0.97, 5e9, 1e9, 0.05, 0, 0};
static const oracle_soil soil_elastic = {14e6, 6e6, 1816, 0, 0, 0, 0, 0, 0.05, 1, 0};
static const oracle_soil soil_elastic0 = {14e6, 6e6, 1816, 0, 0, 0, 0, 0, 0.0, 1, 0};

static const struct {
    const char *name;
    const oracle_soil *s;
} soils[] = {{"notes", &soil_notes},
             {"paper-b1e6", &soil_paper6},
             {"paper-b1e9", &soil_paper9},
             {"elastic", &soil_elastic},
             {"elastic-undamped", &soil_elastic0}};
#define NSOIL ((int)(sizeof soils / sizeof soils[0]))

static const double freqs[] = {0.5, 2, 10, 50, 200, -0.5, -10, -200}; /* Hz */
#define NFREQ ((int)(sizeof freqs / sizeof freqs[0]))
/* horizontal wave vectors in units of k_s = |w| / c_s */
static const double kq[][2] = {{0, 0},       {0.5, 0},   {0, 0.8},   {-0.6, 0.9}, {1.2, -0.7},
                               {-2.5, -1.5}, {4.0, 0.5}, {0, -6.0},  {-12, 5},    {0.03, 0}};
#define NK ((int)(sizeof kq / sizeof kq[0]))
static const double depths[] = {0, 0.5, 3, 10};
#define NZ ((int)(sizeof depths / sizeof depths[0]))

static const char *hname(int h) { return h == 0 ? "permeable" : h == 1 ? "impermeable" : "dpdz"; }
static double ks_of(const oracle_soil *s, double w) { return fabs(w) / sqrt(s->mu / s->rho); }

/* worst |A - B| over the (ni x nj) block, relative to the largest entry of
 * each column of the dimensionless G (scales of sol o) */
static double green_diff(const oracle_sol *o, double complex A[4][4], double complex B[4][4], int ni, int nj,
                         int *wi, int *wj)
{
    double rs[8], cs[4], worst = 0;
    oracle_scales(o, rs, cs);
    for (int j = 0; j < nj; j++) {
        double cm = 0;
        for (int i = 0; i < ni; i++) cm = pvt_max(cm, pvt_max(cabs(A[i][j]), cabs(B[i][j])) * rs[i] * cs[j]);
        if (cm <= 1e-290) continue; /* a NaN scale falls through: the errors become NaN */
        for (int i = 0; i < ni; i++) {
            double e = cabs(A[i][j] - B[i][j]) * rs[i] * cs[j] / cm;
            if (pvt_worse(e, worst)) {
                worst = e;
                if (wi) *wi = i, *wj = j;
            }
        }
    }
    return worst;
}

/* ---- dispersion relation and the numbers of the physics notes ---- */
static void test_dispersion_numbers(void)
{
    const oracle_soil *s = &soil_notes;
    double complex L2[3];
    double w = TWO_PI * 1e-4; /* low frequency */
    oracle_wavenumbers(s, w, L2);
    double cp = w / creal(oracle_wavenumber(L2[0]));
    double cs = w / creal(oracle_wavenumber(L2[2]));
    double cp_th = sqrt((s->lambda + 2 * s->mu + s->alpha * s->alpha * s->M) / s->rho);
    CHECK_CLOSE("notes/fast-P-low-frequency-speed-1687.23", cp, 1687.23, 3e-6, 0);
    CHECK_CLOSE("notes/fast-P-equals-undrained-speed", cp, cp_th, 1e-7, 0);
    CHECK_CLOSE("notes/S-low-frequency-speed-70.888", cs, 70.888, 1e-5, 0);
    CHECK_CLOSE("notes/S-equals-sqrt-mu-over-rho", cs, sqrt(s->mu / s->rho), 1e-7, 0);
    /* slow wave: diffusive at low frequency, L^2 ~ i b w (H + a^2 M)/(H M) */
    double complex Ls = oracle_wavenumber(L2[1]);
    double H = s->lambda + 2 * s->mu;
    double complex Ls_diff = csqrt(I * s->b * w * (H + s->alpha * s->alpha * s->M) / (H * s->M));
    CHECK_CLOSE("notes/slow-wave-diffusive-at-low-frequency", Ls, Ls_diff, 1e-6, 0);
    oracle_wavenumbers(s, TWO_PI * 1.0, L2);
    Ls = oracle_wavenumber(L2[1]);
    CHECK("notes/slow-wave-number-1Hz-2.7858+2.7854i",
          fabs(creal(Ls) - 2.7858) < 6e-5 && fabs(cimag(Ls) - 2.7854) < 6e-5, "got %.6f%+.6fi", creal(Ls),
          cimag(Ls));

    /* the quadratic is the 2x2 determinant (at arbitrary L^2), and its roots
     * are roots (residual relative to the sum of the terms); wave numbers
     * decay (Im L > 0) for w > 0 */
    double wexp = 0, wroot = 0;
    int bad_sign = 0;
    for (int si = 0; si < 3; si++)
        for (int fi = 0; fi < NFREQ; fi++) {
            const oracle_soil *t = soils[si].s;
            double ww = TWO_PI * freqs[fi];
            oracle_freq f = {0};
            if (oracle_freq_init(t, ww, &f)) bad_sign++;
            oracle_wavenumbers(t, ww, L2);
            double w2 = ww * ww, a2 = f.alpha * f.alpha * f.M;
            double complex a = f.H * f.M, b = (f.H + a2) * f.beta + w2 * f.M * (f.rho - 2 * f.alpha * f.rho_f),
                           c = w2 * (f.rho * f.beta - w2 * f.rho_f * f.rho_f);
            for (int r = 0; r < 3; r++) {
                double complex l = r < 2 ? L2[r] : (0.3 + 0.7 * I) * L2[0] * 5.0; /* r = 2: arbitrary point */
                double complex d11 = l * (f.H + a2) - w2 * f.rho, d12 = l * f.alpha * f.M - w2 * f.rho_f,
                               d22 = l * f.M - f.beta;
                double complex det = d11 * d22 - d12 * d12, poly = a * l * l - b * l + c;
                double sc = cabs(a * l * l) + cabs(b * l) + cabs(c);
                wexp = pvt_max(wexp, cabs(det - poly) / sc);
                if (r < 2) wroot = pvt_max(wroot, cabs(poly) / sc);
            }
            if (ww > 0)
                for (int r = 0; r < 3; r++) bad_sign += !(cimag(oracle_wavenumber(L2[r])) > 0);
        }
    CHECK("dispersion/quadratic-equals-determinant", wexp < 1e-13, "worst rel %.3g", wexp);
    CHECK("dispersion/roots-are-roots-and-decay", wroot < 1e-14 && bad_sign == 0, "worst rel residual %.3g, %d wrong signs",
          wroot, bad_sign);
}

/* ---- decaying eigenvalues against the dispersion relation ---- */
static void test_eigenvalues(void)
{
    for (int si = 0; si < NSOIL; si++) {
        const oracle_soil *s = soils[si].s;
        double worst = 0;
        char where[256] = "";
        int fails = 0, badsign = 0;
        for (int fi = 0; fi < NFREQ; fi++)
            for (int ki = 0; ki < NK; ki++) {
                double w = TWO_PI * freqs[fi], ks = ks_of(s, w);
                double q = kq[ki][0] * ks, p = kq[ki][1] * ks, k2 = q * q + p * p;
                oracle_sol o;
                if (oracle_solve(s, 1, q, p, w, &o)) {
                    fails++;
                    continue;
                }
                double complex L2[3], ref[4];
                oracle_wavenumbers(s, w, L2);
                int nr = s->elastic ? 3 : 4;
                if (s->elastic) ref[0] = k2 - L2[0], ref[1] = ref[2] = k2 - L2[2];
                else ref[0] = k2 - L2[0], ref[1] = k2 - L2[1], ref[2] = ref[3] = k2 - L2[2];
                int used[4] = {0};
                for (int r = 0; r < nr; r++) {
                    /* gamma = sqrt(gamma^2) with Re > 0: compare gamma = -lam */
                    double complex g = csqrt(ref[r]);
                    if (creal(g) < 0) g = -g;
                    int best = -1;
                    double bd = INFINITY;
                    for (int c = 0; c < o.nm; c++) {
                        if (used[c]) continue;
                        double d = cabs(o.lam[c] * o.lam[c] - ref[r]);
                        if (best < 0 || d < bd) bd = d, best = c; /* a NaN distance still picks one */
                    }
                    used[best] = 1;
                    double complex gl = -o.lam[best];
                    double e;
                    int prop = !(fabs(creal(g)) > 1e-9 * cabs(g));
                    if (!prop) e = cabs(gl - g) / pvt_max(cabs(g), sqrt(k2));
                    else /* undamped, propagating: the radiating sign, Im(gamma) sgn w < 0 */
                        e = cabs(gl * gl - ref[r]) / pvt_max(cabs(ref[r]), k2), badsign += !(cimag(gl) * w < 0);
                    if (pvt_worse(e, worst)) {
                        worst = e;
                        snprintf(where, sizeof where, "f=%g Hz k=(%g,%g)k_s wave %d", freqs[fi], kq[ki][0], kq[ki][1], r);
                    }
                    if (!prop && !(creal(gl) > 0)) badsign++;
                }
            }
        char nm[96];
        snprintf(nm, sizeof nm, "eigen/%s/decaying-roots-match-dispersion", soils[si].name);
        CHECK(nm, fails == 0 && worst < 1e-10 && badsign == 0, "worst rel err %.3g at %s, %d failures, %d wrong signs",
              worst, where, fails, badsign);
    }
}

/* ---- eigenmodes against the original u-w equations (not the rows of A) ---- */
static double mode_residual(const oracle_sol *o, int c)
{
    const oracle_freq *f = &o->f;
    const double w2 = f->w * f->w, q = o->q, p = o->p;
    const double complex lm = o->lam[c];
    double complex v[8];
    for (int i = 0; i < 8; i++) v[i] = o->V[i][c];
    double complex u[3] = {v[0], v[1], v[2]}, pf = v[3], wz = v[7];
    double complex g[3] = {I * q, I * p, lm};
    double complex wv[3] = {0, 0, wz};
    if (!f->elastic) {
        wv[0] = (I * q * pf - w2 * f->rho_f * u[0]) / f->beta; /* Darcy, x, y */
        wv[1] = (I * p * pf - w2 * f->rho_f * u[1]) / f->beta;
    }
    double complex du = g[0] * u[0] + g[1] * u[1] + g[2] * u[2];
    double complex dw = g[0] * wv[0] + g[1] * wv[1] + g[2] * wv[2];
    double complex lap = lm * lm - q * q - p * p;
    const double complex mu = f->mu, la = f->lambda;
    const double al = f->alpha, M = f->M;
    /* scales of the mode: stress-like and force-like */
    double gm = pvt_max(cabs(lm), hypot(q, p)), umax = 0, smax = 0;
    for (int i = 0; i < 3; i++) umax = pvt_max(umax, cabs(u[i]));
    for (int i = 3; i < 7; i++) smax = pvt_max(smax, cabs(v[i]));
    double ss = pvt_max(smax, cabs(mu) * gm * umax), fs = ss * gm;
    double r[16];
    int nr = 0;
    /* constitutive law */
    r[nr++] = cabs(v[4] - mu * (lm * u[0] + I * q * u[2])) / ss;
    r[nr++] = cabs(v[5] - mu * (lm * u[1] + I * p * u[2])) / ss;
    r[nr++] = cabs(v[6] - (la * du + 2.0 * mu * lm * u[2] - al * pf)) / ss;
    double fsS = fs, fsF = fs;
    for (int i = 0; i < 3; i++) {
        fsS = pvt_max(fsS, pvt_max(cabs(mu * lap * u[i]), cabs((la + al * al * M + mu) * g[i] * du)));
        fsF = pvt_max(fsF, pvt_max(cabs(al * M * g[i] * du), cabs(M * g[i] * dw)));
    }
    for (int i = 0; i < 3; i++) {
        /* (S): mu lap u + (la + a^2 M + mu) grad div u + a M grad div w + w^2 (rho u + rho_f w) = 0 */
        r[nr++] = cabs(mu * lap * u[i] + (la + al * al * M + mu) * g[i] * du + al * M * g[i] * dw +
                       w2 * (f->rho * u[i] + f->rho_f * wv[i])) / fsS;
        /* (F): a M grad div u + M grad div w + w^2 rho_f u + beta w = 0 */
        if (!f->elastic)
            r[nr++] = cabs(al * M * g[i] * du + M * g[i] * dw + w2 * f->rho_f * u[i] + f->beta * wv[i]) / fsF;
    }
    if (!f->elastic) /* (P) */
        r[nr++] = cabs(pf + M * (al * du + dw)) / pvt_max(ss, pvt_max(cabs(M * al * du), cabs(M * dw)));
    double worst = 0;
    for (int i = 0; i < nr; i++) worst = pvt_max(worst, r[i]);
    return worst;
}

static void scaled(const oracle_sol *o, double complex S[8][4], double complex T[8][4])
{
    double rs[8], cs[4];
    oracle_scales(o, rs, cs);
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 4; j++) T[i][j] = S[i][j] * rs[i] * cs[j];
}

/* worst over columns of max_i |X - Y|_ij / (max_i |Y_ij| + khat max_i |Z_ij|), dimensionless */
static double col_resid(double complex X[8][4], double complex Y[8][4], double complex Z[8][4], double kh, int nin)
{
    double worst = 0;
    for (int j = 0; j < nin; j++) {
        double sc = 0, e = 0;
        for (int i = 0; i < 8; i++) {
            sc = pvt_max(sc, cabs(Y[i][j]) + kh * cabs(Z[i][j]));
            e = pvt_max(e, cabs(X[i][j] - Y[i][j]));
        }
        if (!(sc <= 1e-290)) worst = pvt_max(worst, e / sc); /* NaN included */
    }
    return worst;
}

static void matvec(const oracle_sol *o, double complex S[8][4], double complex R[8][4])
{
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 4; j++) {
            R[i][j] = 0;
            for (int l = 0; l < 8; l++) R[i][j] += o->A[i][l] * S[l][j];
        }
}

static void test_modes_and_residuals(void)
{
    for (int si = 0; si < NSOIL; si++) {
        const oracle_soil *s = soils[si].s;
        for (int hyd = 0; hyd < (s->elastic ? 1 : 3); hyd++) {
            double wm = 0, wb = 0, wo = 0, wfd = 0, minrc = INFINITY, minvs = INFINITY;
            char where_m[256] = "", where_b[256] = "", where_o[256] = "", where_fd[256] = "", where_c[256] = "";
            int fails = 0;
            for (int fi = 0; fi < NFREQ; fi++)
                for (int ki = 0; ki < NK; ki++) {
                    double w = TWO_PI * freqs[fi], ks = ks_of(s, w);
                    double q = kq[ki][0] * ks, p = kq[ki][1] * ks;
                    char at[96];
                    snprintf(at, sizeof at, "f=%g k=(%g,%g)k_s", freqs[fi], kq[ki][0], kq[ki][1]);
                    oracle_sol o;
                    if (oracle_solve(s, hyd, q, p, w, &o)) {
                        fails++;
                        continue;
                    }
                    if (o.rcond < minrc || o.vsep < minvs) snprintf(where_c, sizeof where_c, "%s", at);
                    minrc = pvt_min(minrc, o.rcond);
                    minvs = pvt_min(minvs, o.vsep);
                    for (int c = 0; c < o.nm; c++) {
                        double e = mode_residual(&o, c);
                        if (pvt_worse(e, wm)) wm = e, snprintf(where_m, sizeof where_m, "%s mode %d", at, c);
                    }
                    int nin = s->elastic ? 3 : 4;
                    double rs[8], cs[4];
                    oracle_scales(&o, rs, cs);
                    /* surface conditions: s_jz(0) = -t_j and the hydraulic one */
                    double complex S[8][4], dS[8][4], T[8][4], dT[8][4], AS[8][4], AT[8][4];
                    oracle_state(&o, 0, S, dS);
                    scaled(&o, S, T);
                    for (int j = 0; j < nin; j++) {
                        double sc = 0;
                        for (int i = 0; i < 8; i++) sc = pvt_max(sc, cabs(T[i][j]));
                        for (int t = 0; t < (s->elastic ? 3 : 4); t++) {
                            int row = t == 0 ? ORC_SXZ : t == 1 ? ORC_SYZ : t == 2 ? ORC_SZZ : hyd == 1 ? ORC_WZ : ORC_PF;
                            double complex in = t < 3 ? -(double)(j == t) : (double)(j == 3);
                            double complex val = (t == 3 && hyd == 2) ? dS[row][j] : S[row][j];
                            double rsc = (t == 3 && hyd == 2) ? rs[row] / o.khat : rs[row];
                            double e = cabs(val - in) * rsc * cs[j] / pvt_max(sc, cabs(in) * rsc * cs[j]);
                            if (pvt_worse(e, wb)) wb = e, snprintf(where_b, sizeof where_b, "%s input %d row %d", at, j, t);
                        }
                    }
                    /* ds/dz = A s: modal derivative against A times the state */
                    for (int zi = 0; zi < 3; zi++) {
                        oracle_state(&o, depths[zi], S, dS);
                        matvec(&o, S, AS);
                        scaled(&o, S, T);
                        scaled(&o, dS, dT);
                        scaled(&o, AS, AT);
                        double e = col_resid(AT, dT, T, o.khat, nin);
                        if (pvt_worse(e, wo)) wo = e, snprintf(where_o, sizeof where_o, "%s z=%g", at, depths[zi]);
                    }
                    /* and by 4th-order finite differences at z0 (step small against the fastest decay) */
                    double lmax = 0;
                    for (int c = 0; c < o.nm; c++) lmax = pvt_max(lmax, cabs(o.lam[c]));
                    double z0 = 0.3 / lmax, h = 2e-3 / lmax;
                    double complex P1[8][4], M1[8][4], P2[8][4], M2[8][4], FD[8][4], FT[8][4];
                    oracle_state(&o, z0 + h, P1, 0);
                    oracle_state(&o, z0 - h, M1, 0);
                    oracle_state(&o, z0 + 2 * h, P2, 0);
                    oracle_state(&o, z0 - 2 * h, M2, 0);
                    oracle_state(&o, z0, S, 0);
                    for (int i = 0; i < 8; i++)
                        for (int j = 0; j < 4; j++)
                            FD[i][j] = (8.0 * (P1[i][j] - M1[i][j]) - (P2[i][j] - M2[i][j])) / (12 * h);
                    matvec(&o, S, AS);
                    scaled(&o, S, T);
                    scaled(&o, FD, FT);
                    scaled(&o, AS, AT);
                    double e = col_resid(AT, FT, T, o.khat, nin);
                    if (pvt_worse(e, wfd)) wfd = e, snprintf(where_fd, sizeof where_fd, "%s", at);
                }
            char nm[128];
            const char *hn = s->elastic ? "elastic" : hname(hyd);
            snprintf(nm, sizeof nm, "modes/%s/%s/satisfy-u-w-equations", soils[si].name, hn);
            CHECK(nm, fails == 0 && wm < 1e-10, "worst rel residual %.3g at %s (%d failures)", wm, where_m, fails);
            snprintf(nm, sizeof nm, "bc/%s/%s/surface-conditions", soils[si].name, hn);
            CHECK(nm, wb < 1e-11, "worst residual %.3g at %s", wb, where_b);
            snprintf(nm, sizeof nm, "ode/%s/%s/ds-dz-equals-A-s", soils[si].name, hn);
            CHECK(nm, wo < 1e-10, "worst rel residual %.3g at %s", wo, where_o);
            snprintf(nm, sizeof nm, "ode/%s/%s/finite-difference-ds-dz", soils[si].name, hn);
            CHECK(nm, wfd < 1e-8, "worst rel residual %.3g at %s", wfd, where_fd);
            snprintf(nm, sizeof nm, "cond/%s/%s/conditioning", soils[si].name, hn);
            CHECK(nm, minrc > 1e-5 && minvs > 1e-4, "min rcond %.3g, min eigvec separation %.3g at %s", minrc, minvs,
                  where_c);
        }
    }
}

/* ---- classical elastic half-space (Lamb), potentials, any (q, p) ---- */
static double complex radiating(double complex g2, double w)
{
    double complex g = csqrt(g2);
    if (creal(g) < 0) g = -g;
    if (fabs(creal(g)) <= 1e-14 * cabs(g)) g = -I * (w > 0 ? 1 : -1) * fabs(cimag(g));
    return g;
}

static void lamb_green(const oracle_soil *s, double q, double p, double w, double z, double complex G[4][4])
{
    double complex d = 1.0 - 2.0 * I * s->delta * (w > 0 ? 1 : -1);
    double complex mu = s->mu * d, la = s->lambda * d, H = la + 2.0 * mu;
    double complex kp2 = w * w * s->rho / H, ks2 = w * w * s->rho / mu;
    double k = hypot(q, p), cx = k > 0 ? q / k : 1, cy = k > 0 ? p / k : 0;
    double complex gp = radiating(k * k - kp2, w), gs = radiating(k * k - ks2, w);
    /* P-SV in the (r, z) plane, phi = A e^{-gp z}, psi = B e^{-gs z}:
     * u_r = i k A e^{-gp z} + gs B e^{-gs z}, u_z = -gp A e^{-gp z} + i k B e^{-gs z};
     * s_zz(0) = mu (2k^2 - ks2) A - 2 i mu k gs B = -t_z,
     * s_rz(0) = -mu (2 i k gp A + (2k^2 - ks2) B) = -t_r.
     * SH: u_t = t_t e^{-gs z} / (mu gs). */
    double complex a11 = mu * (2 * k * k - ks2), a12 = -2.0 * I * mu * k * gs;
    double complex a21 = -2.0 * I * mu * k * gp, a22 = -mu * (2 * k * k - ks2);
    double complex det = a11 * a22 - a12 * a21;
    double complex ep = cexp(-gp * z), es = cexp(-gs * z);
    double complex ur[2], uz[2]; /* per unit t_r, t_z */
    for (int j = 0; j < 2; j++) {
        double complex r1 = j == 1 ? -1.0 : 0.0; /* s_zz row */
        double complex r2 = j == 0 ? -1.0 : 0.0; /* s_rz row */
        double complex A = (r1 * a22 - a12 * r2) / det, B = (a11 * r2 - a21 * r1) / det;
        ur[j] = I * k * A * ep + gs * B * es;
        uz[j] = -gp * A * ep + I * k * B * es;
    }
    double complex ut = es / (mu * gs);
    /* t_r = cx t_x + cy t_y, t_t = -cy t_x + cx t_y; u_x = cx u_r - cy u_t, u_y = cy u_r + cx u_t */
    double complex Gr[3][3] = {{cx * ur[0], cy * ur[0], ur[1]}, {-cy * ut, cx * ut, 0}, {cx * uz[0], cy * uz[0], uz[1]}};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) G[i][j] = 0;
    for (int j = 0; j < 3; j++) {
        G[0][j] = cx * Gr[0][j] - cy * Gr[1][j];
        G[1][j] = cy * Gr[0][j] + cx * Gr[1][j];
        G[2][j] = Gr[2][j];
    }
}

static void test_elastic_lamb(void)
{
    for (int si = 3; si < 5; si++) {
        const oracle_soil *s = soils[si].s;
        double worst = 0;
        char where[256] = "";
        for (int fi = 0; fi < NFREQ; fi++)
            for (int ki = 0; ki < NK; ki++) {
                double w = TWO_PI * freqs[fi], ks = ks_of(s, w);
                double q = kq[ki][0] * ks, p = kq[ki][1] * ks;
                if (q == 0 && p == 0) q = 1e-9 * ks; /* the potentials degenerate at k = 0 */
                oracle_sol o;
                if (oracle_solve(s, 0, q, p, w, &o)) {
                    worst = INFINITY;
                    continue;
                }
                for (int zi = 0; zi < NZ; zi++) {
                    double complex S[8][4], G[4][4], L[4][4];
                    oracle_state(&o, depths[zi], S, 0);
                    for (int i = 0; i < 4; i++)
                        for (int j = 0; j < 4; j++) G[i][j] = S[i][j];
                    lamb_green(s, q, p, w, depths[zi], L);
                    int wi = 0, wj = 0;
                    double e = green_diff(&o, G, L, 3, 3, &wi, &wj);
                    if (pvt_worse(e, worst))
                        worst = e, snprintf(where, sizeof where, "f=%g k=(%g,%g)k_s z=%g G[%d][%d]", freqs[fi], kq[ki][0],
                                            kq[ki][1], depths[zi], wi, wj);
                }
            }
        char nm[96];
        snprintf(nm, sizeof nm, "lamb/%s/oracle-equals-classical-closed-form", soils[si].name);
        CHECK(nm, worst < 1e-10, "worst err %.3g (rel to column max) at %s", worst, where);
    }
}

/* ---- rotation invariance, conjugate symmetry, k -> 0 ---- */
static void test_symmetries(void)
{
    for (int si = 0; si < NSOIL; si++) {
        const oracle_soil *s = soils[si].s;
        int n = s->elastic ? 3 : 4;
        double wrot = 0, wconj = 0, wk0 = 0;
        char wr[256] = "", wc[256] = "", wk[256] = "";
        for (int hyd = 0; hyd < (s->elastic ? 1 : 3); hyd++)
            for (int fi = 0; fi < NFREQ; fi++)
                for (int ki = 0; ki < NK; ki++) {
                    double w = TWO_PI * freqs[fi], ks = ks_of(s, w);
                    double q = kq[ki][0] * ks, p = kq[ki][1] * ks, k = hypot(q, p);
                    oracle_sol o, oc, orr;
                    if (oracle_solve(s, hyd, q, p, w, &o) || oracle_solve(s, hyd, -q, -p, -w, &oc) ||
                        oracle_solve(s, hyd, k, 0, w, &orr)) {
                        wconj = INFINITY;
                        continue;
                    }
                    for (int zi = 0; zi < NZ; zi++) {
                        double complex S[8][4], G[4][4], Gc[4][4], Gr[4][4], R[4][4];
                        oracle_state(&o, depths[zi], S, 0);
                        for (int i = 0; i < 4; i++)
                            for (int j = 0; j < 4; j++) G[i][j] = S[i][j];
                        oracle_state(&oc, depths[zi], S, 0);
                        for (int i = 0; i < 4; i++)
                            for (int j = 0; j < 4; j++) Gc[i][j] = conj(S[i][j]);
                        double e = green_diff(&o, G, Gc, n, n, 0, 0);
                        if (pvt_worse(e, wconj))
                            wconj = e, snprintf(wc, sizeof wc, "%s f=%g k=(%g,%g)k_s z=%g", hname(hyd), freqs[fi],
                                                kq[ki][0], kq[ki][1], depths[zi]);
                        if (k == 0) continue;
                        /* G(q, p) = Rot G(k, 0) Rot^T on the horizontal components */
                        oracle_state(&orr, depths[zi], S, 0);
                        for (int i = 0; i < 4; i++)
                            for (int j = 0; j < 4; j++) Gr[i][j] = S[i][j];
                        double c = q / k, sn = p / k;
                        double Rm[4][4] = {{c, -sn, 0, 0}, {sn, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
                        for (int i = 0; i < 4; i++)
                            for (int j = 0; j < 4; j++) {
                                R[i][j] = 0;
                                for (int l = 0; l < 4; l++)
                                    for (int m = 0; m < 4; m++) R[i][j] += Rm[i][l] * Gr[l][m] * Rm[j][m];
                            }
                        e = green_diff(&o, G, R, n, n, 0, 0);
                        if (pvt_worse(e, wrot))
                            wrot = e, snprintf(wr, sizeof wr, "%s f=%g k=(%g,%g)k_s z=%g", hname(hyd), freqs[fi],
                                               kq[ki][0], kq[ki][1], depths[zi]);
                    }
                    if (ki == 0) { /* k = 0 against a tiny k: differences O(k/k_s), constants up to ~200 */
                        oracle_sol oe;
                        if (oracle_solve(s, hyd, 1e-13 * ks, 0, w, &oe)) {
                            wk0 = INFINITY;
                            continue;
                        }
                        double complex S0[8][4], Se[8][4], G0[4][4], Ge[4][4];
                        oracle_state(&o, 0.5, S0, 0);
                        oracle_state(&oe, 0.5, Se, 0);
                        for (int i = 0; i < 4; i++)
                            for (int j = 0; j < 4; j++) G0[i][j] = S0[i][j], Ge[i][j] = Se[i][j];
                        double e = green_diff(&o, G0, Ge, n, n, 0, 0);
                        if (pvt_worse(e, wk0)) wk0 = e, snprintf(wk, sizeof wk, "%s f=%g", hname(hyd), freqs[fi]);
                    }
                }
        char nm[96];
        snprintf(nm, sizeof nm, "sym/%s/rotation-invariance", soils[si].name);
        CHECK(nm, wrot < 1e-10, "worst %.3g at %s", wrot, wr);
        snprintf(nm, sizeof nm, "sym/%s/G(-q,-p,-w)=conj(G)", soils[si].name);
        CHECK(nm, wconj < 1e-11, "worst %.3g at %s", wconj, wc);
        snprintf(nm, sizeof nm, "sym/%s/k=0-continuous", soils[si].name);
        CHECK(nm, wk0 < 1e-9, "worst %.3g at %s", wk0, wk);
    }
}

/* ---- Biot with a vanishing fluid against the elastic variant ---- */
static void test_elastic_limit(void)
{
    /* rho_f, m, alpha, M, b all 1e-4 (the paper's elastic comparison sets the
     * fluid parameters to 1e-4) */
    oracle_soil t = soil_elastic;
    t.elastic = 0;
    t.rho_f = t.m = t.alpha = t.M = t.b = 1e-4;
    for (int hyd = 0; hyd < 3; hyd++) {
        double worst = 0;
        char where[256] = "";
        for (int fi = 0; fi < NFREQ; fi++)
            for (int ki = 1; ki < NK; ki++) {
                double w = TWO_PI * freqs[fi], ks = ks_of(&soil_elastic, w);
                double q = kq[ki][0] * ks, p = kq[ki][1] * ks;
                oracle_sol o, oe;
                if (oracle_solve(&t, hyd, q, p, w, &o) || oracle_solve(&soil_elastic, 0, q, p, w, &oe)) {
                    worst = INFINITY;
                    continue;
                }
                double complex S[8][4], G[4][4], E[4][4];
                oracle_state(&o, 0, S, 0);
                for (int i = 0; i < 4; i++)
                    for (int j = 0; j < 4; j++) G[i][j] = S[i][j];
                oracle_state(&oe, 0, S, 0);
                for (int i = 0; i < 4; i++)
                    for (int j = 0; j < 4; j++) E[i][j] = S[i][j];
                double e = green_diff(&oe, G, E, 3, 3, 0, 0);
                if (pvt_worse(e, worst)) worst = e, snprintf(where, sizeof where, "f=%g k=(%g,%g)k_s", freqs[fi], kq[ki][0], kq[ki][1]);
            }
        char nm[96];
        snprintf(nm, sizeof nm, "elastic-limit/%s/biot-with-vanishing-fluid", hname(hyd));
        CHECK(nm, worst < 1e-6, "worst %.3g at %s", worst, where);
    }
}

int main(void)
{
    PVT_SUITE("biot_oracle");
    test_dispersion_numbers();
    test_eigenvalues();
    test_modes_and_residuals();
    test_elastic_lamb();
    test_symmetries();
    test_elastic_limit();
    PVT_END();
}
