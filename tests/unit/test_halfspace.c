/* Half-space kernel: dispersion, limits, symmetry, residuals, stability. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "halfspace.h"
#include "harness.h"

/* The paper's Table 4 soil (whole-soil density reading), mu = 6 MPa, nu = 0.35;
 * for the leaky case a surface as conductive as 3.3 m of the soil itself,
 * chi = 0.3 / b, where both terms of i w w_z - chi p_f count. */
static pv_soil paper_soil(double b)
{
    pv_soil s = {.lambda = 14e6, .mu = 6e6, .rho = 1816, .rho_f = 1000, .m = 2500,
                 .alpha = 0.97, .M = 5e9, .b = b, .delta = 0.05, .elastic = 0, .chi = 0.3 / b};
    return s;
}

/* The physics notes' independent test case (no damping). */
static pv_soil notes_soil(void)
{
    pv_soil s = {.lambda = 20e6, .mu = 10e6, .rho = 1990, .rho_f = 1000, .m = 2500,
                 .alpha = 1, .M = 5.625e9, .b = 9.81e7, .delta = 0, .elastic = 0};
    return s;
}

static void test_dispersion(void)
{
    pv_soil s = notes_soil();
    pv_ground_freq hf;
    pv_err e;
    /* low-frequency speeds: w / Re(L) */
    double w = 2 * M_PI * 1e-3;
    CHECK("notes-init", pv_halfspace_init(&hf, &s, w, &e) == 0, "%s", e.msg);
    double cP = w / creal(csqrt(hf.top.L2[0])), cS = w / creal(csqrt(hf.top.L2[2]));
    CHECK_CLOSE("notes-fast-P-speed", cP, 1687.23, 3e-6, 0);
    CHECK_CLOSE("notes-S-speed", cS, 70.888, 2e-5, 0);
    w = 2 * M_PI * 1.0;
    pv_halfspace_init(&hf, &s, w, &e);
    double complex L2s = csqrt(hf.top.L2[1]);
    CHECK_CLOSE("notes-slow-wavenumber-1Hz", L2s, 2.7858 + 2.7854 * I, 5e-5, 0);
    /* every root satisfies the characteristic equation of Biot's P waves */
    pv_soil ps = paper_soil(1e6);
    double freqs[] = {0.01, 1, 10, 100, 1000};
    double worst = 0;
    for (int i = 0; i < 5; i++) {
        double om = 2 * M_PI * freqs[i];
        pv_halfspace_init(&hf, &ps, om, &e);
        double complex H = hf.top.lambda + 2.0 * hf.top.mu;
        double complex S2 = (ps.rho - ps.rho_f * hf.top.theta) * om * om;
        double complex am = ps.alpha - hf.top.theta;
        for (int j = 0; j < 2; j++) {
            double complex L = hf.top.L2[j];
            double complex t1 = (S2 - H * L) * (hf.top.beta / ps.M - L), t2 = am * am * hf.top.beta * L;
            worst = pvt_max(worst, cabs(t1 - t2) / (cabs(t1) + cabs(t2)));
            /* both pore-pressure forms agree on the root */
            double complex pa = (S2 - H * L) / am, pb = ps.M * am * hf.top.beta * L / (hf.top.beta - ps.M * L);
            worst = pvt_max(worst, cabs(pa - pb) / cabs(pa));
        }
        CHECK_CLOSE("paper-L1-L2-difference", hf.top.L2[0] - hf.top.L2[1], hf.top.dL12, 1e-12, 0);
    }
    CHECK("biot-characteristic-equation", worst < 1e-9, "worst relative residual %.3g", worst);
    /* diffusive slow wave at low frequency: L2^2 ~ i w b (H + alpha^2 M) / (M H) */
    double om = 2 * M_PI * 1e-3;
    pv_halfspace_init(&hf, &ps, om, &e);
    double Hd = ps.lambda + 2 * ps.mu;
    double complex diff = I * om * ps.b * (Hd + ps.alpha * ps.alpha * ps.M) / (ps.M * Hd);
    CHECK_CLOSE("slow-wave-diffusive-limit", hf.top.L2[1], diff * (1 - 2 * I * ps.delta) / (1 - 2 * I * ps.delta), 0.12, 0);
}

/* Classical elastic half-space: G_zz = ks^2 gp / (mu (4 k^2 gp gs - (2k^2 - ks^2)^2)),
 * with the Rayleigh function rationalised so that it keeps full accuracy at large k. */
static double complex elastic_gzz(double complex mu, double complex kp2, double complex ks2, double k)
{
    double complex gp = csqrt(k * k - kp2), gs = csqrt(k * k - ks2);
    double complex X = k * k, a = kp2, s = ks2;
    double complex num = 16 * (a - s) * X * X * X + (24 * s * s - 16 * a * s) * X * X - 8 * s * s * s * X + s * s * s * s;
    double complex den = (2 * X - s) * (2 * X - s) + 4 * X * gp * gs;
    double complex F = num / den; /* (2k^2 - ks^2)^2 - 4 k^2 gp gs */
    return ks2 * gp / (mu * (-F));
}

static void test_elastic(void)
{
    pv_soil s = paper_soil(1e6);
    s.elastic = 1;
    pv_err e;
    double worst = 0, worst_k = 0;
    double ws[] = {2 * M_PI * 0.01, 2 * M_PI * 5, 2 * M_PI * 50};
    for (int iw = 0; iw < 3; iw++) {
        pv_ground_freq hf;
        pv_halfspace_init(&hf, &s, ws[iw], &e);
        for (double k = 1e-3; k < 1e4; k *= 1.7) {
            double complex A[3][3], sh;
            pv_green_rotated(&hf, PV_HYD_PERMEABLE, k, 0.0, A, &sh);
            double complex ref = elastic_gzz(hf.top.mu, hf.top.L2[0], hf.top.L2[2], k);
            double err = cabs(A[1][1] - ref) / cabs(ref);
            if (pvt_worse(err, worst)) { worst = err; worst_k = k; }
        }
    }
    CHECK("elastic-closed-form-Gzz", worst < 1e-11, "worst rel err %.3g at k=%g", worst, worst_k);

    /* Boussinesq: u_z = (1 - nu) P / (mu k) when w -> 0 */
    double nu = s.lambda / (2 * (s.lambda + s.mu));
    pv_soil sd = s;
    sd.delta = 0;
    pv_ground_freq hf;
    pv_halfspace_init(&hf, &sd, 1e-6, &e);
    double complex A[3][3], sh;
    pv_green_rotated(&hf, PV_HYD_PERMEABLE, 2.0, 0.0, A, &sh);
    CHECK_CLOSE("elastic-boussinesq", A[1][1], (1 - nu) / (s.mu * 2.0), 1e-9, 0);
    CHECK_CLOSE("elastic-static-SH", sh, 1 / (s.mu * 2.0), 1e-9, 0);
}

static void test_static_biot(void)
{
    /* drained limit of the saturated soil for both hydraulic cases */
    for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++) {
        pv_soil s = paper_soil(1e6);
        s.delta = 0;
        double nu = s.lambda / (2 * (s.lambda + s.mu));
        pv_ground_freq hf;
        pv_err e;
        pv_halfspace_init(&hf, &s, 1e-9, &e);
        double complex A[3][3], sh;
        double k = 1.5;
        pv_green_rotated(&hf, hyd, k, 0.0, A, &sh);
        char name[64];
        snprintf(name, sizeof name, "boussinesq-drained-%s", pv_hydraulic_name(hyd));
        CHECK_CLOSE(name, A[1][1], (1 - nu) / (s.mu * k), 1e-4, 0);
        /* and the static horizontal compliance under a horizontal load (Cerruti) */
        snprintf(name, sizeof name, "cerruti-drained-%s", pv_hydraulic_name(hyd));
        CHECK_CLOSE(name, A[0][0], (1 - nu) / (s.mu * k), 1e-4, 0);
    }
}

static void test_symmetry(void)
{
    pv_err e;
    double worst = 0;
    for (int el = 0; el < 2; el++)
        for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++) {
            pv_soil s = paper_soil(1e6);
            s.elastic = el;
            double pts[][3] = {{0.3, -1.2, 40}, {2.0, 0.7, 300}, {-0.05, 0.02, 3}, {5, 9, 900}};
            for (int i = 0; i < 4; i++) {
                pv_ground_freq hp, hm;
                pv_halfspace_init(&hp, &s, pts[i][2], &e);
                pv_halfspace_init(&hm, &s, -pts[i][2], &e);
                double complex Gp[4][4], Gm[4][4];
                for (double z = 0; z < 5; z += 2.3) {
                    pv_green(&hp, hyd, pts[i][0], pts[i][1], z, Gp);
                    pv_green(&hm, hyd, -pts[i][0], -pts[i][1], z, Gm);
                    for (int a = 0; a < 4; a++)
                        for (int b = 0; b < 4; b++) {
                            double sc = cabs(Gp[a][b]) + 1e-300;
                            worst = pvt_max(worst, cabs(Gm[a][b] - conj(Gp[a][b])) / sc);
                        }
                }
            }
        }
    CHECK("reality-symmetry", worst < 1e-12, "worst |G(-q,-p,-w) - conj G(q,p,w)| rel %.3g", worst);
}

/* Residuals of the governing equations (rotated frame) and of the boundary
 * conditions, with analytic z-derivatives of the computed solution. */
static void residuals(const pv_soil *s, const pv_ground_freq *hf, int hyd, double k, double z,
                      double *eq, double *bc)
{
    double complex A0[3][3], A1[3][3], A2[3][3], sh0, sh1, sh2;
    pv_green_rotated_deriv(hf, hyd, k, z, 0, A0, &sh0);
    pv_green_rotated_deriv(hf, hyd, k, z, 1, A1, &sh1);
    pv_green_rotated_deriv(hf, hyd, k, z, 2, A2, &sh2);
    double complex mu = hf->top.mu, lam = hf->top.lambda, w = hf->top.omega;
    double complex th = hf->top.elastic ? 0 : hf->top.theta, am = hf->top.elastic ? 0 : s->alpha - th;
    double complex S2 = (s->rho - (hf->top.elastic ? 0 : s->rho_f * th)) * w * w;
    double complex ik = I * k;
    *eq = 0;
    *bc = 0;
    int nin = hf->top.elastic ? 2 : 3;
    for (int j = 0; j < nin; j++) {
        double complex ur = A0[0][j], uz = A0[1][j], pf = A0[2][j];
        double complex ur1 = A1[0][j], uz1 = A1[1][j], pf1 = A1[2][j];
        double complex ur2 = A2[0][j], uz2 = A2[1][j], pf2 = A2[2][j];
        double complex thv = ik * ur + uz1, thv1 = ik * ur1 + uz2;
        /* r and z momentum: mu lap u + (lambda + mu) grad theta - (alpha - theta) grad p + S^2 u = 0,
         * and the pressure equation (M / beta)(p'' - k^2 p) + p + M (alpha - theta) theta_v = 0.
         * Mechanical residuals are scaled by the largest term of the two momentum
         * equations; the pressure residual by its largest term or, where the
         * pressure vanishes (a drained surface), by the unit input in Pa. */
        double complex r[3][4] = {
            {mu * (ur2 - k * k * ur), (lam + mu) * ik * thv, -am * ik * pf, S2 * ur},
            {mu * (uz2 - k * k * uz), (lam + mu) * thv1, -am * pf1, S2 * uz},
            {0, 0, 0, 0}};
        if (!hf->top.elastic) {
            r[2][0] = s->M / hf->top.beta * (pf2 - k * k * pf);
            r[2][1] = pf;
            r[2][2] = s->M * am * thv;
        }
        /* each term's scale counts the parts it is summed from (theta = i k u_r + u_z'
         * cancels for a nearly incompressible fast wave) */
        double thsc = k * cabs(ur) + cabs(uz1), thsc1 = k * cabs(ur1) + cabs(uz2);
        double lsc[3][4] = {
            {cabs(mu) * (cabs(ur2) + k * k * cabs(ur)), cabs(lam + mu) * k * thsc, cabs(r[0][2]), cabs(r[0][3])},
            {cabs(mu) * (cabs(uz2) + k * k * cabs(uz)), cabs(lam + mu) * thsc1, cabs(r[1][2]), cabs(r[1][3])},
            {hf->top.elastic ? 0 : cabs(s->M / hf->top.beta) * (cabs(pf2) + k * k * cabs(pf)), cabs(pf),
             hf->top.elastic ? 0 : cabs(s->M * am) * thsc, 0}};
        double sc[3] = {0, 0, 0};
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 4; b++) sc[a] = pvt_max(sc[a], lsc[a][b]);
        double mech = pvt_max(sc[0], sc[1]) + 1e-300;
        for (int a = 0; a < 3; a++) {
            double complex sum = r[a][0] + r[a][1] + r[a][2] + r[a][3];
            *eq = pvt_max(*eq, cabs(sum) / (a < 2 ? mech : pvt_max(sc[2], 1.0)));
        }
        if (z == 0.0) {
            /* sigma_rz = mu (u_r' + i k u_z) = -t_r ; sigma_zz = lambda theta + 2 mu u_z' - alpha p = -t_z */
            double complex srz = mu * (ur1 + ik * uz), szz = lam * thv + 2 * mu * uz1 - (hf->top.elastic ? 0 : s->alpha) * pf;
            double scale = cabs(mu * ur1) + cabs(mu * k * uz) + cabs(lam * thv) + cabs(mu * uz1) + cabs(pf) + 1e-300;
            double want_rz = j == 0 ? -1 : 0, want_zz = j == 1 ? -1 : 0;
            *bc = pvt_max(*bc, cabs(srz - want_rz) / pvt_max(scale, 1));
            *bc = pvt_max(*bc, cabs(szz - want_zz) / pvt_max(scale, 1));
            if (!hf->top.elastic) {
                double complex wz = pf1 / hf->top.beta - th * uz;
                double w = hf->top.omega;
                double complex hv = hyd == PV_HYD_PERMEABLE ? pf : hyd == PV_HYD_IMPERMEABLE ? wz
                                  : hyd == PV_HYD_LEAKY ? I * w * wz - s->chi * pf : pf1;
                double hs = hyd == PV_HYD_PERMEABLE ? cabs(pf) : hyd == PV_HYD_IMPERMEABLE ? cabs(pf1 / hf->top.beta) + cabs(th * uz)
                          : hyd == PV_HYD_LEAKY ? fabs(w) * (cabs(pf1 / hf->top.beta) + cabs(th * uz)) + s->chi * cabs(pf)
                                                : cabs(pf1);
                double want = j == 2 ? 1 : 0;
                *bc = pvt_max(*bc, cabs(hv - want) / pvt_max(hs, 1));
            }
        }
    }
}

static void test_residuals(void)
{
    double bs[] = {1e6, 1e9};
    for (int el = 0; el < 2; el++)
        for (int ib = 0; ib < 2; ib++)
            for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++) {
                if (el && (ib || hyd)) continue;
                pv_soil s = paper_soil(bs[ib]);
                s.elastic = el;
                double weq = 0, wbc = 0, wk = 0, ww = 0;
                const char *wwhat = "";
                for (double f = 1e-3; f < 2e3; f *= 3.1) {
                    pv_ground_freq hf;
                    pv_err e;
                    pv_halfspace_init(&hf, &s, 2 * M_PI * f, &e);
                    /* Past k ~ 30 |L|max the residual sums themselves cancel (the test's
                     * conditioning, not the solution's): the forward-error test
                     * below covers that range. */
                    double kmax = 30 * sqrt(pvt_max(cabs(hf.top.L2[2]), cabs(hf.top.L2[1])));
                    if (!isfinite(kmax)) weq = NAN; /* no k loop would run: fail, not pass */
                    for (double k = 0; k < kmax; k = k ? k * 2.9 : 1e-4) {
                        double zs[] = {0.0, 0.37, 4.0};
                        for (int iz = 0; iz < 3; iz++) {
                            double eq, bc;
                            residuals(&s, &hf, hyd, k, zs[iz], &eq, &bc);
                            if (pvt_worse(eq, weq)) { weq = eq; wk = k; ww = f; wwhat = zs[iz] == 0 ? "z=0" : "z>0"; }
                            wbc = pvt_max(wbc, bc);
                        }
                    }
                }
                char name[96];
                snprintf(name, sizeof name, "residual-equations-%s-b%.0e-%s", el ? "elastic" : "biot", bs[ib], pv_hydraulic_name(hyd));
                CHECK(name, weq < 1e-11, "worst relative residual %.3g at f=%g Hz k=%g (%s)", weq, ww, wk, wwhat);
                snprintf(name, sizeof name, "residual-boundary-%s-b%.0e-%s", el ? "elastic" : "biot", bs[ib], pv_hydraulic_name(hyd));
                CHECK(name, wbc < 1e-11, "worst boundary residual %.3g", wbc);
            }
}

/* Reference: the plain basis {P1, P2, S} at the surface, solved by Cramer's
 * rule in binary128 (eps ~ 1e-34). Its cancellation costs eps (k / k_min)^2
 * per degenerate pair, so it stays a reference to better than 1e-14 over the
 * range tested, where the same algorithm in double would be off by up to
 * ~1e-6. Complex binary128 is spelled out so that gcc and clang agree. */
typedef __float128 qr;
typedef struct { qr re, im; } qc;
static qc qmk(double complex z) { qc r = {creal(z), cimag(z)}; return r; }
static qc qadd(qc a, qc b) { qc r = {a.re + b.re, a.im + b.im}; return r; }
static qc qsub(qc a, qc b) { qc r = {a.re - b.re, a.im - b.im}; return r; }
static qc qmul(qc a, qc b) { qc r = {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; return r; }
static qc qdiv(qc a, qc b)
{
    qr d = b.re * b.re + b.im * b.im;
    qc r = {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
    return r;
}
static qc qsc(qr s, qc a) { qc r = {s * a.re, s * a.im}; return r; }
static qc qsqrt(qc x)
{
    qc z = qmk(csqrt((double)x.re + I * (double)x.im));
    for (int i = 0; i < 4; i++) z = qsc(0.5, qadd(z, qdiv(x, z)));
    return z;
}
static double qabs(qc a) { return cabs((double)a.re + I * (double)a.im); }
static qc qdet3(qc m[3][3])
{
    qc a = qmul(m[0][0], qsub(qmul(m[1][1], m[2][2]), qmul(m[1][2], m[2][1])));
    qc b = qmul(m[0][1], qsub(qmul(m[1][0], m[2][2]), qmul(m[1][2], m[2][0])));
    qc c = qmul(m[0][2], qsub(qmul(m[1][0], m[2][1]), qmul(m[1][1], m[2][0])));
    return qadd(qsub(a, b), c);
}

static void naive_quad(const pv_ground_freq *hf, int hyd, double k, qc A[3][3])
{
    qc I1 = {0, 1}, mu = qmk(hf->top.mu), th = qmk(hf->top.theta), bet = qmk(hf->top.beta), kk = {k, 0};
    qc L[3] = {qmk(hf->top.L2[0]), qmk(hf->top.L2[1]), qmk(hf->top.L2[2])}, Pi[2] = {qmk(hf->top.Pi[0]), qmk(hf->top.Pi[1])};
    qc g[3];
    for (int j = 0; j < 3; j++) g[j] = qsqrt(qsub(qmul(kk, kk), L[j]));
    qc twok2ks = qsub(qsc(2, qmul(kk, kk)), L[2]);
    qc B[3][3], R[3][3];
    for (int j = 0; j < 2; j++) {
        B[0][j] = qmul(qsc(-2, I1), qmul(mu, qmul(kk, g[j])));
        B[1][j] = qsub(qmul(mu, twok2ks), qmul(th, Pi[j]));
        qc wz = qmul(qsc(-1, g[j]), qsub(qdiv(Pi[j], bet), th)), dp = qsc(-1, qmul(g[j], Pi[j]));
        /* leaky: i w w_z - chi p_f */
        qc lk = qsub(qmul(qmk(I * hf->top.omega), wz), qsc(hf->top.chi, Pi[j]));
        B[2][j] = hyd == 0 ? Pi[j] : hyd == 1 ? wz : hyd == 3 ? lk : dp;
        R[0][j] = qmul(I1, kk);
        R[1][j] = qsc(-1, g[j]);
        R[2][j] = Pi[j];
    }
    B[0][2] = qmul(qsc(-1, I1), qmul(mu, twok2ks));
    B[1][2] = qsc(2, qmul(mu, qmul(kk, g[2])));
    B[2][2] = hyd == 1 ? qmul(th, kk) : hyd == 3 ? qmul(qmk(I * hf->top.omega), qmul(th, kk)) : qmk(0);
    R[0][2] = qmul(I1, g[2]);
    R[1][2] = qsc(-1, kk);
    R[2][2] = qmk(0);
    qc det = qdet3(B), X[3][3];
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) {
            qc M[3][3];
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++) M[i][j] = j == r ? qmk(i == c ? (c == 2 ? 1 : -1) : 0) : B[i][j];
            X[r][c] = qdiv(qdet3(M), det);
        }
    for (int i = 0; i < 3; i++)
        for (int c = 0; c < 3; c++)
            A[i][c] = qadd(qadd(qmul(R[i][0], X[0][c]), qmul(R[i][1], X[1][c])), qmul(R[i][2], X[2][c]));
}

static void test_stability(void)
{
    for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++) {
        double worst = 0, wk = 0, wf = 0;
        for (int ib = 0; ib < 2; ib++) {
            pv_soil s = paper_soil(ib ? 1e9 : 1e6);
            double fs[] = {0.01, 0.3, 5, 60};
            for (int i = 0; i < 4; i++) {
                pv_ground_freq hf;
                pv_err e;
                pv_halfspace_init(&hf, &s, 2 * M_PI * fs[i], &e);
                double ks = cabs(csqrt(hf.top.L2[2]));
                for (double k = ks; k < 1e4 * ks; k *= 1.9) {
                    double complex A[3][3], sh;
                    qc R[3][3];
                    pv_green_rotated(&hf, hyd, k, 0.0, A, &sh);
                    naive_quad(&hf, hyd, k, R);
                    /* displacements relative to the column's largest displacement;
                     * pore pressure (Pa per unit input) to an absolute 1e-13 */
                    for (int c = 0; c < 3; c++) {
                        double colmax = pvt_max(qabs(R[0][c]), qabs(R[1][c]));
                        for (int r = 0; r < 3; r++) {
                            double d = qabs(qsub(qmk(A[r][c]), R[r][c]));
                            double err = r < 2 ? d / colmax : d / pvt_max(qabs(R[2][c]), 0.1);
                            if (pvt_worse(err, worst)) { worst = err; wk = k / ks; wf = fs[i]; }
                        }
                    }
                }
            }
        }
        char name[80];
        snprintf(name, sizeof name, "no-cancellation-large-k-%s", pv_hydraulic_name(hyd));
        CHECK(name, worst < 1e-12, "worst rel err %.3g vs binary128 reference at k/ks=%g, f=%g Hz", worst, wk, wf);
    }
}

/* The leaky surface between the paper's limits: chi -> infinity is the
 * permeable surface, chi = 0 the impermeable one (w_z = 0), for the traction
 * columns at every depth, frequency and wave number (the law itself,
 * i w w_z = chi p_f at the surface, is checked with the other boundary
 * conditions in test_residuals, and against the ODE oracle). */
static void test_leaky_limits(void)
{
    double worst_inf = 0, worst_zero = 0;
    for (int ib = 0; ib < 2; ib++)
        for (double f = 0.3; f < 300; f *= 4.7)
            for (double k = 0.02; k < 60; k *= 3.3) {
                pv_soil s = paper_soil(ib ? 1e9 : 1e6);
                pv_err e;
                pv_ground_freq hp, hi, hl;
                pv_halfspace_init(&hp, &s, 2 * M_PI * f, &e);
                pv_halfspace_init(&hi, &s, 2 * M_PI * f, &e);
                double complex Ap[3][3], Ai[3][3], Al[3][3], sh;
                for (double z = 0; z < 5; z += 2.1) {
                    pv_green_rotated(&hp, PV_HYD_PERMEABLE, k, z, Ap, &sh);
                    pv_green_rotated(&hi, PV_HYD_IMPERMEABLE, k, z, Ai, &sh);
                    for (int lim = 0; lim < 2; lim++) {
                        pv_soil sl = s;
                        sl.chi = lim ? 1e14 : 0; /* far above w |w_z| / |p_f| */
                        pv_halfspace_init(&hl, &sl, 2 * M_PI * f, &e);
                        pv_green_rotated(&hl, PV_HYD_LEAKY, k, z, Al, &sh);
                        const double complex (*R)[3] = lim ? (const double complex(*)[3])Ap : (const double complex(*)[3])Ai;
                        for (int j = 0; j < 2; j++) {
                            double su = pvt_max(cabs(R[0][j]), cabs(R[1][j]));
                            for (int i = 0; i < 3; i++) {
                                double sc = i < 2 ? su : pvt_max(cabs(R[2][j]), 1e-6);
                                double d = cabs(Al[i][j] - R[i][j]) / sc;
                                if (lim) worst_inf = pvt_max(worst_inf, d);
                                else worst_zero = pvt_max(worst_zero, d);
                            }
                        }
                    }
                }
            }
    CHECK("leaky-chi-infinite-is-permeable", worst_inf < 1e-8, "worst %.3g", worst_inf);
    CHECK("leaky-chi-zero-is-impermeable", worst_zero < 1e-10, "worst %.3g", worst_zero);
}

/* w = 0: the drained static closed form is the limit of the dynamic kernel,
 * satisfies the static field equations and the boundary conditions. */
static void test_static_closed_form(void)
{
    pv_err e;
    for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++) {
        pv_soil s = paper_soil(1e6);
        s.delta = 0; /* hysteretic damping jumps at w = 0 (sgn w): compare undamped */
        pv_ground_freq h0, hw;
        CHECK("static-init", pv_halfspace_init(&h0, &s, 0.0, &e) == 0, "%s", e.msg);
        pv_halfspace_init(&hw, &s, 1e-9, &e);
        double worst = 0, wres = 0;
        for (double k = 0.05; k < 200; k *= 2.3)
            for (double z = 0; z < 6; z += 1.7) {
                double complex A0[3][3], Aw[3][3], s0, sw;
                pv_green_rotated(&h0, hyd, k, z, A0, &s0);
                pv_green_rotated(&hw, hyd, k, z, Aw, &sw);
                /* columns t_r, t_z always; the h column where the limit is regular
                 * (impermeable: a static relative displacement needs no pressure) */
                int ncol = hyd == PV_HYD_IMPERMEABLE ? 2 : 3;
                for (int j = 0; j < ncol; j++) {
                    double su = pvt_max(cabs(Aw[0][j]), cabs(Aw[1][j])), sp = pvt_max(cabs(Aw[2][j]), 1e-3 * (j == 2));
                    for (int i = 0; i < 3; i++) {
                        double sc = i < 2 ? su : pvt_max(sp, 1e-300);
                        if (i == 2 && j < 2) sc = 1.0; /* drained: p per unit traction -> 0 */
                        worst = pvt_max(worst, cabs(A0[i][j] - Aw[i][j]) / sc);
                    }
                }
                worst = pvt_max(worst, cabs(s0 - sw) / cabs(sw));
                /* static Navier: mu lap u + (lambda + mu) grad theta - alpha grad p = 0, lap p = 0 */
                double complex A1[3][3], A2[3][3], t;
                pv_green_rotated_deriv(&h0, hyd, k, z, 1, A1, &t);
                pv_green_rotated_deriv(&h0, hyd, k, z, 2, A2, &t);
                double complex mu = h0.top.mu, lam = h0.top.lambda, ik = I * k;
                for (int j = 0; j < 3; j++) {
                    double complex th = ik * A0[0][j] + A1[1][j], th1 = ik * A1[0][j] + A2[1][j];
                    double complex r1 = mu * (A2[0][j] - k * k * A0[0][j]) + (lam + mu) * ik * th - s.alpha * ik * A0[2][j];
                    double complex r2 = mu * (A2[1][j] - k * k * A0[1][j]) + (lam + mu) * th1 - s.alpha * A1[2][j];
                    double complex r3 = A2[2][j] - k * k * A0[2][j];
                    double sc = cabs(mu) * k * k * (cabs(A0[0][j]) + cabs(A0[1][j])) + k * cabs(A0[2][j]) + 1e-300;
                    wres = pvt_max(wres, (cabs(r1) + cabs(r2)) / sc);
                    wres = pvt_max(wres, cabs(r3) / (k * k * cabs(A0[2][j]) + 1e-300));
                    if (z == 0) {
                        double complex srz = mu * (A1[0][j] + ik * A0[1][j]);
                        double complex szz = lam * th + 2 * mu * A1[1][j] - s.alpha * A0[2][j];
                        double complex want_rz = j == 0 ? -1 : 0, want_zz = j == 1 ? -1 : 0;
                        /* in Pa per unit input: the h column's own pressure sets its scale */
                        wres = pvt_max(wres, (cabs(srz - want_rz) + cabs(szz - want_zz)) /
                                                 (j == 2 ? pvt_max(1, cabs(A0[2][2])) : 1));
                        if (j == 2 && hyd == PV_HYD_PERMEABLE) wres = pvt_max(wres, cabs(A0[2][2] - 1));
                        if (j == 2 && hyd == PV_HYD_DPDZ) wres = pvt_max(wres, cabs(A1[2][2] - 1));
                        /* leaky at w = 0: the upward seepage (1/b) dp/dz - chi p_f = h */
                        if (j == 2 && hyd == PV_HYD_LEAKY)
                            wres = pvt_max(wres, cabs(A1[2][2] / s.b - s.chi * A0[2][2] - 1));
                    }
                }
            }
        char name[80];
        snprintf(name, sizeof name, "static-is-low-frequency-limit-%s", pv_hydraulic_name(hyd));
        CHECK(name, worst < 1e-4, "worst rel diff to w = 1e-9 rad/s: %.3g", worst);
        snprintf(name, sizeof name, "static-residuals-%s", pv_hydraulic_name(hyd));
        CHECK(name, wres < 1e-12, "worst residual %.3g", wres);
    }
}

/* Energy: for w > 0 the half-space absorbs power, (G - G^H) / 2i >= 0 for the
 * traction block (and Im of the SH compliance >= 0); for w < 0 the reverse. */
static void test_energy_sign(void)
{
    pv_err e;
    double worst = 0;
    int bad = 0;
    for (int el = 0; el < 2; el++)
        for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++)
            for (double delta = 0; delta < 0.1; delta += 0.05) {
                pv_soil s = paper_soil(1e6);
                s.elastic = el;
                s.delta = delta;
                for (double f = 0.5; f < 300; f *= 2.7) {
                    for (int sg = -1; sg <= 1; sg += 2) {
                        pv_ground_freq hf;
                        pv_halfspace_init(&hf, &s, sg * 2 * M_PI * f, &e);
                        for (double k = 0; k < 60; k = k ? k * 1.6 : 0.01) {
                            double complex A[3][3], sh;
                            pv_green_rotated(&hf, hyd, k, 0.0, A, &sh);
                            /* D = (A - A^H) / 2i on (t_r, t_z): eigenvalues of a 2x2 Hermitian */
                            double d11 = cimag(A[0][0]), d22 = cimag(A[1][1]);
                            double complex d12 = (A[0][1] - conj(A[1][0])) / (2 * I);
                            double tr = d11 + d22, det = d11 * d22 - creal(d12 * conj(d12));
                            double lmin = 0.5 * (tr - sqrt(fmax(tr * tr - 4 * det, 0)));
                            double lmax = 0.5 * (tr + sqrt(fmax(tr * tr - 4 * det, 0)));
                            double scale = cabs(A[0][0]) + cabs(A[1][1]);
                            double viol = sg > 0 ? -lmin : lmax; /* must be >= 0 (w > 0) or <= 0 */
                            double vsh = sg > 0 ? -cimag(sh) : cimag(sh);
                            worst = pvt_max(worst, pvt_max(viol, vsh * scale / cabs(sh)) / scale);
                            if (pvt_bad(viol, 1e-12 * scale) || pvt_bad(vsh, 1e-12 * cabs(sh))) bad++;
                        }
                    }
                }
            }
    CHECK("energy-loss-sign", bad == 0, "%d points where the ground gives power back (worst %.3g)", bad, worst);
}

/* The paper's own elastic limit (fluid parameters 1e-4) against the direct
 * single-phase solution at the surface. */
static void test_fluidless_limit(void)
{
    pv_soil fl, el;
    pv_soil_preset("paper-fluidless", &fl);
    pv_soil_preset("paper-elastic", &el);
    pv_err e;
    double worst = 0;
    for (int hyd = 0; hyd < PV_HYD_SURFACE_COUNT; hyd++)
        for (double f = 0.5; f < 200; f *= 2.3) {
            pv_ground_freq hf, he;
            pv_halfspace_init(&hf, &fl, 2 * M_PI * f, &e);
            pv_halfspace_init(&he, &el, 2 * M_PI * f, &e);
            for (double k = 0; k < 50; k = k ? k * 1.7 : 0.02) {
                double complex Af[3][3], Ae[3][3], sf, se;
                pv_green_rotated(&hf, hyd, k, 0.0, Af, &sf);
                pv_green_rotated(&he, hyd, k, 0.0, Ae, &se);
                double sc = pvt_max(cabs(Ae[0][0]), cabs(Ae[1][1]));
                for (int i = 0; i < 2; i++)
                    for (int j = 0; j < 2; j++) worst = pvt_max(worst, cabs(Af[i][j] - Ae[i][j]) / sc);
            }
        }
    CHECK("paper-fluidless-equals-elastic", worst < 1e-5, "worst rel diff %.3g", worst);
    printf("# fluid parameters 1e-4 vs single-phase: worst relative difference %.2g\n", worst);
}

/* The exact impermeable condition (w_z = 0) against the paper's dp/dz = 0:
 * the vertical surface compliance at k = 0 differs by 6.4 % at 10 Hz and by
 * 26 % at 45 Hz for the paper's soil (the physics notes' "a few per cent at
 * 10 Hz, 20-30 per cent at 30-60 Hz"). */
static void test_impermeable_variants(void)
{
    pv_soil s = paper_soil(1e6);
    pv_err e;
    double fs[2] = {10, 45}, want[2] = {0.064, 0.263};
    for (int i = 0; i < 2; i++) {
        pv_ground_freq hf;
        pv_halfspace_init(&hf, &s, 2 * M_PI * fs[i], &e);
        double complex A[3][3], B[3][3], sh;
        pv_green_rotated(&hf, PV_HYD_IMPERMEABLE, 0.0, 0.0, A, &sh);
        pv_green_rotated(&hf, PV_HYD_DPDZ, 0.0, 0.0, B, &sh);
        double d = cabs(A[1][1] - B[1][1]) / cabs(A[1][1]);
        char name[64];
        snprintf(name, sizeof name, "wz0-vs-dpdz0-%gHz", fs[i]);
        CHECK_CLOSE(name, d, want[i], 0.02, 0);
    }
}

int main(void)
{
    PVT_SUITE("halfspace");
    test_dispersion();
    test_elastic();
    test_static_biot();
    test_symmetry();
    test_residuals();
    test_stability();
    test_static_closed_form();
    test_leaky_limits();
    test_energy_sign();
    test_fluidless_limit();
    test_impermeable_variants();
    PVT_END();
}
