/* The study layer: the study file's errors (FILE:LINE), axes and ranges with
 * units, substitution, case ids, and the random axes against their
 * definitions: sample k the same for N = 10 and N = 1000, the sample mean
 * and variance of each distribution within their sampling errors, Latin
 * hypercube strata each hit once, a correlated pair's correlation within its
 * sampling error; the statistics' percentiles and intervals. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "axisvalues.h"
#include "harness.h"
#include "plan.h"
#include "sample.h"
#include "stats.h"
#include "studyfile.h"
#include "units.h"

static pv_study S;
static pv_plan P;

/* Parses text as "t.study" in /tmp and plans it; 0 when both worked. */
static int plan_text(const char *text, pv_err *err)
{
    pv_plan_free(&P);
    pv_study_free(&S);
    if (pv_study_parse(text, "t.study", "/tmp", &S, err))
        return -1;
    return pv_plan_make(&S, &P, err);
}

/* The message of a refused study, or "" when it was accepted. */
static const char *refusal(const char *text)
{
    static pv_err err;
    err.msg[0] = 0;
    return plan_text(text, &err) ? err.msg : "";
}

static void test_errors(void)
{
    static const struct { const char *text, *want; } bad[] = {
        {"axis v = 1,2\nrun x ${v}\n\nfoo bar\nresult r = echo 1\n", "t.study:4: unknown keyword 'foo'"},
        {"axis v = 1,2\nrun x ${v}\n", "at least one run line and one result line"},
        {"axis v = 1:3\nrun x ${v}\nresult r = echo 1\n", "t.study:1: a range is FROM:TO:STEP"},
        {"axis v = 1,1\nrun x ${v}\nresult r = echo 1\n", "t.study:1: the value 1 is given twice"},
        {"axis v = 1,2km/q\nrun x ${v}\nresult r = echo 1\n", "t.study:1:"},
        {"axis v = 1,2\naxis w = 3,4\nrun x ${v}\nresult r = echo 1\n", "compute the same thing"},
        {"axis v = 1,2\nrun x ${w}\nresult r = echo 1\n", "t.study:2: ${w}: no axis or parameter"},
        {"random a = normal 1 0\nsamples 4\nrun x ${a}\nresult r = echo 1\n", "t.study:1: the standard deviation"},
        {"random a = normal 1 1\nrun x ${a}\nresult r = echo 1\n", "no 'samples N' line"},
        {"random a = normal 0 1\nrandom b = normal 0 1\nrandom c = normal 0 1\ncorrelate a b = 0.9\n"
         "correlate b c = 0.9\ncorrelate a c = -0.9\nsamples 4\nrun x ${a} ${b} ${c}\nresult r = echo 1\n",
         "not a valid correlation matrix"},
        {"axis v = 1,2\naxis w = 1,2,3\ncombine zip\nrun x ${v} ${w}\nresult r = echo 1\n", "t.study:2: combine zip"},
        {"axis v = 1,2\nset p = ${p}\nrun x ${v} ${p}\nresult r = echo 1\n", "in a loop"},
        {"axis v = a;b\nrun x ${v}\nresult r = echo 1\n", "neither a number nor a plain word"},
        {"axis here = 1\nrun x\nresult r = echo 1\n", "not a valid name"},
        {"axis v = 1m,2km/h\nrun x ${v}\nresult r = echo 1\n", "t.study:1: '2km/h' is not of the unit of the axis's first number"},
        {"axis v = 0:1e7:1\nrun x ${v}\nresult r = echo 1\n", "t.study:1: range 0:1e+07:1 gives more than 100000 values"},
        {"random a = normal 1m/s 2MPa\nsamples 2\nrun x ${a}\nresult r = echo 1\n", "t.study:1: '2MPa' is not of the unit"},
        {"random a = normal 1m 10% truncate 0.5km/h 2m\nsamples 2\nrun x ${a}\nresult r = echo 1\n", "t.study:1: '0.5km/h' is not of the unit"},
        {"set p0 = 1\nset p1 = ${p0}\nset p2 = ${p1}\nset p3 = ${p2}\nset p4 = ${p3}\nset p5 = ${p4}\nset p6 = ${p5}\nset p7 = ${p6}\nset p8 = ${p7}\nset p9 = ${p8}\nset p10 = ${p9}\nset p11 = ${p10}\nset p12 = ${p11}\nset p13 = ${p12}\nset p14 = ${p13}\nset p15 = ${p14}\nset p16 = ${p15}\nset p17 = ${p16}\nset p18 = ${p17}\nset p19 = ${p18}\nset p20 = ${p19}\naxis v = 1,2\nrun x ${v} ${p20}\nresult r = echo 1\n", "set parameters nested more than 16 deep"},
        {"set a = ${b}\nset b = x${a}\naxis v = 1,2\nrun x ${v} ${a}\nresult r = echo 1\n", "${a}: parameters refer to each other in a loop"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char name[32];
        snprintf(name, sizeof name, "refused-%zu", i);
        const char *m = refusal(bad[i].text);
        CHECK(name, *m && strstr(m, bad[i].want), "got '%s', want '%s'", m, bad[i].want);
    }
    CHECK("set-chain-of-9-plans", !*refusal("set p0 = 1\nset p1 = ${p0}\nset p2 = ${p1}\nset p3 = ${p2}\nset p4 = ${p3}\nset p5 = ${p4}\nset p6 = ${p5}\nset p7 = ${p6}\nset p8 = ${p7}\nset p9 = ${p8}\naxis v = 1,2\nrun x ${v} ${p9}\nresult r = echo 1\n"),
          "%s", refusal("set p0 = 1\nset p1 = ${p0}\nset p2 = ${p1}\nset p3 = ${p2}\nset p4 = ${p3}\nset p5 = ${p4}\nset p6 = ${p5}\nset p7 = ${p6}\nset p8 = ${p7}\nset p9 = ${p8}\naxis v = 1,2\nrun x ${v} ${p9}\nresult r = echo 1\n"));
}

static void test_axes(void)
{
    pv_err err;
    int rc = plan_text("axis speed = 70:250:10km/h\naxis site = crust,mezher2016\nset LW = 240\n"
                       "run pvkernel speed=${speed} window=${LW/speed} soil=${site} n=${2^3+sqrt(4)}\n"
                       "result r = echo 1\n", &err);
    CHECK("range-with-units", rc == 0 && S.var[0].nvalues == 19, "%s", err.msg);
    if (rc)
        return;
    double v80, v250;
    pv_parse_quantity("80km/h", PV_U_SPEED, &v80, &err);
    pv_parse_quantity("250km/h", PV_U_SPEED, &v250, &err);
    CHECK("range-values-as-typed", S.var[0].values[1].num == v80 && S.var[0].values[18].num == v250,
          "%.17g %.17g", S.var[0].values[1].num, S.var[0].values[18].num);
    CHECK("product", P.ncases == 38 && P.ncombos == 38, "%zu cases", P.ncases);
    char *cmd;
    rc = pv_plan_subst(&P, 3, S.run[0].text, NULL, &cmd, &err); /* speed 80 km/h, site mezher2016 */
    char want[256], w[32], s[32];
    pv_fmt_exact(s, sizeof s, v80);
    pv_fmt_exact(w, sizeof w, 240 / v80);
    snprintf(want, sizeof want, "pvkernel speed=%s window=%s soil=mezher2016 n=10", s, w);
    CHECK("substitution", rc == 0 && !strcmp(cmd, want), "'%s' want '%s'", rc ? err.msg : cmd, want);
    free(cmd);
    char id0[17];
    snprintf(id0, sizeof id0, "%s", P.id[0]);
    rc = plan_text("axis speed = 70:250:10km/h\naxis site = crust,mezher2016\nset LW = 480\n"
                   "run pvkernel speed=${speed} window=${LW/speed} soil=${site} n=${2^3+sqrt(4)}\n"
                   "result r = echo 1\n", &err);
    CHECK("id-follows-what-it-computes", rc == 0 && strcmp(id0, P.id[0]) && strlen(id0) == 16, "%s %s", id0, P.id[0]);
    rc = plan_text("axis a = 1,2,3\naxis b = x,y,z\ncombine zip\nrun r ${a} ${b}\nresult r = echo 1\n", &err);
    CHECK("zip", rc == 0 && P.ncases == 3, "%s", err.msg);
}

/* The values of random axis j of the planned study, sample by sample. */
static double rv(size_t k, size_t j) { return P.rand[k * pv_study_nrandom(&S) + j]; }

static const char *RANDOM4 =
    "random a = normal 10 2\nrandom b = lognormal 5 20%%\nrandom c = uniform 1 3\n"
    "random d = normal 0 1 truncate -1 2\nsamples %d %s seed=7\nrun x ${a} ${b} ${c} ${d}\nresult r = echo 1\n";

static void test_sample_k_any_n(void)
{
    pv_err err;
    char text[512];
    double first[10][4];
    snprintf(text, sizeof text, RANDOM4, 10, "mc");
    int rc = plan_text(text, &err);
    for (size_t k = 0; k < 10 && !rc; k++)
        for (size_t j = 0; j < 4; j++)
            first[k][j] = rv(k, j);
    snprintf(text, sizeof text, RANDOM4, 1000, "mc");
    rc |= plan_text(text, &err);
    size_t differ = 0;
    for (size_t k = 0; k < 10 && !rc; k++)
        for (size_t j = 0; j < 4; j++)
            differ += first[k][j] != rv(k, j);
    CHECK("mc-sample-k-same-for-N-10-and-1000", rc == 0 && differ == 0, "%s; %zu values differ", err.msg, differ);
}

/* Moments of the truncated normal N(0, 1) on [lo, hi] by Simpson's rule on its density. */
static void truncated_moments(double lo, double hi, double *mean, double *var, double *m4)
{
    const int n = 20000;
    double h = (hi - lo) / n, s0 = 0, s1 = 0, s2 = 0, s4 = 0;
    for (int i = 0; i <= n; i++) {
        double x = lo + i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2), f = w * exp(-x * x / 2);
        s0 += f, s1 += f * x, s2 += f * x * x;
    }
    *mean = s1 / s0;
    *var = s2 / s0 - *mean * *mean;
    for (int i = 0; i <= n; i++) {
        double x = lo + i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2), d = x - *mean;
        s4 += w * exp(-x * x / 2) * d * d * d * d;
    }
    *m4 = s4 / s0;
}

static void test_moments(void)
{
    pv_err err;
    char text[512];
    const int n = 20000;
    snprintf(text, sizeof text, RANDOM4, n, "mc");
    if (plan_text(text, &err)) {
        CHECK("moments-plan", 0, "%s", err.msg);
        return;
    }
    double w = 1 + 0.04, ls = 5 * 0.2, tm, tv, t4;
    truncated_moments(-1, 2, &tm, &tv, &t4);
    const double mean[4] = {10, 5, 2, tm}, var[4] = {4, ls * ls, 4.0 / 12, tv};
    const double m4[4] = {3 * 16, (w * w * w * w + 2 * w * w * w + 3 * w * w - 3) * ls * ls * ls * ls, 16.0 / 80, t4};
    static const char *names[4] = {"normal", "lognormal", "uniform", "truncated-normal"};
    for (size_t j = 0; j < 4; j++) {
        double s = 0, v = 0;
        for (int k = 0; k < n; k++)
            s += rv((size_t)k, j);
        s /= n;
        for (int k = 0; k < n; k++)
            v += (rv((size_t)k, j) - s) * (rv((size_t)k, j) - s);
        v /= n - 1;
        double zm = (s - mean[j]) / sqrt(var[j] / n), zv = (v - var[j]) / sqrt((m4[j] - var[j] * var[j]) / n);
        char name[64];
        snprintf(name, sizeof name, "mean-within-sampling-error/%s", names[j]);
        CHECK(name, fabs(zm) < 4, "mean %.6g, want %.6g: %.2f standard errors", s, mean[j], zm);
        snprintf(name, sizeof name, "variance-within-sampling-error/%s", names[j]);
        CHECK(name, fabs(zv) < 4, "variance %.6g, want %.6g: %.2f standard errors", v, var[j], zv);
    }
    int inside = 1;
    for (int k = 0; k < n; k++)
        inside &= rv((size_t)k, 3) >= -1 && rv((size_t)k, 3) <= 2;
    CHECK("truncation-respected", inside, "a truncated sample outside [-1, 2]");
}

static void test_lhs(void)
{
    pv_err err;
    const size_t n = 64;
    char text[512];
    snprintf(text, sizeof text, "random a = uniform 0 1\nrandom b = uniform 0 1\nsamples %zu lhs\n"
             "run x ${a} ${b}\nresult r = echo 1\n", n);
    int rc = plan_text(text, &err), once = rc == 0;
    for (size_t j = 0; j < 2 && once; j++) {
        int hit[64] = {0};
        for (size_t k = 0; k < n; k++) {
            int s = (int)floor(rv(k, j) * (double)n);
            once &= s >= 0 && s < 64 && !hit[s]++;
        }
    }
    CHECK("lhs-each-stratum-once", once, "%s", rc ? err.msg : "a stratum hit twice");
    double first = rc ? NAN : rv(0, 0);
    snprintf(text, sizeof text, "random a = uniform 0 1\nrandom b = uniform 0 1\nsamples %zu lhs\n"
             "run x ${a} ${b}\nresult r = echo 1\n", n);
    rc |= plan_text(text, &err);
    CHECK("lhs-same-for-one-N", rc == 0 && rv(0, 0) == first, "%s", err.msg);
}

static void test_correlation(void)
{
    pv_err err;
    const int n = 20000;
    const double rho = 0.7;
    char text[512];
    snprintf(text, sizeof text, "random a = normal 150 30\nrandom b = normal 200 40\ncorrelate a b = %g\n"
             "samples %d\nrun x ${a} ${b}\nresult r = echo 1\n", rho, n);
    if (plan_text(text, &err)) {
        CHECK("correlation-plan", 0, "%s", err.msg);
        return;
    }
    double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0;
    for (int k = 0; k < n; k++)
        ma += rv((size_t)k, 0), mb += rv((size_t)k, 1);
    ma /= n, mb /= n;
    for (int k = 0; k < n; k++) {
        double x = rv((size_t)k, 0) - ma, y = rv((size_t)k, 1) - mb;
        saa += x * x, sbb += y * y, sab += x * y;
    }
    double r = sab / sqrt(saa * sbb), se = (1 - rho * rho) / sqrt((double)n);
    CHECK("correlation-within-sampling-error", fabs(r - rho) < 4 * se, "r = %.4f, want %.2f (se %.4f)", r, rho, se);
    CHECK("correlated-marginal-kept", fabs(ma - 150) < 4 * 30 / sqrt(n) && fabs(sqrt(saa / (n - 1)) - 30) < 1.5,
          "mean %.3f, sd %.3f", ma, sqrt(saa / (n - 1)));
}

/* The intervals' coverage: of 400 normal samples of 60, about 95 % of the
 * mean's and the 90th percentile's intervals hold the true value. */
static void test_stats(void)
{
    double x[101];
    for (int i = 0; i <= 100; i++)
        x[i] = 100 - i;
    pv_stats st;
    pv_stats_compute(x, 101, 0.95, 2, &st);
    CHECK("percentile-type7", st.pval == 95 && pv_percentile(x, 101, 0.5) == 50 && st.mean == 50, "%g", st.pval);
    size_t lo, hi;
    pv_percentile_ranks(1000, 0.95, &lo, &hi);
    CHECK("percentile-ranks", lo == 936 && hi == 965, "%zu %zu", lo, hi);
    int cover_mean = 0, cover_p = 0;
    const int reps = 400, n = 60;
    double q90 = pv_norm_quantile(0.9), y[60];
    for (int r = 0; r < reps; r++) {
        for (int i = 0; i < n; i++)
            y[i] = pv_norm_quantile(pv_counter_uniform(3, (uint64_t)r, (uint64_t)i));
        pv_stats_compute(y, (size_t)n, 0.9, 1, &st);
        cover_mean += st.mean_lo <= 0 && 0 <= st.mean_hi;
        cover_p += st.p_lo <= q90 && q90 <= st.p_hi;
    }
    double band = 3 * sqrt(0.95 * 0.05 / reps);
    CHECK("mean-interval-covers-95", fabs((double)cover_mean / reps - 0.95) < band, "%d of %d", cover_mean, reps);
    CHECK("percentile-interval-covers-95", (double)cover_p / reps > 0.95 - band, "%d of %d", cover_p, reps);
    CHECK("norm-quantile", fabs(pv_norm_quantile(0.975) - 1.959963984540054) < 1e-14 &&
          fabs(pv_norm_cdf(pv_norm_quantile(1e-10)) - 1e-10) < 1e-22, "%.17g", pv_norm_quantile(0.975));
}


/* The id holds the contents of the input files a command names, not where
 * the study is: the same study and files in two folders give one id, an
 * edited file another. */
static void test_input_files(void)
{
    char d1[] = "/tmp/pvt-study-XXXXXX", d2[] = "/tmp/pvt-study-XXXXXX";
    if (!mkdtemp(d1) || !mkdtemp(d2)) {
        CHECK("input-files-tmp", 0, "mkdtemp failed");
        return;
    }
    const char *text = "axis v = 1,2\nrun pvkernel par=${here}/k.par speed=${v}\nresult r = echo 1\n";
    char path[64], id[3][17];
    pv_err err;
    const char *dirs[3] = {d1, d2, d1}, *content[3] = {"nq=32\n", "nq=32\n", "nq=64\n"};
    int rc = 0;
    for (int i = 0; i < 3 && !rc; i++) {
        snprintf(path, sizeof path, "%s/k.par", dirs[i]);
        FILE *fp = fopen(path, "w");
        rc = !fp || fputs(content[i], fp) < 0 || fclose(fp);
        pv_plan_free(&P);
        pv_study_free(&S);
        rc = rc || pv_study_parse(text, "t.study", dirs[i], &S, &err) || pv_plan_make(&S, &P, &err);
        if (!rc)
            snprintf(id[i], sizeof id[i], "%s", P.id[0]);
    }
    CHECK("id-independent-of-folder", rc == 0 && !strcmp(id[0], id[1]), "%s %s", id[0], id[1]);
    CHECK("id-follows-input-file", rc == 0 && strcmp(id[0], id[2]), "%s %s", id[0], id[2]);
    for (int i = 0; i < 2; i++) {
        snprintf(path, sizeof path, "%s/k.par", dirs[i]);
        remove(path);
        remove(dirs[i]);
    }
}

int main(void)
{
    PVT_SUITE("study");
    test_errors();
    test_axes();
    test_input_files();
    test_sample_k_any_n();
    test_moments();
    test_lhs();
    test_correlation();
    test_stats();
    pv_plan_free(&P);
    pv_study_free(&S);
    PVT_END();
}
