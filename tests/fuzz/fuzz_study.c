/* libFuzzer target: study files (docs/STUDIES.md) through the parser and
 * the planner pvstudy uses (pv_text_file_read refuses NUL bytes and more
 * than 1 MiB before parsing; so does this harness). A study that parses and
 * plans must have 1..1e6 cases with distinct 16-hex-digit ids, finite random
 * samples, and every run line substituted for its first and last case; a
 * refused one must say why. Inputs naming /dev, /proc or /sys (an axis file
 * or template that could block) and studies of more than 4096 cases are
 * skipped. pv_fuzz_study returns the number of cases, or -1 when the text
 * is refused. Built by tests/fuzz/run.sh; the replay test runs
 * tests/fuzz/corpus/study through it in `make check`. */
#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "plan.h"
#include "studyfile.h"

static int pv_fuzz_study(const uint8_t *data, size_t size)
{
    if (size > ((size_t)1 << 20) || (size && memchr(data, '\0', size))) {
        pv_fuzz_why("study", "not text, or larger than 1 MiB");
        return -1;
    }
    char *text = pv_fuzz_cstr(data, size);
    if (strstr(text, "/dev") || strstr(text, "/proc") || strstr(text, "/sys")) {
        free(text);
        return -1;
    }
    pv_study *s = malloc(sizeof *s);
    if (!s) abort();
    pv_err err = {0, ""};
    int rc = pv_study_parse(text, "<fuzz>", "/nonexistent-fuzz", s, &err);
    free(text);
    if (rc != 0) {
        if (!err.msg[0]) abort(); /* a refusal says why */
        pv_fuzz_why("study", err.msg);
        free(s);
        return -1;
    }
    size_t cases = s->nsamples ? s->nsamples : 1;
    for (size_t i = 0; i < s->nvar; i++)
        if (s->var[i].kind == PV_VAR_AXIS)
            cases *= s->var[i].nvalues;
    pv_plan p;
    if (cases > 4096 || pv_plan_make(s, &p, &err) != 0) {
        if (cases <= 4096 && !err.msg[0]) abort();
        pv_fuzz_why("study", err.msg);
        pv_study_free(s);
        free(s);
        return -1;
    }
    if (p.ncases < 1 || p.ncases > 1000000) abort();
    for (size_t c = 0; c < p.ncases; c++) {
        if (strlen(p.id[c]) != 16) abort();
        for (const char *q = p.id[c]; *q; q++)
            if (!isxdigit((unsigned char)*q)) abort();
        for (size_t d = 0; d < c && p.ncases <= 256; d++)
            if (!strcmp(p.id[c], p.id[d])) abort();
    }
    for (size_t k = 0; k < p.nsamples * pv_study_nrandom(s); k++)
        if (!isfinite(p.rand[k])) abort();
    for (size_t i = 0; i < s->nrun; i++) {
        char *cmd;
        if (pv_plan_subst(&p, 0, s->run[i].text, NULL, &cmd, &err) != 0) abort();
        free(cmd);
        if (pv_plan_subst(&p, p.ncases - 1, s->run[i].text, NULL, &cmd, &err) != 0) abort();
        free(cmd);
    }
    int n = (int)p.ncases;
    pv_plan_free(&p);
    pv_study_free(s);
    free(s);
    return n;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_study(data, size);
    return 0;
}
#endif
