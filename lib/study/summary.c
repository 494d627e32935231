/* A random study's statistics, their convergence, and the picture (collect.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "collect.h"
#include "engines.h"
#include "stats.h"

/* "v1,v2," of the deterministic axes of combination g (for a CSV row) */
static void combo_prefix(const pv_plan *p, size_t g, char *buf, size_t len)
{
    char v[64];
    double num;
    size_t n = 0;
    buf[0] = 0;
    for (size_t i = 0; i < p->s->nvar; i++)
        if (p->s->var[i].kind == PV_VAR_AXIS && n < len)
            n += (size_t)snprintf(buf + n, len - n, "%s,", pv_plan_value(p, g * p->nsamples, i, &num, v, sizeof v));
}

static void axes_header(const pv_study *s, FILE *fp)
{
    for (size_t i = 0; i < s->nvar; i++)
        if (s->var[i].kind == PV_VAR_AXIS)
            fprintf(fp, "%s,", s->var[i].name);
}

/* The present samples of measure m in combination g, in sample order (the
 * first n of them are what n samples would have given). */
static size_t samples_of(const pv_plan *p, const pv_results *r, size_t g, size_t m, double *x)
{
    size_t n = 0;
    for (size_t k = 0; k < p->nsamples; k++) {
        size_t c = g * p->nsamples + k;
        if (r->present[c])
            x[n++] = r->value[c * r->nmeasures + m];
    }
    return n;
}

static void pct_name(double pth, char *buf, size_t len) { snprintf(buf, len, "p%g", 100 * pth); }

/* ",v" of each value; an undefined one (the sd and its intervals of one
 * sample) is an empty cell, never a 'nan' taken for a number. */
static void write_cells(FILE *fp, const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        isfinite(v[i]) ? fprintf(fp, ",%.10g", v[i]) : fputc(',', fp);
    fputc('\n', fp);
}

static void write_stats_row(FILE *fp, const char *prefix, const char *name, const pv_stats *st, double p05,
                            double p50)
{
    const double v[] = {st->mean,  st->sd,   st->mean_lo, st->mean_hi, p05,         p50,
                        st->pval,  st->p_lo, st->p_hi,    st->mksd,    st->mksd_lo, st->mksd_hi};
    fprintf(fp, "%s%s,%zu", prefix, name, st->n);
    write_cells(fp, v, sizeof v / sizeof *v);
}

/* The sample counts of the convergence table: 10, 20, 50, 100, ... and n. */
static size_t next_count(size_t n, size_t total)
{
    size_t d = 1;
    while (d * 10 <= n)
        d *= 10;
    size_t m = n / d, next = m < 2 ? 2 * d : m < 5 ? 5 * d : 10 * d;
    return n < 10 ? (total < 10 ? total : 10) : next < total ? next : total;
}

static void write_convergence(FILE *fp, const char *prefix, const char *name, double *x, size_t n, double pth,
                              double k)
{
    double *y = malloc((n + 1) * sizeof *y);
    if (!y)
        return;
    for (size_t m = next_count(0, n); m <= n; m = next_count(m, n)) {
        pv_stats st;
        memcpy(y, x, m * sizeof *y);
        pv_stats_compute(y, m, pth, k, &st);
        const double v[] = {st.mean, st.mean_lo, st.mean_hi, st.pval, st.p_lo, st.p_hi, st.mksd, st.mksd_lo, st.mksd_hi};
        fprintf(fp, "%s%s,%zu", prefix, name, m);
        write_cells(fp, v, sizeof v / sizeof *v);
        if (m == n)
            break;
    }
    free(y);
}

int pv_results_stats(const pv_plan *p, const pv_results *r, double pth, double k, const char *stats_path,
                     const char *conv_path, pv_err *err)
{
    FILE *fs = fopen(stats_path, "w"), *fc = fopen(conv_path, "w");
    double *x = malloc((p->nsamples + 1) * sizeof *x), *y = malloc((p->nsamples + 1) * sizeof *y);
    if (!fs || !fc || !x || !y) {
        if (fs) fclose(fs);
        if (fc) fclose(fc);
        free(x);
        free(y);
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s or %s: %s", stats_path, conv_path, strerror(errno));
    }
    char pn[32], kn[32], prefix[4096], name[PV_STUDY_NAME_MAX];
    pct_name(pth, pn, sizeof pn);
    snprintf(kn, sizeof kn, "mean+%gsd", k);
    axes_header(p->s, fs);
    fprintf(fs, "measure,n,mean,sd,mean_lo,mean_hi,p5,p50,%s,%s_lo,%s_hi,%s,%s_lo,%s_hi\n", pn, pn, pn, kn, kn, kn);
    axes_header(p->s, fc);
    fprintf(fc, "measure,n,mean,mean_lo,mean_hi,%s,%s_lo,%s_hi,%s,%s_lo,%s_hi\n", pn, pn, pn, kn, kn, kn);
    for (size_t g = 0; g < p->ncombos; g++) {
        combo_prefix(p, g, prefix, sizeof prefix);
        for (size_t m = 0; m < r->nmeasures; m++) {
            size_t n = samples_of(p, r, g, m, x);
            if (!n)
                continue;
            pv_study_measure(p->s, m, name, sizeof name);
            write_convergence(fc, prefix, name, x, n, pth, k);
            pv_stats st;
            memcpy(y, x, n * sizeof *y);
            pv_stats_compute(y, n, pth, k, &st);
            write_stats_row(fs, prefix, name, &st, pv_percentile(y, n, 0.05), pv_percentile(y, n, 0.5));
        }
    }
    free(x);
    free(y);
    int cbad = ferror(fc), sbad = ferror(fs); /* a write that failed before the last flush */
    int rc = (fclose(fc) | cbad) ? pv_fail(err, PV_ERR_RUNTIME, "cannot write %s", conv_path) : 0;
    return (fclose(fs) | sbad) || rc ? pv_fail(err, PV_ERR_RUNTIME, "cannot write %s", stats_path) : 0;
}
