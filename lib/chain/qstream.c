#include "qstream.h"
#include "chainframe.h"
#include "limits.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Keys that differ from one q frame of a case to the next. */
static const char *const PV_FRAME_KEYS[] = {
    PV_KEY_Q, PV_KEY_OMEGA, PV_KEY_Q_INDEX, PV_KEY_Q_SHARD, PV_KEY_PART, "quadrature.nodes", "kernel.table",
    PV_KEY_UNITS, "couple.fz_ground", "couple.rcond", PV_KEY_CASE_ID, NULL,
};

int pv_meta_is_frame_key(const char *key)
{
    for (size_t i = 0; PV_FRAME_KEYS[i]; i++)
        if (strcmp(key, PV_FRAME_KEYS[i]) == 0)
            return 1;
    return 0;
}

static int in_case(const char *key)
{
    return !pv_meta_is_axis_key(key) && !pv_meta_is_history_key(key) && !pv_meta_is_frame_key(key);
}

static int cmp_kv(const void *a, const void *b)
{
    const pv_kv *x = *(const pv_kv *const *)a, *y = *(const pv_kv *const *)b;
    int c = strcmp(x->key, y->key);
    return c ? c : strcmp(x->val, y->val);
}

static uint64_t fnv1a(uint64_t h, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        h ^= (unsigned char)s[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

uint64_t pv_case_fingerprint(const pv_meta *m)
{
    const pv_kv **v = malloc((m->n ? m->n : 1) * sizeof *v);
    if (!v)
        return 0;
    size_t n = 0;
    for (size_t i = 0; i < m->n; i++)
        if (in_case(m->kv[i].key))
            v[n++] = &m->kv[i];
    qsort(v, n, sizeof *v, cmp_kv);
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t i = 0; i < n; i++) {
        h = fnv1a(h, v[i]->key, strlen(v[i]->key));
        h = fnv1a(h, "=", 1);
        h = fnv1a(h, v[i]->val, strlen(v[i]->val));
        h = fnv1a(h, "\n", 1);
    }
    free(v);
    return h ? h : 1;
}

int pv_case_stamp(pv_meta *m)
{
    uint64_t h = pv_case_fingerprint(m);
    if (!h) {
        pv_meta_mark_failed(m, PV_META_CASE_ID);
        return -1;
    }
    return pv_meta_set(m, PV_META_CASE_ID, "%016llx", (unsigned long long)h);
}

void pv_qtrack_init(pv_qtrack *t, const char *name)
{
    memset(t, 0, sizeof *t);
    snprintf(t->name, sizeof t->name, "%s", name ? name : "<stream>");
}

void pv_qtrack_free(pv_qtrack *t)
{
    free(t->seen);
    free(t->shard_seen);
    t->seen = t->shard_seen = NULL;
}

#define PV_QCOUNT_MAX PV_NQ_MAX

static int bit(const unsigned char *b, long i) { return (b[i >> 3] >> (i & 7)) & 1; }
static void set_bit(unsigned char *b, long i) { b[i >> 3] |= (unsigned char)(1u << (i & 7)); }

/* "k/n" with 0 <= k < n <= count. */
static int parse_shard(const char *s, long count, long *k, long *n)
{
    char *end;
    *k = strtol(s, &end, 10);
    if (end == s || *end != '/')
        return -1;
    const char *p = end + 1;
    *n = strtol(p, &end, 10);
    if (end == p || *end || *n < 1 || *n > count || *k < 0 || *k >= *n)
        return -1;
    return 0;
}

static long block_lo(long count, long k, long n) { return (long)((int64_t)count * k / n); }

int pv_meta_put_qframe(pv_meta *m, const pv_qframe *f)
{
    int rc = pv_meta_set(m, PV_KEY_Q, "%.17g", f->q);
    rc |= pv_meta_set(m, PV_KEY_OMEGA, "%.17g", f->omega);
    rc |= pv_meta_set(m, PV_KEY_Q_INDEX, "%ld", f->index);
    rc |= pv_meta_set(m, PV_KEY_Q_COUNT, "%ld", f->count);
    if (f->dq > 0) rc |= pv_meta_set(m, PV_KEY_Q_DQ, "%.17g", f->dq);
    if (f->shards > 1) rc |= pv_meta_set(m, PV_KEY_Q_SHARD, "%ld/%ld", f->shard, f->shards);
    if (f->half) rc |= pv_meta_set(m, PV_KEY_Q_HALF, "conj");
    return rc ? -1 : 0;
}

int pv_meta_get_qframe(const pv_meta *m, pv_qframe *f, pv_err *err)
{
    memset(f, 0, sizeof *f);
    f->shards = 1;
    if (pv_meta_get_long(m, PV_KEY_Q_COUNT, &f->count) || f->count < 1 || f->count > PV_QCOUNT_MAX)
        return pv_fail(err, PV_ERR_FORMAT, "bad or missing '%s' (1 .. %ld)", PV_KEY_Q_COUNT,
                       (long)PV_QCOUNT_MAX);
    if (pv_meta_get_long(m, PV_KEY_Q_INDEX, &f->index) || f->index < 0 || f->index >= f->count)
        return pv_fail(err, PV_ERR_FORMAT, "bad or missing '%s' (0 .. q.count - 1 = %ld)",
                       PV_KEY_Q_INDEX, f->count - 1);
    if (pv_meta_get_double(m, PV_KEY_Q, &f->q) || pv_meta_get_double(m, PV_KEY_OMEGA, &f->omega))
        return pv_fail(err, PV_ERR_FORMAT, "bad or missing '%s' or '%s'", PV_KEY_Q, PV_KEY_OMEGA);
    if (pv_meta_get(m, PV_KEY_Q_DQ) && (pv_meta_get_double(m, PV_KEY_Q_DQ, &f->dq) || !(f->dq > 0)))
        return pv_fail(err, PV_ERR_FORMAT, "'%s' is not a number > 0", PV_KEY_Q_DQ);
    const char *sh = pv_meta_get(m, PV_KEY_Q_SHARD);
    if (sh && parse_shard(sh, f->count, &f->shard, &f->shards))
        return pv_fail(err, PV_ERR_FORMAT, "%s='%s' is not k/n with 0 <= k < n <= q.count",
                       PV_KEY_Q_SHARD, sh);
    const char *half = pv_meta_get(m, PV_KEY_Q_HALF);
    if (half && strcmp(half, "conj") != 0)
        return pv_fail(err, PV_ERR_FORMAT, "%s='%s': the only symmetry known is 'conj'", PV_KEY_Q_HALF, half);
    if (half && !(f->q > 0 && f->dq > 0))
        return pv_fail(err, PV_ERR_FORMAT, "%s=conj needs q > 0 and q.dq (q = %.17g)", PV_KEY_Q_HALF, f->q);
    f->half = half != NULL;
    return 0;
}

int pv_qtrack_add(pv_qtrack *t, const pv_meta *m, const char *what, pv_qframe *out, pv_err *err)
{
    pv_qframe qf;
    pv_err e = {0};
    if (pv_meta_get_qframe(m, &qf, &e))
        return pv_fail(err, e.cls, "%s: %s", what, e.msg);
    long qc = qf.count, qi = qf.index, k = qf.shard, n = qf.shards;
    const char *sh = pv_meta_get(m, PV_KEY_Q_SHARD);
    if (qi < block_lo(qc, k, n) || qi >= block_lo(qc, k + 1, n))
        return pv_fail(err, PV_ERR_FORMAT, "%s: q.index %ld lies outside shard %ld/%ld", what, qi, k, n);
    uint64_t fp = pv_case_fingerprint(m);
    if (!fp)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    if (!t->started) {
        t->count = qc;
        t->shards = n;
        t->fp = fp;
        t->seen = calloc((size_t)(qc + 7) / 8, 1);
        t->shard_seen = calloc((size_t)n, 1);
        if (!t->seen || !t->shard_seen)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory for a grid of %ld q", qc);
        t->started = 1;
    } else {
        if (qc != t->count)
            return pv_fail(err, PV_ERR_FORMAT, "%s: q.count = %ld, the stream began with %ld: frames "
                           "of different q grids", what, qc, t->count);
        if (n != t->shards)
            return pv_fail(err, PV_ERR_FORMAT, "%s: q.shard '%s' belongs to a split in %ld, the stream "
                           "began with a split in %ld", what, sh, n, t->shards);
        if (fp != t->fp)
            return pv_fail(err, PV_ERR_FORMAT,
                           "%s: describes another case than the stream's first frame (case %016llx, "
                           "first %016llx: soil, load, receivers, hydraulic cases or grid differ; "
                           "pvinfo shows both)", what, (unsigned long long)fp,
                           (unsigned long long)t->fp);
    }
    if (bit(t->seen, qi))
        return pv_fail(err, PV_ERR_FORMAT, "%s: q.index %ld arrives a second time", what, qi);
    set_bit(t->seen, qi);
    t->shard_seen[k] = 1;
    t->frames++;
    if (out)
        *out = qf;
    return 0;
}

long pv_qtrack_first_missing(const pv_qtrack *t)
{
    for (long i = 0; t->started && i < t->count; i++)
        if (!bit(t->seen, i))
            return i;
    return -1;
}

int pv_qtrack_finish(const pv_qtrack *t, int need_all, pv_err *err)
{
    if (!t->started)
        return 0;
    for (long k = 0; k < t->shards; k++) {
        long lo = block_lo(t->count, k, t->shards), hi = block_lo(t->count, k + 1, t->shards);
        if (!t->shard_seen[k]) {
            if (need_all)
                return pv_fail(err, PV_ERR_FORMAT,
                               "%s: incomplete: shard %ld/%ld (q.index %ld .. %ld) is missing; "
                               "concatenate every shard", t->name, k, t->shards, lo, hi - 1);
            continue;
        }
        long have = 0, miss = -1;
        for (long i = lo; i < hi; i++) {
            if (bit(t->seen, i))
                have++;
            else if (miss < 0)
                miss = i;
        }
        if (miss >= 0)
            return pv_fail(err, PV_ERR_FORMAT,
                           "%s: incomplete: %ld of the %ld q frames%s arrived, q.index %ld is the first "
                           "missing (an interrupted run upstream?)", t->name, have, hi - lo,
                           t->shards > 1 ? " of its shard" : "", miss);
    }
    return 0;
}

int pv_q_stream_read(pv_reader *rd, const char *name, pv_kind kind, const char *tool, pv_q_take_fn take, void *ctx,
                     double *dq, pv_err *err)
{
    pv_qtrack track;
    pv_qtrack_init(&track, name);
    pv_frame f;
    memset(&f, 0, sizeof f);
    long k = 0;
    double *q = NULL, dq_meta = 0;
    int rc, fail = 0, half = 0;
    while (!fail && (rc = pv_read(rd, &f, err)) == 1) {
        char what[300];
        snprintf(what, sizeof what, "%s frame %ld", name, k++);
        pv_qframe qf;
        fail = pv_frame_expect_kind(&f, kind, tool, err) || pv_qtrack_add(&track, &f.meta, what, &qf, err);
        if (!fail && !q && !(q = calloc((size_t)track.count, sizeof *q)))
            fail = pv_fail(err, PV_ERR_RUNTIME, "out of memory for a grid of %ld q", track.count);
        if (!fail) {
            q[qf.index] = qf.q;
            dq_meta = qf.dq;
            half = qf.half;
            fail = take(&f, what, &qf, ctx, err) != 0;
        }
        pv_frame_free(&f);
    }
    if (!fail && rc < 0)
        fail = 1;
    if (!fail && k == 0)
        fail = pv_fail(err, PV_ERR_FORMAT, "%s: no frames (an empty stream)", name);
    if (!fail)
        fail = pv_qtrack_finish(&track, 1, err) != 0;
    if (!fail)
        fail = pv_q_grid_check(q, track.count, dq_meta, half, name, dq, err) != 0;
    if (!fail && dq_meta > 0)
        *dq = dq_meta; /* checked against the values; the writer's own number */
    free(q);
    pv_qtrack_free(&track);
    return fail ? -1 : 0;
}

int pv_q_grid_check(const double *q, long nq, double dq_meta, int half, const char *name, double *dq_out,
                    pv_err *err)
{
    double dq = nq > 1 ? (q[nq - 1] - q[0]) / (double)(nq - 1) : dq_meta;
    if (!(dq > 0) || !isfinite(dq))
        return pv_fail(err, PV_ERR_FORMAT, "%s: the q grid does not increase (dq = %g)", name, dq);
    for (long n = 0; n < nq; n++)
        if (!(fabs(q[n] - (q[0] + (double)n * dq)) <= 1e-6 * dq))
            return pv_fail(err, PV_ERR_FORMAT, "%s: q is not uniform (q[%ld] = %.10g, expected %.10g): "
                           "pvkernel's grid is wanted", name, n, q[n], q[0] + (double)n * dq);
    if (dq_meta > 0 && !pv_same_number(dq, dq_meta, 1e-6))
        return pv_fail(err, PV_ERR_FORMAT, "%s: the q spacing %.10g disagrees with q.dq = %.10g", name, dq,
                       dq_meta);
    if (half && !(fabs(q[0] - 0.5 * dq) <= 1e-6 * dq))
        return pv_fail(err, PV_ERR_FORMAT, "%s: q.half=conj, but the grid starts at q = %.10g, not dq/2 = %.10g",
                       name, q[0], 0.5 * dq);
    *dq_out = dq;
    return 0;
}

int pv_check_load(double V, double omega, const char *what, pv_err *err)
{
    if (!(V >= PV_SPEED_MIN && V <= PV_SPEED_MAX))
        return pv_fail(err, PV_ERR_FORMAT, "%s: load.speed = %g m/s lies outside [%g, %g] m/s", what, V, PV_SPEED_MIN,
                       PV_SPEED_MAX);
    if (!(fabs(omega) <= 2 * M_PI * PV_LOAD_FREQ_MAX))
        return pv_fail(err, PV_ERR_FORMAT, "%s: load.omega = %g rad/s lies outside |f0| <= %g Hz", what, omega,
                       PV_LOAD_FREQ_MAX);
    return 0;
}
