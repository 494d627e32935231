/* Channel maps and units of measured records (chanmap.h). */
#include "chanmap.h"
#include "units.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct {
    const char *name;
    int order;
    double si;
} units[] = {
    {"m", 0, 1},        {"mm", 0, 1e-3},       {"um", 0, 1e-6},    {"m/s", 1, 1},    {"mm/s", 1, 1e-3},
    {"um/s", 1, 1e-6},  {"nm/s", 1, 1e-9},     {"in/s", 1, 0.0254}, {"m/s^2", 2, 1}, {"m/s2", 2, 1},
    {"mm/s^2", 2, 1e-3}, {"mm/s2", 2, 1e-3},   {"g", 2, 9.80665},  {"Pa", 3, 1},     {"kPa", 3, 1e3},
};

int pv_unit_lookup(const char *name, int *order, double *to_si)
{
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (!strcmp(units[i].name, name)) {
            *order = units[i].order;
            *to_si = units[i].si;
            return 0;
        }
    return -1;
}

const char *pv_order_unit(int order)
{
    static const char *const si[] = {"m", "m/s", "m/s^2", "Pa"};
    return order >= 0 && order <= 3 ? si[order] : "";
}

int pv_receiver_position(const char *name, double *y, double *z)
{
    if (name[0] != 'y')
        return -1;
    size_t ny, nz; /* the one decimal reader (units.h): y0x10:z0 is no position */
    if (pv_decimal_read(name + 1, y, &ny) != PV_DEC_OK || name[1 + ny] != ':' || name[2 + ny] != 'z')
        return -1;
    const char *zs = name + 3 + ny;
    if (pv_decimal_read(zs, z, &nz) != PV_DEC_OK || zs[nz] || fabs(*y) > 1e6 || fabs(*z) > 1e6)
        return -1;
    return 0;
}

static int comp_order(const char *c)
{
    if (!strcmp(c, "pf"))
        return 3;
    if (strlen(c) != 2 || !strchr("xyz", c[1]) || !c[1])
        return -1;
    const char *o = strchr("uva", c[0]);
    return o && c[0] ? (int)(o - "uva") : -1;
}

/* One "channel:component@receiver" word. */
static int parse_entry(const char *w, const char *def_receiver, pv_map_entry *e, pv_err *err)
{
    memset(e, 0, sizeof *e);
    const char *colon = strchr(w, ':');
    if (!colon || colon == w)
        return pv_fail(err, PV_ERR_USAGE, "map=: '%s' is not channel:component@receiver", w);
    size_t nc = (size_t)(colon - w);
    if (nc >= sizeof e->channel)
        return pv_fail(err, PV_ERR_USAGE, "map=: the channel name in '%s' is too long", w);
    memcpy(e->channel, w, nc);
    const char *comp = colon + 1, *at = strchr(comp, '@');
    size_t ncomp = at ? (size_t)(at - comp) : strlen(comp);
    if (ncomp >= sizeof e->comp)
        return pv_fail(err, PV_ERR_USAGE, "map=: '%.*s' is not one of ux uy uz vx vy vz ax ay az pf", (int)ncomp, comp);
    memcpy(e->comp, comp, ncomp);
    if ((e->comp_order = comp_order(e->comp)) < 0)
        return pv_fail(err, PV_ERR_USAGE, "map=: '%s' is not one of ux uy uz vx vy vz ax ay az pf", e->comp);
    const char *recv = at ? at + 1 : def_receiver;
    if (!recv || !*recv)
        return pv_fail(err, PV_ERR_USAGE, "map=: '%s' names no receiver (channel:component@y<Y>:z<Z>, or give "
                       "receiver=)", w);
    if (strlen(recv) >= sizeof e->receiver || pv_receiver_position(recv, &e->y, &e->z))
        return pv_fail(err, PV_ERR_USAGE, "map=: receiver '%.80s' is not y<Y>:z<Z> (metres, as the predictions "
                       "name theirs)", recv);
    snprintf(e->receiver, sizeof e->receiver, "%s", recv);
    e->scale = 1;
    return 0;
}

int pv_map_parse(const char *text, const char *def_receiver, pv_map_entry *e, size_t *n, pv_err *err)
{
    *n = 0;
    size_t len = strlen(text);
    if (len == 0)
        return pv_fail(err, PV_ERR_USAGE, "map= is empty");
    char *buf = malloc(len + 1);
    if (!buf)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    memcpy(buf, text, len + 1);
    int rc = 0;
    char *save = NULL;
    for (char *w = strtok_r(buf, ",", &save); w && !rc; w = strtok_r(NULL, ",", &save)) {
        if (*n == PV_MAP_MAX) {
            rc = pv_fail(err, PV_ERR_USAGE, "map=: more than %d channels", PV_MAP_MAX);
            break;
        }
        pv_map_entry *m = &e[*n];
        if ((rc = parse_entry(w, def_receiver, m, err)))
            break;
        for (size_t j = 0; j < *n && !rc; j++) {
            if (!strcmp(e[j].comp, m->comp) && e[j].y == m->y && e[j].z == m->z)
                rc = pv_fail(err, PV_ERR_USAGE, "map=: %s at %s twice", m->comp, m->receiver);
            else if (!strcmp(e[j].channel, m->channel))
                rc = pv_fail(err, PV_ERR_USAGE, "map=: channel %s twice", m->channel);
        }
        (*n)++;
    }
    free(buf);
    if (!rc && *n == 0)
        rc = pv_fail(err, PV_ERR_USAGE, "map= names no channel");
    return rc;
}
