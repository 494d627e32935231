/* A study planned into cases (docs/STUDIES.md, "Cases"): the deterministic
 * axes' combinations (full product, first axis slowest, or zipped) times the
 * samples of the random axes (common to every combination), each case named
 * by a hash of what it computes: its commands with every ${...} substituted,
 * its generated files, and the contents of the input files it names. */
#ifndef PV_PLAN_H
#define PV_PLAN_H

#include <stddef.h>
#include <stdint.h>

#include "pv_common.h"
#include "studyfile.h"

#define PV_CASE_ID_LEN 16

typedef struct {
    const pv_study *s;
    size_t ncases;        /* ncombos * max(1, nsamples) */
    size_t ncombos;       /* combinations of the deterministic axes */
    size_t nsamples;      /* 1 when there are no random axes */
    double *rand;         /* nsamples x nrandom sampled values (SI) */
    char **tmpl;          /* the file lines' template texts */
    char (*id)[PV_CASE_ID_LEN + 1];
    struct pv_file_hash *files; /* the input files' content hashes, each file read once per plan */
    size_t nfiles;
} pv_plan;

int pv_plan_make(const pv_study *s, pv_plan *p, pv_err *err);
/* The same without the ids (empty) and their distinctness: for running one
 * case of a large study, whose id pv_plan_case_hash gives. */
int pv_plan_make_lazy(const pv_study *s, pv_plan *p, pv_err *err);
void pv_plan_free(pv_plan *p);

/* The text and number (NAN for text) of variable v (an axis or random axis)
 * in case c; a set parameter's text is its expression before substitution. */
const char *pv_plan_value(const pv_plan *p, size_t c, size_t v, double *num, char *buf, size_t len);
/* The case's combination and sample: c = combo * nsamples + sample. */
size_t pv_plan_combo(const pv_plan *p, size_t c);
size_t pv_plan_sample(const pv_plan *p, size_t c);
/* The case called id, or -1. */
long pv_plan_find(const pv_plan *p, const char *id);

/* Substitutes every ${...} of text for case c into a malloc'd *out: a name
 * gives its value, an expression (+ - * / ^, parentheses, sqrt exp log abs)
 * its exact number, ${here} the study's folder (here_word when not NULL, as
 * the hash takes it), ${sample} the sample index; $${ is a literal ${. */
int pv_plan_subst(const pv_plan *p, size_t c, const char *text, const char *here_word, char **out, pv_err *err);

/* The hash of case c (16 hex digits into id). */
int pv_plan_case_hash(pv_plan *p, size_t c, char id[PV_CASE_ID_LEN + 1], pv_err *err);

#endif
