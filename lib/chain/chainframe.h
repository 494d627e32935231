/* Frame helpers shared by the end of the chain (pvload, pvifft, pvstat):
 * reading the categorical axes of a frame by name, and carrying the case
 * metadata from an input frame to an output frame. */
#ifndef PV_CHAINFRAME_H
#define PV_CHAINFRAME_H

#include "frame.h"

#define PV_CHAIN_MAX_AXES 5

/* The axes of a frame, checked against the expected labels in order
 * (NULL-terminated list, e.g. {"component", "receiver", "hydraulic", NULL}):
 * their count, labels and sizes must match the payload. what names the
 * frame in messages ("a.pv frame 3"). Caller frees with pv_chain_axes_free. */
typedef struct {
    int n;
    pv_axis ax[PV_CHAIN_MAX_AXES];
} pv_chain_axes;

int pv_chain_axes_get(const pv_frame *f, const char *const *labels, const char *what,
                      pv_chain_axes *ca, pv_err *err);
void pv_chain_axes_free(pv_chain_axes *ca);

/* 1 when two categorical axes hold the same names in the same order. */
int pv_axis_same_labels(const pv_axis *a, const pv_axis *b);
/* "a,b,c" of a categorical axis into buf. */
void pv_axis_join(const pv_axis *a, char *buf, size_t cap);

/* Appends the metadata of src to dst except the axis keys, the keys listed
 * in drop (NULL-terminated, may be NULL) and, if !history, history lines. */
int pv_meta_copy_case(pv_meta *dst, const pv_meta *src, const char *const *drop, int history);

/* Numbers equal to a relative tolerance (and both finite). */
int pv_same_number(double a, double b, double rtol);

#endif
