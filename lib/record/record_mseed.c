/* MiniSEED records through libmseed 2 (record.h). A first pass reads the
 * records' headers only and checks each channel (NET_STA_LOC_CHA) for
 * gaps, overlaps and sample-rate changes (half a sample's tolerance, a
 * 1e-4 relative rate tolerance, as libmseed's own defaults) and that the
 * channels start together at one rate with one sample count; then each
 * channel is decoded record by record from its own pass over the file, so
 * memory holds one record per channel. Every record must start where the
 * last ended: bytes between records or after the last are an error. libmseed's diagnostics (a failed
 * Steim integrity check, a short read) are errors, never warnings on the
 * side: its log goes to a buffer that the error message quotes. */
#include "record.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libmseed.h>

/* libmseed logs through one process-wide hook; the last diagnostic is kept
 * here for the message of the call that caused it. */
static char ms_diag[256];
static void ms_quiet(char *msg) { (void)msg; }
static void ms_capture(char *msg)
{
    size_t n = strcspn(msg, "\n");
    snprintf(ms_diag, sizeof ms_diag, "%.*s", (int)n, msg);
}

typedef struct {
    MSFileParam *fp;
    MSRecord *msr;
    int64_t next; /* next sample of msr to deliver */
} chan_stream;

typedef struct {
    chan_stream ch[PV_REC_MAX_CHANNELS];
    int records;
} ms_state;

typedef struct {
    hptime_t start, expect;
    double rate;
    uint64_t count;
} chan_scan;

static void stream_close(chan_stream *s)
{
    if (s->fp || s->msr)
        ms_readmsr_r(&s->fp, &s->msr, NULL, 0, NULL, NULL, 0, 0, 0);
    s->fp = NULL;
    s->msr = NULL;
}

static int ms_error(const pv_record *r, int rc, long recno, pv_err *err)
{
    return pv_fail(err, PV_ERR_FORMAT, "%s: record %ld: %s%s%s", r->path, recno, ms_errorstr(rc),
                   ms_diag[0] ? ": " : "", ms_diag);
}

/* One record's header against its channel's so far. */
static int scan_record(pv_record *r, chan_scan *cs, MSRecord *msr, long recno, pv_err *err)
{
    double rate = msr_samprate(msr);
    if (!(rate > 0) || !isfinite(rate))
        return pv_fail(err, PV_ERR_FORMAT, "%s: record %ld: sample rate %g", r->path, recno, rate);
    if (msr->encoding == DE_ASCII)
        return pv_fail(err, PV_ERR_FORMAT, "%s: record %ld holds text (ASCII encoding), not samples", r->path, recno);
    if (cs->count == 0) {
        cs->start = msr->starttime;
        cs->rate = rate;
    } else {
        if (fabs(1 - rate / cs->rate) > 1e-4)
            return pv_fail(err, PV_ERR_FORMAT, "%s: record %ld: the sample rate changes from %.9g to %.9g Hz",
                           r->path, recno, cs->rate, rate);
        double off = (double)(msr->starttime - cs->expect) * cs->rate / HPTMODULUS;
        char at[40];
        pv_record_time_text((double)cs->expect / HPTMODULUS, at, sizeof at);
        if (off > 0.5)
            return pv_fail(err, PV_ERR_FORMAT, "%s: record %ld: a gap of %.1f samples at %s", r->path, recno, off, at);
        if (off < -0.5)
            return pv_fail(err, PV_ERR_FORMAT, "%s: record %ld: an overlap of %.1f samples at %s", r->path, recno,
                           -off, at);
    }
    cs->count += (uint64_t)msr->samplecnt;
    cs->expect = cs->start + (hptime_t)llround((double)cs->count / cs->rate * HPTMODULUS);
    return 0;
}

static int channel_of(pv_record *r, const char *src, pv_err *err)
{
    for (size_t c = 0; c < r->nch; c++)
        if (!strcmp(r->name[c], src))
            return (int)c;
    if (r->nch == PV_REC_MAX_CHANNELS)
        return pv_fail(err, PV_ERR_FORMAT, "%s: more than %d channels", r->path, PV_REC_MAX_CHANNELS);
    snprintf(r->name[r->nch], PV_REC_NAME_MAX, "%s", src);
    return (int)r->nch++;
}

/* The headers of every record: channels, start, rate, counts. */
static int scan(pv_record *r, chan_scan *cs, pv_err *err)
{
    MSFileParam *fp = NULL;
    MSRecord *msr = NULL;
    long recno = 0;
    off_t pos = 0, end = 0;
    int rc, fail = 0;
    /* libmseed 2 prints a record it cannot parse with ms_parse_raw, which
     * loops forever on a blockette chain that points back at itself (found
     * by fuzz_mseed): so non-data is skipped by libmseed and refused here,
     * every record having to start where the last ended */
    while ((rc = ms_readmsr_r(&fp, &msr, r->path, 0, &pos, NULL, 1, 0, 0)) == MS_NOERROR) {
        recno++;
        if (pos != end) {
            fail = pv_fail(err, PV_ERR_FORMAT, "%s: %lld bytes at byte %lld are not a MiniSEED record", r->path,
                           (long long)(pos - end), (long long)end) || 1;
            break;
        }
        end = pos + msr->reclen;
        if (msr->samplecnt <= 0)
            continue;
        char src[60];
        msr_srcname(msr, src, 0);
        int c = channel_of(r, src, err);
        if (c < 0 || scan_record(r, &cs[c], msr, recno, err)) {
            fail = 1;
            break;
        }
        if (recno == 1 || !r->encoding[0])
            snprintf(r->encoding, sizeof r->encoding, "%s", ms_encodingstr(msr->encoding));
    }
    if (!fail && rc != MS_ENDOFFILE)
        fail = ms_error(r, rc, recno + 1, err) || 1;
    ms_readmsr_r(&fp, &msr, NULL, 0, NULL, NULL, 0, 0, 0);
    FILE *f = fail ? NULL : fopen(r->path, "rb");
    if (f && !fseeko(f, 0, SEEK_END) && ftello(f) > end)
        fail = pv_fail(err, PV_ERR_FORMAT, "%s: record %ld: %lld bytes after record %ld are not a whole record "
                       "(truncated?)%s%s", r->path, recno + 1, (long long)(ftello(f) - end), recno,
                       ms_diag[0] ? ": " : "", ms_diag) || 1;
    if (f)
        fclose(f);
    if (!fail && r->nch == 0)
        fail = pv_fail(err, PV_ERR_FORMAT, "%s: no MiniSEED record with samples", r->path) || 1;
    return fail ? -1 : 0;
}

static int check_channels(pv_record *r, const chan_scan *cs, pv_err *err)
{
    for (size_t c = 1; c < r->nch; c++) {
        double off = (double)(cs[c].start - cs[0].start) * cs[0].rate / HPTMODULUS;
        if (fabs(1 - cs[c].rate / cs[0].rate) > 1e-4 || fabs(off) > 0.5 || cs[c].count != cs[0].count)
            return pv_fail(err, PV_ERR_FORMAT, "%s: channel %s (%.9g Hz, %llu samples, %+.1f samples from the first) "
                           "and %s (%.9g Hz, %llu samples) are not one record: cut them alike first", r->path,
                           r->name[c], cs[c].rate, (unsigned long long)cs[c].count, off, r->name[0], cs[0].rate,
                           (unsigned long long)cs[0].count);
    }
    if (cs[0].count < 2)
        return pv_fail(err, PV_ERR_FORMAT, "%s: fewer than 2 samples", r->path);
    r->rate = cs[0].rate;
    r->start = (double)cs[0].start / HPTMODULUS;
    r->nsamples = cs[0].count;
    return 0;
}

/* The next sample of channel c, decoding its next record when needed. */
static int next_sample(pv_record *r, ms_state *s, size_t c, double *x, pv_err *err)
{
    chan_stream *cs = &s->ch[c];
    while (!cs->msr || cs->next >= cs->msr->numsamples) {
        ms_diag[0] = '\0';
        int rc = ms_readmsr_r(&cs->fp, &cs->msr, r->path, 0, NULL, NULL, 1, 1, 0); /* skipping: scan's contiguity */
        if (rc != MS_NOERROR)
            return rc == MS_ENDOFFILE ? pv_fail(err, PV_ERR_FORMAT, "%s: channel %s ends early", r->path, r->name[c])
                                      : ms_error(r, rc, -1, err);
        if (ms_diag[0])
            return pv_fail(err, PV_ERR_FORMAT, "%s: channel %s: %s", r->path, r->name[c], ms_diag);
        char src[60];
        msr_srcname(cs->msr, src, 0);
        cs->next = 0;
        if (cs->msr->samplecnt <= 0 || strcmp(src, r->name[c]))
            cs->next = cs->msr->numsamples; /* not this channel's */
        else if (cs->msr->numsamples != cs->msr->samplecnt || !strchr("ifd", cs->msr->sampletype))
            return pv_fail(err, PV_ERR_FORMAT, "%s: channel %s: a record decodes to %lld of its %lld samples",
                           r->path, r->name[c], (long long)cs->msr->numsamples, (long long)cs->msr->samplecnt);
    }
    int64_t i = cs->next++;
    switch (cs->msr->sampletype) {
    case 'i': *x = ((const int32_t *)cs->msr->datasamples)[i]; break;
    case 'f': *x = ((const float *)cs->msr->datasamples)[i]; break;
    default: *x = ((const double *)cs->msr->datasamples)[i]; break;
    }
    return 0;
}

static int ms_read(pv_record *r, double *buf, size_t n, size_t *got, pv_err *err)
{
    ms_state *s = r->priv;
    uint64_t left = r->nsamples - r->done;
    size_t k = (uint64_t)n < left ? n : (size_t)left;
    for (size_t c = 0; c < r->nch; c++)
        for (size_t i = 0; i < k; i++)
            if (next_sample(r, s, c, buf + i * r->nch + c, err))
                return -1;
    *got = k;
    return 0;
}

static void ms_close(pv_record *r)
{
    ms_state *s = r->priv;
    if (!s)
        return;
    for (size_t c = 0; c < PV_REC_MAX_CHANNELS; c++)
        stream_close(&s->ch[c]);
    free(s);
    r->priv = NULL;
}

int pv_rec_mseed_open(pv_record *r, const pv_rec_opts *o, pv_err *err)
{
    (void)o;
    ms_loginit(ms_quiet, NULL, ms_capture, NULL);
    ms_diag[0] = '\0';
    FILE *probe = fopen(r->path, "rb");
    if (!probe)
        return pv_fail(err, PV_ERR_USAGE, "cannot open %s", r->path);
    fclose(probe);
    chan_scan *cs = calloc(PV_REC_MAX_CHANNELS, sizeof *cs);
    ms_state *s = calloc(1, sizeof *s);
    if (!cs || !s) {
        free(cs);
        free(s);
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    r->priv = s;
    r->close = ms_close;
    r->read = ms_read;
    snprintf(r->format_name, sizeof r->format_name, "mseed");
    int rc = scan(r, cs, err) || check_channels(r, cs, err);
    free(cs);
    if (rc) {
        ms_close(r);
        return -1;
    }
    return 0;
}
