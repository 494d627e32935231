/* Delimited text records (record.h): a header line naming the columns, one
 * row per sample, '#' comment lines and blank lines anywhere. The delimiter
 * is the header's: a tab, else a comma, else a semicolon, else blanks. A
 * column named "vz [mm/s]" or "vz (mm/s)" carries its unit. The time column
 * (time_col, or one named t or time) sets the rate from its first step and
 * is checked on every row: a step that goes back or stands still (an
 * overlap), a larger step (a gap) or another step (a rate change), and a
 * drift of half a sample from the first time plus i steps, are errors
 * naming FILE:LINE. */
#include "record.h"
#include "units.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define CSV_LINE_MAX (1 << 20)

typedef struct {
    FILE *fp;
    int own;
    char *line;
    size_t cap;
    unsigned long lineno;
    char delim;      /* 0: blanks */
    size_t ncols;
    int tcol;        /* -1: none */
    double tscale;
    double dt, tfirst, tprev;
    uint64_t rows;   /* data rows parsed */
    double *pending; /* rows parsed at open (to find the rate), ncols each */
    size_t npending, ipending;
    double *row;
} csv_state;

/* The next line that is not blank or a comment, without its end of line;
 * 0 at the end of the file. */
static int next_line(pv_record *r, csv_state *s, char **out, pv_err *err)
{
    for (;;) {
        errno = 0;
        ssize_t n = getline(&s->line, &s->cap, s->fp);
        if (n < 0) {
            if (ferror(s->fp))
                return pv_fail(err, PV_ERR_RUNTIME, "%s:%lu: read error", r->path, s->lineno + 1);
            return 0;
        }
        s->lineno++;
        if (n > CSV_LINE_MAX)
            return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: a line longer than %d bytes", r->path, s->lineno,
                           CSV_LINE_MAX);
        if (memchr(s->line, '\0', (size_t)n))
            return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: a NUL byte: not a text file", r->path, s->lineno);
        while (n > 0 && (s->line[n - 1] == '\n' || s->line[n - 1] == '\r'))
            s->line[--n] = '\0';
        char *p = s->line;
        while (*p == ' ' || *p == '\t')
            p++;
        if (*p == '\0' || *p == '#')
            continue;
        *out = s->line;
        return 1;
    }
}

/* Splits line at the delimiter in place; returns the field count (at most cap). */
static size_t split(char *line, char delim, char **field, size_t cap, int *over)
{
    size_t n = 0;
    *over = 0;
    char *p = line;
    for (;;) {
        if (!delim)
            while (*p == ' ' || *p == '\t')
                p++;
        if (!delim && !*p)
            break;
        if (n == cap) {
            *over = 1;
            break;
        }
        field[n++] = p;
        char *e = delim ? strchr(p, delim) : p + strcspn(p, " \t");
        if (!e || !*e)
            break;
        *e = '\0';
        p = e + 1;
    }
    return n;
}

static char *trim(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    size_t n = strlen(s);
    while (n && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    if (n >= 2 && s[0] == '"' && s[n - 1] == '"') {
        s[n - 1] = '\0';
        s++;
    }
    return s;
}

/* "vz [mm/s]" -> name "vz", unit "mm/s". */
static int header_field(pv_record *r, csv_state *s, char *f, size_t c, pv_err *err)
{
    f = trim(f);
    char *u = strpbrk(f, "[(");
    char unit[64] = "";
    if (u) {
        char close = *u == '[' ? ']' : ')';
        char *e = strchr(u, close);
        if (!e || e[1])
            return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: column %zu ('%s'): a unit is written 'name [unit]'",
                           r->path, s->lineno, c + 1, f);
        *e = '\0';
        snprintf(unit, sizeof unit, "%s", trim(u + 1));
        *u = '\0';
        f = trim(f);
    }
    if (!*f || strlen(f) >= PV_REC_NAME_MAX || strlen(unit) >= sizeof r->unit[0])
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: column %zu has an empty or too long name or unit", r->path,
                       s->lineno, c + 1);
    memcpy(r->name[c], f, strlen(f) + 1); /* both fit: checked above */
    memcpy(r->unit[c], unit, strlen(unit) + 1);
    return 0;
}

static int parse_header(pv_record *r, csv_state *s, const pv_rec_opts *o, pv_err *err)
{
    char *line;
    int rc = next_line(r, s, &line, err);
    if (rc <= 0)
        return rc < 0 ? -1 : pv_fail(err, PV_ERR_FORMAT, "%s: no header line (a text record starts with its "
                                     "column names)", r->path);
    s->delim = strchr(line, '\t') ? '\t' : strchr(line, ',') ? ',' : strchr(line, ';') ? ';' : 0;
    char *field[PV_REC_MAX_CHANNELS + 2];
    int over;
    size_t n = split(line, s->delim, field, PV_REC_MAX_CHANNELS + 1, &over);
    if (over)
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: more than %d columns", r->path, s->lineno,
                       PV_REC_MAX_CHANNELS + 1);
    char names[PV_REC_MAX_CHANNELS + 1][PV_REC_NAME_MAX], units[PV_REC_MAX_CHANNELS + 1][24];
    s->tcol = -1;
    for (size_t c = 0; c < n; c++) {
        if (header_field(r, s, field[c], c < PV_REC_MAX_CHANNELS ? c : 0, err))
            return -1;
        size_t k = c < PV_REC_MAX_CHANNELS ? c : 0;
        memcpy(names[c], r->name[k], sizeof names[c]);
        memcpy(units[c], r->unit[k], sizeof units[c]);
        for (size_t j = 0; j < c; j++)
            if (!strcmp(names[j], names[c]))
                return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: two columns named '%s'", r->path, s->lineno, names[c]);
        int is_time = o && o->time_col && *o->time_col ? !strcmp(names[c], o->time_col)
                                                        : (!strcasecmp(names[c], "t") || !strcasecmp(names[c], "time"));
        if (is_time && s->tcol < 0)
            s->tcol = (int)c;
    }
    if (o && o->time_col && *o->time_col && s->tcol < 0)
        return pv_fail(err, PV_ERR_USAGE, "%s:%lu: no column named '%s' (time=)", r->path, s->lineno, o->time_col);
    int numeric = 1;
    for (size_t c = 0; c < n && numeric; c++) {
        double v;
        numeric = pv_parse_decimal(names[c], &v) == PV_DEC_OK;
    }
    if (numeric)
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: the first line holds numbers: a text record starts with its "
                       "column names", r->path, s->lineno);
    s->ncols = n;
    r->nch = 0;
    for (size_t c = 0; c < n; c++) {
        if ((int)c == s->tcol)
            continue;
        memcpy(r->name[r->nch], names[c], PV_REC_NAME_MAX);
        memcpy(r->unit[r->nch], units[c], sizeof r->unit[0]);
        r->nch++;
    }
    if (r->nch == 0)
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: no data column beside the time", r->path, s->lineno);
    s->tscale = o && o->time_scale > 0 ? o->time_scale : 1;
    if (s->tcol >= 0 && !strcmp(units[s->tcol], "ms"))
        s->tscale = 1e-3;
    else if (s->tcol >= 0 && units[s->tcol][0] && strcmp(units[s->tcol], "s"))
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: the time column's unit '%s' is not s or ms", r->path, s->lineno,
                       units[s->tcol]);
    return 0;
}

/* One data row into s->row (ncols numbers). 0 at the end. */
static int parse_row(pv_record *r, csv_state *s, pv_err *err)
{
    char *line;
    int rc = next_line(r, s, &line, err);
    if (rc <= 0)
        return rc;
    char *field[PV_REC_MAX_CHANNELS + 2];
    int over;
    size_t n = split(line, s->delim, field, s->ncols + 1, &over);
    if (n != s->ncols)
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: %s%zu fields where the header has %zu", r->path, s->lineno,
                       over ? "more than " : "", n, s->ncols);
    for (size_t c = 0; c < n; c++) {
        /* the project's one decimal reader (units.h): no hex, inf, nan or junk */
        char *f = trim(field[c]), *end;
        double v;
        int d = pv_parse_decimal(f, &v);
        if (d == PV_DEC_OK) {
            s->row[c] = v;
            continue;
        }
        double t = strtod(f, &end);
        if (d == PV_DEC_RANGE || (*f && !*end && !isfinite(t)))
            return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: column %zu ('%.40s') is not a finite number", r->path,
                           s->lineno, c + 1, f);
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: column %zu ('%.40s') is not a decimal number", r->path,
                       s->lineno, c + 1, f);
    }
    return 1;
}

/* The time of row s->rows (just parsed) against the rate. */
static int check_time(pv_record *r, csv_state *s, pv_err *err)
{
    double t = s->row[s->tcol] * s->tscale;
    if (s->rows == 0) {
        s->tfirst = s->tprev = t;
        return 0;
    }
    double step = t - s->tprev;
    if (s->dt == 0) {
        if (!(step > 0))
            return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: the time %.9g s does not follow %.9g s", r->path, s->lineno,
                           t, s->tprev);
        s->dt = step;
        r->rate = 1 / step;
    }
    if (!(step > 0))
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: the time %.9g s does not follow %.9g s (an overlap)", r->path,
                       s->lineno, t, s->tprev);
    if (step > 1.5 * s->dt)
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: a gap of %.9g s (%.0f samples) after %.9g s", r->path,
                       s->lineno, step - s->dt, step / s->dt - 1, s->tprev);
    if (fabs(step - s->dt) > 0.05 * s->dt)
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: the time step %.9g s where the record's is %.9g s (a change of "
                       "sample rate)", r->path, s->lineno, step, s->dt);
    double drift = (t - s->tfirst) / s->dt - (double)s->rows;
    if (fabs(drift) > 0.5)
        return pv_fail(err, PV_ERR_FORMAT, "%s:%lu: the time %.9g s is %.2f samples off the rate %.9g Hz (give the "
                       "record's rate=)", r->path, s->lineno, t, drift, r->rate);
    s->tprev = t;
    return 0;
}

static int csv_next(pv_record *r, csv_state *s, double *out, pv_err *err)
{
    if (s->ipending < s->npending) {
        memcpy(s->row, s->pending + s->ncols * s->ipending++, s->ncols * sizeof *s->row);
    } else {
        int rc = parse_row(r, s, err);
        if (rc <= 0)
            return rc;
        if (s->tcol >= 0 && check_time(r, s, err))
            return -1;
        s->rows++;
    }
    size_t k = 0;
    for (size_t c = 0; c < s->ncols; c++)
        if ((int)c != s->tcol)
            out[k++] = s->row[c];
    return 1;
}

static int csv_read(pv_record *r, double *buf, size_t n, size_t *got, pv_err *err)
{
    csv_state *s = r->priv;
    size_t i = 0;
    for (; i < n; i++) {
        int rc = csv_next(r, s, buf + i * r->nch, err);
        if (rc < 0)
            return -1;
        if (rc == 0)
            break;
    }
    *got = i;
    return 0;
}

static void csv_close(pv_record *r)
{
    csv_state *s = r->priv;
    if (!s)
        return;
    if (s->own && s->fp)
        fclose(s->fp);
    free(s->line);
    free(s->pending);
    free(s->row);
    free(s);
    r->priv = NULL;
}

/* Reads the first two rows, so that a time column gives the rate before
 * any sample is delivered. */
static int csv_prime(pv_record *r, csv_state *s, const pv_rec_opts *o, pv_err *err)
{
    s->pending = calloc(2 * s->ncols, sizeof *s->pending);
    s->row = calloc(s->ncols, sizeof *s->row);
    if (!s->pending || !s->row)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    if (o && o->rate > 0) {
        r->rate = o->rate;
        s->dt = 1 / o->rate;
    }
    for (int k = 0; k < 2; k++) {
        int rc = parse_row(r, s, err);
        if (rc < 0)
            return -1;
        if (rc == 0)
            break;
        if (s->tcol >= 0 && check_time(r, s, err))
            return -1;
        s->rows++;
        memcpy(s->pending + s->ncols * s->npending++, s->row, s->ncols * sizeof *s->row);
    }
    if (s->npending < 2)
        return pv_fail(err, PV_ERR_FORMAT, "%s: fewer than 2 rows of data", r->path);
    if (s->tcol < 0 && !(r->rate > 0))
        return pv_fail(err, PV_ERR_USAGE, "%s has no time column (t or time): give rate=", r->path);
    if (s->tcol >= 0)
        r->t0 = s->tfirst;
    return 0;
}

int pv_rec_csv_open(pv_record *r, const pv_rec_opts *o, pv_err *err)
{
    csv_state *s = calloc(1, sizeof *s);
    if (!s)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    r->priv = s;
    r->close = csv_close;
    r->read = csv_read;
    s->own = strcmp(r->path, "-") != 0;
    s->fp = s->own ? fopen(r->path, "r") : stdin;
    if (!s->fp) {
        csv_close(r);
        return pv_fail(err, PV_ERR_USAGE, "cannot open %s", r->path);
    }
    snprintf(r->format_name, sizeof r->format_name, "csv");
    snprintf(r->encoding, sizeof r->encoding, "text");
    if (parse_header(r, s, o, err) || csv_prime(r, s, o, err)) {
        csv_close(r);
        return -1;
    }
    return 0;
}
