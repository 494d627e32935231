/* What makes frames belong together, and whether a q stream is whole.
 *
 * The case of a frame is all its metadata except the axes, the history lines
 * and the keys that change from one q frame to the next (PV_FRAME_KEYS in
 * qstream.c: q, omega, q.index, q.shard, part, quadrature.nodes, units, the
 * per-q diagnostics of pvcouple). Its fingerprint is a 64-bit FNV-1a hash of
 * those key=value lines, sorted; writers stamp it as case.id, readers
 * recompute it and refuse a frame whose case differs from the first one's,
 * so streams of different soils, receivers, hydraulic orders or grids cannot
 * be mixed silently.
 *
 * A q stream is whole when, for each shard it holds (q.shard = "k/n", absent
 * for an unsharded stream), every q.index of that shard's block
 * [q.count k / n, q.count (k+1) / n) arrived exactly once. Tools that need the
 * whole grid (pvifft) also need every shard. */
#ifndef PV_QSTREAM_H
#define PV_QSTREAM_H

#include <stdint.h>

#include "chainkeys.h"
#include "frame.h"

#define PV_META_CASE_ID PV_KEY_CASE_ID

/* What a q frame says of itself, read and checked in one place. */
typedef struct {
    double q, omega;
    double dq;         /* 0: absent (an explicit q list) */
    long index, count; /* 0 <= index < count <= PV_NQ_MAX */
    long shard, shards; /* 0/1 when unsharded */
    int half;           /* q.half=conj: the q > 0 half of a grid of 2 count samples */
} pv_qframe;

/* Writes q, omega, q.index, q.count, q.dq (if > 0), q.shard (if shards > 1) and
 * q.half (if half). */
int pv_meta_put_qframe(pv_meta *m, const pv_qframe *f);
/* Reads and checks them; the message names the key that is missing or bad. */
int pv_meta_get_qframe(const pv_meta *m, pv_qframe *f, pv_err *err);

/* 1 for a key that varies between the q frames of one case. */
int pv_meta_is_frame_key(const char *key);
/* The case fingerprint of m (see above); 0 on out of memory (never a real hash). */
uint64_t pv_case_fingerprint(const pv_meta *m);
/* Sets case.id to the fingerprint, as 16 hex digits. */
int pv_case_stamp(pv_meta *m);

/* The q frames seen in one stream. */
typedef struct {
    char name[256];      /* stream name for messages */
    int started;
    uint64_t fp;         /* case fingerprint of the first frame */
    long count;          /* q.count */
    long shards;         /* n of q.shard (1 if absent) */
    unsigned char *seen; /* bitmap of q.index */
    unsigned char *shard_seen;
    long frames;
} pv_qtrack;

void pv_qtrack_init(pv_qtrack *t, const char *name);
/* Records one q frame: checks its case against the first frame's, q.count,
 * q.shard and q.index (in range, not seen before). what names the frame in
 * messages. *qf (may be NULL) receives what the frame says of its q. */
int pv_qtrack_add(pv_qtrack *t, const pv_meta *m, const char *what, pv_qframe *qf, pv_err *err);
/* At the end of the stream: every shard present is complete; need_all: every
 * q of the grid is present. */
int pv_qtrack_finish(const pv_qtrack *t, int need_all, pv_err *err);
/* How many q frames arrived, and the first missing q.index of the grid (-1 if none). */
long pv_qtrack_first_missing(const pv_qtrack *t);
void pv_qtrack_free(pv_qtrack *t);

/* Reads a whole q stream from rd (named name in messages): every frame must
 * be of kind `kind` (tool names the reader in that message), is recorded by
 * a pv_qtrack and handed to take(f, what, qf, ctx, err), what = "NAME frame
 * K"; take may keep f's payload by emptying f. The stream must hold frames
 * and every q of its grid, and the grid's values pass pv_q_grid_check; *dq
 * receives its spacing (q.dq when given, checked against the values). Returns take's, the reader's or the grid's error. */
/* The q values of a whole grid, by q.index (nq >= 1): increasing and uniform,
 * q_n = q_0 + n dq to 1e-6 dq, the spacing agreeing with q.dq (dq_meta > 0,
 * to 1e-6; 0: absent) and, for a q.half=conj grid, starting at dq/2. Every
 * reader that sums over q or takes a count or scale from the grid checks it
 * here, so metadata that disagrees with its own values is refused, not
 * trusted. *dq receives the spacing of the values (q.dq for one q). */
int pv_q_grid_check(const double *q, long nq, double dq_meta, int half, const char *name, double *dq,
                    pv_err *err);

/* The speed V (m/s) and load frequency Omega (rad/s) a stream says it was
 * made at, inside the limits every tool applies (limits.h): they scale the
 * sums and set the time grids of the tools that read them. */
int pv_check_load(double V, double omega, const char *what, pv_err *err);

typedef int (*pv_q_take_fn)(pv_frame *f, const char *what, const pv_qframe *qf, void *ctx, pv_err *err);
int pv_q_stream_read(pv_reader *rd, const char *name, pv_kind kind, const char *tool, pv_q_take_fn take, void *ctx,
                     double *dq, pv_err *err);

#endif
