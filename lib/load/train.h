/* Trains as axle layouts, and the axle sum that turns the response to one
 * moving axle into the response to a whole train (docs/TRAINS.md).
 *
 * An axle k sits pos_k metres behind the first axle (pos_0 = 0, increasing)
 * and carries the static load F_k (N). In the project's convention the load
 * moves in +x and the first axle passes x = 0 at t = 0, so axle k is at
 * x = V t + x_k with x_k = -pos_k <= 0 and passes x = 0 at t = pos_k / V.
 * The axle sum is S(q) = sum_k F_k exp(-i q x_k) = sum_k F_k exp(i q pos_k). */
#ifndef PV_TRAIN_H
#define PV_TRAIN_H

#include <complex.h>

#include "pv_common.h"

typedef struct {
    double pos;  /* m behind the first axle, >= 0 */
    double load; /* N, > 0 */
} pv_axle;

typedef struct {
    char name[64];
    char source[160]; /* file name or "preset" */
    size_t n;
    pv_axle *ax; /* owned */
} pv_train;

/* Parses a train file's text (docs/TRAINS.md). fname names it in messages,
 * which read "FILE:LINE: what is wrong". */
int pv_train_parse(const char *text, const char *fname, pv_train *t, pv_err *err);
/* Reads and parses a train file (at most 1 MiB). */
int pv_train_read_file(const char *path, pv_train *t, pv_err *err);
/* A built-in train (pv_train_preset_names lists them). These and
 * pv_train_get live in trainpreset.c, above the rest (train.c), which
 * knows nothing of the presets. */
int pv_train_preset(const char *name, pv_train *t, pv_err *err);
#define PV_TRAIN_PRESETS "paper5|ice3|thalys|tgv|x2000|single" /* the preset names */
const char *pv_train_preset_names(void);                  /* PV_TRAIN_PRESETS */
/* The preset by name, else the file at that path. */
int pv_train_get(const char *name_or_path, pv_train *t, pv_err *err);
void pv_train_free(pv_train *t);

/* Checks the rules every train obeys (also for presets): n >= 1, pos_0 = 0,
 * strictly increasing positions, finite positive loads. where prefixes the
 * message ("name"). */
int pv_train_check(const pv_train *t, pv_err *err);

double pv_train_length(const pv_train *t);     /* first to last axle, m */
double pv_train_total_load(const pv_train *t); /* N */
/* S(q) = sum_k F_k exp(i q pos_k), N. */
double complex pv_train_sum(const pv_train *t, double q);
/* Writes the train in the train-file format into buf (snprintf semantics:
 * returns the length it needs). */
size_t pv_train_format(const pv_train *t, char *buf, size_t cap);

/* Building blocks for layouts: appends one axle (pos, load) with growth. */
int pv_train_push(pv_train *t, double pos, double load, pv_err *err);

#endif
