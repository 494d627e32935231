/* Reading the cases' results and writing the table (collect.h). */
#include "collect.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "textfile.h"

void pv_results_free(pv_results *r)
{
    if (r->text)
        for (size_t i = 0; i < r->ncases * r->nmeasures; i++)
            free(r->text[i]);
    free(r->text);
    free(r->value);
    free(r->present);
    memset(r, 0, sizeof *r);
}

/* One result.txt: "case.id ID" then "NAME VALUE" per measure, in order. */
static int read_one(const pv_plan *p, const pv_results *r, size_t c, const char *path, char *body, pv_err *err)
{
    char *save, *line = strtok_r(body, "\n", &save), name[PV_STUDY_NAME_MAX];
    char want[64];
    snprintf(want, sizeof want, "case.id %s", p->id[c]);
    if (!line || strcmp(line, want))
        return pv_fail(err, PV_ERR_FORMAT, "%s: '%.40s' is not this case's id (%s): a result of another case or "
                       "study is refused", path, line ? line : "", p->id[c]);
    for (size_t m = 0; m < r->nmeasures; m++) {
        line = strtok_r(NULL, "\n", &save);
        pv_study_measure(p->s, m, name, sizeof name);
        size_t l = strlen(name);
        char *end;
        double x = line && !strncmp(line, name, l) && line[l] == ' ' ? strtod(line + l + 1, &end) : NAN;
        if (!isfinite(x) || *end)
            return pv_fail(err, PV_ERR_FORMAT, "%s: line %zu is not '%s VALUE': the study's results changed? "
                           "(a result of other measures is refused)", path, m + 2, name);
        r->value[c * r->nmeasures + m] = x;
        if (!(r->text[c * r->nmeasures + m] = strdup(line + l + 1)))
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    if (strtok_r(NULL, "\n", &save))
        return pv_fail(err, PV_ERR_FORMAT, "%s: more lines than the study's measures", path);
    return 0;
}

int pv_results_read(const pv_plan *p, const char *out, pv_results *r, pv_err *err)
{
    memset(r, 0, sizeof *r);
    r->ncases = p->ncases;
    r->nmeasures = pv_study_nmeasures(p->s);
    size_t n = r->ncases * r->nmeasures + 1;
    r->text = calloc(n, sizeof *r->text);
    r->value = calloc(n, sizeof *r->value);
    r->present = calloc(r->ncases + 1, 1);
    if (!r->text || !r->value || !r->present) {
        pv_results_free(r);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    for (size_t c = 0; c < p->ncases; c++) {
        char path[4300], *body;
        snprintf(path, sizeof path, "%s/cases/%s/result.txt", out, p->id[c]);
        FILE *fp = fopen(path, "r");
        if (!fp && errno == ENOENT)
            continue;
        if (fp)
            fclose(fp);
        int rc = pv_text_file_read(path, path, &body, err);
        if (!rc) {
            rc = read_one(p, r, c, path, body, err);
            free(body);
        }
        if (rc) {
            pv_results_free(r);
            return -1;
        }
        r->present[c] = 1;
        r->npresent++;
    }
    return 0;
}

static int close_checked(FILE *fp, const char *path, pv_err *err)
{
    int bad = ferror(fp);
    bad |= fclose(fp) != 0;
    return bad ? pv_fail(err, PV_ERR_RUNTIME, "cannot write %s", path) : 0;
}

int pv_results_table(const pv_plan *p, const pv_results *r, const char *path, pv_err *err)
{
    const pv_study *s = p->s;
    FILE *fp = fopen(path, "w");
    if (!fp)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s: %s", path, strerror(errno));
    char name[PV_STUDY_NAME_MAX], buf[64];
    fprintf(fp, "case");
    for (size_t i = 0; i < s->nvar; i++)
        if (s->var[i].kind == PV_VAR_AXIS)
            fprintf(fp, ",%s", s->var[i].name);
    if (s->nsamples)
        fprintf(fp, ",sample");
    for (size_t i = 0; i < s->nvar; i++)
        if (s->var[i].kind == PV_VAR_RANDOM)
            fprintf(fp, ",%s", s->var[i].name);
    for (size_t m = 0; m < r->nmeasures; m++)
        fprintf(fp, ",%s", pv_study_measure(s, m, name, sizeof name));
    fprintf(fp, "\n");
    for (size_t c = 0; c < p->ncases; c++) {
        if (!r->present[c])
            continue;
        double num;
        fprintf(fp, "%s", p->id[c]);
        for (int pass = 0; pass < 2; pass++) {
            if (pass == 1 && s->nsamples)
                fprintf(fp, ",%zu", pv_plan_sample(p, c));
            for (size_t i = 0; i < s->nvar; i++)
                if (s->var[i].kind == (pass ? PV_VAR_RANDOM : PV_VAR_AXIS))
                    fprintf(fp, ",%s", pv_plan_value(p, c, i, &num, buf, sizeof buf));
        }
        for (size_t m = 0; m < r->nmeasures; m++)
            fprintf(fp, ",%s", r->text[c * r->nmeasures + m]);
        fprintf(fp, "\n");
    }
    return close_checked(fp, path, err);
}

int pv_results_extremes(const pv_plan *p, const pv_results *r, const char *path, pv_err *err)
{
    FILE *fp = fopen(path, "w");
    if (!fp)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s: %s", path, strerror(errno));
    fprintf(fp, "measure,min,min_case,min_number,max,max_case,max_number\n");
    for (size_t m = 0; m < r->nmeasures; m++) {
        size_t lo = p->ncases, hi = p->ncases;
        for (size_t c = 0; c < p->ncases; c++) {
            if (!r->present[c])
                continue;
            double x = r->value[c * r->nmeasures + m];
            if (lo == p->ncases || x < r->value[lo * r->nmeasures + m])
                lo = c;
            if (hi == p->ncases || x > r->value[hi * r->nmeasures + m])
                hi = c;
        }
        char name[PV_STUDY_NAME_MAX];
        if (lo < p->ncases)
            fprintf(fp, "%s,%s,%s,%zu,%s,%s,%zu\n", pv_study_measure(p->s, m, name, sizeof name),
                    r->text[lo * r->nmeasures + m], p->id[lo], lo, r->text[hi * r->nmeasures + m], p->id[hi], hi);
    }
    return close_checked(fp, path, err);
}
