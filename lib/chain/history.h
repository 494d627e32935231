/* A history frame (pvifft's output) as the tools that measure it read it:
 * the t x component x receiver x hydraulic payload, checked, with the
 * receivers' positions and pvifft's error estimates. */
#ifndef PV_HISTORY_H
#define PV_HISTORY_H

#include "chainframe.h"

#define PV_HISTORY_DT_MIN 1e-9 /* s */
#define PV_HISTORY_DT_MAX 1e4  /* s */
#define PV_HISTORY_T_MAX 1e9   /* s: a record's length */

typedef struct {
    pv_frame f;
    char where[300]; /* "a.pv frame 3", for messages */
    pv_chain_axes ca;
    size_t N, nc, nr, nh;
    double dt, t0;
    double *y, *z; /* receivers */
    double *err;   /* pvifft's error.estimate per receiver; NULL if the frame has none */
} pv_history;

/* Checks h->f (read, with h->where set) and fills the rest; tool names the
 * caller in messages. pv_history_clear frees all of it for the next frame. */
int pv_history_load(pv_history *h, const char *tool, pv_err *err);
void pv_history_clear(pv_history *h);

/* The series of component c, receiver r, hydraulic case k. */
static inline const double *pv_history_series(const pv_history *h, size_t c, size_t r, size_t k)
{
    return (const double *)h->f.data + h->N * (c + h->nc * (r + h->nr * k));
}

#endif
