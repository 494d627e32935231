/* The coupling plan (couple.h): a plan reused over many q, cases and a
 * failed solve gives bit for bit the outputs of a fresh solve; a static
 * embankment on a ground that does not hold it is exactly singular and
 * fails at the factor step with its q named; a NaN in the compliance fails
 * at the equilibration; pv_couple_plan_new refuses what
 * pv_embankment_check refuses and a kernel with fewer modes; the condensed
 * solve (u_top eliminated mode by mode) agrees with the whole system's LU to
 * round-off, and where it cannot solve it falls back to the whole system. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "couple.h"
#include "ground.h"
#include "harness.h"

enum { MK = 10, M = 8, NQ = 5 };

static void make_embankment(pv_embankment *E, int Mm, pv_track_kind kind, pv_sleeper_form form)
{
    memset(E, 0, sizeof *E);
    E->layer = pv_layer_table3();
    pv_track_paper(&E->track);
    E->track.kind = kind;
    E->track.sleeper = form;
    E->a = 4;
    E->M = Mm;
}

typedef struct {
    double complex ut[3 * M], ub[3 * M], Tg[3 * M];
    pv_couple_out o;
} result;

static void result_init(result *r)
{
    memset(r, 0, sizeof *r);
    r->o.u_top = r->ut;
    r->o.u_bot = r->ub;
    r->o.Tg = r->Tg;
}

#define SAME(a, b) (memcmp(&(a), &(b), sizeof(a)) == 0)

/* Every output, bit for bit (the mortar's for its sizes). */
static int same_outputs(const result *x, const result *y)
{
    const pv_couple_out *a = &x->o, *b = &y->o;
    int ok = SAME(x->ut, y->ut) && SAME(x->ub, y->ub) && SAME(x->Tg, y->Tg);
    ok = ok && SAME(a->Fz_ground, b->Fz_ground) && SAME(a->rcond, b->rcond) && SAME(a->w_rail, b->w_rail);
    ok = ok && SAME(a->top0, b->top0) && a->nplate == b->nplate && a->nrail == b->nrail;
    ok = ok && !memcmp(a->wp, b->wp, (size_t)a->nplate * sizeof *a->wp);
    ok = ok && !memcmp(a->lam, b->lam, (size_t)a->nplate * sizeof *a->lam);
    ok = ok && !memcmp(a->lam_x, b->lam_x, (size_t)a->nrail * sizeof *a->lam_x);
    ok = ok && !memcmp(a->lam_y, b->lam_y, (size_t)a->nrail * sizeof *a->lam_y);
    return ok && SAME(a->rail_x, b->rail_x) && SAME(a->rail_y, b->rail_y);
}

/* The kernel (MK modes, impermeable and permeable) at the test's q values. */
typedef struct {
    double q[NQ], V;
    double complex *C[NQ][2];
} kernels;

static int kernels_make(kernels *k, pv_err *e)
{
    static const double qs[NQ] = {0.3, -0.7, 1.5, 0.3, 2e-3};
    const pv_hydraulic hyd[2] = {PV_HYD_IMPERMEABLE, PV_HYD_PERMEABLE};
    size_t N = pv_proj_size(MK);
    k->V = 250 / 3.6;
    for (int h = 0; h < 2; h++) {
        pv_ground_case gc = {0};
        pv_soil_preset("paper", &gc.soil);
        gc.V = k->V;
        gc.proj.a = 4;
        gc.proj.M = MK;
        gc.proj.accuracy = 2;
        gc.nhyd = 1;
        gc.hyd[0] = hyd[h];
        for (int i = 0; i < NQ; i++) {
            k->q[i] = qs[i];
            k->C[i][h] = malloc(N * N * sizeof *k->C[i][h]);
            if (!k->C[i][h] || pv_ground_at(&gc, qs[i], k->C[i][h], NULL, NULL, e)) return -1;
        }
    }
    return 0;
}

static void kernels_free(kernels *k)
{
    for (int i = 0; i < NQ; i++)
        for (int h = 0; h < 2; h++) free(k->C[i][h]);
}

/* One plan over every q and both cases against a fresh solve of each. */
static void test_reuse(const kernels *k, pv_track_kind kind, pv_sleeper_form form, const char *name)
{
    pv_err e = {0};
    pv_embankment E;
    make_embankment(&E, M, kind, form);
    pv_couple_plan *p = pv_couple_plan_new(&E, MK, &e);
    int solved = 0, same = 0, rc = p ? 0 : -1;
    for (int i = 0; i < NQ && !rc; i++)
        for (int h = 0; h < 2 && !rc; h++) {
            result rp, rf;
            result_init(&rp);
            result_init(&rf);
            double w = k->q[i] * k->V;
            rc = pv_couple_solve_plan(p, k->q[i], w, k->C[i][h], &rp.o, &e);
            if (!rc) rc = pv_couple_solve(&E, k->q[i], w, k->C[i][h], MK, &rf.o, &e);
            solved += !rc;
            same += !rc && same_outputs(&rp, &rf);
        }
    char cn[80];
    snprintf(cn, sizeof cn, "plan-reused-equals-fresh-%s", name);
    CHECK(cn, rc == 0 && solved == 2 * NQ && same == solved, "%d of %d solves identical (%s)", same, solved,
          rc ? e.msg : "");
    pv_couple_plan_free(p);
}

/* Largest |a_i - b_i| over max |b_i| of n values. */
static double rel_change(const double complex *a, const double complex *b, size_t n)
{
    double d = 0, m = 0;
    for (size_t i = 0; i < n; i++) {
        d = fmax(d, cabs(a[i] - b[i]));
        m = fmax(m, cabs(b[i]));
    }
    return m > 0 ? d / m : d;
}

/* Every output of a condensed solve against the whole system's, relative to
 * the size of each output. */
static double outputs_change(const result *x, const result *y)
{
    const pv_couple_out *a = &x->o, *b = &y->o;
    double w = fmax(rel_change(x->ut, y->ut, 3 * M), rel_change(x->ub, y->ub, 3 * M));
    w = fmax(w, fmax(rel_change(x->Tg, y->Tg, 3 * M), rel_change(&a->w_rail, &b->w_rail, 1)));
    w = fmax(w, fmax(rel_change(&a->top0[0], &b->top0[0], 1), rel_change(&a->top0[2], &b->top0[2], 1)));
    w = fmax(w, fmax(rel_change(a->wp, b->wp, (size_t)b->nplate), rel_change(a->lam, b->lam, (size_t)b->nplate)));
    w = fmax(w, fmax(rel_change(a->lam_x, b->lam_x, (size_t)b->nrail), rel_change(a->lam_y, b->lam_y, (size_t)b->nrail)));
    return fmax(w, fmax(rel_change(&a->rail_x, &b->rail_x, 1), rel_change(&a->rail_y, &b->rail_y, 1)));
}

/* The condensed solve against the whole system's at every q and case: the
 * same outputs to round-off, each solution's backward error on the whole
 * system under PV_COUPLE_BERR_MAX; the weak and literal forms (KT != 0) do
 * not condense. */
static void test_condensed(const kernels *k, pv_track_kind kind, pv_sleeper_form form, const char *name)
{
    pv_err e = {0};
    pv_embankment E;
    make_embankment(&E, M, kind, form);
    pv_couple_plan *p = pv_couple_plan_new(&E, MK, &e);
    int rc = p ? 0 : -1, condensed = 0, solved = 0;
    double worst = 0, berr = 0;
    for (int i = 0; i < NQ && !rc; i++)
        for (int h = 0; h < 2 && !rc; h++) {
            result rc1, rw;
            result_init(&rc1);
            result_init(&rw);
            double w = k->q[i] * k->V;
            pv_couple_plan_condense(p, 1);
            rc = pv_couple_solve_plan(p, k->q[i], w, k->C[i][h], &rc1.o, &e);
            pv_couple_stats st = pv_couple_plan_stats(p);
            condensed += st.condensed && !st.fell_back;
            berr = fmax(berr, st.berr);
            pv_couple_plan_condense(p, 0);
            if (!rc) rc = pv_couple_solve_plan(p, k->q[i], w, k->C[i][h], &rw.o, &e);
            if (!rc) worst = fmax(worst, outputs_change(&rc1, &rw));
            solved += !rc;
        }
    int want = form == PV_SLEEPER_MORTAR || kind != PV_TRACK_FULL ? solved : 0;
    printf("# condensed against whole (%s): %d of %d solves condensed, largest change %.3g, backward error %.3g\n",
           name, condensed, solved, worst, berr);
    char cn[80];
    snprintf(cn, sizeof cn, "condensed-equals-whole-%s", name);
    CHECK(cn, rc == 0 && solved == 2 * NQ && condensed == want && worst < 1e-12 && berr <= PV_COUPLE_BERR_MAX,
          "%d of %d condensed (want %d), change %.3g, backward error %.3g %s", condensed, solved, want, worst, berr,
          rc ? e.msg : "");
    pv_couple_plan_free(p);
}

/* A compliance C (1 mode) that holds the base by c0 in x and z. */
static void base_support(double complex C[9], double c0)
{
    for (int i = 0; i < 9; i++) C[i] = 0;
    C[0] = C[8] = c0;
}

/* Statically (q = omega = 0) the layer's single mode translates rigidly
 * under no stiffness from the track, and a ground that does not hold it (a
 * compliance of 1e300: its row equilibrated, the base row is minus the top
 * row, exactly) leaves that translation free: the system is singular and
 * zgetrf finds the exact zero pivot. The same plan then solves the base on
 * a finite compliance, as a fresh solve does. */
static void test_singular(pv_track_kind kind, pv_sleeper_form form, const char *name)
{
    pv_err e = {0};
    pv_embankment E;
    make_embankment(&E, 1, kind, form);
    pv_couple_plan *p = pv_couple_plan_new(&E, 1, &e);
    double complex C[9];
    result r, rf;
    result_init(&r);
    result_init(&rf);
    base_support(C, 1e300);
    int rc = p ? pv_couple_solve_plan(p, 0.0, 0.0, C, &r.o, &e) : 0;
    char cn[80];
    pv_couple_stats st = p ? pv_couple_plan_stats(p) : (pv_couple_stats){0};
    snprintf(cn, sizeof cn, "floating-embankment-fails-at-factor-%s", name);
    CHECK(cn, p && rc == -1 && st.fell_back == (form == PV_SLEEPER_MORTAR || kind != PV_TRACK_FULL) && e.cls == PV_ERR_RUNTIME && strstr(e.msg, "q=0,") && strstr(e.msg, "factor") &&
                  strstr(e.msg, "zgetrf info") && strstr(e.msg, "singular"),
          "rc %d: %s", rc, e.msg);
    base_support(C, 1e-9);
    rc = p ? pv_couple_solve_plan(p, 0.0, 0.0, C, &r.o, &e) : -1;
    int rcf = pv_couple_solve(&E, 0.0, 0.0, C, 1, &rf.o, &e);
    snprintf(cn, sizeof cn, "plan-after-failure-equals-fresh-%s", name);
    CHECK(cn, rc == 0 && rcf == 0 && same_outputs(&r, &rf) && r.o.rcond > 1e-12, "rc %d, %d, rcond %.3g: %s", rc,
          rcf, r.o.rcond, rc || rcf ? e.msg : "");
    pv_couple_plan_free(p);
}

/* A NaN in the compliance stops the solve before LAPACK, naming the step. */
static void test_nan(const kernels *k)
{
    pv_err e = {0};
    pv_embankment E;
    make_embankment(&E, M, PV_TRACK_FULL, PV_SLEEPER_MORTAR);
    size_t N = pv_proj_size(MK);
    double complex *C = malloc(N * N * sizeof *C);
    memcpy(C, k->C[0][0], N * N * sizeof *C);
    C[(2 * (size_t)MK + 3) * N + 2 * MK + 1] = NAN; /* z mode 3 under z mode 1 */
    pv_couple_plan *p = pv_couple_plan_new(&E, MK, &e);
    result r;
    result_init(&r);
    int rc = p ? pv_couple_solve_plan(p, k->q[0], k->q[0] * k->V, C, &r.o, &e) : 0;
    CHECK("nan-compliance-fails-at-equilibrate", p && rc == -1 && strstr(e.msg, "equilibrate") &&
                                                     strstr(e.msg, "not finite") && strstr(e.msg, "q=0.3,"),
          "rc %d: %s", rc, e.msg);
    free(C);
    pv_couple_plan_free(p);
}

static void test_lapack_check(void)
{
    pv_err e = {PV_ERR_NONE, "untouched"};
    int ok0 = pv_couple_lapack_check(0, "zgetrs", "solve", 1.5, &e) == 0 && strcmp(e.msg, "untouched") == 0;
    int neg = pv_couple_lapack_check(-4, "zgecon", "condition estimate", 1.5, &e) == -1 &&
              strstr(e.msg, "q=1.5, condition estimate: zgecon info -4") && strstr(e.msg, "argument 4");
    CHECK("lapack-check-passes-zero-names-illegal-argument", ok0 && neg, "%s", e.msg);
}

/* plan_new refuses what pv_embankment_check refuses, and a short kernel. */
static void test_refuse(void)
{
    pv_embankment E;
    pv_err e;
    int refused = 0, usage = 0, cases = 0;
    for (int i = 0; i < 6; i++, cases++) {
        make_embankment(&E, M, PV_TRACK_FULL, PV_SLEEPER_MORTAR);
        int Mk = MK;
        switch (i) {
        case 0: E.M = 0; break;
        case 1: E.a = -1; break;
        case 2: E.layer.mu = 0; break;
        case 3: E.track.c = NAN; break;
        case 4: E.track.c = 1e-4; break; /* the mortar's tail would need > PV_MORTAR_TAIL_MAX modes */
        default: Mk = M - 1; break;
        }
        memset(&e, 0, sizeof e);
        pv_couple_plan *p = pv_couple_plan_new(&E, Mk, &e);
        refused += p == NULL && e.msg[0];
        usage += e.cls == PV_ERR_USAGE;
        pv_couple_plan_free(p);
    }
    CHECK("plan-new-refuses-invalid-embankment", refused == cases && usage == cases, "%d of %d refused, %d usage",
          refused, cases, usage);
    make_embankment(&E, M, PV_TRACK_FULL, PV_SLEEPER_MORTAR);
    pv_couple_plan *p = pv_couple_plan_new(&E, MK, &e);
    CHECK("plan-new-accepts-the-paper-embankment", p != NULL, "%s", p ? "" : e.msg);
    pv_couple_plan_free(p);
}

/* The mortar tail interpolated between its nodes against the sum over every
 * tail mode: both embankment readings, M = 4 and 8, constant and 30 Hz loads. */
static void test_tail_nodes(const kernels *k)
{
    pv_err e = {0};
    double worst = 0;
    int ok = 1, nodes = 0, modes = 0;
    for (int stiff = 0; stiff < 2; stiff++)
        for (int Mm = 4; Mm <= 8; Mm += 4) {
            pv_embankment E;
            make_embankment(&E, Mm, PV_TRACK_FULL, PV_SLEEPER_MORTAR);
            if (stiff) E.layer.mu *= 10, E.layer.lambda *= 10;
            pv_mortar *mo = pv_mortar_new(&E.layer, &E.track, E.a, Mm, &e);
            if (!mo) {
                ok = 0;
                continue;
            }
            nodes = pv_mortar_tail_nodes(mo);
            modes = pv_mortar_tail_modes(&E.track, E.a, Mm) - Mm;
            for (int i = 0; i < NQ; i++)
                for (int f0 = 0; f0 <= 30; f0 += 30) {
                    double w = 2 * M_PI * f0 + k->q[i] * k->V;
                    double complex Ft[2][PV_MORTAR_NI_MAX * PV_MORTAR_NI_MAX], t0[2][3 * PV_MORTAR_NI_MAX];
                    memset(Ft, 0, sizeof Ft);
                    memset(t0, 0, sizeof t0);
                    for (int x = 0; x < 2; x++) {
                        pv_mortar_tail_exact(mo, x);
                        ok &= pv_mortar_tail_at(mo, k->q[i], w, k->C[i][0], MK, Ft[x], t0[x], &e) == 0;
                    }
                    double dF = 0, F = 0, dt = 0, t = 0;
                    for (int j = 0; j < PV_MORTAR_NI_MAX * PV_MORTAR_NI_MAX; j++) {
                        dF = pvt_max(dF, cabs(Ft[0][j] - Ft[1][j]));
                        F = pvt_max(F, cabs(Ft[1][j]));
                    }
                    for (int j = 0; j < 3 * PV_MORTAR_NI_MAX; j++) {
                        dt = pvt_max(dt, cabs(t0[0][j] - t0[1][j]));
                        t = pvt_max(t, cabs(t0[1][j]));
                    }
                    worst = pvt_max(worst, pvt_max(dF / F, dt / t));
                }
            pv_mortar_free(mo);
        }
    printf("# mortar tail: %d nodes for %d modes, worst %.3g\n", nodes, modes, worst);
    CHECK("mortar-tail-nodes-vs-every-mode", ok && worst < 1e-4, "worst %.3g of max |Ft|, |t0| (%d nodes for %d modes)",
          worst, nodes, modes);
}

int main(void)
{
    PVT_SUITE("couple-plan");
    pv_err e = {0};
    kernels k;
    memset(&k, 0, sizeof k);
    int rc = kernels_make(&k, &e);
    CHECK("kernels", rc == 0, "%s", e.msg);
    if (rc == 0) {
        test_reuse(&k, PV_TRACK_FULL, PV_SLEEPER_MORTAR, "mortar");
        test_reuse(&k, PV_TRACK_FULL, PV_SLEEPER_WEAK, "weak");
        test_reuse(&k, PV_TRACK_FULL, PV_SLEEPER_LITERAL, "literal");
        test_reuse(&k, PV_TRACK_NONE, PV_SLEEPER_MORTAR, "track-none");
        test_reuse(&k, PV_TRACK_STRIP, PV_SLEEPER_MORTAR, "track-strip");
        test_condensed(&k, PV_TRACK_FULL, PV_SLEEPER_MORTAR, "mortar");
        test_condensed(&k, PV_TRACK_NONE, PV_SLEEPER_MORTAR, "track-none");
        test_condensed(&k, PV_TRACK_STRIP, PV_SLEEPER_MORTAR, "track-strip");
        test_condensed(&k, PV_TRACK_FULL, PV_SLEEPER_WEAK, "weak");
        test_nan(&k);
        test_tail_nodes(&k);
    }
    kernels_free(&k);
    test_singular(PV_TRACK_NONE, PV_SLEEPER_WEAK, "track-none");
    test_singular(PV_TRACK_FULL, PV_SLEEPER_WEAK, "weak");
    test_singular(PV_TRACK_FULL, PV_SLEEPER_MORTAR, "mortar");
    test_lapack_check();
    test_refuse();
    PVT_END();
}
