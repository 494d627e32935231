/* The study's cases: combinations, samples and their hashes (plan.h). */
#include "plan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "sample.h"
#include "textfile.h"

/* The uniforms of every random axis (Monte Carlo: counter-based; Latin
 * hypercube: k's stratum plus a counter-based offset within it), then the
 * Gaussian copula of the correlations, then each axis's quantile. */
static int draw_samples(pv_plan *p, pv_err *err)
{
    const pv_study *s = p->s;
    size_t nr = pv_study_nrandom(s), n = s->nsamples;
    p->rand = calloc(n * nr + 1, sizeof *p->rand);
    size_t *perm = calloc(n + 1, sizeof *perm);
    double *l = calloc(nr * nr + 1, sizeof *l), *z = calloc(nr + 1, sizeof *z);
    int rc = p->rand && perm && l && z ? 0 : pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    if (!rc && s->corr) {
        memcpy(l, s->corr, nr * nr * sizeof *l);
        if (pv_cholesky(l, nr))
            rc = pv_fail(err, PV_ERR_USAGE, "the correlation matrix is not positive definite");
    }
    for (size_t j = 0; j < nr && !rc; j++) {
        uint64_t stream = pv_stream_of(s->var[pv_study_random_var(s, j)].name);
        if (s->sampling == PV_SAMPLING_LHS && pv_lhs_strata(s->seed, stream, n, perm))
            rc = pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        for (size_t k = 0; k < n && !rc; k++) {
            double u = pv_counter_uniform(s->seed, stream, k);
            p->rand[k * nr + j] = s->sampling == PV_SAMPLING_LHS ? ((double)perm[k] + u) / (double)n : u;
        }
    }
    for (size_t k = 0; k < n && !rc; k++) {
        double *u = p->rand + k * nr;
        if (s->corr) {
            for (size_t j = 0; j < nr; j++)
                z[j] = pv_norm_quantile(u[j]);
            for (size_t i = 0; i < nr; i++) {
                double t = 0;
                for (size_t j = 0; j <= i; j++)
                    t += l[i * nr + j] * z[j];
                u[i] = fmin(fmax(pv_norm_cdf(t), 0x1p-60), 1 - 0x1p-53);
            }
        }
        for (size_t j = 0; j < nr; j++)
            u[j] = pv_dist_quantile(&s->var[pv_study_random_var(s, j)].dist, u[j]);
    }
    free(perm);
    free(l);
    free(z);
    return rc;
}

static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ p[i]) * 0x100000001b3ULL;
    return h;
}

static uint64_t fnv_str(uint64_t h, const char *s) { return fnv(h, s, strlen(s) + 1); }

struct pv_file_hash {
    char *path;
    uint64_t hash;
    int ok; /* a regular file that read to its end */
};

/* The content hash of the regular file at path (ok 0: not one), read once
 * per plan however many cases name it: a large input named by 10^4 cases
 * is read once. */
static const struct pv_file_hash *file_hash(pv_plan *p, const char *path)
{
    for (size_t i = 0; i < p->nfiles; i++)
        if (!strcmp(p->files[i].path, path))
            return &p->files[i];
    struct pv_file_hash *nf = realloc(p->files, (p->nfiles + 1) * sizeof *nf);
    if (!nf)
        return NULL;
    p->files = nf;
    struct pv_file_hash *f = &p->files[p->nfiles];
    *f = (struct pv_file_hash){strdup(path), 0xcbf29ce484222325ULL, 0};
    if (!f->path)
        return NULL;
    p->nfiles++;
    struct stat st;
    FILE *fp = stat(path, &st) == 0 && S_ISREG(st.st_mode) ? fopen(path, "rb") : NULL;
    if (fp) {
        char buf[65536];
        size_t got;
        while ((got = fread(buf, 1, sizeof buf, fp)) > 0)
            f->hash = fnv(f->hash, buf, got);
        f->ok = !ferror(fp);
        fclose(fp);
    }
    return f;
}

/* Every absolute path in text that names a regular file: its contents
 * (folders, devices and pipes are not inputs: /dev/zero would never end). */
static void hash_named_files(pv_plan *p, uint64_t *h, const char *text)
{
    static const char *sep = " \t\n'\"=,;|()<>";
    for (const char *t = text; *t;) {
        t += strspn(t, sep);
        size_t n = strcspn(t, sep);
        if (n && t[0] == '/' && n < 4096) {
            char path[4096];
            memcpy(path, t, n);
            path[n] = 0;
            const struct pv_file_hash *f = file_hash(p, path);
            if (f && f->ok) {
                *h = fnv_str(*h, "<file>");
                *h = fnv(*h, &f->hash, sizeof f->hash);
            }
        }
        t += n;
    }
}

/* Hashes one text of the case: as substituted with ${here} symbolic (so the
 * study's place on disk does not change the case), and the files it names. */
static int hash_text(pv_plan *p, size_t c, uint64_t *h, const char *tag, const pv_study_line *l,
                     const char *text, pv_err *err)
{
    char *sym = NULL, *real = NULL;
    if (pv_plan_subst(p, c, text, "${here}", &sym, err) || pv_plan_subst(p, c, text, NULL, &real, err)) {
        free(sym);
        char msg[sizeof err->msg];
        snprintf(msg, sizeof msg, "%s", err->msg);
        return pv_fail(err, err->cls, "%s:%d: %s", p->s->path, l->line, msg);
    }
    *h = fnv_str(fnv_str(*h, tag), sym);
    hash_named_files(p, h, real);
    free(sym);
    free(real);
    return 0;
}

int pv_plan_case_hash(pv_plan *p, size_t c, char id[PV_CASE_ID_LEN + 1], pv_err *err)
{
    const pv_study *s = p->s;
    uint64_t h = fnv_str(0xcbf29ce484222325ULL, "porovib study case 1");
    for (size_t i = 0; i < s->nrun; i++)
        if (hash_text(p, c, &h, "run", &s->run[i], s->run[i].text, err))
            return -1;
    for (size_t i = 0; i < s->nresult; i++)
        if (hash_text(p, c, &h, s->result[i].names, &s->result[i], s->result[i].text, err))
            return -1;
    for (size_t i = 0; i < s->nfile; i++)
        if (hash_text(p, c, &h, s->file[i].names, &s->file[i], p->tmpl[i], err))
            return -1;
    h = fnv_str(h, s->discard ? s->discard : "");
    snprintf(id, PV_CASE_ID_LEN + 1, "%016llx", (unsigned long long)h);
    return 0;
}


typedef struct {
    const char *id;
    size_t c;
} id_of;

static int by_id(const void *a, const void *b)
{
    const id_of *x = a, *y = b;
    int d = strcmp(x->id, y->id);
    return d ? d : (x->c > y->c) - (x->c < y->c);
}

/* Two cases with one id compute the same thing: an axis that no command uses. */
static int check_distinct(const pv_plan *p, pv_err *err)
{
    id_of *v = malloc((p->ncases + 1) * sizeof *v);
    if (!v)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    for (size_t i = 0; i < p->ncases; i++)
        v[i] = (id_of){p->id[i], i};
    qsort(v, p->ncases, sizeof *v, by_id);
    int rc = 0;
    for (size_t i = 1; i < p->ncases && !rc; i++)
        if (!strcmp(v[i].id, v[i - 1].id))
            rc = pv_fail(err, PV_ERR_USAGE, "%s: cases %zu and %zu compute the same thing (case %s): "
                         "an axis that no run, result or file line uses?", p->s->path, v[i - 1].c, v[i].c, v[i].id);
    free(v);
    return rc;
}

static int read_templates(pv_plan *p, pv_err *err)
{
    const pv_study *s = p->s;
    p->tmpl = calloc(s->nfile + 1, sizeof *p->tmpl);
    if (!p->tmpl)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    for (size_t i = 0; i < s->nfile; i++) {
        char path[8192], what[8300];
        const char *t = s->file[i].text;
        snprintf(path, sizeof path, "%s%s%s", t[0] == '/' ? "" : s->here, t[0] == '/' ? "" : "/", t);
        snprintf(what, sizeof what, "%s:%d: template '%s'", s->path, s->file[i].line, t);
        if (pv_text_file_read(path, what, &p->tmpl[i], err))
            return -1;
    }
    return 0;
}

static int plan_make(const pv_study *s, pv_plan *p, int lazy, pv_err *err)
{
    memset(p, 0, sizeof *p);
    p->s = s;
    p->ncombos = 1;
    for (size_t i = 0; i < s->nvar; i++)
        if (s->var[i].kind == PV_VAR_AXIS)
            p->ncombos = s->zip ? s->var[i].nvalues : p->ncombos * s->var[i].nvalues;
    p->nsamples = s->nsamples ? s->nsamples : 1;
    p->ncases = p->ncombos * p->nsamples;
    p->id = calloc(p->ncases + 1, sizeof *p->id);
    int rc = p->id ? 0 : pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    if (!rc)
        rc = read_templates(p, err);
    if (!rc && s->nsamples)
        rc = draw_samples(p, err);
    for (size_t c = 0; c < p->ncases && !rc && !lazy; c++)
        rc = pv_plan_case_hash(p, c, p->id[c], err);
    if (!rc && !lazy)
        rc = check_distinct(p, err);
    if (rc)
        pv_plan_free(p);
    return rc;
}

int pv_plan_make(const pv_study *s, pv_plan *p, pv_err *err) { return plan_make(s, p, 0, err); }
int pv_plan_make_lazy(const pv_study *s, pv_plan *p, pv_err *err) { return plan_make(s, p, 1, err); }

void pv_plan_free(pv_plan *p)
{
    if (p->tmpl && p->s)
        for (size_t i = 0; i < p->s->nfile; i++)
            free(p->tmpl[i]);
    free(p->tmpl);
    free(p->rand);
    free(p->id);
    for (size_t i = 0; i < p->nfiles; i++)
        free(p->files[i].path);
    free(p->files);
    memset(p, 0, sizeof *p);
}

long pv_plan_find(const pv_plan *p, const char *id)
{
    for (size_t c = 0; c < p->ncases; c++)
        if (!strcmp(p->id[c], id))
            return (long)c;
    return -1;
}
