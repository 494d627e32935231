/* pvstudy: plans a study file (docs/STUDIES.md) into cases, runs them on
 * this machine's cores (make -j), over ssh hosts (GNU parallel) or as a
 * Slurm job array, keeps what is complete, and collects the table, the
 * statistics of random axes and a picture. Every engine runs each case
 * through `pvstudy exec`, so the results are the same bytes everywhere. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "caserun.h"
#include "collect.h"
#include "engines.h"
#include "plan.h"
#include "studyfile.h"
#include "tool.h"

static const pv_param params[] = {
    {"out", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "the study's folder (default: NAME.out beside the study file)"},
    {"override", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "NAME=VALUES[;NAME=VALUES]: new values of axes and set parameters (speed=170,200km/h), passed to every case"},
    {"engine", PV_P_CHOICE, "local", PV_U_NONE, 1, 0, "local|parallel|slurm",
     "run: local (make -j on this machine), parallel (GNU parallel --sshlogin), slurm (a job array)"},
    {"jobs", PV_P_INT, "0", PV_U_NONE, 0, 4096, NULL, "cases at once, local and per ssh login (0: cores / the study's threads)"},
    {"cores", PV_P_INT, "0", PV_U_NONE, 0, 4096, NULL, "cores to fill (0: this machine's online processors)"},
    {"sshlogin", PV_P_STRING, ":", PV_U_NONE, 1, 0, NULL, "engine=parallel: GNU parallel's --sshlogin (':' this host; 'N/host,...')"},
    {"throttle", PV_P_INT, "0", PV_U_NONE, 0, 100000, NULL, "engine=slurm: array tasks running at once (sbatch --array=...%N; 0: no limit)"},
    {"chunk", PV_P_INT, "1", PV_U_NONE, 1, 1000000, NULL, "engine=slurm: cases per array task (small cases: fewer, longer tasks)"},
    {"mem", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "engine=slurm: memory per task (sbatch --mem, e.g. 2G)"},
    {"time", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "engine=slurm: time limit per task (sbatch --time, e.g. 1:00:00)"},
    {"partition", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "engine=slurm: the partition (sbatch --partition)"},
    {"sbatch", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "engine=slurm: more sbatch words for the array job (e.g. '--account=x')"},
    {"submit", PV_P_BOOL, "y", PV_U_NONE, 1, 0, NULL, "engine=slurm: n writes the job scripts and prints the sbatch commands"},
    {"case", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "exec: the case to run: its id, its number, or NUMBER:ID (as the engines call it)"},
    {"partial", PV_P_BOOL, "n", PV_U_NONE, 1, 0, NULL, "collect: tables of the complete cases, the missing ones named, where it refuses"},
    {"p", PV_P_DOUBLE, "0.95", PV_U_NONE, 0.5, 0.999, NULL, "collect: the percentile reported with its interval"},
    {"k", PV_P_DOUBLE, "1.645", PV_U_NONE, 0, 10, NULL, "collect: mean + k sigma"},
    {"plot", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "collect: a measure to draw (out/plot-MEASURE.png, gnuplot)"},
    {"x", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL, "collect: the axis to draw it against (default: the first axis of numbers)"},
};

static const pv_tool tool = {
    .name = "pvstudy",
    .purpose = "plan, run, resume and collect a study of many cases (docs/STUDIES.md)",
    .synopsis = "pvstudy plan|run|status|collect|exec STUDY [key=value ...]",
    .details =
        "plan: the cases, one a line (number, id, state, axes). run: runs the cases that are not\n"
        "complete, with engine=local|parallel|slurm; a case writes into OUT/cases/.tmp-ID/ and\n"
        "is renamed to OUT/cases/ID when its results are taken; a failed case moves to\n"
        "OUT/failed/ID with its log and the others go on. status: counts and the failed cases.\n"
        "collect: OUT/table.csv and OUT/table.pv (a stat frame); with random axes OUT/stats.csv and\n"
        "OUT/convergence.csv; plot= a picture. It refuses an incomplete study (naming the missing\n"
        "cases) unless partial=y, and a result that is not its case's. exec: one case (the engines\n"
        "call it). A case's id is a hash of its commands, generated files and input files.",
    .example = "pvstudy run sweep.study && pvstudy collect sweep.study plot=uz x=speed",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 2,
    .reads_frames = 0,
};

typedef struct {
    pv_args *a;
    pv_study study;
    pv_plan plan;
    char study_path[4096]; /* absolute */
    char out[4096];        /* absolute */
    char bindir[4096];     /* where this pvstudy is */
    char self[4096];
} session;

static const char *state_name(pv_case_state s)
{
    return s == PV_CASE_COMPLETE ? "complete" : s == PV_CASE_FAILED ? "failed" : s == PV_CASE_RUNNING ? "running"
                                                                                                      : "pending";
}

/* An absolute path: path itself, or the current folder's path before it. */
static void absolute(const char *path, char *buf, size_t len)
{
    char cwd[4096] = ".";
    if (path[0] != '/' && !getcwd(cwd, sizeof cwd))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "cannot read the current folder: %s", strerror(errno));
    if (snprintf(buf, len, "%s%s%s", path[0] == '/' ? "" : cwd, path[0] == '/' ? "" : "/", path) >= (int)len - 64)
        pv_tool_fail(&tool, PV_ERR_USAGE, "%.80s...: path too long", path);
    size_t n = strlen(buf);
    while (n > 1 && buf[n - 1] == '/')
        buf[--n] = 0;
}

static void find_self(session *S)
{
    ssize_t n = readlink("/proc/self/exe", S->self, sizeof S->self - 1);
    if (n <= 0)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "cannot find my own executable (/proc/self/exe): %s", strerror(errno));
    S->self[n] = 0;
    snprintf(S->bindir, sizeof S->bindir, "%s", S->self);
    *strrchr(S->bindir, '/') = 0;
}

static const char *open_session(session *S, int argc, char **argv)
{
    static const char *verbs[] = {"plan", "run", "status", "collect", "exec"};
    pv_err err = {0, ""};
    S->a = pv_tool_start(&tool, argc, argv);
    if (pv_args_nfiles(S->a) != 2)
        pv_tool_fail(&tool, PV_ERR_USAGE, "needs a verb (plan, run, status, collect, exec) and a study file; "
                     "pvstudy -h says more");
    const char *verb = pv_args_file(S->a, 0), *path = pv_args_file(S->a, 1);
    size_t v = 0;
    while (v < 5 && strcmp(verb, verbs[v]))
        v++;
    if (v == 5)
        pv_tool_fail(&tool, PV_ERR_USAGE, "'%s' is not a verb: plan, run, status, collect or exec", verb);
    find_self(S);
    const char *over = pv_get_string(S->a, "override");
    if (pv_study_read(path, &S->study, &err) || (over && pv_study_override(&S->study, over, "override=", &err)))
        pv_tool_die(&tool, &err);
    absolute(path, S->study_path, sizeof S->study_path);
    const char *which = pv_get_string(S->a, "case");
    int lazy = !strcmp(verb, "exec") && which && strchr(which, ':'); /* N:ID from an engine: one hash, not all */
    if ((lazy ? pv_plan_make_lazy : pv_plan_make)(&S->study, &S->plan, &err))
        pv_tool_die(&tool, &err);
    const char *out = pv_get_string(S->a, "out");
    char def[4200];
    snprintf(def, sizeof def, "%s/%s.out", S->study.here, S->study.name);
    absolute(out ? out : def, S->out, sizeof S->out);
    return verb;
}

static void close_session(session *S)
{
    pv_plan_free(&S->plan);
    pv_study_free(&S->study);
    pv_args_free(S->a);
}

/* plan: one line per case: number, id, state, the axes' values. */
static void print_plan(const session *S)
{
    const pv_study *s = &S->study;
    printf("# %s: %zu cases (%zu combinations x %zu samples), folder %s\n# number id state", s->name,
           S->plan.ncases, S->plan.ncombos, S->plan.nsamples, S->out);
    for (size_t i = 0; i < s->nvar; i++)
        if (s->var[i].kind != PV_VAR_SET)
            printf(" %s", s->var[i].name);
    printf("\n");
    for (size_t c = 0; c < S->plan.ncases; c++) {
        printf("%zu %s %s", c, S->plan.id[c], state_name(pv_case_state_of(&S->plan, c, S->out)));
        for (size_t i = 0; i < s->nvar; i++) {
            char buf[64];
            double num;
            if (s->var[i].kind != PV_VAR_SET)
                printf(" %s", pv_plan_value(&S->plan, c, i, &num, buf, sizeof buf));
        }
        printf("\n");
    }
}

/* The counts of each state; the failed cases named (at most 10) on stderr. */
static size_t report_states(const session *S, size_t *count)
{
    size_t shown = 0;
    memset(count, 0, 4 * sizeof *count);
    for (size_t c = 0; c < S->plan.ncases; c++) {
        pv_case_state st = pv_case_state_of(&S->plan, c, S->out);
        count[st]++;
        if (st == PV_CASE_FAILED && shown++ < 10)
            fprintf(stderr, "pvstudy: case %zu (%s) failed; its log: %s/failed/%s/log\n", c, S->plan.id[c], S->out,
                    S->plan.id[c]);
    }
    printf("%s: %zu cases: %zu complete, %zu failed, %zu running, %zu pending\n", S->study.name, S->plan.ncases,
           count[PV_CASE_COMPLETE], count[PV_CASE_FAILED], count[PV_CASE_RUNNING], count[PV_CASE_PENDING]);
    return count[PV_CASE_COMPLETE];
}

static void do_exec(session *S)
{
    pv_err err = {0, ""};
    const char *which = pv_get_string(S->a, "case");
    if (!which)
        pv_tool_fail(&tool, PV_ERR_USAGE, "exec needs case=ID or case=NUMBER");
    char *end;
    if (strchr(which, ':')) { /* N:ID, as the engines write it */
        unsigned long long n = strtoull(which, &end, 10);
        if (*end != ':' || end == which || n >= S->plan.ncases || pv_plan_case_hash(&S->plan, n, S->plan.id[n], &err))
            pv_tool_fail(&tool, PV_ERR_USAGE, "case=%s: no case %llu in %s%s%s", which, n, S->study.path,
                         err.msg[0] ? ": " : "", err.msg);
        if (strcmp(end + 1, S->plan.id[n]))
            pv_tool_fail(&tool, PV_ERR_USAGE, "case=%s: case %llu is now %s: the study or its input files changed "
                         "since the run was planned (run it again)", which, n, S->plan.id[n]);
    }
    long c = strchr(which, ':') ? (long)strtoull(which, NULL, 10) : pv_plan_find(&S->plan, which);
    unsigned long long k = strtoull(which, &end, 10);
    if (c < 0 && strlen(which) != PV_CASE_ID_LEN && !*end && *which && k < S->plan.ncases)
        c = (long)k;
    if (c < 0)
        pv_tool_fail(&tool, PV_ERR_USAGE, "case=%s: no such case in %s (pvstudy plan lists them; the study changed?)",
                     which, S->study.path);
    int skipped;
    if (pv_mkdir_p(S->out, &err) || pv_case_run(&S->plan, (size_t)c, S->out, S->bindir, &skipped, &err))
        pv_tool_die(&tool, &err);
}

static size_t jobs_for(const session *S)
{
    long jobs = pv_get_int(S->a, "jobs"), cores = pv_get_int(S->a, "cores");
    if (jobs > 0)
        return (size_t)jobs;
    if (cores <= 0)
        cores = sysconf(_SC_NPROCESSORS_ONLN);
    long j = (cores > 0 ? cores : 1) / S->study.threads;
    return j > 0 ? (size_t)j : 1;
}

/* The collect job's words: the collect parameters given to run. */
static void collect_words(const session *S, char *buf, size_t len)
{
    static const char *keys[] = {"partial", "p", "k", "plot", "x"};
    size_t n = 0;
    buf[0] = 0;
    for (size_t i = 0; i < 5; i++)
        if (pv_is_set(S->a, keys[i]) && n < len) {
            const char *v = pv_get_string(S->a, keys[i]);
            char num[32];
            if (!v) {
                pv_fmt_exact(num, sizeof num, pv_get_double(S->a, keys[i]));
                v = !strcmp(keys[i], "partial") ? (pv_get_bool(S->a, keys[i]) ? "y" : "n") : num;
            }
            n += (size_t)snprintf(buf + n, len - n, "%s%s=%s", n ? " " : "", keys[i], v);
        }
}

static void do_run(session *S)
{
    pv_err err = {0, ""};
    char collect[1024], msg[1024];
    collect_words(S, collect, sizeof collect);
    pv_engine_opts o = {S->self, S->study_path, S->out, jobs_for(S), pv_get_string(S->a, "sshlogin"),
                        (size_t)pv_get_int(S->a, "throttle"), (size_t)pv_get_int(S->a, "chunk"),
                        pv_get_string(S->a, "mem"), pv_get_string(S->a, "time"), pv_get_string(S->a, "partition"),
                        pv_get_string(S->a, "sbatch"), pv_get_bool(S->a, "submit"), collect, S->study.threads,
                        pv_get_string(S->a, "override")};
    if (!o.mem) o.mem = "";
    if (!o.time) o.time = "";
    if (!o.partition) o.partition = "";
    if (!o.sbatch_args) o.sbatch_args = "";
    if (pv_mkdir_p(S->out, &err))
        pv_tool_die(&tool, &err);
    int engine = pv_get_choice(S->a, "engine"), status = 0;
    if (engine == 2) {
        if (pv_engine_slurm(&S->plan, &o, msg, sizeof msg, &err))
            pv_tool_die(&tool, &err);
        printf("%s\n", msg);
        return;
    }
    if ((engine == 0 ? pv_engine_local(&S->plan, &o, &status, &err) : pv_engine_parallel(&S->plan, &o, &status, &err)))
        pv_tool_die(&tool, &err);
    size_t count[4];
    if (report_states(S, count) != S->plan.ncases)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "%zu of %zu cases are not complete; a rerun runs only those",
                     S->plan.ncases - count[PV_CASE_COMPLETE], S->plan.ncases);
}

/* Names the missing cases (at most 8) into buf. */
static void missing_list(const session *S, const pv_results *r, char *buf, size_t len)
{
    size_t n = 0, shown = 0;
    buf[0] = 0;
    for (size_t c = 0; c < S->plan.ncases; c++)
        if (!r->present[c] && shown++ < 8 && n < len)
            n += (size_t)snprintf(buf + n, len - n, "%s%zu (%s)", shown > 1 ? ", " : "", c, S->plan.id[c]);
    if (shown > 8 && n < len)
        snprintf(buf + n, len - n, " and %zu more", shown - 8);
}

/* table.pv: a stat frame, quantity (the numeric axes, the random axes, the
 * measures) x case (the present cases' ids). */
static void write_frame(const session *S, const pv_results *r, const char *path)
{
    const pv_study *s = &S->study;
    pv_err err = {0, ""};
    const char *names[PV_STUDY_VARS_MAX + 256];
    char mbuf[256][PV_STUDY_NAME_MAX];
    size_t nq = 0, col[PV_STUDY_VARS_MAX];
    for (size_t i = 0; i < s->nvar; i++) {
        int numeric = s->var[i].kind == PV_VAR_RANDOM;
        for (size_t j = 0; s->var[i].kind == PV_VAR_AXIS && j < s->var[i].nvalues; j++)
            numeric = j == 0 ? !isnan(s->var[i].values[j].num) : numeric && !isnan(s->var[i].values[j].num);
        if (numeric)
            col[nq] = i, names[nq++] = s->var[i].name;
    }
    size_t nv = nq;
    for (size_t m = 0; m < r->nmeasures && m < 256; m++)
        names[nq++] = pv_study_measure(s, m, mbuf[m], sizeof mbuf[m]);
    const char **ids = pv_tool_alloc(&tool, r->npresent + 1, sizeof *ids);
    pv_frame f;
    if (pv_frame_init(&f, PV_KIND_STAT, PV_F64, (uint64_t)nq * (r->npresent ? r->npresent : 1), &err))
        pv_tool_die(&tool, &err);
    double *d = f.data;
    for (size_t c = 0, row = 0; c < S->plan.ncases; c++) {
        if (!r->present[c])
            continue;
        ids[row] = S->plan.id[c];
        char buf[64];
        for (size_t q = 0; q < nv; q++)
            pv_plan_value(&S->plan, c, col[q], &d[row * nq + q], buf, sizeof buf);
        for (size_t m = 0; m < nq - nv; m++)
            d[row * nq + nv + m] = r->value[c * r->nmeasures + m];
        row++;
    }
    pv_frame_set_axis_labels(&f, 1, "quantity", nq, names);
    pv_frame_set_axis_labels(&f, 2, "case", r->npresent, ids);
    pv_meta_set(&f.meta, "stat.measure", "study");
    pv_meta_set(&f.meta, "study.name", "%s", s->name);
    pv_meta_set(&f.meta, "study.cases", "%zu", S->plan.ncases);
    pv_tool_history(&tool, &f);
    FILE *fp = fopen(path, "wb");
    pv_writer *w = fp ? pv_writer_new(fp, path, 6) : NULL;
    if (!w || pv_write(w, &f, &err) || pv_writer_close(w, &err) || fclose(fp))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "cannot write %s%s%s", path, err.msg[0] ? ": " : "", err.msg);
    pv_frame_free(&f);
    free(ids);
}

static void do_collect(session *S)
{
    pv_err err = {0, ""};
    pv_results r;
    char path[4300], conv[4300], missing[2048];
    if (pv_results_read(&S->plan, S->out, &r, &err))
        pv_tool_die(&tool, &err);
    missing_list(S, &r, missing, sizeof missing);
    if (r.npresent < r.ncases && !pv_get_bool(S->a, "partial"))
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "%s is incomplete: %zu of %zu cases missing: %s (pvstudy run completes "
                     "it; partial=y collects what is there)", S->study.name, r.ncases - r.npresent, r.ncases, missing);
    if (r.npresent < r.ncases)
        fprintf(stderr, "pvstudy: partial: %zu of %zu cases; missing: %s\n", r.npresent, r.ncases, missing);
    if (!r.npresent)
        pv_tool_fail(&tool, PV_ERR_RUNTIME, "%s: no case is complete: nothing to collect", S->study.name);
    snprintf(path, sizeof path, "%s/table.csv", S->out);
    if (pv_results_table(&S->plan, &r, path, &err))
        pv_tool_die(&tool, &err);
    printf("%s (%zu cases)\n", path, r.npresent);
    snprintf(path, sizeof path, "%s/table.pv", S->out);
    write_frame(S, &r, path);
    printf("%s\n", path);
    snprintf(path, sizeof path, "%s/extremes.csv", S->out);
    if (pv_results_extremes(&S->plan, &r, path, &err))
        pv_tool_die(&tool, &err);
    printf("%s\n", path);
    double p = pv_get_double(S->a, "p");
    if (S->study.nsamples) {
        snprintf(path, sizeof path, "%s/stats.csv", S->out);
        snprintf(conv, sizeof conv, "%s/convergence.csv", S->out);
        if (pv_results_stats(&S->plan, &r, p, pv_get_double(S->a, "k"), path, conv, &err))
            pv_tool_die(&tool, &err);
        printf("%s\n%s\n", path, conv);
    }
    const char *plot = pv_get_string(S->a, "plot");
    if (plot) {
        if (pv_results_plot(&S->plan, &r, plot, pv_get_string(S->a, "x"), p, S->out, &err))
            pv_tool_die(&tool, &err);
        printf("%s/plot-%s.png\n", S->out, plot);
    }
    pv_results_free(&r);
}

int main(int argc, char **argv)
{
    session S;
    memset(&S, 0, sizeof S);
    const char *verb = open_session(&S, argc, argv);
    if (!strcmp(verb, "plan"))
        print_plan(&S);
    else if (!strcmp(verb, "exec"))
        do_exec(&S);
    else if (!strcmp(verb, "run"))
        do_run(&S);
    else if (!strcmp(verb, "collect"))
        do_collect(&S);
    else {
        size_t count[4];
        report_states(&S, count);
    }
    close_session(&S);
    pv_tool_finish(&tool);
}
