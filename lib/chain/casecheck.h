/* Whether two inputs that a tool combines describe one case, key by key.
 *
 * The case of a frame is its metadata without axes, history lines and per-q
 * keys (qstream.h). Two inputs belong together when every case key of either
 * is in the other with the same value, except the keys of an explicit list
 * of what may differ between them (a name ending in '.' stands for every key
 * it begins: "error."). A key that one has and the other lacks is a
 * difference too, so a new kind of case key is compared without being listed
 * here. The refusal names the key and both values.
 *
 * PV_CASE_ACCURACY lists what only sets the accuracy of one physical case
 * (grid, modes, tolerances and their estimates); every list below includes it. */
#ifndef PV_CASECHECK_H
#define PV_CASECHECK_H

#include "frame.h"

extern const char *const PV_CASE_ACCURACY[];
/* a grid of load frequencies (pvrlevels, pvrsample): the load frequency */
extern const char *const PV_CASE_GRID_DIFFER[];
/* the passages of a timetable (pvassess): train, speed and what pvifft chose */
extern const char *const PV_CASE_PASSAGE_DIFFER[];

/* 0 when m (named name) and ref (named refname) agree on every case key
 * outside differ (NULL-terminated, PV_CASE_ACCURACY always included), else a
 * usage error naming the first key that differs. */
int pv_case_check(const pv_meta *ref, const char *refname, const pv_meta *m, const char *name,
                  const char *const *differ, pv_err *err);

/* A label a file declares against the data it points at: train (a name or the
 * first word of the name the train carries, train.name; case aside) and speed
 * (m/s, to 1e-6 of it) against the history's train.name and load.speed. where
 * names the label's line in messages, name the history. */
int pv_case_check_labels(const pv_meta *m, const char *name, const char *where, const char *train, double speed,
                         pv_err *err);

#endif
