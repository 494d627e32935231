/* One case: its folder, its script, its run, its results (caserun.h). */
#include "caserun.h"

#include <dirent.h>
#include <errno.h>
#include <ftw.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include "axisvalues.h"
#include "textfile.h"

static int rm_one(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)ftw;
    return flag == FTW_DP ? rmdir(path) : unlink(path);
}

int pv_rm_rf(const char *path)
{
    struct stat st;
    if (lstat(path, &st))
        return errno == ENOENT ? 0 : -1;
    return nftw(path, rm_one, 16, FTW_DEPTH | FTW_PHYS);
}

int pv_mkdir_p(const char *path, pv_err *err)
{
    char buf[4096];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
        return pv_fail(err, PV_ERR_USAGE, "%.100s...: path too long", path);
    for (char *p = buf + 1;; p++) {
        if (*p == '/' || !*p) {
            char c = *p;
            *p = 0;
            if (mkdir(buf, 0777) && errno != EEXIST)
                return pv_fail(err, PV_ERR_RUNTIME, "cannot make folder %s: %s", buf, strerror(errno));
            if (!(*p = c))
                return 0;
        }
    }
}

int pv_write_file(const char *path, const char *text, pv_err *err)
{
    char tmp[4200]; /* this process's own: two runs of one study never write one temporary */
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    FILE *fp = fopen(tmp, "w");
    if (!fp)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s: %s", tmp, strerror(errno));
    int bad = fputs(text, fp) < 0;
    bad |= fclose(fp) != 0;
    if (bad || rename(tmp, path)) {
        int e = errno;
        unlink(tmp);
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s: %s", path, strerror(e));
    }
    return 0;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* A case runs in cases/.tmp-ID/HOST-PID/. A folder there left by a process
 * of this host that is gone (killed) is removed, so that the case runs
 * again; others are left (another host's run may be alive). */
static void remove_stale(const char *cases, const char *id)
{
    char host[256] = "", dir[4300];
    gethostname(host, sizeof host - 1);
    snprintf(dir, sizeof dir, "%s/.tmp-%s", cases, id);
    DIR *d = opendir(dir);
    if (!d)
        return;
    size_t hl = strlen(host);
    for (struct dirent *e; (e = readdir(d));) {
        const char *n = e->d_name;
        if (strncmp(n, host, hl) || n[hl] != '-')
            continue;
        long pid = strtol(n + hl + 1, NULL, 10);
        if (pid > 0 && kill((pid_t)pid, 0) && errno == ESRCH) {
            char path[8192];
            snprintf(path, sizeof path, "%s/%s", dir, n);
            pv_rm_rf(path);
        }
    }
    closedir(d);
}

/* The case's state: three stats, whatever the number of cases. */
pv_case_state pv_case_state_of(const pv_plan *p, size_t c, const char *out)
{
    char path[8192];
    snprintf(path, sizeof path, "%s/cases/%s/result.txt", out, p->id[c]);
    if (exists(path))
        return PV_CASE_COMPLETE;
    snprintf(path, sizeof path, "%s/failed/%s", out, p->id[c]);
    if (exists(path))
        return PV_CASE_FAILED;
    snprintf(path, sizeof path, "%s/cases/.tmp-%s", out, p->id[c]);
    DIR *d = opendir(path);
    pv_case_state st = PV_CASE_PENDING;
    for (struct dirent *e; d && (e = readdir(d));)
        if (e->d_name[0] != '.')
            st = PV_CASE_RUNNING;
    if (d)
        closedir(d);
    return st;
}

#include <stdarg.h>

typedef struct {
    char *b;
    size_t n;
    int failed;
} text;

static void tadd(text *t, const char *fmt, ...)
{
    va_list ap, ap2;
    va_start(ap, fmt);
    va_copy(ap2, ap);
    int k = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *nb = k < 0 || t->failed ? NULL : realloc(t->b, t->n + (size_t)k + 1);
    if (!nb) {
        t->failed = 1;
        va_end(ap2);
        return;
    }
    t->b = nb;
    vsnprintf(t->b + t->n, (size_t)k + 1, fmt, ap2);
    t->n += (size_t)k;
    va_end(ap2);
}

/* case.sh: the run lines, each result line's output into .result-N, the
 * discarded files removed; bash -e with pipefail, so any failing command
 * fails the case. case.txt: what the case is, for people. */
static int write_script(const pv_plan *p, size_t c, const char *dir, pv_err *err)
{
    const pv_study *s = p->s;
    text t = {0}, info = {0};
    tadd(&t, "# pvstudy: case %s (number %zu) of %s\nset -eo pipefail\n", p->id[c], c, s->path);
    tadd(&info, "case.id %s\nstudy %s\nnumber %zu\n", p->id[c], s->name, c);
    int rc = 0;
    for (size_t i = 0; i < s->nvar && !rc; i++) {
        char buf[64];
        double num;
        if (s->var[i].kind != PV_VAR_SET)
            tadd(&info, "%s %s\n", s->var[i].name, pv_plan_value(p, c, i, &num, buf, sizeof buf));
    }
    for (size_t i = 0; i < s->nrun + s->nresult && !rc; i++) {
        const pv_study_line *l = i < s->nrun ? &s->run[i] : &s->result[i - s->nrun];
        char *cmd;
        if ((rc = pv_plan_subst(p, c, l->text, NULL, &cmd, err)))
            break;
        if (i < s->nrun)
            tadd(&t, "%s\n", cmd);
        else
            tadd(&t, "( %s\n) > .result-%zu\n", cmd, i - s->nrun);
        free(cmd);
    }
    if (s->discard)
        tadd(&t, "rm -f -- %s\n", s->discard);
    char path[8192];
    if (!rc && (t.failed || info.failed))
        rc = pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    snprintf(path, sizeof path, "%s/case.sh", dir);
    if (!rc)
        rc = pv_write_file(path, t.b, err);
    snprintf(path, sizeof path, "%s/case.txt", dir);
    if (!rc)
        rc = pv_write_file(path, info.b, err);
    free(t.b);
    free(info.b);
    return rc;
}

static int write_generated(const pv_plan *p, size_t c, const char *dir, pv_err *err)
{
    for (size_t i = 0; i < p->s->nfile; i++) {
        char *body, path[8192];
        if (pv_plan_subst(p, c, p->tmpl[i], NULL, &body, err))
            return -1;
        snprintf(path, sizeof path, "%s/%s", dir, p->s->file[i].names);
        int rc = pv_write_file(path, body, err);
        free(body);
        if (rc)
            return -1;
    }
    return 0;
}

/* bash case.sh in dir, its output into dir/log; the exit status or -signal. */
static int run_script(const char *dir, const char *bindir, pv_err *err)
{
    pid_t pid = fork();
    if (pid < 0)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot start a case: %s", strerror(errno));
    if (pid == 0) {
        char path[8192];
        const char *old = getenv("PATH");
        snprintf(path, sizeof path, "%s%s%s", bindir ? bindir : "", bindir ? ":" : "", old ? old : "/usr/bin:/bin");
        setenv("PATH", path, 1);
        setenv("OPENBLAS_NUM_THREADS", "1", 1);
        setenv("OMP_NUM_THREADS", "1", 1);
        int fd = chdir(dir) ? -1 : open("log", O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fd < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0)
            _exit(126);
        int devnull = open("/dev/null", O_RDONLY);
        if (devnull >= 0)
            dup2(devnull, 0);
        execl("/bin/bash", "bash", "case.sh", (char *)NULL);
        _exit(127);
    }
    int st;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR)
            return pv_fail(err, PV_ERR_RUNTIME, "cannot wait for a case: %s", strerror(errno));
    return WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
}

/* Each result line's output: one finite number per name, as printed. */
static int take_results(const pv_plan *p, size_t c, const char *dir, pv_err *err)
{
    const pv_study *s = p->s;
    text t = {0};
    tadd(&t, "case.id %s\n", p->id[c]);
    int rc = 0;
    for (size_t i = 0; i < s->nresult && !rc; i++) {
        char path[8192], *body, *save;
        snprintf(path, sizeof path, "%s/.result-%zu", dir, i);
        if ((rc = pv_text_file_read(path, "a result's output", &body, err)))
            break;
        size_t k = 0, want = pv_word_count(s->result[i].names);
        for (char *w = strtok_r(body, " \t\n", &save); w && !rc; w = strtok_r(NULL, " \t\n", &save), k++) {
            char *end, name[PV_STUDY_NAME_MAX];
            double x = strtod(w, &end);
            if (k >= want || *end || end == w || !isfinite(x))
                rc = pv_fail(err, PV_ERR_RUNTIME, "%s:%d: result %s printed '%.40s'%s", s->path, s->result[i].line,
                             s->result[i].names, w, k >= want ? ", more words than names" : ", not a finite number");
            else
                tadd(&t, "%s %s\n", pv_word_at(s->result[i].names, k, name, sizeof name), w);
        }
        if (!rc && k < want)
            rc = pv_fail(err, PV_ERR_RUNTIME, "%s:%d: result %s printed %zu numbers for %zu names", s->path,
                         s->result[i].line, s->result[i].names, k, want);
        free(body);
        unlink(path);
    }
    char path[8192];
    snprintf(path, sizeof path, "%s/result.txt", dir);
    if (!rc)
        rc = t.failed ? pv_fail(err, PV_ERR_RUNTIME, "out of memory") : pv_write_file(path, t.b, err);
    free(t.b);
    return rc;
}

/* "exit status N: LAST LOG LINE" (or the signal) */
static void last_log_line(const char *dir, int st, char *msg, size_t len)
{
    char path[8192], line[512] = "", last[512] = "";
    snprintf(path, sizeof path, "%s/log", dir);
    FILE *fp = fopen(path, "r");
    while (fp && fgets(line, sizeof line, fp))
        if (line[0] != '\n')
            memcpy(last, line, sizeof last);
    if (fp)
        fclose(fp);
    last[strcspn(last, "\n")] = 0;
    snprintf(msg, len, st > 0 ? "exit status %d%s%.300s" : "killed by signal %d%s%.300s", st > 0 ? st : -st,
             last[0] ? ": " : "", last);
}

/* The failed case's folder, with its log, to out/failed/ID (the previous
 * failure's replaced). */
static void keep_failure(const char *out, const char *id, const char *tmp, char *where, size_t len)
{
    char failed[8192];
    snprintf(failed, sizeof failed, "%s/failed", out);
    mkdir(failed, 0777);
    snprintf(where, len, "%s/failed/%s", out, id);
    pv_rm_rf(where);
    if (rename(tmp, where))
        snprintf(where, len, "%s", tmp);
}

/* A folder cases/ID without its result.txt (deleted, a copy cut short) is
 * not a complete case but would block the rename of every rerun: it is
 * moved into the case's temporary folder and removed, and the new result
 * takes its place. */
static int rename_over_incomplete(const pv_plan *p, size_t c, const char *out, const char *tmp, const char *done)
{
    if (!rename(tmp, done))
        return 0;
    int e = errno;
    if ((e != ENOTEMPTY && e != EEXIST) || pv_case_state_of(p, c, out) == PV_CASE_COMPLETE) {
        errno = e;
        return -1;
    }
    char aside[8300];
    snprintf(aside, sizeof aside, "%s.incomplete", tmp);
    if (rename(done, aside) && errno != ENOENT) {
        errno = e;
        return -1;
    }
    pv_rm_rf(aside);
    return rename(tmp, done);
}

int pv_case_run(const pv_plan *p, size_t c, const char *out, const char *bindir, int *skipped, pv_err *err)
{
    char cases[4200], done[4300], lock[4300], tmp[4600], host[256] = "";
    *skipped = 0;
    snprintf(cases, sizeof cases, "%s/cases", out);
    snprintf(done, sizeof done, "%s/%s", cases, p->id[c]);
    if (pv_case_state_of(p, c, out) == PV_CASE_COMPLETE) {
        *skipped = 1;
        return 0;
    }
    if (pv_mkdir_p(cases, err))
        return -1;
    remove_stale(cases, p->id[c]);
    gethostname(host, sizeof host - 1);
    snprintf(lock, sizeof lock, "%s/.tmp-%s", cases, p->id[c]);
    snprintf(tmp, sizeof tmp, "%s/%s-%ld", lock, host, (long)getpid());
    pv_rm_rf(tmp);
    if ((mkdir(lock, 0777) && errno != EEXIST) || mkdir(tmp, 0777))
        return pv_fail(err, PV_ERR_RUNTIME, "cannot make folder %s: %s", tmp, strerror(errno));
    int st = 0;
    pv_err why = {0, ""};
    int rc = write_generated(p, c, tmp, &why) || write_script(p, c, tmp, &why);
    if (!rc && (st = run_script(tmp, bindir, &why)) != 0) {
        rc = -1;
        if (!why.msg[0])
            last_log_line(tmp, st, why.msg, sizeof why.msg);
    }
    if (!rc)
        rc = take_results(p, c, tmp, &why);
    if (rc) {
        char where[8300];
        keep_failure(out, p->id[c], tmp, where, sizeof where);
        rmdir(lock);
        return pv_fail(err, PV_ERR_RUNTIME, "case %s (number %zu) failed: %s; its log: %s/log", p->id[c], c,
                       why.msg, where);
    }
    int renamed = rename_over_incomplete(p, c, out, tmp, done), e = errno;
    if (renamed)
        pv_rm_rf(tmp);
    rmdir(lock); /* when no other run of the case is in it */
    if (renamed) {
        if (pv_case_state_of(p, c, out) == PV_CASE_COMPLETE) { /* another run finished it first */
            *skipped = 1;
            return 0;
        }
        return pv_fail(err, PV_ERR_RUNTIME, "cannot rename %s to %s: %s", tmp, done, strerror(e));
    }
    snprintf(tmp, sizeof tmp, "%s/failed/%s", out, p->id[c]);
    pv_rm_rf(tmp);
    snprintf(tmp, sizeof tmp, "%s/failed", out);
    rmdir(tmp); /* when it was the last failure */
    return 0;
}
