/* The gnuplot picture of one measure of a study (collect.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "collect.h"
#include "engines.h"
#include "stats.h"

static int numeric_axis(const pv_var *v)
{
    if (v->kind != PV_VAR_AXIS)
        return 0;
    for (size_t j = 0; j < v->nvalues; j++)
        if (isnan(v->values[j].num))
            return 0;
    return 1;
}

/* The other axes' values of combination g, "a=1 b=x", the key of its curve. */
static void other_key(const pv_plan *p, size_t g, int x, char *buf, size_t len)
{
    char v[64];
    double num;
    size_t n = 0;
    buf[0] = 0;
    for (size_t i = 0; i < p->s->nvar; i++)
        if (p->s->var[i].kind == PV_VAR_AXIS && (int)i != x && n < len)
            n += (size_t)snprintf(buf + n, len - n, "%s%s=%s", n ? " " : "", p->s->var[i].name,
                                  pv_plan_value(p, g * p->nsamples, i, &num, v, sizeof v));
}

/* One row of combination g: "x y" (deterministic) or "x p5 p50 pth mean". */
static void data_row(FILE *fp, const pv_plan *p, const pv_results *r, size_t g, int x, size_t m, double pth, double *buf)
{
    double num;
    char v[64];
    pv_plan_value(p, g * p->nsamples, (size_t)x, &num, v, sizeof v);
    size_t n = 0;
    for (size_t k = 0; k < p->nsamples; k++)
        if (r->present[g * p->nsamples + k])
            buf[n++] = r->value[(g * p->nsamples + k) * r->nmeasures + m];
    if (!n)
        return;
    if (!p->s->nsamples) {
        fprintf(fp, "%.10g %.10g\n", num, buf[0]);
        return;
    }
    pv_stats st;
    pv_stats_compute(buf, n, pth, 0, &st);
    fprintf(fp, "%.10g %.10g %.10g %.10g %.10g\n", num, pv_percentile(buf, n, 0.05), pv_percentile(buf, n, 0.5),
            st.pval, st.mean);
}

/* Blocks of the data file, one per value of the other axes; their keys. */
static size_t write_curves(FILE *fp, const pv_plan *p, const pv_results *r, int x, size_t m, double pth,
                           char (*keys)[256], size_t maxkeys)
{
    double *buf = malloc((p->nsamples + 1) * sizeof *buf);
    size_t nk = 0;
    for (size_t g = 0; g < p->ncombos && buf; g++) {
        char key[256];
        other_key(p, g, x, key, sizeof key);
        size_t j = 0;
        while (j < nk && strcmp(keys[j], key))
            j++;
        if (j < nk || nk == maxkeys)
            continue;
        snprintf(keys[nk++], 256, "%s", key);
        fprintf(fp, "%s# %s\n", nk > 1 ? "\n\n" : "", key);
        for (size_t h = g; h < p->ncombos; h++) {
            char k2[256];
            other_key(p, h, x, k2, sizeof k2);
            if (!strcmp(k2, key))
                data_row(fp, p, r, h, x, m, pth, buf);
        }
    }
    free(buf);
    return nk;
}

/* The convergence of the mean and the pth percentile, with their intervals. */
static void write_convergence_data(FILE *fp, const pv_plan *p, const pv_results *r, size_t m, double pth)
{
    double *x = malloc((p->nsamples + 1) * sizeof *x), *y = malloc((p->nsamples + 1) * sizeof *y);
    size_t n = 0;
    for (size_t k = 0; x && y && k < p->nsamples; k++)
        if (r->present[k])
            x[n++] = r->value[k * r->nmeasures + m];
    for (size_t c = 2; x && y && n; c = c < 10 ? c + 1 : c + c / 4) {
        if (c > n)
            c = n; /* the last row is all n samples */
        pv_stats st;
        memcpy(y, x, c * sizeof *y);
        pv_stats_compute(y, c, pth, 0, &st);
        fprintf(fp, "%zu %.10g %.10g %.10g %.10g %.10g %.10g\n", c, st.mean, st.mean_lo, st.mean_hi, st.pval,
                st.p_lo, st.p_hi);
        if (c == n)
            break;
    }
    free(x);
    free(y);
}

static int find_x(const pv_plan *p, const char *x, pv_err *err)
{
    for (size_t i = 0; i < p->s->nvar; i++)
        if (x ? !strcmp(p->s->var[i].name, x) : numeric_axis(&p->s->var[i])) {
            if (!numeric_axis(&p->s->var[i]))
                return pv_fail(err, PV_ERR_USAGE, "x=%s: not an axis of numbers", x), -2;
            return (int)i;
        }
    return x ? (pv_fail(err, PV_ERR_USAGE, "x=%s: no axis of that name", x), -2) : -1;
}

int pv_results_plot(const pv_plan *p, const pv_results *r, const char *measure, const char *x, double pth,
                    const char *out, pv_err *err)
{
    char name[PV_STUDY_NAME_MAX], dat[4300], gp[4300], png[4300], keys[12][256];
    size_t m = 0;
    while (m < r->nmeasures && strcmp(pv_study_measure(p->s, m, name, sizeof name), measure))
        m++;
    if (m == r->nmeasures)
        return pv_fail(err, PV_ERR_USAGE, "plot=%s: not a measure of the study", measure);
    int xi = find_x(p, x, err);
    if (xi == -2 || (xi < 0 && !p->s->nsamples))
        return xi == -2 ? -1 : pv_fail(err, PV_ERR_USAGE, "plot=%s: the study has no axis of numbers", measure);
    snprintf(dat, sizeof dat, "%s/plot-%s.dat", out, measure);
    snprintf(gp, sizeof gp, "%s/plot-%s.gp", out, measure);
    snprintf(png, sizeof png, "%s/plot-%s.png", out, measure);
    FILE *fd = fopen(dat, "w"), *fg = fopen(gp, "w");
    if (!fd || !fg) {
        if (fd) fclose(fd);
        if (fg) fclose(fg);
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s: %s", dat, strerror(errno));
    }
    size_t nk = xi >= 0 ? write_curves(fd, p, r, xi, m, pth, keys, 12) : (write_convergence_data(fd, p, r, m, pth), 1);
    fprintf(fg, "set terminal pngcairo noenhanced size 900,600 font \",10\"\nset output '%s.tmp'\nset grid\nset key outside bottom center horizontal\n", png);
    fprintf(fg, "set title \"%s: %s%s%s\"\nset ylabel '%s'\n", p->s->name, measure, xi >= 0 ? " against " : ", convergence in the sample count",
            xi >= 0 ? p->s->var[xi].name : "", measure);
    if (xi < 0)
        fprintf(fg, "set logscale x\nset xlabel 'samples'\nplot '%s' using 1:3:4 with filledcurves fc rgb '#bcd2ee' title 'mean, 95 %% interval', "
                "'' using 1:2 with lines lw 2 lc rgb '#1f4e9a' title 'mean', '' using 1:6:7 with filledcurves fc rgb '#f4c7a0' fs transparent solid 0.6 title 'p%g, 95 %% interval', "
                "'' using 1:5 with lines lw 2 lc rgb '#b35806' title 'p%g'\n", dat, 100 * pth, 100 * pth);
    else
        fprintf(fg, "set xlabel '%s [SI]'\nplot", p->s->var[xi].name);
    for (size_t i = 0; xi >= 0 && i < nk; i++) {
        const char *t = keys[i][0] ? keys[i] : measure;
        if (p->s->nsamples)
            fprintf(fg, "%s '%s' index %zu using 1:2:4 with filledcurves fs transparent solid 0.3 title '%s: 5-%g %%', '' index %zu using 1:3 with linespoints pt 7 title '%s: median', '' index %zu using 1:5 with points pt 6 title 'mean'",
                    i ? "," : "", dat, i, t, 100 * pth, i, t, i);
        else
            fprintf(fg, "%s '%s' index %zu using 1:2 with linespoints pt 7 title '%s'", i ? "," : "", dat, i, t);
    }
    fprintf(fg, "\n");
    int bad = fclose(fd) != 0;
    bad |= fclose(fg) != 0;
    if (bad)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s", gp);
    char *argv[] = {"gnuplot", gp, NULL};
    int st = pv_spawn(argv, NULL, 0, err);
    if (st != 0)
        return st < 0 ? -1 : pv_fail(err, PV_ERR_RUNTIME, "gnuplot %s failed (status %d)", gp, st);
    char tmp[4400];
    snprintf(tmp, sizeof tmp, "%s.tmp", png);
    return rename(tmp, png) ? pv_fail(err, PV_ERR_RUNTIME, "cannot rename %s: %s", tmp, strerror(errno)) : 0;
}
