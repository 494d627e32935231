/* A timetable for an assessment (docs/ASSESSMENT.md): one line per train
 * type and speed, '#' comments:
 *
 *   passage train=ice3 speed=300km/h day=40 night=6 history=ice3-300.pv
 *
 * day, night: passages in the day (16 h) and night (8 h) periods; spread: the coefficient of variation of the passages' maxima
 * (NS 8176's statistics; 0: the model's passages are all alike); history:
 * the predicted history of one passage (pvifft's frame; relative paths from
 * the timetable's directory); name: the row's label (default train@speed).
 * Errors name FILE:LINE. */
#ifndef PV_TIMETABLE_H
#define PV_TIMETABLE_H

#include <stddef.h>

#include "pv_common.h"

#define PV_TIMETABLE_ROWS 64

typedef struct {
    char name[64], train[64], history[1024];
    double speed;             /* m/s */
    double day, night;        /* passages per period */
    double spread;            /* coefficient of variation of the maxima */
} pv_timetable_row;

typedef struct {
    size_t n;
    pv_timetable_row row[PV_TIMETABLE_ROWS];
} pv_timetable;

int pv_timetable_parse(const char *text, const char *name, const char *dir, pv_timetable *t, pv_err *err);
int pv_timetable_load(const char *path, pv_timetable *t, pv_err *err);

#endif
