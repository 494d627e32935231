/* Embankment layer: modal dynamic stiffness of a finite elastic layer.
 *
 * DERIVATION SUMMARY (for docs/THEORY.md)
 *
 * 1. Mode -> plane wave. u = U cos(p y), v = V sin(p y), w = W cos(p y) is
 *    half the sum of the plane waves (q, +p) and (q, -p), which are mirror
 *    images under y -> -y. With plane-wave amplitudes (u^, v^, w^) of the
 *    (q, p) wave: U = u^, V = i v^, W = w^, and likewise Sxz, Syz = i s^yz,
 *    Szz. So K_mode = D K_plane D^-1, D = diag(1, i, 1, 1, i, 1). The side
 *    conditions v = du/dy = dw/dy = 0 at |y| = a_e hold because sin(p_m a_e)
 *    = 0; no equation is spent on them.
 * 2. Plane wave -> rotated frame. With r along (q, p)/k, k = |(q, p)|, the
 *    problem splits into P-SV (u_r, u_z) and SH (u_theta). At k = 0 any
 *    direction works (r = x is used); the rotation is orthogonal, so round-off
 *    stays absolute at the size of K as k -> 0.
 * 3. Mid-plane symmetry. zeta = z + d/2 in [-h, h], h = d/2. The reflection
 *    zeta -> -zeta maps the layer onto itself, so every solution is a sum of
 *    a symmetric part (u_r, u_theta even, u_z odd) and an antisymmetric part.
 *    Each part is a 2x2 (P-SV) plus a 1x1 (SH) problem on the bottom face:
 *    K_s, K_a = T(h) U(h)^-1 from two basis columns. With R = diag(1, 1, -1)
 *    on (r, theta, z):
 *      K_bb = (K_s + K_a)/2, K_bt = (K_s - K_a) R/2,
 *      K_tb = R (K_s - K_a)/2, K_tt = R (K_s + K_a) R/2.
 *    K_s alone carries the rigid-translation response, so the O(d) inertia
 *    of a thin layer is not the difference of two O(1/d) numbers.
 * 4. Columns. Potentials phi (P, phi'' = gp^2 phi) and psi (SV, psi'' =
 *    gs^2 psi), gp^2 = k^2 - kp^2, gs^2 = k^2 - ks^2, kp^2 = rho w^2/(lambda
 *    + 2 mu), ks^2 = rho w^2/mu:  u_r = i k phi - psi', u_z = phi' + i k psi,
 *    and on horizontal planes s_rz = mu (u_r' + i k u_z), s_zz = lambda i k
 *    u_r + (lambda + 2 mu) u_z'  (these two rows give T; the displacement
 *    rows give U; the equation of motion holds by the potentials). Per wave
 *    type, C = cosh(g zeta) and S = sinh(g zeta)/g: entire in g^2, so
 *    regular at g -> 0 (grazing waves, thin layers, k = w = 0) and free of
 *    the branch of g. Symmetric part: {S_s (psi = S_s), P_c (phi = C_p)};
 *    antisymmetric: {P_s (phi = S_p), S_c (psi = C_s)}. Whenever an
 *    exponent is large the functions are scaled by exp(-g h) and written as
 *    (exp(g (zeta - h)) +- exp(-g (zeta + h)))/2: every exponential has
 *    modulus <= 1 (Re g >= 0), i.e. waves decaying away from each face.
 * 5. Cancellation. As k -> inf or w -> 0 (gp, gs -> k) the P and S columns
 *    become parallel (the Rayleigh-denominator problem); for a thin layer
 *    with k >> kp^2 h, P_c and S_s also both tend to horizontal motion. Two
 *    difference columns replace P_c (sym) and S_c (anti):
 *    DD (mid-plane centred, unscaled; applicable while |gp - gs| h <= 1.5
 *      and |gp + gs| h <= 10): D1 = (P_c + i k S_s)/Delta,
 *      D2 = (S_c - i k P_s)/Delta, Delta = ks^2 - kp^2 = gp^2 - gs^2. With
 *      DC = (C_p - C_s)/Delta, DS = (S_p - S_s)/Delta (divided differences in
 *      g^2: DC = (zeta^2/2) sinhc(m) sinhc(e), DS = zeta (cosh m sinhc e -
 *      sinhc m cosh e)/(2 gp gs) or, for |m| < 2, a power series;
 *      m = (gp + gs) zeta/2, e = (gp - gs) zeta/2) and the
 *      frequency-independent real ratios b1 = kp^2/Delta = mu/(lambda + mu),
 *      b2 = ks^2/Delta = (lambda + 2 mu)/(lambda + mu):
 *        D1: u_r = i k DC,                  u_z = gp^2 DS - b1 S_s
 *        D2: u_r = gp^2 DS + S_s + b1 S_p,  u_z = -i k DC
 *      These stay finite and independent at w = 0 (the static zeta e^{k zeta}
 *      solutions) and at k = w = 0 (linear shear and compression). Centred on
 *      the mid-plane they grow parallel to S_s like |gp + gs| h, hence the
 *      bound.
 *    FACE (face centred, own exp(-g h) scaling; applicable for k^2 >=
 *      2|ks^2| and min(|gp|, |gs|) h > 1): D1' = (P^_c + i k S^_s)/Delta,
 *      D2' = (S^_c - i k P^_s)/Delta, over the atoms exp(g x), x = zeta - h or
 *      -(zeta + h) <= 0, and ED(x) = (exp(gp x) - exp(gs x))/Delta =
 *      x exp(g x) phi1(+-(gp - gs) x)/(gp + gs), phi1(z) = expm1(z)/z, with
 *      the factor of modulus <= 1 outside. The coefficients gp^n - gs^n,
 *      gp^(n+1) - k^2 gs^(n-1), k^2 gp^(n-1) - gs^(n+1) are rewritten as sums
 *      that do not cancel, e.g. gp gs - k^2 = (kp^2 ks^2 - k^2 (kp^2 +
 *      ks^2))/(gp gs + k^2), and divided by Delta analytically (kp^2 = b1
 *      Delta, ks^2 = b2 Delta), so the columns are finite at w = 0 too. This
 *      is the half-space kernel's trick, one face at a time.
 *    PLAIN: the columns of 4 (always applicable). Each of the symmetric and
 *    antisymmetric problems uses, among the applicable bases, the one whose
 *    face matrix U(h) is best conditioned (largest |det U| / (|col 1|
 *    |col 2|)). The result does not depend on the basis, only its round-off.
 *    (Static-like parallelism needs k^2 >> |ks^2|: there FACE applies for
 *    k h > ~1.4 and DD below; thin-layer parallelism needs |g| h small, where
 *    DD applies.)
 * 6. Derivatives. d/dzeta maps C -> g^2 S, S -> C, DC -> gp^2 DS + S_s,
 *    DS -> DC, and the FACE atoms exp(+-g x) into themselves, so the field
 *    and its z-derivatives come from the same closed forms.
 * 7. Symmetries. Reciprocity gives K_plane(q, p)^T = K_plane(-q, -p), and the
 *    rotation by pi about z gives K_plane(-q, -p) = P2 K_plane P2 with P2 =
 *    diag(-1, -1, 1, -1, -1, 1). Hence K_plane^T = P2 K_plane P2 and, through
 *    D, the mode stiffness scaled by s = (i, 1, 1, i, 1, 1), K_jl s_l/s_j, is
 *    symmetric. Real fields give K(-q, -w) = conj K(q, w). The time-averaged
 *    power put into the layer is -(w/2) Im(u^H K u) (times the y-average of
 *    cos^2 or sin^2), >= 0 with damping and 0 without (no radiation from a
 *    finite layer: K is Hermitian for delta = 0 and real q, w).
 * 8. Limits and accuracy. K(k, w = 0) is the static layer (undamped, since
 *    sgn 0 = 0: with hysteretic damping K jumps at w = 0 by the factor
 *    1 - 2 i delta; w -> 0+ gives the static layer with the damped moduli).
 *    At k = w = 0, K = (1/d)[[E, -E], [-E, E]] exactly. Measured against a
 *    binary128 transfer-matrix evaluation (tests/unit/test_layer.c): relative
 *    error (max norm) a few 1e-15, growing like eps lambda/mu for nearly
 *    incompressible layers and otherwise bounded by the conditioning of the
 *    problem itself (near resonances); the field inside is accurate relative
 *    to its largest value. Thick layers reduce to two half-spaces without overflow
 *    (k d = 1e4 and beyond). Undamped, K has poles at the clamped-layer
 *    resonances (an exact hit returns an error).
 */
#include "cnum.h"
#include "layer.h"

#include <math.h>
#include <string.h>

enum { BASIS_PLAIN = 0, BASIS_DD = 1, BASIS_FACE = 2 };

typedef struct {
    double k, k2, h;
    double complex ik;
    double complex mu, lam, H;
    double complex kp2, ks2, dL;    /* dL = ks^2 - kp^2 = gp^2 - gs^2 */
    double complex gp, gs, gp2, gs2;
    double complex sg, dg;          /* gp + gs, gp - gs */
    double complex R1;              /* (gp gs - k^2)/Delta (FACE only) */
    double b1, b3, b4;              /* mu, lambda, 2 lambda + 3 mu over lambda + mu */
    int dd_ok, face_ok;
    int basis[2];                   /* per part: 0 symmetric, 1 antisymmetric */
    double complex Uinv[2][2][2];   /* inverse face displacement matrices */
    double complex Kp[2][2][2];     /* P-SV part stiffness (r, z) at the bottom face */
    double complex shf[2];          /* SH face values: C^_s(h), S^_s(h) */
    double complex Ksh[2];
    double c, s;                    /* rotation: r = (c, s) */
} ctx;

int pv_layer_check(const pv_layer *L, pv_err *err)
{
    if (!L) return pv_fail(err, PV_ERR_USAGE, "layer: no parameters");
    if (!isfinite(L->lambda) || !isfinite(L->mu) || !isfinite(L->rho) || !isfinite(L->delta) ||
        !isfinite(L->d))
        return pv_fail(err, PV_ERR_USAGE,
                       "layer: parameters must be finite (lambda=%g mu=%g rho=%g delta=%g d=%g)",
                       L->lambda, L->mu, L->rho, L->delta, L->d);
    if (L->mu <= 0) return pv_fail(err, PV_ERR_USAGE, "layer: shear modulus mu=%g must be > 0", L->mu);
    if (3.0 * L->lambda + 2.0 * L->mu <= 0)
        return pv_fail(err, PV_ERR_USAGE,
                       "layer: bulk modulus lambda + 2 mu/3 = %g must be > 0 (Poisson ratio in (-1, 1/2))",
                       L->lambda + 2.0 * L->mu / 3.0);
    if (L->rho <= 0) return pv_fail(err, PV_ERR_USAGE, "layer: density rho=%g must be > 0", L->rho);
    if (L->d <= 0) return pv_fail(err, PV_ERR_USAGE, "layer: height d=%g must be > 0", L->d);
    if (L->delta < 0 || L->delta > 1)
        return pv_fail(err, PV_ERR_USAGE, "layer: damping ratio delta=%g outside [0, 1]", L->delta);
    return 0;
}

int pv_layer_from_mu_nu(double mu, double nu, double rho, double delta, double d, pv_layer *L,
                        pv_err *err)
{
    if (!isfinite(nu) || nu <= -1.0 || nu >= 0.5)
        return pv_fail(err, PV_ERR_USAGE, "layer: Poisson ratio nu=%g outside (-1, 1/2)", nu);
    pv_layer t = {.lambda = 2.0 * mu * nu / (1.0 - 2.0 * nu), .mu = mu, .rho = rho, .delta = delta, .d = d};
    if (pv_layer_check(&t, err)) return -1;
    *L = t;
    return 0;
}

int pv_layer_from_E_nu(double E, double nu, double rho, double delta, double d, pv_layer *L,
                       pv_err *err)
{
    if (!isfinite(nu) || nu <= -1.0 || nu >= 0.5)
        return pv_fail(err, PV_ERR_USAGE, "layer: Poisson ratio nu=%g outside (-1, 1/2)", nu);
    return pv_layer_from_mu_nu(E / (2.0 * (1.0 + nu)), nu, rho, delta, d, L, err);
}

pv_layer pv_layer_table3(void)
{
    pv_layer L = {.lambda = 2.0 * 5.4e6 * 0.3 / (1.0 - 2.0 * 0.3), .mu = 5.4e6, .rho = 1800,
                  .delta = 0.03, .d = 0.5};
    return L;
}

/* ---- scalar helpers ---------------------------------------------------- */

/* pv_decay_root, pv_cexpm1: lib/cnum.h (K does not depend on the branch: it is even in gp, gs). */

/* sinh(z)/z */
static double complex sinhc(double complex z)
{
    if (pv_cabs2(z) < 1e-8) {
        double complex z2 = z * z;
        return 1.0 + z2 / 6.0 * (1.0 + z2 / 20.0);
    }
    return csinh(z) / z;
}

/* exp(-g h) cosh(g zeta), exp(-g h) sinh(g zeta)/g for |zeta| <= h. */
static void own_cs(double complex g, double zeta, double h, double complex *c, double complex *s)
{
    double complex gz = g * zeta;
    if (pv_cabs2(g) * h * h <= 1.0) {
        double complex e = cexp(-g * h);
        *c = e * ccosh(gz);
        *s = e * zeta * sinhc(gz);
        return;
    }
    double complex ea = cexp(g * (zeta - h)), eb = cexp(-g * (zeta + h));
    *c = 0.5 * (ea + eb);
    *s = pv_cabs2(gz) >= 1.0 ? (ea - eb) / (2.0 * g) : cexp(-g * h) * zeta * sinhc(gz);
}

/* n-th derivatives (n = 0..4) of C and S given C, S and g^2. */
static void derivs(double complex c, double complex s, double complex g2, double complex Cd[5],
                   double complex Sd[5])
{
    double complex g4 = g2 * g2;
    Cd[0] = c, Cd[1] = g2 * s, Cd[2] = g2 * c, Cd[3] = g4 * s, Cd[4] = g4 * c;
    Sd[0] = s, Sd[1] = c, Sd[2] = g2 * s, Sd[3] = g2 * c, Sd[4] = g4 * s;
}

/* Divided differences in g^2 of cosh(g zeta) and sinh(g zeta)/g between gp
 * and gs: DC and DS, valid at gp = gs. */
static void divdiff(const ctx *c, double zeta, double complex *DC, double complex *DS)
{
    double complex m = 0.5 * c->sg * zeta, e = 0.5 * c->dg * zeta;
    *DC = 0.5 * zeta * zeta * sinhc(m) * sinhc(e);
    if (pv_cabs2(m) < 4.0) {
        /* [F(A) - F(B)]/(A - B), F(y) = sinh(sqrt y)/sqrt y = sum y^n/(2n+1)! */
        double complex A = c->gp2 * zeta * zeta, B = c->gs2 * zeta * zeta;
        double complex hn = 1.0, Bn = 1.0, sum = 0.0;
        double f = 6.0; /* (2n+1)! for n = 1 */
        for (int n = 1; n <= 40; n++) {
            double complex t = hn / f;
            sum += t;
            if (pv_cabs2(t) <= 1e-36 * pv_cabs2(sum)) break;
            Bn *= B;
            hn = A * hn + Bn;
            f *= (2.0 * n + 2.0) * (2.0 * n + 3.0);
        }
        *DS = zeta * zeta * zeta * sum;
    } else {
        *DS = zeta * (ccosh(m) * sinhc(e) - sinhc(m) * ccosh(e)) / (2.0 * c->gp * c->gs);
    }
}

/* expm1(z)/z */
static double complex phi1(double complex z)
{
    if (pv_cabs2(z) < 1e-10) return 1.0 + z * (0.5 + z / 6.0);
    return pv_cexpm1(z) / z;
}

/* (exp(gp x) - exp(gs x))/Delta for x <= 0 = x exp(g x) phi1(+-dg x)/(gp + gs),
 * with the factor of modulus <= 1 outside: no cancellation, no overflow,
 * finite at w = 0. */
static double complex expdiff(const ctx *c, double x)
{
    if (x == 0.0) return 0.0;
    if (creal(c->dg) * x <= 0.0) return x * cexp(c->gs * x) * phi1(c->dg * x) / c->sg;
    return x * cexp(c->gp * x) * phi1(-c->dg * x) / c->sg;
}

/* ---- basis columns ---------------------------------------------------- */

/* Column 1 of part `part` in the PLAIN basis: P_c (symmetric) or S_c. */
static void column_plain(const ctx *c, int part, double zeta, double complex ur[4], double complex uz[4])
{
    double complex ik = c->ik, Cd[5], Sd[5], cc, ss;
    if (part == 0) { /* P_c */
        own_cs(c->gp, zeta, c->h, &cc, &ss);
        derivs(cc, ss, c->gp2, Cd, Sd);
        for (int n = 0; n < 4; n++) ur[n] = ik * Cd[n], uz[n] = Cd[n + 1];
    } else { /* S_c */
        own_cs(c->gs, zeta, c->h, &cc, &ss);
        derivs(cc, ss, c->gs2, Cd, Sd);
        for (int n = 0; n < 4; n++) ur[n] = -Cd[n + 1], uz[n] = ik * Cd[n];
    }
}

/* Column 1 in the DD basis: D1 = (P_c + i k S_s)/Delta or D2 = (S_c - i k P_s)/Delta. */
static void column_dd(const ctx *c, int part, double zeta, double complex ur[4], double complex uz[4])
{
    double complex ik = c->ik;
    double complex Cp = ccosh(c->gp * zeta), Sp = zeta * sinhc(c->gp * zeta);
    double complex Cs = ccosh(c->gs * zeta), Ss = zeta * sinhc(c->gs * zeta);
    double complex DC, DS, gp2 = c->gp2, gs2 = c->gs2, gp4 = gp2 * gp2, gps = gp2 + gs2;
    double b1 = c->b1;
    divdiff(c, zeta, &DC, &DS);
    /* DD[C^(n)]: divided differences of the derivatives of cosh */
    double complex DDC[4] = {DC, gp2 * DS + Ss, gp2 * DC + Cs, gp4 * DS + gps * Ss};
    if (part == 0) { /* D1 = (P_c + i k S_s)/Delta */
        double complex c1 = gp2 - b1 * gs2;
        for (int n = 0; n < 4; n++) ur[n] = ik * DDC[n];
        uz[0] = gp2 * DS - b1 * Ss;
        uz[1] = gp2 * DC - b1 * Cs;
        uz[2] = gp4 * DS + c1 * Ss;
        uz[3] = gp4 * DC + c1 * Cs;
    } else { /* D2 = (S_c - i k P_s)/Delta */
        ur[0] = gp2 * DS + Ss + b1 * Sp;
        ur[1] = gp2 * DC + Cs + b1 * Cp;
        ur[2] = gp4 * DS + gps * Ss + b1 * gp2 * Sp;
        ur[3] = gp4 * DC + gps * Cs + b1 * gp2 * Cp;
        for (int n = 0; n < 4; n++) uz[n] = -ik * DDC[n];
    }
}

/* Column 1 in the FACE basis: D1', D2' (below). */
static void column_face(const ctx *c, int part, double zeta, double complex ur[4], double complex uz[4])
{
    double complex ik = c->ik;
    double h = c->h;
    /* FACE, divided by Delta: atoms exp(g a), exp(g b), a = zeta - h, b = -(zeta + h)
     * (both <= 0), and ED = (exp(gp x) - exp(gs x))/Delta. Every coefficient of
     * gp^n - gs^n, gp^(n+1) - k^2 gs^(n-1), ... is rewritten so that it is a
     * sum of terms that do not cancel, and divided by Delta analytically with
     * kp^2 = b1 Delta, ks^2 = b2 Delta. */
    double a = zeta - h, b = -(zeta + h);
    double complex gp = c->gp, gs = c->gs, k2 = c->k2, kp2 = c->kp2, ks2 = c->ks2, sg = c->sg;
    double b1 = c->b1, b2 = 1.0 + c->b1;
    double complex Esa = cexp(gs * a), Esb = cexp(gs * b);
    double complex EDa = expdiff(c, a), EDb = expdiff(c, b);
    double complex gpn[5] = {1.0, gp, c->gp2, gp * c->gp2, c->gp2 * c->gp2};
    /* (gp^n - gs^n)/Delta */
    double complex dpow[4] = {0.0, 1.0 / sg, 1.0, (c->gp2 + gp * gs + c->gs2) / sg};
    double sgn = 1.0;
    for (int n = 0; n < 4; n++, sgn = -sgn) {
        double complex Qa = gpn[n] * EDa + dpow[n] * Esa, Qb = gpn[n] * EDb + dpow[n] * Esb;
        double complex Cdiff = 0.5 * (Qa + sgn * Qb); /* (C^_p^(n) - C^_s^(n))/Delta */
        if (part == 0) { /* D1' = (P^_c + i k S^_s)/Delta */
            /* (gp^(n+1) - k^2 gs^(n-1))/Delta */
            double complex om[4] = {c->R1 / gs, -b1, k2 / sg - b1 * gp, k2 * c->b3 + b1 * kp2};
            double complex Wa = gpn[n + 1] * EDa + om[n] * Esa, Wb = gpn[n + 1] * EDb + om[n] * Esb;
            ur[n] = ik * Cdiff;
            uz[n] = 0.5 * (Wa - sgn * Wb);
        } else { /* D2' = (S^_c - i k P^_s)/Delta */
            /* (k^2 gp^(n-1) - gs^(n+1))/Delta */
            double complex gpm1[4] = {1.0 / gp, 1.0, gp, c->gp2};
            double complex nu[4] = {-c->R1 / gp, b2, k2 / sg + b2 * gs, k2 * c->b4 - b2 * ks2};
            double complex Va = k2 * gpm1[n] * EDa + nu[n] * Esa, Vb = k2 * gpm1[n] * EDb + nu[n] * Esb;
            ur[n] = 0.5 * (Va - sgn * Vb);
            uz[n] = -ik * Cdiff;
        }
    }
}

/* u_r^(n), u_z^(n) (n = 0..3) of the two columns of part `part` in `basis`
 * at zeta. Column 0 is S^_s (symmetric) or P^_s (antisymmetric). */
static void columns(const ctx *c, int part, int basis, double zeta, double complex ur[2][4],
                    double complex uz[2][4])
{
    double complex ik = c->ik, Cd[5], Sd[5], cc, ss;
    if (part == 0) {
        own_cs(c->gs, zeta, c->h, &cc, &ss);
        derivs(cc, ss, c->gs2, Cd, Sd);
        for (int n = 0; n < 4; n++) ur[0][n] = -Sd[n + 1], uz[0][n] = ik * Sd[n];
    } else {
        own_cs(c->gp, zeta, c->h, &cc, &ss);
        derivs(cc, ss, c->gp2, Cd, Sd);
        for (int n = 0; n < 4; n++) ur[0][n] = ik * Sd[n], uz[0][n] = Sd[n + 1];
    }
    if (basis == BASIS_PLAIN) column_plain(c, part, zeta, ur[1], uz[1]);
    else if (basis == BASIS_DD) column_dd(c, part, zeta, ur[1], uz[1]);
    else column_face(c, part, zeta, ur[1], uz[1]);
}

/* s_rz^(n), s_zz^(n) from the displacement derivatives (n <= 2). */
static void stresses(const ctx *c, const double complex ur[4], const double complex uz[4], int n,
                     double complex *srz, double complex *szz)
{
    *srz = c->mu * (ur[n + 1] + c->ik * uz[n]);
    *szz = c->lam * c->ik * ur[n] + c->H * uz[n + 1];
}

static double colnorm(double complex a, double complex b) { return pv_cabs1(a) + pv_cabs1(b); }

/* ---- set-up ----------------------------------------------------------- */

/* A P-SV part: the best-conditioned applicable basis, its face matrices
 * solved (Uinv, Kp). */
static int part_face(ctx *c, int part, double omega, pv_err *err)
{
    double h = c->h;
    double best = -1.0;
    double complex U[2][2] = {{0}}, T[2][2] = {{0}};
    for (int basis = 0; basis < 3; basis++) {
        if ((basis == BASIS_DD && !c->dd_ok) || (basis == BASIS_FACE && !c->face_ok)) continue;
        double complex ur[2][4], uz[2][4];
        columns(c, part, basis, h, ur, uz);
        double complex det = ur[0][0] * uz[1][0] - ur[1][0] * uz[0][0];
        double r = pv_cabs1(det) / (colnorm(ur[0][0], uz[0][0]) * colnorm(ur[1][0], uz[1][0]));
        if (!(r > best)) continue; /* also skips NaN (0/0 at k = w = 0) */
        best = r;
        c->basis[part] = basis;
        for (int j = 0; j < 2; j++) {
            U[0][j] = ur[j][0];
            U[1][j] = uz[j][0];
            stresses(c, ur[j], uz[j], 0, &T[0][j], &T[1][j]);
        }
    }
    double complex det = U[0][0] * U[1][1] - U[0][1] * U[1][0];
    if (!(best > 0) || det == 0 || !isfinite(creal(det)) || !isfinite(cimag(det)))
        return pv_fail(err, PV_ERR_RUNTIME,
                       "layer: singular face system at k=%g, w=%g (clamped-layer resonance)", c->k,
                       omega);
    double complex (*Ui)[2] = c->Uinv[part];
    Ui[0][0] = U[1][1] / det, Ui[0][1] = -U[0][1] / det;
    Ui[1][0] = -U[1][0] / det, Ui[1][1] = U[0][0] / det;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) c->Kp[part][i][j] = T[i][0] * Ui[0][j] + T[i][1] * Ui[1][j];
    return 0;
}

/* SH: symmetric u_theta = C^_s, antisymmetric u_theta = S^_s. */
static int sh_face(ctx *c, double omega, pv_err *err)
{
    double h = c->h;
    double complex cc, ss, Cd[5], Sd[5];
    own_cs(c->gs, h, h, &cc, &ss);
    derivs(cc, ss, c->gs2, Cd, Sd);
    c->shf[0] = cc;
    c->shf[1] = ss;
    if (cc == 0 || ss == 0)
        return pv_fail(err, PV_ERR_RUNTIME,
                       "layer: singular SH face system at k=%g, w=%g (clamped-layer resonance)",
                       c->k, omega);
    c->Ksh[0] = c->mu * Cd[1] / cc;
    c->Ksh[1] = c->mu * Sd[1] / ss;
    return 0;
}

static int ctx_init(ctx *c, const pv_layer *L, double q, double pm, double omega, pv_err *err)
{
    if (pv_layer_check(L, err)) return -1;
    if (!isfinite(q) || !isfinite(pm) || !isfinite(omega))
        return pv_fail(err, PV_ERR_USAGE, "layer: q=%g, p=%g, w=%g must be finite", q, pm, omega);
    memset(c, 0, sizeof *c);
    c->k = hypot(q, pm);
    c->k2 = c->k * c->k;
    c->h = 0.5 * L->d;
    c->ik = I * c->k;
    if (c->k > 0) c->c = q / c->k, c->s = pm / c->k;
    else c->c = 1.0, c->s = 0.0;
    double sgw = omega > 0 ? 1.0 : (omega < 0 ? -1.0 : 0.0);
    double complex damp = 1.0 - 2.0 * I * L->delta * sgw;
    c->mu = L->mu * damp;
    c->lam = L->lambda * damp;
    c->H = c->lam + 2.0 * c->mu;
    double rw2 = L->rho * omega * omega;
    c->kp2 = rw2 / c->H;
    c->ks2 = rw2 / c->mu;
    c->dL = rw2 * (c->lam + c->mu) / (c->mu * c->H);
    c->gp2 = c->k2 - c->kp2;
    c->gs2 = c->k2 - c->ks2;
    c->gp = pv_decay_root(c->gp2, omega);
    c->gs = pv_decay_root(c->gs2, omega);
    c->sg = c->gp + c->gs;
    c->dg = c->sg == 0 ? 0 : c->dL / c->sg;
    c->b1 = L->mu / (L->lambda + L->mu);
    c->b3 = L->lambda / (L->lambda + L->mu);
    c->b4 = (2.0 * L->lambda + 3.0 * L->mu) / (L->lambda + L->mu);
    double h = c->h;
    c->dd_ok = pv_cabs2(c->dg) * h * h <= 2.25 && pv_cabs2(c->sg) * h * h <= 100.0;
    c->face_ok = c->k > 0 && c->k2 * c->k2 >= 4.0 * pv_cabs2(c->ks2) && fmin(pv_cabs2(c->gp), pv_cabs2(c->gs)) * h * h > 1.0;
    if (c->face_ok) {
        double complex pg = c->gp * c->gs;
        /* gp gs - k^2 = (kp^2 ks^2 - k^2 (kp^2 + ks^2))/(gp gs + k^2), over Delta */
        c->R1 = (c->b1 * c->ks2 - c->k2 * (2.0 * c->b1 + 1.0)) / (pg + c->k2);
    }
    /* P-SV parts: the best-conditioned applicable basis each; then SH */
    for (int part = 0; part < 2; part++)
        if (part_face(c, part, omega, err)) return -1;
    return sh_face(c, omega, err);
}

/* Mode components = M rotated components, M = diag(1, i, 1) Rot. */
static void to_mode(const ctx *c, const double complex r[3], double complex m[3])
{
    m[0] = c->c * r[0] - c->s * r[1];
    m[1] = I * (c->s * r[0] + c->c * r[1]);
    m[2] = r[2];
}

static void from_mode(const ctx *c, const double complex m[3], double complex r[3])
{
    double complex vh = -I * m[1];
    r[0] = c->c * m[0] + c->s * vh;
    r[1] = -c->s * m[0] + c->c * vh;
    r[2] = m[2];
}

int pv_layer_stiffness(const pv_layer *L, double q, double pm, double omega,
                       double complex K[6][6], pv_err *err)
{
    ctx c;
    if (ctx_init(&c, L, q, pm, omega, err)) return -1;
    /* 3x3 part stiffnesses on (r, theta, z) */
    double complex Ks[2][3][3];
    for (int part = 0; part < 2; part++) {
        memset(Ks[part], 0, sizeof Ks[part]);
        Ks[part][0][0] = c.Kp[part][0][0];
        Ks[part][0][2] = c.Kp[part][0][1];
        Ks[part][2][0] = c.Kp[part][1][0];
        Ks[part][2][2] = c.Kp[part][1][1];
        Ks[part][1][1] = c.Ksh[part];
    }
    const double R[3] = {1.0, 1.0, -1.0};
    double complex Kr[6][6];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double complex sum = 0.5 * (Ks[0][i][j] + Ks[1][i][j]);
            double complex dif = 0.5 * (Ks[0][i][j] - Ks[1][i][j]);
            Kr[i][j] = R[i] * sum * R[j];         /* top-top */
            Kr[i][3 + j] = R[i] * dif;            /* top-bottom */
            Kr[3 + i][j] = dif * R[j];            /* bottom-top */
            Kr[3 + i][3 + j] = sum;               /* bottom-bottom */
        }
    /* K = M Kr M^-1 blockwise: column j of K is M Kr M^-1 e_j. */
    for (int fj = 0; fj < 2; fj++)
        for (int j = 0; j < 3; j++) {
            double complex e[3] = {0, 0, 0}, er[3];
            e[j] = 1.0;
            from_mode(&c, e, er);
            for (int fi = 0; fi < 2; fi++) {
                double complex tr[3], tm[3];
                for (int i = 0; i < 3; i++) {
                    tr[i] = 0;
                    for (int l = 0; l < 3; l++) tr[i] += Kr[3 * fi + i][3 * fj + l] * er[l];
                }
                to_mode(&c, tr, tm);
                for (int i = 0; i < 3; i++) K[3 * fi + i][3 * fj + j] = tm[i];
            }
        }
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            if (!isfinite(creal(K[i][j])) || !isfinite(cimag(K[i][j])))
                return pv_fail(err, PV_ERR_RUNTIME, "layer: non-finite stiffness at k=%g, w=%g", c.k,
                               omega);
    return 0;
}

int pv_layer_field_deriv(const pv_layer *L, double q, double pm, double omega,
                         const double complex u_top[3], const double complex u_bot[3], double z,
                         int order, double complex state[6], pv_err *err)
{
    if (order < 0 || order > 2)
        return pv_fail(err, PV_ERR_USAGE, "layer: derivative order %d not in 0..2", order);
    ctx c;
    if (ctx_init(&c, L, q, pm, omega, err)) return -1;
    double d = L->d;
    if (!(z >= -d * (1 + 1e-12) && z <= d * 1e-12))
        return pv_fail(err, PV_ERR_USAGE, "layer: depth z=%g outside [-d, 0] = [%g, 0]", z, -d);
    double zeta = fmin(fmax(z + c.h, -c.h), c.h);
    double complex wt[3], wb[3];
    from_mode(&c, u_top, wt);
    from_mode(&c, u_bot, wb);
    /* symmetric and antisymmetric parts on the bottom face: (r, z) and theta */
    double complex fs[2] = {0.5 * (wb[0] + wt[0]), 0.5 * (wb[2] - wt[2])};
    double complex fa[2] = {0.5 * (wb[0] - wt[0]), 0.5 * (wb[2] + wt[2])};
    double complex ths = 0.5 * (wb[1] + wt[1]) / c.shf[0], tha = 0.5 * (wb[1] - wt[1]) / c.shf[1];
    double complex rot_u[3] = {0, 0, 0}, rot_t[3] = {0, 0, 0};
    for (int part = 0; part < 2; part++) {
        const double complex *f = part ? fa : fs;
        double complex (*Ui)[2] = c.Uinv[part];
        double complex amp[2] = {Ui[0][0] * f[0] + Ui[0][1] * f[1], Ui[1][0] * f[0] + Ui[1][1] * f[1]};
        double complex ur[2][4], uz[2][4];
        columns(&c, part, c.basis[part], zeta, ur, uz);
        for (int j = 0; j < 2; j++) {
            double complex srz, szz;
            stresses(&c, ur[j], uz[j], order, &srz, &szz);
            rot_u[0] += amp[j] * ur[j][order];
            rot_u[2] += amp[j] * uz[j][order];
            rot_t[0] += amp[j] * srz;
            rot_t[2] += amp[j] * szz;
        }
    }
    {
        double complex cc, ss, Cd[5], Sd[5];
        own_cs(c.gs, zeta, c.h, &cc, &ss);
        derivs(cc, ss, c.gs2, Cd, Sd);
        rot_u[1] = ths * Cd[order] + tha * Sd[order];
        rot_t[1] = c.mu * (ths * Cd[order + 1] + tha * Sd[order + 1]);
    }
    to_mode(&c, rot_u, state);
    to_mode(&c, rot_t, state + 3);
    for (int i = 0; i < 6; i++)
        if (!isfinite(creal(state[i])) || !isfinite(cimag(state[i])))
            return pv_fail(err, PV_ERR_RUNTIME, "layer: non-finite field at z=%g", z);
    return 0;
}

int pv_layer_field(const pv_layer *L, double q, double pm, double omega,
                   const double complex u_top[3], const double complex u_bot[3], double z,
                   double complex state[6], pv_err *err)
{
    return pv_layer_field_deriv(L, q, pm, omega, u_top, u_bot, z, 0, state, err);
}
