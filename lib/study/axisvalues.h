/* An axis's values as a study file writes them: lists ("170,200,240km/h",
 * "crust,mezher2016"), ranges ("70:250:10km/h": from, to, step), a file of
 * values one per line; distributions of random axes; small word-list helpers. */
#ifndef PV_AXISVALUES_H
#define PV_AXISVALUES_H

#include <stddef.h>

#include "pv_common.h"
#include "sample.h"
#include "studyfile.h"

int pv_axis_values_parse(const char *text, pv_value **out, size_t *n, pv_err *err);
/* path: where to read; shown: how messages name it */
int pv_axis_values_file(const char *path, const char *shown, pv_value **out, size_t *n, pv_err *err);
/* "normal MEAN SD|P%", "lognormal MEAN COV|P%", "uniform LO HI", each with an
 * optional "truncate LO HI". */
int pv_dist_parse(const char *text, pv_dist *d, pv_err *err);

/* Blank-separated word lists. */
int pv_word_in(const char *list, const char *w);
size_t pv_word_count(const char *list);
const char *pv_word_at(const char *list, size_t k, char *buf, size_t len); /* NULL past the end */

#endif
