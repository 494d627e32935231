/* make, GNU parallel and Slurm as the study's engines (engines.h). */
#include "engines.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "caserun.h"

int pv_spawn(char *const argv[], char *capture, size_t len, pv_err *err)
{
    int fd[2] = {-1, -1};
    if (capture && pipe(fd))
        return pv_fail(err, PV_ERR_RUNTIME, "cannot make a pipe: %s", strerror(errno));
    pid_t pid = fork();
    if (pid < 0)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot start %s: %s", argv[0], strerror(errno));
    if (pid == 0) {
        if (capture && (dup2(fd[1], 1) < 0 || close(fd[0]) || close(fd[1])))
            _exit(126);
        execvp(argv[0], argv);
        _exit(127);
    }
    size_t n = 0;
    if (capture) {
        close(fd[1]);
        for (ssize_t k; (k = read(fd[0], capture + n, len - 1 - n)) != 0;) {
            if (k < 0 && errno == EINTR)
                continue;
            if (k < 0 || (n += (size_t)k) >= len - 1)
                break;
        }
        capture[n] = 0;
        close(fd[0]);
    }
    int st;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR)
            return pv_fail(err, PV_ERR_RUNTIME, "cannot wait for %s: %s", argv[0], strerror(errno));
    if (WIFEXITED(st) && WEXITSTATUS(st) == 127)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot run %s (is it installed?)", argv[0]);
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/* Appends printf output to a malloc'd string; NULL stays NULL on failure. */
static char *cat(char *s, const char *fmt, const char *a, const char *b)
{
    if (!s)
        return NULL;
    size_t n = strlen(s), k = strlen(fmt) + strlen(a) + strlen(b) + 1;
    char *ns = realloc(s, n + k);
    if (!ns) {
        free(s);
        return NULL;
    }
    snprintf(ns + n, k, fmt, a, b);
    return ns;
}

int pv_engine_pending(const pv_plan *p, const char *out, size_t *n, pv_err *err)
{
    char *list = calloc(1, 1), path[4200];
    *n = 0;
    for (size_t c = 0; c < p->ncases; c++)
        if (pv_case_state_of(p, c, out) != PV_CASE_COMPLETE) {
            char num[32];
            snprintf(num, sizeof num, "%zu:", c);
            list = cat(list, "%s%s\n", num, p->id[c]);
            ++*n;
        }
    if (!list)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    snprintf(path, sizeof path, "%s/pending.txt", out);
    int rc = pv_write_file(path, list, err);
    free(list);
    return rc;
}

/* A word for a shell or a make recipe: single-quoted. */
static char *quoted(const char *s, char *buf, size_t len)
{
    size_t n = 0;
    buf[n++] = '\'';
    for (; *s && n + 6 < len; s++) {
        if (*s == '\'') {
            memcpy(buf + n, "'\\''", 4);
            n += 4;
        } else {
            buf[n++] = *s;
        }
    }
    buf[n++] = '\'';
    buf[n] = 0;
    return buf;
}

/* "'pvstudy' exec 'study' out='out'": the start of every case's command. */
static void exec_prefix(const pv_engine_opts *o, char *buf, size_t len)
{
    char a[4200], b[4200], c[4200], d[4200] = "";
    if (o->override)
        quoted(o->override, d, sizeof d);
    snprintf(buf, len, "%s exec %s out=%s%s%s", quoted(o->pvstudy, a, sizeof a), quoted(o->study, b, sizeof b),
             quoted(o->out, c, sizeof c), *d ? " override=" : "", d);
}

static void unset_make_env(void)
{
    unsetenv("MAKEFLAGS");
    unsetenv("MFLAGS");
    unsetenv("MAKELEVEL");
}

int pv_engine_local(const pv_plan *p, const pv_engine_opts *o, int *status, pv_err *err)
{
    char prefix[13000], path[4200], jobs[32];
    exec_prefix(o, prefix, sizeof prefix);
    if (strchr(prefix, '$'))
        return pv_fail(err, PV_ERR_USAGE, "a '$' in the study's or pvstudy's path: make would expand it");
    char *mk = cat(calloc(1, 1), "# pvstudy run: the pending cases of %s, one target each (make -j)\nall:", o->study, "");
    for (size_t c = 0; c < p->ncases; c++)
        if (pv_case_state_of(p, c, o->out) != PV_CASE_COMPLETE)
            mk = cat(mk, " c-%s%s", p->id[c], "");
    mk = cat(mk, "\n.PHONY: all\n", "", "");
    for (size_t c = 0; c < p->ncases; c++)
        if (pv_case_state_of(p, c, o->out) != PV_CASE_COMPLETE) {
            mk = cat(mk, "c-%s:\n\t@%s", p->id[c], prefix);
            char num[32];
            snprintf(num, sizeof num, "%zu", c);
            mk = cat(mk, " case=%s:", num, "");
            mk = cat(mk, "%s || true\n.PHONY: c-%s\n", p->id[c], p->id[c]); /* the case says why; the others go on */
        }
    if (!mk)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    snprintf(path, sizeof path, "%s/run.mk", o->out);
    int rc = pv_write_file(path, mk, err);
    free(mk);
    if (rc)
        return -1;
    snprintf(jobs, sizeof jobs, "-j%zu", o->jobs);
    char *argv[] = {"make", "--no-print-directory", "-s", jobs, "-f", path, NULL};
    unset_make_env();
    return (*status = pv_spawn(argv, NULL, 0, err)) < 0 ? -1 : 0;
}

int pv_engine_parallel(const pv_plan *p, const pv_engine_opts *o, int *status, pv_err *err)
{
    char prefix[13000], cmd[13100], list[4200], jobs[32];
    size_t n;
    if (pv_engine_pending(p, o->out, &n, err))
        return -1;
    if (!n)
        return *status = 0;
    exec_prefix(o, prefix, sizeof prefix);
    snprintf(cmd, sizeof cmd, "%s case={}", prefix);
    snprintf(list, sizeof list, "%s/pending.txt", o->out);
    snprintf(jobs, sizeof jobs, "%zu", o->jobs);
    char *argv[] = {"parallel", "--will-cite", "--halt", "never", "-j", jobs, "--sshlogin", (char *)o->sshlogin,
                    cmd, "::::", list, NULL};
    return (*status = pv_spawn(argv, NULL, 0, err)) < 0 ? -1 : 0;
}

#include <time.h>

/* The two job scripts of one submission, stamped so that a resubmission
 * never rewrites the list that running tasks read. */
static int write_slurm_scripts(const pv_plan *p, const pv_engine_opts *o, const char *list, const char *array,
                               const char *collect, pv_err *err)
{
    char q1[4200], q2[4200], q3[4200], prefix[13000], head[9000];
    exec_prefix(o, prefix, sizeof prefix);
    snprintf(head, sizeof head, "#!/bin/bash\n#SBATCH --job-name=pvstudy-%s\n#SBATCH --requeue\n", p->s->name);
    char t[32];
    snprintf(t, sizeof t, "%d", o->threads);
    char *a = cat(calloc(1, 1), "%s#SBATCH --cpus-per-task=%s\n", head, t);
    a = cat(a, "#SBATCH --output=%s/slurm/task-%%A_%%a.out\n", o->out, "");
    a = cat(a, "# pvstudy: one array task runs the cases of its lines of %s%s\n", list, "");
    snprintf(t, sizeof t, "%zu", o->chunk);
    a = cat(a, "first=$((SLURM_ARRAY_TASK_ID * %s + 1))\nlast=$((first + %s - 1))\nst=0\n", t, t);
    a = cat(a, "for id in $(sed -n \"${first},${last}p\" %s); do\n    %s", quoted(list, q1, sizeof q1), prefix);
    a = cat(a, " case=\"$id\" || st=1\ndone\nexit $st\n%s%s", "", "");
    char *c = cat(calloc(1, 1), "%s#SBATCH --output=%s/slurm/collect-%%j.out\n", head, o->out);
    c = cat(c, "# pvstudy: the study's tables once every array task has succeeded (afterok)\nexec %s collect %s",
            quoted(o->pvstudy, q1, sizeof q1), quoted(o->study, q2, sizeof q2));
    c = cat(c, " out=%s %s", quoted(o->out, q3, sizeof q3), o->collect_args ? o->collect_args : "");
    c = cat(c, "%s%s\n", o->override ? " override=" : "", o->override ? quoted(o->override, q3, sizeof q3) : "");
    int rc = !a || !c ? pv_fail(err, PV_ERR_RUNTIME, "out of memory") : 0;
    if (!rc)
        rc = pv_write_file(array, a, err);
    if (!rc)
        rc = pv_write_file(collect, c, err);
    free(a);
    free(c);
    return rc;
}

/* sbatch --parsable ARGS... SCRIPT: the job id into id. */
static int sbatch(char **argv, size_t n, char *id, size_t len, pv_err *err)
{
    argv[n] = NULL;
    int st = pv_spawn(argv, id, len, err);
    if (st < 0)
        return -1;
    id[strcspn(id, ";\n")] = 0;
    if (st != 0 || !*id)
        return pv_fail(err, PV_ERR_RUNTIME, "sbatch failed (status %d)", st);
    return 0;
}

/* The sbatch words of the per-task options. */
static size_t task_options(const pv_engine_opts *o, char **argv, size_t n, char *buf, size_t len)
{
    if (*o->mem)
        snprintf(buf, len / 3, "--mem=%s", o->mem), argv[n++] = buf;
    if (*o->time)
        snprintf(buf + len / 3, len / 3, "--time=%s", o->time), argv[n++] = buf + len / 3;
    if (*o->partition)
        snprintf(buf + 2 * len / 3, len / 3, "--partition=%s", o->partition), argv[n++] = buf + 2 * len / 3;
    return n;
}

int pv_engine_slurm(const pv_plan *p, const pv_engine_opts *o, char *msg, size_t len, pv_err *err)
{
    size_t n;
    char dir[4200], list[4300], array[4300], collect[4300], src[4300];
    snprintf(dir, sizeof dir, "%s/slurm", o->out);
    if (pv_mkdir_p(dir, err) || pv_engine_pending(p, o->out, &n, err))
        return -1;
    long stamp = (long)time(NULL);
    snprintf(src, sizeof src, "%s/pending.txt", o->out);
    snprintf(list, sizeof list, "%s/cases-%ld-%ld.txt", dir, stamp, (long)getpid());
    snprintf(array, sizeof array, "%s/array-%ld-%ld.sh", dir, stamp, (long)getpid());
    snprintf(collect, sizeof collect, "%s/collect-%ld-%ld.sh", dir, stamp, (long)getpid());
    if (rename(src, list))
        return pv_fail(err, PV_ERR_RUNTIME, "cannot rename %s: %s", src, strerror(errno));
    if (write_slurm_scripts(p, o, list, array, collect, err))
        return -1;
    size_t tasks = (n + o->chunk - 1) / o->chunk;
    char range[64], opt[3000], words[1024], aid[256], cid[256], dep[300];
    snprintf(range, sizeof range, tasks ? "--array=0-%zu" : "--array=0", tasks ? tasks - 1 : 0);
    if (o->throttle)
        snprintf(range + strlen(range), sizeof range - strlen(range), "%%%zu", o->throttle);
    char *argv[64] = {"sbatch", "--parsable", range};
    size_t k = task_options(o, argv, 3, opt, sizeof opt);
    snprintf(words, sizeof words, "%s", o->sbatch_args);
    for (char *w = strtok(words, " \t"); w && k < 60; w = strtok(NULL, " \t"))
        argv[k++] = w;
    if (!o->submit) {
        snprintf(msg, len, "%zu pending cases in %zu tasks; to submit: sbatch --parsable %s%s%s %s, then "
                 "sbatch --dependency=afterok:ID %s", n, tasks, range, *o->sbatch_args ? " " : "", o->sbatch_args,
                 array, collect);
        return 0;
    }
    if (!n) {
        snprintf(msg, len, "every case is complete: nothing submitted (pvstudy collect makes the tables)");
        return 0;
    }
    argv[k++] = array;
    if (sbatch(argv, k, aid, sizeof aid, err))
        return -1;
    snprintf(dep, sizeof dep, "--dependency=afterok:%s", aid);
    char *cargv[8] = {"sbatch", "--parsable", dep, collect};
    if (sbatch(cargv, 4, cid, sizeof cid, err))
        return -1;
    snprintf(msg, len, "submitted array job %s (%zu cases in %zu tasks) and collect job %s (afterok)", aid, n, tasks, cid);
    return 0;
}
