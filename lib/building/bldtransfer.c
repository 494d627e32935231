/* Building files and presets: the empirical transfer into a building (bldtransfer.h). */
#include "bldtransfer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bldfloor.h"
#include "textfile.h"
#include "units.h"

/* The presets are building files, read by the same parser. The FTA figures
 * are its general assessment's adjustments (Hanson, Towers & Meister 2006,
 * Table 10-1; Quagliata et al. 2018, Table 6-11), the de-* ones the shape of
 * the German chain (a foundation reduction growing with frequency, a floor
 * resonance) with typical numbers; every one is from memory here (M). */
#define FTA_FLOORS "storey -2 M\nstorey_high -1 M\namplification 6 M\n"
static const struct {
    const char *name, *text;
} presets[] = {
    {"none", "name none\nfoundation all 0 C\nstorey 0 C\n"},
    {"fta-wood", "name fta-wood\n# FTA: wood frame houses\nfoundation all -5 M\n" FTA_FLOORS},
    {"fta-commercial", "name fta-commercial\n# FTA: 1-2 storey commercial\nfoundation all -7 M\n" FTA_FLOORS},
    {"fta-masonry", "name fta-masonry\n# FTA: 2-4 storey masonry\nfoundation all -10 M\n" FTA_FLOORS},
    {"fta-masonry-piles", "name fta-masonry-piles\n# FTA: large masonry on piles\nfoundation all -10 M\n" FTA_FLOORS},
    {"fta-masonry-spread",
     "name fta-masonry-spread\n# FTA: large masonry on spread footings\nfoundation all -13 M\n" FTA_FLOORS},
    {"fta-rock", "name fta-rock\n# FTA: foundation in rock\nfoundation all 0 M\n" FTA_FLOORS},
    {"de-strip-concrete",
     "name de-strip-concrete\n# strip footings, a concrete floor: typical numbers of the German chain\n"
     "foundation 8 0 M\nfoundation 16 -2 M\nfoundation 31.5 -5 M\nfoundation 63 -8 M\nfoundation 125 -10 M\n"
     "storey -1 M\nfloor 25 0.05 M\n"},
    {"de-strip-timber",
     "name de-strip-timber\n# strip footings, a timber floor: typical numbers of the German chain\n"
     "foundation 8 0 M\nfoundation 16 -2 M\nfoundation 31.5 -5 M\nfoundation 63 -8 M\nfoundation 125 -10 M\n"
     "storey -1 M\nfloor 14 0.04 M\n"},
};
#define NPRESETS (sizeof presets / sizeof presets[0])

const char *pv_bld_emp_preset_text(const char *name)
{
    for (size_t i = 0; i < NPRESETS; i++)
        if (!strcmp(name, presets[i].name))
            return presets[i].text;
    return NULL;
}

const char *pv_bld_emp_preset_names(void)
{
    static char buf[512];
    if (!buf[0])
        for (size_t i = 0; i < NPRESETS; i++) {
            strcat(buf, i ? "," : "");
            strcat(buf, presets[i].name);
        }
    return buf;
}

typedef struct {
    pv_bld_emp *e;
    int given[PV_NBANDS], all, storey, storey_high, nfound;
    double all_db;
    char all_grade;
} parse_state;

static int word_count(char *line, char **w, int cap)
{
    int n = 0;
    for (char *t = strtok(line, " \t\r"); t; t = strtok(NULL, " \t\r")) {
        if (n == cap)
            return cap + 1;
        w[n++] = t;
    }
    return n;
}

static int number(const char *w, const char *what, double lo, double hi, double *v, pv_err *err)
{
    /* the project's one number reader: no hex float (0x10), inf, nan or underflow */
    int rc = pv_parse_decimal(w, v);
    if (rc == PV_DEC_RANGE)
        return pv_fail(err, PV_ERR_USAGE, "%s '%s' is out of the range of a double", what, w);
    if (rc != PV_DEC_OK)
        return pv_fail(err, PV_ERR_USAGE, "%s '%s' is not a decimal number (no hex, inf or nan)", what, w);
    if (*v < lo || *v > hi)
        return pv_fail(err, PV_ERR_USAGE, "%s %g is outside [%g, %g]", what, *v, lo, hi);
    return 0;
}

static int grade(const char *w, char *g, pv_err *err)
{
    if (strlen(w) != 1 || !strchr("CSM", w[0]))
        return pv_fail(err, PV_ERR_USAGE, "grade '%s' is not C (confirmed), S (secondary) or M (from memory)", w);
    *g = w[0];
    return 0;
}

/* C < S < M: the worse of two grades. */
static char worse(char a, char b)
{
    static const char order[] = "CSM";
    return strchr(order, a) - order >= strchr(order, b) - order ? a : b;
}

static int band_index(const char *w, pv_err *err)
{
    for (int b = 0; b < PV_NBANDS; b++)
        if (!strcmp(w, pv_band_nominal(b)))
            return b;
    return pv_fail(err, PV_ERR_USAGE, "band '%s' is not a nominal one-third-octave centre 4 .. 315 Hz", w);
}

static int arity(int n, int want, const char *key, const char *form, pv_err *err)
{
    return n == want ? 0 : pv_fail(err, PV_ERR_USAGE, "%s takes %s", key, form);
}

static int foundation_line(parse_state *st, char **w, int n, pv_err *err)
{
    double v;
    char g = 'C';
    if (arity(n, 4, "foundation", "all|BAND DB GRADE", err) || number(w[2], "foundation dB", -60, 40, &v, err) ||
        grade(w[3], &g, err))
        return -1;
    if (!strcmp(w[1], "all")) {
        if (st->all)
            return pv_fail(err, PV_ERR_USAGE, "foundation all given twice");
        st->all = 1;
        st->all_db = v;
        st->all_grade = g;
        return 0;
    }
    int b = band_index(w[1], err);
    if (b < 0)
        return -1;
    if (st->given[b])
        return pv_fail(err, PV_ERR_USAGE, "foundation %s Hz given twice", w[1]);
    st->given[b] = 1;
    st->nfound++;
    st->e->found[b] = v;
    st->e->found_grade[b] = g;
    return 0;
}

static int line_fn(char *line, void *ctx, pv_err *err)
{
    parse_state *st = ctx;
    pv_bld_emp *e = st->e;
    char *w[8] = {0};
    int n = word_count(line, w, 6);
    if (n > 6)
        return pv_fail(err, PV_ERR_USAGE, "too many words");
    const char *k = w[0];
    if (!strcmp(k, "name")) {
        if (e->name[0])
            return pv_fail(err, PV_ERR_USAGE, "name given twice");
        if (arity(n, 2, "name", "one word", err))
            return -1;
        if (strlen(w[1]) >= sizeof e->name)
            return pv_fail(err, PV_ERR_USAGE, "name is longer than %zu characters", sizeof e->name - 1);
        strcpy(e->name, w[1]);
        return 0;
    }
    if (!strcmp(k, "foundation"))
        return foundation_line(st, w, n, err);
    if (!strcmp(k, "storey") || !strcmp(k, "storey_high")) {
        int high = k[6] == '_';
        int *seen = high ? &st->storey_high : &st->storey;
        if ((*seen)++)
            return pv_fail(err, PV_ERR_USAGE, "%s given twice", k);
        return arity(n, 3, k, "DB GRADE", err) || number(w[1], "storey dB", -20, 10, high ? &e->storey_high : &e->storey, err) ||
               grade(w[2], high ? &e->storey_high_grade : &e->storey_grade, err);
    }
    if (!strcmp(k, "amplification")) {
        if (e->has_amp++)
            return pv_fail(err, PV_ERR_USAGE, "amplification given twice");
        return arity(n, 3, k, "DB GRADE", err) || number(w[1], "amplification dB", -20, 30, &e->amp, err) ||
               grade(w[2], &e->amp_grade, err);
    }
    if (!strcmp(k, "floor")) {
        if (e->has_floor++)
            return pv_fail(err, PV_ERR_USAGE, "floor given twice");
        return arity(n, 4, k, "F0 ZETA GRADE", err) || number(w[1], "floor f0 (Hz)", 1, 500, &e->f0, err) ||
               number(w[2], "floor damping ratio", 0.001, 0.9, &e->zeta, err) || grade(w[3], &e->floor_grade, err);
    }
    return pv_fail(err, PV_ERR_USAGE, "unknown record '%s' (name, foundation, storey, storey_high, amplification, "
                   "floor)", k);
}

/* Every band's foundation figure: 'all', else linear in lg f between the
 * given bands and flat outside them; no figure at all: 0 dB, confirmed. */
static void resolve_bands(parse_state *st)
{
    pv_bld_emp *e = st->e;
    for (int b = 0; b < PV_NBANDS; b++) {
        if (st->given[b])
            continue;
        if (st->all || !st->nfound) {
            e->found[b] = st->all ? st->all_db : 0;
            e->found_grade[b] = st->all ? st->all_grade : 'C';
            continue;
        }
        int lo = b, hi = b;
        while (lo >= 0 && !st->given[lo]) lo--;
        while (hi < PV_NBANDS && !st->given[hi]) hi++;
        if (lo < 0 || hi == PV_NBANDS) {
            int s = lo < 0 ? hi : lo;
            e->found[b] = e->found[s];
            e->found_grade[b] = e->found_grade[s];
        } else { /* the centres are equally spaced in lg f */
            double t = (double)(b - lo) / (double)(hi - lo);
            e->found[b] = (1 - t) * e->found[lo] + t * e->found[hi];
            e->found_grade[b] = worse(e->found_grade[lo], e->found_grade[hi]);
        }
    }
}

int pv_bld_emp_parse(const char *text, const char *name, pv_bld_emp *e, pv_err *err)
{
    memset(e, 0, sizeof *e);
    parse_state st;
    memset(&st, 0, sizeof st);
    st.e = e;
    e->storey_grade = e->storey_high_grade = 'C';
    if (pv_text_each_line(text, name, line_fn, &st, err))
        return -1;
    if (!e->name[0])
        return pv_fail(err, PV_ERR_USAGE, "%s: no name record", name);
    if (e->has_amp && e->has_floor)
        return pv_fail(err, PV_ERR_USAGE, "%s: amplification and floor are two models of the floor's resonance: "
                       "give one", name);
    if (!st.storey_high) {
        e->storey_high = e->storey;
        e->storey_high_grade = e->storey_grade;
    }
    resolve_bands(&st);
    return 0;
}

int pv_bld_emp_get(const char *name_or_path, pv_bld_emp *e, pv_err *err)
{
    const char *t = pv_bld_emp_preset_text(name_or_path);
    if (t)
        return pv_bld_emp_parse(t, name_or_path, e, err);
    char *text;
    char what[1024];
    snprintf(what, sizeof what, "building file '%s' (or a preset: %s)", name_or_path, pv_bld_emp_preset_names());
    if (pv_text_file_read(name_or_path, what, &text, err))
        return -1;
    int rc = pv_bld_emp_parse(text, name_or_path, e, err);
    free(text);
    return rc;
}

double pv_bld_emp_db(const pv_bld_emp *e, int b, int floor)
{
    double db = e->found[b];
    if (floor < 0)
        return db;
    db += pv_storey_db(floor, e->storey, e->storey_high);
    if (e->has_amp)
        db += e->amp;
    if (e->has_floor)
        db += pv_floor_band_db(e->f0, e->zeta, pv_band_lo(b), pv_band_hi(b));
    return db;
}

int pv_bld_band_of(double f)
{
    for (int b = 0; b < PV_NBANDS; b++)
        if (f < pv_band_hi(b))
            return b;
    return PV_NBANDS - 1;
}

char pv_bld_emp_grade(const pv_bld_emp *e, int floor)
{
    char g = 'C';
    for (int b = 0; b < PV_NBANDS; b++)
        g = worse(g, e->found_grade[b]);
    if (floor >= 0) {
        if (floor > 0) g = worse(g, e->storey_grade);
        if (floor > 5) g = worse(g, e->storey_high_grade);
        if (e->has_amp) g = worse(g, e->amp_grade);
        if (e->has_floor) g = worse(g, e->floor_grade);
    }
    return g;
}
