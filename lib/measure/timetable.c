/* Timetable files (timetable.h). */
#include "timetable.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "textfile.h"
#include "units.h"

typedef struct {
    pv_timetable *t;
    const char *dir;
} reading;

static int set_text(char *dst, size_t len, const char *key, const char *val, pv_err *err)
{
    if (!*val)
        return pv_fail(err, PV_ERR_USAGE, "%s= is empty", key);
    if (strlen(val) >= len)
        return pv_fail(err, PV_ERR_USAGE, "%s=%.40s...: longer than %zu characters", key, val, len - 1);
    snprintf(dst, len, "%s", val);
    return 0;
}

static int set_count(double *dst, const char *key, const char *val, pv_err *err)
{
    double v;
    if (pv_parse_quantity(val, PV_U_NONE, &v, err))
        return -1;
    if (!(v >= 0 && v <= 1e5))
        return pv_fail(err, PV_ERR_USAGE, "%s=%s: passages per period lie in [0, 100000]", key, val);
    *dst = v;
    return 0;
}

static int row_line(char *line, void *ctx, pv_err *err)
{
    reading *r = ctx;
    char *save = NULL, *word = strtok_r(line, " \t\r", &save);
    if (strcmp(word, "passage"))
        return pv_fail(err, PV_ERR_USAGE, "'%s': a line is 'passage key=value ...'", word);
    if (r->t->n == PV_TIMETABLE_ROWS)
        return pv_fail(err, PV_ERR_USAGE, "more than %d passage lines", PV_TIMETABLE_ROWS);
    pv_timetable_row row = {.speed = NAN, .day = NAN, .night = NAN};
    char history[sizeof row.history] = "";
    for (char *kv = strtok_r(NULL, " \t\r", &save); kv; kv = strtok_r(NULL, " \t\r", &save)) {
        char *eq = strchr(kv, '=');
        if (!eq || eq == kv)
            return pv_fail(err, PV_ERR_USAGE, "'%s' is not key=value", kv);
        *eq = 0;
        const char *key = kv, *val = eq + 1;
        int rc;
        if (!strcmp(key, "train"))
            rc = set_text(row.train, sizeof row.train, key, val, err);
        else if (!strcmp(key, "name"))
            rc = set_text(row.name, sizeof row.name, key, val, err);
        else if (!strcmp(key, "history"))
            rc = set_text(history, sizeof history, key, val, err);
        else if (!strcmp(key, "speed")) {
            rc = pv_parse_quantity(val, PV_U_SPEED, &row.speed, err);
            if (!rc && !(row.speed > 0 && row.speed <= 300))
                rc = pv_fail(err, PV_ERR_USAGE, "speed=%s: must lie in (0, 300] m/s", val);
        } else if (!strcmp(key, "day"))
            rc = set_count(&row.day, key, val, err);
        else if (!strcmp(key, "night"))
            rc = set_count(&row.night, key, val, err);
        else if (!strcmp(key, "spread")) {
            rc = pv_parse_quantity(val, PV_U_NONE, &row.spread, err);
            if (!rc && !(row.spread >= 0 && row.spread <= 2))
                rc = pv_fail(err, PV_ERR_USAGE, "spread=%s: a coefficient of variation in [0, 2]", val);
        } else
            rc = pv_fail(err, PV_ERR_USAGE, "unknown key '%s' (train, speed, day, night, spread, history, name)", key);
        if (rc)
            return -1;
    }
    if (!*row.train)
        return pv_fail(err, PV_ERR_USAGE, "a passage needs train= (the train's name)");
    if (isnan(row.speed))
        return pv_fail(err, PV_ERR_USAGE, "a passage needs speed= (m/s or km/h)");
    if (isnan(row.day) || isnan(row.night))
        return pv_fail(err, PV_ERR_USAGE, "a passage needs day= and night= (passages per period)");
    if (!*history)
        return pv_fail(err, PV_ERR_USAGE, "a passage needs history= (the predicted history of one passage)");
    int n = history[0] == '/' || !r->dir || !*r->dir
                ? snprintf(row.history, sizeof row.history, "%s", history)
                : snprintf(row.history, sizeof row.history, "%s/%s", r->dir, history);
    if (n < 0 || (size_t)n >= sizeof row.history)
        return pv_fail(err, PV_ERR_USAGE, "history=%s: the path is too long", history);
    if (!*row.name)
        snprintf(row.name, sizeof row.name, "%.40s@%.0fkm/h", row.train, row.speed * 3.6);
    for (size_t i = 0; i < r->t->n; i++)
        if (!strcmp(r->t->row[i].name, row.name))
            return pv_fail(err, PV_ERR_USAGE, "a second passage named '%s' (give name=)", row.name);
    r->t->row[r->t->n++] = row;
    return 0;
}

int pv_timetable_parse(const char *text, const char *name, const char *dir, pv_timetable *t, pv_err *err)
{
    memset(t, 0, sizeof *t);
    reading r = {t, dir};
    if (pv_text_each_line(text, name, row_line, &r, err))
        return -1;
    if (t->n == 0)
        return pv_fail(err, PV_ERR_USAGE, "%s: no passage lines", name);
    double total = 0;
    for (size_t i = 0; i < t->n; i++)
        total += t->row[i].day + t->row[i].night;
    if (!(total > 0))
        return pv_fail(err, PV_ERR_USAGE, "%s: no passages at all (every day= and night= is 0)", name);
    return 0;
}

int pv_timetable_load(const char *path, pv_timetable *t, pv_err *err)
{
    char *text, dir[1024] = "";
    if (pv_text_file_read(path, path, &text, err))
        return -1;
    const char *slash = strrchr(path, '/');
    if (slash && (size_t)(slash - path) < sizeof dir)
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    int rc = pv_timetable_parse(text, path, dir, t, err);
    free(text);
    return rc;
}
