/* The engines that run a study's pending cases, each through `pvstudy exec`
 * (docs/STUDIES.md, "Engines"): make -j on this machine, GNU parallel over
 * ssh logins, a Slurm job array with a dependent collect job. None schedules
 * by itself; each hands the list of cases to an existing tool. */
#ifndef PV_ENGINES_H
#define PV_ENGINES_H

#include <stddef.h>

#include "plan.h"

typedef struct {
    const char *pvstudy;   /* the pvstudy executable, absolute */
    const char *study;     /* the study file, absolute */
    const char *out;       /* the study's folder, absolute */
    size_t jobs;           /* cases at once (local, per ssh login) */
    const char *sshlogin;  /* GNU parallel's --sshlogin */
    size_t throttle;       /* Slurm: tasks at once (%N), 0 no limit */
    size_t chunk;          /* Slurm: cases per array task */
    const char *mem, *time, *partition, *sbatch_args; /* Slurm: per task; "" not given */
    int submit;            /* Slurm: 0 writes the scripts and prints the sbatch commands */
    const char *collect_args; /* Slurm: words for the collect job's pvstudy collect */
    int threads;           /* threads one case uses: --cpus-per-task */
    const char *override;  /* pvstudy override= of this run, passed to every exec and collect; NULL none */
} pv_engine_opts;

/* The pending (not complete) cases, one id a line, into out/pending.txt; count. */
int pv_engine_pending(const pv_plan *p, const char *out, size_t *n, pv_err *err);
/* make -k -j jobs over out/run.mk; the make's status. */
int pv_engine_local(const pv_plan *p, const pv_engine_opts *o, int *status, pv_err *err);
/* parallel --sshlogin over out/pending.txt; parallel's status. */
int pv_engine_parallel(const pv_plan *p, const pv_engine_opts *o, int *status, pv_err *err);
/* out/slurm/array.sh and collect.sh; submitted (array, then collect
 * afterok) unless o->submit is 0. The job ids into msg. */
int pv_engine_slurm(const pv_plan *p, const pv_engine_opts *o, char *msg, size_t len, pv_err *err);

/* Runs argv (argv[0] found on PATH), stdout into capture (len bytes, NUL
 * terminated) when not NULL; the exit status, or -1 with err when it could
 * not start. */
int pv_spawn(char *const argv[], char *capture, size_t len, pv_err *err);

#endif
