/* Track-embankment-ground coupling: force balance, the thin-embankment limit
 * against a direct half-space integration, the assembled equations after the
 * solve, reality symmetry, mode convergence and the rail's beam limit, for
 * the weak and the mortar sleeper forms. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "couple.h"
#include "ground.h"
#include "harness.h"

typedef struct {
    pv_ground_case gc;
    pv_embankment E;
    pv_receiver rc[3];
} setup;

static void make_setup(setup *S, int M, pv_track_kind kind, pv_sleeper_form form)
{
    memset(S, 0, sizeof *S);
    pv_soil_preset("paper", &S->gc.soil);
    S->gc.V = 250 / 3.6;
    S->gc.proj.a = 4;
    S->gc.proj.M = M;
    S->gc.proj.accuracy = 2;
    S->gc.nhyd = 1;
    S->gc.hyd[0] = PV_HYD_IMPERMEABLE;
    S->rc[0] = (pv_receiver){0.0, 0.0};
    S->rc[1] = (pv_receiver){6.0, 0.0};
    S->rc[2] = (pv_receiver){0.0, 3.0};
    S->gc.nr = 3;
    S->gc.rc = S->rc;
    S->E.layer = pv_layer_table3();
    pv_track_paper(&S->E.track);
    S->E.track.kind = kind;
    S->E.track.sleeper = form;
    S->E.a = 4;
    S->E.M = M;
}

typedef struct {
    double complex *C, *R, ut[384], ub[384], Tg[384], rec[3][4];
    pv_couple_out o;
} result;

/* one q: ground, coupling, receivers */
static int solve_at(setup *S, double q, result *r, pv_err *e)
{
    size_t N = pv_proj_size(S->gc.proj.M);
    r->C = malloc(N * N * sizeof *r->C);
    r->R = malloc(S->gc.nr * 4 * N * sizeof *r->R);
    if (pv_ground_at(&S->gc, q, r->C, r->R, NULL, e)) return -1;
    r->o = (pv_couple_out){.u_top = r->ut, .u_bot = r->ub, .Tg = r->Tg};
    double w = S->gc.Omega + q * S->gc.V;
    if (pv_couple_solve(&S->E, q, w, r->C, S->gc.proj.M, &r->o, e)) return -1;
    for (size_t k = 0; k < S->gc.nr; k++)
        for (int i = 0; i < 4; i++) {
            double complex v = 0;
            for (size_t j = 0; j < N; j++) v += r->R[(k * 4 + i) * N + j] * r->Tg[j];
            r->rec[k][i] = v;
        }
    return 0;
}

static void done(result *r)
{
    free(r->C);
    free(r->R);
}

static const char *form_name(pv_sleeper_form f)
{
    return f == PV_SLEEPER_MORTAR ? "mortar" : f == PV_SLEEPER_LITERAL ? "literal" : "weak";
}

static void test_force_balance(void)
{
    pv_err e;
    const char *names[] = {"full", "none", "strip"};
    for (int kind = 0; kind < 3; kind++) {
        setup S;
        make_setup(&S, 16, kind, PV_SLEEPER_WEAK);
        S.gc.V = 5; /* q V small: quasi-static */
        result r;
        int rc = solve_at(&S, 2e-3, &r, &e);
        char name[64];
        snprintf(name, sizeof name, "static-force-reaches-ground-track-%s", names[kind]);
        CHECK(name, rc == 0 && fabs(creal(r.o.Fz_ground) - 1) < 1e-3 && fabs(cimag(r.o.Fz_ground)) < 0.05,
              "vertical force on the ground %.6g%+.6gi per N (%s)", creal(r.o.Fz_ground),
              cimag(r.o.Fz_ground), rc ? e.msg : "");
        done(&r);
    }
    /* the mortar form: the same balance, carried by the plate's contact
     * traction (only T_0 has a resultant: pi b_s l_0), with no net force on
     * the rail feet (they carry no load) */
    for (int M = 4; M <= 16; M *= 2) {
        setup S;
        make_setup(&S, M, PV_TRACK_FULL, PV_SLEEPER_MORTAR);
        S.gc.V = 5;
        result r;
        int rc = solve_at(&S, 2e-3, &r, &e);
        char name[80];
        snprintf(name, sizeof name, "static-force-reaches-ground-track-full-mortar-M%d", M);
        CHECK(name, rc == 0 && fabs(creal(r.o.Fz_ground) - 1) < 1e-3 && fabs(cimag(r.o.Fz_ground)) < 0.05,
              "vertical force on the ground %.6g%+.6gi per N (%s)", creal(r.o.Fz_ground),
              cimag(r.o.Fz_ground), rc ? e.msg : "");
        double complex Fc = M_PI * S.E.track.b_s * r.o.lam[0];
        snprintf(name, sizeof name, "mortar-contact-force-is-axle-load-M%d", M);
        CHECK(name, rc == 0 && fabs(creal(Fc) - 1) < 1e-3 && fabs(cimag(Fc)) < 0.05,
              "plate contact force %.6g%+.6gi per N", creal(Fc), cimag(Fc));
        snprintf(name, sizeof name, "mortar-rail-feet-carry-no-load-M%d", M);
        CHECK(name, rc == 0 && r.o.nrail > 0 && cabs(M_PI * S.E.track.c * r.o.lam_x[0]) < 1e-3 &&
                        cabs(M_PI * S.E.track.c * r.o.lam_y[0]) < 1e-3,
              "rail feet forces %.3g, %.3g per N", cabs(M_PI * S.E.track.c * r.o.lam_x[0]),
              cabs(M_PI * S.E.track.c * r.o.lam_y[0]));
        done(&r);
    }
    /* the paper's literal sleeper term (58) loses most of the load (see the notes) */
    setup S;
    make_setup(&S, 16, PV_TRACK_FULL, PV_SLEEPER_WEAK);
    S.gc.V = 5;
    S.E.track.sleeper = PV_SLEEPER_LITERAL;
    result r;
    solve_at(&S, 2e-3, &r, &e);
    CHECK("literal-sleeper-breaks-force-balance", creal(r.o.Fz_ground) < 0.2,
          "literal form passes %.3g of the load", creal(r.o.Fz_ground));
    printf("# static force reaching the ground with the literal sleeper term: %.3f of the axle load\n",
           creal(r.o.Fz_ground));
    done(&r);
}

/* After the solve: base continuity Nrm u_bot = C Tg and the top equation
 * Nrm t_top + KT u_top = f; for the mortar form the top equation with the
 * contact tractions, the contact conditions (with the tail), the plate's and
 * the rail feet's equations. */
static void test_assembled_equations(void)
{
    for (int form = 0; form < 2; form++) {
        pv_sleeper_form fm = form ? PV_SLEEPER_MORTAR : PV_SLEEPER_WEAK;
        const char *sfx = form ? "-mortar" : "";
        pv_err e;
        setup S;
        int M = 12;
        make_setup(&S, M, PV_TRACK_FULL, fm);
        result r;
        double q = 0.6, w = q * S.gc.V;
        solve_at(&S, q, &r, &e);
        size_t N = 3 * (size_t)M;
        double worst_b = 0, worst_t = 0, sb = 0, st = 0;
        double complex KT[36 * 36], f[36], K[12][6][6];
        pv_track_operator(&S.E.track, S.E.a, M, q, w, KT, f);
        for (int m = 0; m < M; m++) pv_layer_stiffness(&S.E.layer, q, m * M_PI / S.E.a, w, K[m], &e);
        /* the mortar's contact tractions on the top modes */
        int np = 0, nr = 0, nI = form ? pv_mortar_sizes(&S.E.track, S.E.a, M, &np, &nr) : 0;
        double B[(PV_PLATE_MAX + 2 * PV_RAIL_MAX) * 12];
        double complex lam[PV_PLATE_MAX + 2 * PV_RAIL_MAX];
        if (form) {
            pv_mortar_modes(&S.E.track, S.E.a, M, np, nr, B);
            for (int k = 0; k < np; k++) lam[k] = r.o.lam[k];
            for (int k = 0; k < nr; k++) lam[np + k] = r.o.lam_x[k], lam[np + nr + k] = r.o.lam_y[k];
        }
        for (int c = 0; c < 3; c++)
            for (int m = 0; m < M; m++) {
                if (c == 1 && m == 0) continue;
                size_t i = (size_t)c * M + m;
                double complex cu = 0;
                for (size_t j = 0; j < N; j++) cu += r.C[i * N + j] * r.Tg[j];
                double nrm = pv_mode_norm(c, m, S.E.a);
                worst_b = pvt_max(worst_b, cabs(nrm * r.ub[i] - cu));
                sb = pvt_max(sb, cabs(nrm * r.ub[i]));
                double complex tt = 0;
                for (int c2 = 0; c2 < 3; c2++)
                    tt += K[m][c][c2] * r.ut[(size_t)c2 * M + m] + K[m][c][3 + c2] * r.ub[(size_t)c2 * M + m];
                double complex lhs = nrm * tt, rhs = f[i];
                for (int mi = 0; mi < M; mi++) lhs += KT[i * N + (size_t)c * M + mi] * r.ut[(size_t)c * M + mi];
                for (int fi = 0; fi < nI; fi++)
                    if (pv_mortar_comp(fi, np, nr) == c) rhs += B[(size_t)fi * M + m] * lam[fi];
                worst_t = pvt_max(worst_t, cabs(lhs - rhs));
                st = pvt_max(st, cabs(rhs));
            }
        char name[64];
        snprintf(name, sizeof name, "base-continuity-after-solve%s", sfx);
        CHECK(name, worst_b < 1e-10 * sb, "residual %.3g of %.3g", worst_b, sb);
        snprintf(name, sizeof name, "top-equation-after-solve%s", sfx);
        CHECK(name, worst_t < 1e-10 * st, "residual %.3g of %.3g", worst_t, st);
        if (form) {
            double complex Ft[(PV_PLATE_MAX + 2 * PV_RAIL_MAX) * (PV_PLATE_MAX + 2 * PV_RAIL_MAX)];
            double complex t0[3 * (PV_PLATE_MAX + 2 * PV_RAIL_MAX)];
            pv_mortar_tail(&S.E, q, w, r.C, M, Ft, t0, &e);
            double Ep[PV_PLATE_MAX * PV_PLATE_MAX], Fp[PV_PLATE_MAX];
            double complex Kp[PV_PLATE_MAX * PV_PLATE_MAX], kx, ky;
            pv_mortar_plate(&S.E.track, np, Ep);
            pv_plate_operator(&S.E.track, np, q, w, Kp, Fp);
            pv_rail_feet(&S.E.track, q, w, &kx, &ky);
            /* contact: sum_m B u_top + Ft l - (E u_body) = 0, against the size of its terms */
            double worst_c = 0;
            for (int fi = 0; fi < nI; fi++) {
                int c = pv_mortar_comp(fi, np, nr);
                double complex s1 = 0, s2 = 0, s3 = 0;
                for (int m = 0; m < M; m++) s1 += B[(size_t)fi * M + m] * r.ut[(size_t)c * M + m];
                for (int fj = 0; fj < nI; fj++) s2 += Ft[fi * nI + fj] * lam[fj];
                if (fi < np)
                    for (int j = 0; j < np; j++) s3 += Ep[fi * np + j] * r.o.wp[j];
                else if (fi == np) s3 = M_PI * S.E.track.c * r.o.rail_x;
                else if (fi == np + nr) s3 = M_PI * S.E.track.c * r.o.rail_y;
                double scale = cabs(s1) + cabs(s2) + cabs(s3);
                worst_c = pvt_max(worst_c, cabs(s1 + s2 - s3) / (scale > 0 ? scale : 1));
            }
            CHECK("mortar-contact-conditions-after-solve", worst_c < 1e-10, "worst relative residual %.3g", worst_c);
            /* plate: Kp w + E^T l = F; rail feet: k U + pi c l_0 = 0 */
            double worst_p = 0;
            for (int i = 0; i < np; i++) {
                double complex s1 = 0;
                for (int j = 0; j < np; j++) s1 += Kp[i * np + j] * r.o.wp[j] + Ep[j * np + i] * lam[j];
                worst_p = pvt_max(worst_p, cabs(s1 - Fp[i]));
            }
            CHECK("mortar-plate-equation-after-solve", worst_p < 1e-10 * fabs(Fp[0]), "residual %.3g of %.3g", worst_p,
                  fabs(Fp[0]));
            double complex rx = kx * r.o.rail_x + M_PI * S.E.track.c * lam[np];
            double complex ry = ky * r.o.rail_y + M_PI * S.E.track.c * lam[np + nr];
            double sx = cabs(kx * r.o.rail_x) + cabs(M_PI * S.E.track.c * lam[np]);
            double sy = cabs(ky * r.o.rail_y) + cabs(M_PI * S.E.track.c * lam[np + nr]);
            CHECK("mortar-rail-feet-equations-after-solve", cabs(rx) < 1e-10 * sx && cabs(ry) < 1e-10 * sy,
                  "residuals %.3g of %.3g, %.3g of %.3g", cabs(rx), sx, cabs(ry), sy);
            /* the rail output is the plate's mean over the strip */
            double wr[PV_PLATE_MAX];
            pv_plate_rail_weights(&S.E.track, np, wr);
            double complex w_r = 0;
            for (int j = 0; j < np; j++) w_r += wr[j] * r.o.wp[j];
            CHECK("mortar-rail-is-plate-on-strip", cabs(w_r - r.o.w_rail) <= 1e-14 * cabs(w_r), "%.3g vs %.3g",
                  cabs(w_r), cabs(r.o.w_rail));
        } else {
            /* the rail output of the weak form: the mean of w_top over the strip, as before */
            double wr[12];
            pv_track_rail_weights(&S.E.track, S.E.a, M, wr);
            double complex w_r = 0;
            for (int m = 0; m < M; m++) w_r += wr[m] * r.ut[2 * M + m];
            CHECK("weak-rail-is-top-on-strip", w_r == r.o.w_rail, "%.3g vs %.3g", cabs(w_r), cabs(r.o.w_rail));
        }
        done(&r);
    }
}

/* A vanishing embankment with the load on a strip and no track: the ground
 * surface response equals the half-space loaded directly, computed here by a
 * plain midpoint integration of G_zz(q, p) sin(p b)/(p b) e^{ipy} over p. */
static void test_thin_embankment(void)
{
    pv_err e;
    setup S;
    make_setup(&S, 32, PV_TRACK_STRIP, PV_SLEEPER_WEAK);
    S.E.track.strip_b = 1.0;
    S.E.layer.d = 1e-5;
    double q = 0.4, w = q * S.gc.V;
    result r;
    solve_at(&S, q, &r, &e);
    pv_ground_freq hf;
    pv_halfspace_init(&hf, &S.gc.soil, w, &e);
    double worst = 0;
    for (int k = 0; k < 2; k++) {
        double y = S.rc[k].y, b = S.E.track.strip_b;
        double complex direct = 0;
        double h = 1e-3;
        for (double p = -300 + h / 2; p < 300; p += h) {
            double complex G[4][4];
            pv_green(&hf, PV_HYD_IMPERMEABLE, q, p, 0.0, G);
            double L = sin(p * b) / (p * b);
            direct += G[PV_UZ][PV_TZ] * L * cexp(I * p * y) * h / (2 * M_PI);
        }
        worst = pvt_max(worst, cabs(r.rec[k][PV_UZ] - direct) / cabs(direct));
        printf("# thin embankment, y=%g: coupled %.6g%+.6gi, direct %.6g%+.6gi\n", y, creal(r.rec[k][2]),
               cimag(r.rec[k][2]), creal(direct), cimag(direct));
    }
    CHECK("thin-embankment-equals-direct-half-space", worst < 5e-3, "worst rel diff %.3g", worst);
    done(&r);
}

/* The mortar track on a vanishing embankment against the same track on the
 * bare half-space solved without modes: the contact functions' flexibility
 * F_IJ = (1/2 pi) int G_{c_I c_J}(q, p) Phi_J(p) Phi_I(-p) dp by midpoint
 * integration (Phi their transforms: pi b_s (-1)^k J_2k(p b_s) for the plate,
 * 2 Re / -2i Im of pi (c/2) i^k J_k(p c/2) e^{i p b_R} for the rail feet),
 * then the plate, rail-feet and contact equations, and the ground surface
 * from the contact tractions. The coupled side has the modes, the layer and
 * the tail instead. */
static void test_thin_embankment_mortar(void)
{
    pv_err e;
    setup S;
    make_setup(&S, 32, PV_TRACK_FULL, PV_SLEEPER_MORTAR);
    S.E.layer.d = 1e-5;
    const pv_track *t = &S.E.track;
    double q = 0.4, w = q * S.gc.V;
    result r;
    int rc = solve_at(&S, q, &r, &e);
    int np, nr, nI = pv_mortar_sizes(t, S.E.a, S.E.M, &np, &nr);
    pv_ground_freq hf;
    pv_halfspace_init(&hf, &S.gc.soil, w, &e);
    enum { NI = PV_PLATE_MAX + 2 * PV_RAIL_MAX };
    double complex F[NI * NI] = {0};
    const double h = 1e-3, P = 200;
    const int np_ = (int)(P / h);
    double complex (*Gs)[3][3] = malloc((size_t)np_ * sizeof *Gs);
    int comp[NI];
    for (int fi = 0; fi < nI; fi++) comp[fi] = pv_mortar_comp(fi, np, nr);
    /* transforms: Phi(p) = B(p) for x and z (even), -i B(p) for y (odd); Phi(-p) = B, B, +i B */
    for (int i = 0; i < np_; i++) {
        double p = (i + 0.5) * h, B[NI];
        double complex G[4][4];
        pv_green(&hf, PV_HYD_IMPERMEABLE, q, p, 0.0, G);
        for (int a1 = 0; a1 < 3; a1++)
            for (int a2 = 0; a2 < 3; a2++) Gs[i][a1][a2] = G[a1][a2];
        pv_mortar_mode(t, M_PI / p, 1, np, nr, B); /* mode 1 over a = pi / p has p_1 = p */
        for (int fi = 0; fi < nI; fi++)
            for (int fj = 0; fj < nI; fj++) {
                double complex ph = (comp[fi] == 1 ? I : 1) * (comp[fj] == 1 ? -I : 1);
                F[fi * nI + fj] += Gs[i][comp[fi]][comp[fj]] * ph * B[fi] * B[fj] * h / M_PI;
            }
    }
    { /* beyond P: G ~ G(P) P / p and the averages of the products (as in pv_mortar_tail) */
        double complex G[4][4];
        pv_green(&hf, PV_HYD_IMPERMEABLE, q, P, 0.0, G);
        for (int fi = 0; fi < nI; fi++)
            for (int fj = 0; fj < nI; fj++) {
                if (comp[fi] != comp[fj]) continue;
                double complex g = G[comp[fi]][comp[fi]] / M_PI;
                int ki = fi < np + nr ? fi - np : fi - np - nr, kj = fj < np + nr ? fj - np : fj - np - nr;
                if (comp[fi] == 2) F[fi * nI + fj] += g * M_PI * t->b_s;
                else if ((ki - kj) % 2 == 0) F[fi * nI + fj] += g * M_PI * t->c;
            }
    }
    /* unknowns: plate w (np), U_R, V_R, tractions (nI) */
    int n = np + 2 + nI;
    double complex A[(PV_PLATE_MAX + 2 + NI) * (PV_PLATE_MAX + 2 + NI)] = {0}, x[PV_PLATE_MAX + 2 + NI] = {0};
    double Ep[PV_PLATE_MAX * PV_PLATE_MAX], Fp[PV_PLATE_MAX], wr[PV_PLATE_MAX];
    double complex Kp[PV_PLATE_MAX * PV_PLATE_MAX], kx, ky;
    pv_mortar_plate(t, np, Ep);
    pv_plate_operator(t, np, q, w, Kp, Fp);
    pv_rail_feet(t, q, w, &kx, &ky);
    pv_plate_rail_weights(t, np, wr);
    int L0 = np + 2;
    for (int i = 0; i < np; i++) {
        for (int j = 0; j < np; j++) A[i * n + j] = Kp[i * np + j];
        for (int k = 0; k < np; k++) A[i * n + L0 + k] = Ep[k * np + i];
        x[i] = Fp[i];
    }
    A[np * n + np] = kx, A[np * n + L0 + np] = M_PI * t->c;
    A[(np + 1) * n + np + 1] = ky, A[(np + 1) * n + L0 + np + nr] = M_PI * t->c;
    for (int fi = 0; fi < nI; fi++) {
        double complex *row = A + (size_t)(L0 + fi) * n;
        for (int fj = 0; fj < nI; fj++) row[L0 + fj] = F[fi * nI + fj];
        if (fi < np)
            for (int j = 0; j < np; j++) row[j] = -Ep[fi * np + j];
        else if (fi == np) row[np] = -M_PI * t->c;
        else if (fi == np + nr) row[np + 1] = -M_PI * t->c;
    }
    /* Gaussian elimination with partial pivoting */
    for (int c = 0; c < n; c++) {
        int pv = c;
        for (int i = c + 1; i < n; i++)
            if (cabs(A[i * n + c]) > cabs(A[pv * n + c])) pv = i;
        for (int j = 0; j < n; j++) {
            double complex tmp = A[c * n + j];
            A[c * n + j] = A[pv * n + j];
            A[pv * n + j] = tmp;
        }
        double complex tmp = x[c];
        x[c] = x[pv];
        x[pv] = tmp;
        for (int i = c + 1; i < n; i++) {
            double complex l = A[i * n + c] / A[c * n + c];
            for (int j = c; j < n; j++) A[i * n + j] -= l * A[c * n + j];
            x[i] -= l * x[c];
        }
    }
    for (int i = n - 1; i >= 0; i--) {
        for (int j = i + 1; j < n; j++) x[i] -= A[i * n + j] * x[j];
        x[i] /= A[i * n + i];
    }
    double complex rail = 0, u[2] = {0, 0};
    for (int j = 0; j < np; j++) rail += wr[j] * x[j];
    for (int i = 0; i < np_; i++) {
        double p = (i + 0.5) * h, B[NI];
        pv_mortar_mode(t, M_PI / p, 1, np, nr, B);
        double complex v = 0;
        for (int fj = 0; fj < nI; fj++) v += Gs[i][2][comp[fj]] * (comp[fj] == 1 ? -I : 1) * B[fj] * x[L0 + fj];
        for (int k = 0; k < 2; k++) u[k] += v * cos(p * S.rc[k].y) * h / M_PI;
    }
    free(Gs);
    double d_rail = cabs(r.o.w_rail - rail) / cabs(rail), d0 = cabs(r.rec[0][PV_UZ] - u[0]) / cabs(u[0]);
    double d6 = cabs(r.rec[1][PV_UZ] - u[1]) / cabs(u[1]);
    double dx = cabs(r.o.rail_x - x[np]) / cabs(x[np]), dl = cabs(r.o.lam[1] - x[L0 + 1]) / cabs(x[L0 + 1]);
    printf("# thin embankment, mortar track: rail coupled %.6g%+.6gi direct %.6g%+.6gi; rel diff rail %.2g, "
           "ground y=0 %.2g, y=6 %.2g, rail foot x %.2g, plate traction l_1 %.2g\n",
           creal(r.o.w_rail), cimag(r.o.w_rail), creal(rail), cimag(rail), d_rail, d0, d6, dx, dl);
    CHECK("thin-embankment-mortar-rail-equals-direct", rc == 0 && d_rail < 2e-4, "rel diff %.3g", d_rail);
    CHECK("thin-embankment-mortar-far-ground-equals-direct", rc == 0 && d6 < 5e-4, "rel diff %.3g", d6);
    /* under the sleeper the receivers see the modes only (not the tail): M^-3/2 */
    CHECK("thin-embankment-mortar-centre-ground-equals-direct", rc == 0 && d0 < 5e-3, "rel diff %.3g", d0);
    CHECK("thin-embankment-mortar-tractions-equal-direct", rc == 0 && dl < 2e-3 && dx < 2e-3,
          "rel diff plate l_1 %.3g, rail foot U_R %.3g", dl, dx);
    /* Richardson in 1/M (pvcouple extrapolate=y): 2 x(32) - x(16) against the same direct solution */
    setup S16;
    result r16;
    make_setup(&S16, 16, PV_TRACK_FULL, PV_SLEEPER_MORTAR);
    S16.E.layer.d = 1e-5;
    int rc16 = solve_at(&S16, q, &r16, &e);
    (void)rc16;
    double complex x_rail = 2 * r.o.w_rail - r16.o.w_rail, x6 = 2 * r.rec[1][PV_UZ] - r16.rec[1][PV_UZ];
    double complex x0 = 2 * r.rec[0][PV_UZ] - r16.rec[0][PV_UZ];
    double e_rail = cabs(x_rail - rail) / cabs(rail), e6 = cabs(x6 - u[1]) / cabs(u[1]), e0 = cabs(x0 - u[0]) / cabs(u[0]);
    double d16 = cabs(r16.o.w_rail - rail) / cabs(rail), d16_6 = cabs(r16.rec[1][PV_UZ] - u[1]) / cabs(u[1]);
    printf("# thin embankment, mortar: rel diff from direct at M=16, 32, extrapolated 2 x(32) - x(16): "
           "rail %.2g %.2g %.2g, ground y=6 %.2g %.2g %.2g, y=0 %.2g\n", d16, d_rail, e_rail, d16_6, d6, e6, e0);
    done(&r16);
    done(&r);
    /* the weak form of the same track, for comparison (the direct solution
     * is the mortar's; the weak form converges to it slowly) */
    make_setup(&S, 32, PV_TRACK_FULL, PV_SLEEPER_WEAK);
    S.E.layer.d = 1e-5;
    solve_at(&S, q, &r, &e);
    printf("# thin embankment, weak form at M=32: rail rel diff %.2g from the direct mortar solution\n",
           cabs(r.o.w_rail - rail) / cabs(rail));
    done(&r);
}

static void test_symmetry(void)
{
    for (int form = 0; form < 2; form++) {
        pv_err e;
        setup S;
        make_setup(&S, 10, PV_TRACK_FULL, form ? PV_SLEEPER_MORTAR : PV_SLEEPER_WEAK);
        result rp, rm;
        solve_at(&S, 0.7, &rp, &e);
        solve_at(&S, -0.7, &rm, &e);
        double worst = 0, worst_x = 0;
        for (int k = 0; k < 3; k++)
            for (int i = 0; i < 4; i++)
                if (i != PV_UX)
                    worst = pvt_max(worst, cabs(rm.rec[k][i] - conj(rp.rec[k][i])) / (cabs(rp.rec[k][i]) + 1e-300));
                else /* u_x too (w = qV changes sign with q), though it vanishes at y = 0 */
                    worst_x = pvt_max(worst_x, cabs(rm.rec[k][i] - conj(rp.rec[k][i])) /
                                                (pvt_max(cabs(rp.rec[k][i]), 1e-3 * cabs(rp.rec[k][PV_UZ])) + 1e-300));
        CHECK(form ? "coupled-reality-symmetry-mortar" : "coupled-reality-symmetry", worst < 1e-9, "worst %.3g",
              worst);
        CHECK(form ? "coupled-reality-symmetry-ux-mortar" : "coupled-reality-symmetry-ux", worst_x < 1e-9,
              "worst %.3g", worst_x);
        /* the rail and the top on the centre line likewise */
        double wt = cabs(rm.o.w_rail - conj(rp.o.w_rail)) / cabs(rp.o.w_rail);
        wt = pvt_max(wt, cabs(rm.o.top0[2] - conj(rp.o.top0[2])) / cabs(rp.o.top0[2]));
        wt = pvt_max(wt, cabs(rm.o.top0[0] - conj(rp.o.top0[0])) / cabs(rp.o.top0[0]));
        CHECK(form ? "coupled-reality-symmetry-rail-top-mortar" : "coupled-reality-symmetry-rail-top", wt < 1e-9,
              "worst %.3g", wt);
        done(&rp);
        done(&rm);
    }
}

/* Modes: the embankment top and the ground surface response as M doubles. */
static void test_mode_convergence(void)
{
    pv_err e;
    int Ms[3] = {8, 16, 32};
    double complex top[3], gr[3];
    for (int i = 0; i < 3; i++) {
        setup S;
        make_setup(&S, Ms[i], PV_TRACK_FULL, PV_SLEEPER_WEAK);
        result r;
        solve_at(&S, 0.5, &r, &e);
        double complex s = 0;
        for (int m = 0; m < Ms[i]; m++) s += r.ut[2 * Ms[i] + m];
        top[i] = s;
        gr[i] = r.rec[0][PV_UZ];
        done(&r);
    }
    double d1 = cabs(top[1] - top[0]) / cabs(top[2]), d2 = cabs(top[2] - top[1]) / cabs(top[2]);
    double g1 = cabs(gr[1] - gr[0]) / cabs(gr[2]), g2 = cabs(gr[2] - gr[1]) / cabs(gr[2]);
    printf("# modes 8->16->32 at q=0.5: top %.3g, %.3g (ratio %.2f); ground %.3g, %.3g\n", d1, d2, d1 / d2, g1, g2);
    /* The stiff sleeper acts like a rigid punch whose edge singularities the
     * cosine modes resolve slowly: about M^-0.6 (docs/THEORY.md). The test pins
     * that the changes shrink at a rate in that band, not a fast rate. */
    CHECK("mode-convergence-top", d2 < d1 && d1 / d2 > 1.15 && d1 / d2 < 2.5, "changes %.3g then %.3g", d1, d2);
    CHECK("mode-convergence-ground", g2 < g1 && g1 / g2 > 1.15 && g2 < 0.06, "changes %.3g then %.3g", g1, g2);
}

/* The mortar form against the weak form as M doubles, 16 -> 32 -> 64, at two
 * wave numbers, on one kernel per M: the embankment top and the ground
 * surface on the centre line and the rail. */
static void test_mode_convergence_mortar(void)
{
    pv_err e;
    const double qs[2] = {0.5, 2.0};
    const int Ms[3] = {16, 32, 64};
    for (int iq = 0; iq < 2; iq++) {
        double complex v[2][3][3]; /* form, M, (top, ground, rail) */
        for (int i = 0; i < 3; i++) {
            setup S;
            make_setup(&S, Ms[i], PV_TRACK_FULL, PV_SLEEPER_WEAK);
            result r;
            solve_at(&S, qs[iq], &r, &e); /* kernel and the weak form */
            v[0][i][0] = r.o.top0[2], v[0][i][1] = r.rec[0][PV_UZ], v[0][i][2] = r.o.w_rail;
            S.E.track.sleeper = PV_SLEEPER_MORTAR; /* the same kernel, the mortar form */
            r.o = (pv_couple_out){.u_top = r.ut, .u_bot = r.ub, .Tg = r.Tg};
            int rc = pv_couple_solve(&S.E, qs[iq], qs[iq] * S.gc.V, r.C, Ms[i], &r.o, &e);
            double complex g = 0;
            for (size_t j = 0; j < 3 * (size_t)Ms[i]; j++) g += r.R[(0 * 4 + PV_UZ) * 3 * Ms[i] + j] * r.Tg[j];
            v[1][i][0] = r.o.top0[2], v[1][i][1] = g, v[1][i][2] = r.o.w_rail;
            if (rc) v[1][i][0] = NAN;
            done(&r);
        }
        double d[2][2][3]; /* form, step, quantity */
        for (int f = 0; f < 2; f++)
            for (int s = 0; s < 2; s++)
                for (int k = 0; k < 3; k++) d[f][s][k] = cabs(v[f][s + 1][k] - v[f][s][k]) / cabs(v[f][2][k]);
        printf("# q=%g, changes 16->32, 32->64: weak top %.2g %.2g ground %.2g %.2g rail %.2g %.2g; "
               "mortar top %.2g %.2g ground %.2g %.2g rail %.2g %.2g\n", qs[iq], d[0][0][0], d[0][1][0],
               d[0][0][1], d[0][1][1], d[0][0][2], d[0][1][2], d[1][0][0], d[1][1][0], d[1][0][1], d[1][1][1],
               d[1][0][2], d[1][1][2]);
        /* Measured (q = 0.5, 2): mortar 32->64 top 9.4e-4, 1.8e-4; ground 1.1e-3, 4.0e-4;
         * rail 9.5e-4, 1.7e-4; weak 2.9e-2, 4.1e-3; 2.0e-2, 6.4e-3; 3.1e-2, 1.0e-2. What
         * is left is the embankment-ground coupling's own ~M^-0.7 (track=none
         * shows it too), not the sleeper. Pinned with a factor ~2 of margin. */
        char name[80];
        const char *qn = iq ? "q2" : "q05";
        double lim = iq ? 5e-4 : 2.5e-3;
        snprintf(name, sizeof name, "mortar-mode-convergence-%s-small", qn);
        CHECK(name, d[1][1][0] < lim && d[1][1][1] < 2 * lim && d[1][1][2] < lim && d[1][0][1] < 4 * lim,
              "changes 32->64: top %.3g, ground %.3g, rail %.3g", d[1][1][0], d[1][1][1], d[1][1][2]);
        snprintf(name, sizeof name, "mortar-mode-convergence-%s-shrinks", qn);
        CHECK(name, d[1][1][0] < d[1][0][0] && d[1][1][1] < d[1][0][1] && d[1][1][2] < d[1][0][2],
              "top %.3g then %.3g, ground %.3g then %.3g, rail %.3g then %.3g", d[1][0][0], d[1][1][0], d[1][0][1],
              d[1][1][1], d[1][0][2], d[1][1][2]);
        snprintf(name, sizeof name, "mortar-converges-5x-faster-than-weak-%s", qn);
        CHECK(name, d[0][1][0] > 5 * d[1][1][0] && d[0][1][1] > 5 * d[1][1][1] && d[0][1][2] > 5 * d[1][1][2],
              "32->64 weak/mortar: top %.3g/%.3g ground %.3g/%.3g rail %.3g/%.3g", d[0][1][0], d[1][1][0],
              d[0][1][1], d[1][1][1], d[0][1][2], d[1][1][2]);
    }
}

/* The mortar's own discretisation: plate and rail-foot functions beyond the
 * automatic sizes change nothing that matters, and the tail makes the
 * result independent of how many multipliers the modes would resolve. */
static void test_mortar_functions(void)
{
    pv_err e;
    setup S;
    make_setup(&S, 32, PV_TRACK_FULL, PV_SLEEPER_MORTAR);
    result r;
    double q = 2.0, w = q * S.gc.V;
    solve_at(&S, q, &r, &e);
    int np, nr;
    pv_mortar_sizes(&S.E.track, S.E.a, 32, &np, &nr);
    double complex ref = r.o.w_rail, reft = r.o.top0[2];
    const int pn[3] = {6, 12, 16}, rn[2] = {3, 8};
    double worst_p = 0, worst_r = 0;
    pv_couple_out o = {.u_top = r.ut, .u_bot = r.ub, .Tg = r.Tg};
    for (int i = 0; i < 3; i++) {
        S.E.track.plate_n = pn[i];
        pv_couple_solve(&S.E, q, w, r.C, 32, &o, &e);
        worst_p = pvt_max(worst_p, pvt_max(cabs(o.w_rail - ref) / cabs(ref), cabs(o.top0[2] - reft) / cabs(reft)));
    }
    S.E.track.plate_n = 0;
    for (int i = 0; i < 2; i++) {
        S.E.track.rail_n = rn[i];
        pv_couple_solve(&S.E, q, w, r.C, 32, &o, &e);
        worst_r = pvt_max(worst_r, pvt_max(cabs(o.w_rail - ref) / cabs(ref), cabs(o.top0[2] - reft) / cabs(reft)));
    }
    printf("# mortar at q=2, M=32 (np=%d, nr=%d): plate functions 6..16 change rail/top by %.2g, "
           "rail-foot functions 3..8 by %.2g\n", np, nr, worst_p, worst_r);
    /* measured 4e-5 and 8e-8 */
    CHECK("mortar-plate-functions-converged", np == 8 && worst_p < 2e-4, "np=%d, change %.3g", np, worst_p);
    CHECK("mortar-rail-foot-functions-converged", nr == 4 && worst_r < 1e-6, "nr=%d, change %.3g", nr, worst_r);
    /* without the tail, multipliers beyond what the modes resolve drag the
     * result back towards the weak form: np = 12 at M = 32 moves the rail */
    S.E.track.rail_n = 0;
    S.E.track.tail = PV_TAIL_NONE;
    S.E.track.plate_n = 12;
    pv_couple_solve(&S.E, q, w, r.C, 32, &o, &e);
    double dn = cabs(o.w_rail - ref) / cabs(ref);
    printf("# without the tail, np=12 at M=32 moves the rail by %.2g\n", dn);
    CHECK("mortar-tail-needed-for-many-functions", dn > 10 * worst_p, "change %.3g", dn);
    done(&r);
}

/* At large q the rail's bending dominates: 2 EI q^4 H_rail -> 1 (each rail
 * carries half the axle load), the Winkler beam's limit. */
static void test_rail_beam_limit(void)
{
    for (int form = 0; form < 2; form++) {
        pv_err e;
        setup S;
        make_setup(&S, 16, PV_TRACK_FULL, form ? PV_SLEEPER_MORTAR : PV_SLEEPER_WEAK);
        S.gc.V = 5;
        double qs[2] = {6.0, 12.0}, ratio[2];
        for (int i = 0; i < 2; i++) {
            result r;
            solve_at(&S, qs[i], &r, &e);
            double wts[16];
            pv_track_rail_weights(&S.E.track, S.E.a, 16, wts);
            double complex wr = 0;
            for (int m = 0; m < 16; m++) wr += wts[m] * r.ut[32 + m];
            if (form) wr = r.o.w_rail; /* the rail rests on the plate */
            double q4 = pow(qs[i], 4);
            ratio[i] = creal(2 * S.E.track.E_R * S.E.track.I_yR * q4 * wr);
            done(&r);
        }
        printf("# rail (%s): 2 EI q^4 H_rail = %.4f at q=6, %.4f at q=12 1/m\n", form_name(S.E.track.sleeper),
               ratio[0], ratio[1]);
        CHECK(form ? "rail-beam-limit-mortar" : "rail-beam-limit",
              ratio[1] > ratio[0] && ratio[1] > 0.8 && ratio[1] < 1.0001, "2 EI q^4 H = %.4g, %.4g", ratio[0],
              ratio[1]);
    }
}

/* Richardson in 1/M (pvcouple extrapolate=y): on the paper-stiff embankment
 * (Figure 5's) the mortar form is in its 1/M regime (the changes 16 -> 32 ->
 * 64 -> 128 halve), so 2 x(M) - x(M/2) converges faster: its changes from M
 * to 2M are at most a quarter of the plain ones' at the rail, the ground on
 * the centre line and at 6 m (q = 0.5, 1). */
static void test_mode_richardson(void)
{
    static const int Ms[4] = {16, 32, 64, 128};
    static const double qs[2] = {0.5, 1.0};
    pv_err e = {0};
    int ok = 1;
    double worst_plain = 0, worst_ratio = 0, lo_half = 1, hi_half = 0;
    for (int iq = 0; iq < 2 && ok; iq++) {
        double complex x[4][3];
        for (int i = 0; i < 4 && ok; i++) {
            setup S;
            result r;
            make_setup(&S, Ms[i], PV_TRACK_FULL, PV_SLEEPER_MORTAR);
            S.E.layer.mu = 54e6, S.E.layer.lambda = 81e6; /* paper-stiff */
            S.gc.proj.accuracy = 1;
            ok = solve_at(&S, qs[iq], &r, &e) == 0;
            x[i][0] = r.o.w_rail, x[i][1] = r.rec[0][PV_UZ], x[i][2] = r.rec[1][PV_UZ];
            done(&r);
        }
        for (int k = 0; k < 3 && ok; k++) {
            double d[3], dr[2], sz = cabs(x[3][k]);
            for (int i = 0; i < 3; i++) d[i] = cabs(x[i + 1][k] - x[i][k]) / sz;
            for (int i = 0; i < 2; i++) /* R(M) = 2 x(M) - x(M/2), M = 32, 64 and 64, 128 */
                dr[i] = cabs((2 * x[i + 2][k] - x[i + 1][k]) - (2 * x[i + 1][k] - x[i][k])) / sz;
            for (int i = 1; i < 3; i++) {
                lo_half = fmin(lo_half, d[i] / d[i - 1]);
                hi_half = fmax(hi_half, d[i] / d[i - 1]);
            }
            worst_ratio = fmax(worst_ratio, fmax(dr[0] / d[1], dr[1] / d[2]));
            worst_plain = fmax(worst_plain, d[2]);
        }
    }
    printf("# Richardson, paper-stiff, q = 0.5, 1: plain changes per doubling fall by %.2f..%.2f (1/M: 0.5); "
           "extrapolated changes at most %.2f of the plain ones (largest plain change 64 -> 128: %.2g)\n",
           lo_half, hi_half, worst_ratio, worst_plain);
    CHECK("mortar-modes-in-1/M-regime", ok && lo_half > 0.4 && hi_half < 0.62, "ratios %.3g..%.3g: %s", lo_half,
          hi_half, ok ? "" : e.msg);
    CHECK("mortar-richardson-converges-faster", ok && worst_ratio < 0.25, "extrapolated/plain change %.3g",
          worst_ratio);
}

int main(void)
{
    PVT_SUITE("couple");
    test_force_balance();
    test_assembled_equations();
    test_thin_embankment();
    test_thin_embankment_mortar();
    test_symmetry();
    test_mode_convergence();
    test_mode_convergence_mortar();
    test_mode_richardson();
    test_mortar_functions();
    test_rail_beam_limit();
    PVT_END();
}
