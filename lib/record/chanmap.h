/* Which channel of a record is which component at which receiver, and in
 * what unit (pvimport's map=, unit=, scale=, gain=; docs/MEASURED.md):
 *
 *   map=HHZ:vz@y16:z0,HHN:vy@y16:z0     channel:component@receiver, comma list
 *
 * A receiver is named as the predictions name theirs, y<Y>:z<Z> in metres,
 * which places it (receivers.y, receivers.z); "@receiver" may be left to
 * the default receiver. Components: ux uy uz vx vy vz ax ay az pf. */
#ifndef PV_CHANMAP_H
#define PV_CHANMAP_H

#include <stddef.h>

#include "pv_common.h"
#include "record.h"

#define PV_MAP_MAX PV_REC_MAX_CHANNELS

typedef struct {
    char channel[PV_REC_NAME_MAX];
    char comp[4];      /* "vz" */
    int comp_order;    /* 0 displacement, 1 velocity, 2 acceleration, 3 pressure */
    char receiver[80]; /* as written */
    double y, z;
    char unit[24];     /* the channel's unit as given or read */
    int unit_order;    /* as comp_order */
    double to_si;      /* SI per unit */
    double scale;      /* units per file value (scale / gain) */
} pv_map_entry;

/* Parses map= into e[0..*n); def_receiver for entries without '@' (NULL or
 * "": an error). Refuses a component or a (component, receiver) twice. */
int pv_map_parse(const char *text, const char *def_receiver, pv_map_entry *e, size_t *n, pv_err *err);

/* A unit name ("mm/s", "m/s^2", "g", "kPa", ...) to its order and SI factor. */
int pv_unit_lookup(const char *name, int *order, double *to_si);

/* "y16:z0" -> 16, 0; -1 when the name does not say a position. */
int pv_receiver_position(const char *name, double *y, double *z);

/* The SI unit of an order ("m", "m/s", "m/s^2", "Pa"). */
const char *pv_order_unit(int order);

#endif
