/* One load frequency's loaded stream of the roughness chain (pvrough's forces
 * through pvload forces=): the response per m of a roughness
 * exp(-i Omega x / V), read whole and checked, for the tools that combine a
 * grid of them with a roughness spectrum (pvrlevels, pvrsample). */
#ifndef PV_DYNRUN_H
#define PV_DYNRUN_H

#include <complex.h>

#include "chainframe.h"
#include "frameset.h"
#include "qstream.h"

typedef struct {
    char name[256];      /* the stream's name, for messages */
    pv_frame first;      /* the first q frame's metadata and axes (payload kept in L) */
    pv_chain_axes ca;    /* its component, receiver, hydraulic and harmonic axes */
    double omega, V, length, dq; /* dq: the spacing of the q values (pv_q_grid_check) */
    long nq;             /* q.count */
    size_t nval;         /* values per q: components x receivers x cases */
    double *q;           /* q of each index */
    double complex *L;   /* nq x nval, by q.index, each as the frame's payload */
} pv_dyn_run;

/* Reads the whole stream rd (named name in messages; tool names the reader):
 * loaded frames with load.dynamic, q over the whole grid (not a q > 0 half),
 * one harmonic, one load.omega. */
int pv_dyn_run_read(pv_reader *rd, const char *name, const char *tool, pv_dyn_run *R, pv_err *err);
void pv_dyn_run_free(pv_dyn_run *R);

/* The series of component c, receiver r, case h: its value at q.index n is
 * at [n * R->nval]. */
static inline const double complex *pv_dyn_run_series(const pv_dyn_run *R, size_t c, size_t r, size_t h)
{
    size_t nc = R->ca.ax[0].n, nr = R->ca.ax[1].n;
    return R->L + c + nc * (r + nr * h);
}

/* The value of component c, receiver r, case h at q.index n. */
static inline double complex pv_dyn_run_at(const pv_dyn_run *R, long n, size_t c, size_t r, size_t h)
{
    return pv_dyn_run_series(R, c, r, h)[(size_t)n * R->nval];
}

/* One-third-octave band b of the base-ten series: centre 10^(b/10) Hz,
 * edges 10^(b/10 -+ 0.05) (b = 0: 1 Hz, b = 19: 80 Hz). */
double pv_third_octave_lo(int b);
double pv_third_octave_hi(int b);

/* The band energies of the velocity of component c (a displacement) per m^2
 * of roughness: E[b + nb (r + nr h)] += (1/2pi) sum_n |w_n L(q_n)|^2 dq / V
 * over the q whose receiver frequency |w_n| / 2pi = |Omega + q_n V| / 2pi
 * lies in band b (0 <= b < nb, pv_third_octave_lo/hi), per receiver r and
 * case h; E (nb x receivers x cases) is added to. */
void pv_dyn_run_band_energies(const pv_dyn_run *R, size_t c, int nb, double *E);

/* Reads the file at path ("-": standard input) as pv_dyn_run_read does. */
int pv_dyn_run_read_file(const char *path, const char *tool, pv_dyn_run *R, pv_err *err);

/* 0 when b is a's case at another load frequency: the same receivers, cases
 * and speed, and every case key the same but those of PV_CASE_GRID_DIFFER
 * (casecheck.h); else a message naming b, the key and both values. */
int pv_dyn_run_same_case(const pv_dyn_run *a, const pv_dyn_run *b, pv_err *err);

/* A grid of load frequencies: reads the loaded streams at paths[0..n-1] one at
 * a time, the first into *first (kept whole; the caller frees it), each later
 * one checked against it (pv_dyn_run_same_case) and handed to take(R, j, ctx,
 * err), which may keep it by copying *R and emptying it (else it is freed);
 * take(first, 0, ...) too, which must not empty it. Memory: the first input
 * and one more, unless take keeps them. */
typedef int (*pv_dyn_take_fn)(pv_dyn_run *R, size_t j, void *ctx, pv_err *err);
int pv_dyn_grid_read(const char *const *paths, size_t n, const char *tool, pv_dyn_run *first, pv_dyn_take_fn take,
                     void *ctx, pv_err *err);

#endif
