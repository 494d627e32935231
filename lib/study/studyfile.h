/* The study file (docs/STUDIES.md): the chain to run, its axes (lists,
 * ranges with units, files; random axes with correlations), how they
 * combine, fixed parameters, generated files and the results to collect.
 * One keyword per line; every error is "FILE:LINE: ...". */
#ifndef PV_STUDYFILE_H
#define PV_STUDYFILE_H

#include <stddef.h>

#include "pv_common.h"
#include "sample.h"

#define PV_STUDY_NAME_MAX 48     /* names of axes, parameters, results */
#define PV_STUDY_VARS_MAX 64     /* axes + random axes + set parameters */
#define PV_STUDY_LINES_MAX 128   /* run, result, file, discard lines */
#define PV_STUDY_VALUES_MAX 100000 /* values of one axis */
#define PV_STUDY_SAMPLES_MAX 1000000

typedef enum { PV_VAR_AXIS, PV_VAR_RANDOM, PV_VAR_SET } pv_var_kind;

typedef struct {
    char *text;   /* as substituted: the exact shortest form of num when numeric */
    double num;   /* SI; NAN for a text value */
} pv_value;

typedef struct {
    char name[PV_STUDY_NAME_MAX];
    pv_var_kind kind;
    int line;
    pv_value *values; /* PV_VAR_AXIS: the list; PV_VAR_SET: one value (an expression is kept as text) */
    size_t nvalues;
    pv_dist dist;     /* PV_VAR_RANDOM */
} pv_var;

typedef struct {
    char *names;      /* result: the measure names, blank-separated; file: the file's name */
    char *text;       /* the command, or the template's path (relative to the study's folder) */
    int line;
} pv_study_line;

typedef enum { PV_SAMPLING_MC, PV_SAMPLING_LHS } pv_sampling;

typedef struct {
    char path[4096];          /* the study file as given */
    char here[4096];          /* its folder, absolute */
    char name[PV_STUDY_NAME_MAX];
    pv_var var[PV_STUDY_VARS_MAX];
    size_t nvar;
    int zip;                  /* combine zip: axes walk together, else the full product */
    size_t nsamples;          /* 0: no random axes */
    pv_sampling sampling;
    unsigned long long seed;
    double *corr;             /* nrandom x nrandom correlation (row-major, random axes in order), or NULL */
    int corr_ready;           /* corr is compacted and checked */
    int threads;              /* threads one case uses (the runner packs cores / threads cases) */
    pv_study_line run[PV_STUDY_LINES_MAX], result[PV_STUDY_LINES_MAX], file[PV_STUDY_LINES_MAX];
    size_t nrun, nresult, nfile;
    char *discard;            /* blank-separated names removed from a case once its results are taken */
} pv_study;

/* Reads and checks the study file at path (name: how messages call it). */
int pv_study_read(const char *path, pv_study *s, pv_err *err);
/* Parses text as a study whose folder is here (for tests and the fuzzer). */
int pv_study_parse(const char *text, const char *name, const char *here, pv_study *s, pv_err *err);
void pv_study_free(pv_study *s);

/* Replaces axes' values and set parameters' values before planning:
 * "NAME=VALUES[;NAME=VALUES...]" (pvstudy override=; what names it in
 * messages). The study is checked again. */
int pv_study_override(pv_study *s, const char *text, const char *what, pv_err *err);

/* Index of the variable called name, or -1. */
int pv_study_find(const pv_study *s, const char *name);
/* The random axes in order: their count, and the variable index of the j-th. */
size_t pv_study_nrandom(const pv_study *s);
int pv_study_random_var(const pv_study *s, size_t j);
/* The measures' names in order (every result line's names), count. */
size_t pv_study_nmeasures(const pv_study *s);
const char *pv_study_measure(const pv_study *s, size_t i, char *buf, size_t len);

/* A number with an optional unit of any dimension ("250km/h", "20%",
 * "1.5m"), into SI; what names it in messages. */
int pv_study_quantity(const char *text, double *out, pv_err *err);
/* the same, and the quantity it was read as (a pv_unit; -1: a percentage) */
int pv_study_quantity_kind(const char *text, double *out, int *kind, pv_err *err);

#endif
