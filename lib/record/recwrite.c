/* WAV/FLAC and MiniSEED writers (recwrite.h). */
#include "recwrite.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libmseed.h>
#include <sndfile.h>

struct pv_recw {
    int format, encoding;
    char path[1024];
    size_t nch;
    uint64_t done;
    int failed;
    SNDFILE *sf;
    FILE *fp;
    MSTrace *mst[PV_REC_MAX_CHANNELS];
    double rate, start;
};

const char *pv_recw_encoding_name(int e)
{
    static const char *const n[] = {"auto", "pcm16", "pcm24", "pcm32", "float32", "float64", "int32", "steim1",
                                    "steim2"};
    return e >= 0 && e <= PV_E_STEIM2 ? n[e] : "?";
}

static int open_sndfile(pv_recw *w, pv_err *err)
{
    int sub;
    switch (w->encoding) {
    case PV_E_PCM16: sub = SF_FORMAT_PCM_16; break;
    case PV_E_PCM24: sub = SF_FORMAT_PCM_24; break;
    case PV_E_PCM32: sub = SF_FORMAT_PCM_32; break;
    case PV_E_FLOAT32: sub = SF_FORMAT_FLOAT; break;
    case PV_E_FLOAT64: sub = SF_FORMAT_DOUBLE; break;
    default: return pv_fail(err, PV_ERR_USAGE, "encoding=%s is not a WAV/FLAC encoding (pcm16 pcm24 pcm32 float32 "
                            "float64)", pv_recw_encoding_name(w->encoding));
    }
    if (w->format == PV_W_FLAC && sub != SF_FORMAT_PCM_16 && sub != SF_FORMAT_PCM_24)
        return pv_fail(err, PV_ERR_USAGE, "FLAC holds pcm16 or pcm24, not %s", pv_recw_encoding_name(w->encoding));
    if (w->rate != floor(w->rate) || w->rate < 1 || w->rate > 655350)
        return pv_fail(err, PV_ERR_USAGE, "a sound file's rate is a whole number of Hz, not %.9g", w->rate);
    SF_INFO info = {0};
    info.samplerate = (int)w->rate;
    info.channels = (int)w->nch;
    info.format = (w->format == PV_W_FLAC ? SF_FORMAT_FLAC : SF_FORMAT_WAV) | sub;
    if (!sf_format_check(&info))
        return pv_fail(err, PV_ERR_USAGE, "%s: libsndfile cannot write %zu channels of %s", w->path, w->nch,
                       pv_recw_encoding_name(w->encoding));
    w->sf = sf_open(w->path, SFM_WRITE, &info);
    if (!w->sf)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s: %s", w->path, sf_strerror(NULL));
    /* PCM codes are computed here (write_sndfile); floats are written as they are */
    sf_command(w->sf, SFC_SET_NORM_DOUBLE, NULL, sub == SF_FORMAT_FLOAT || sub == SF_FORMAT_DOUBLE ? SF_TRUE : SF_FALSE);
    sf_command(w->sf, SFC_SET_CLIPPING, NULL, SF_FALSE);
    return 0;
}

static int open_mseed(pv_recw *w, char (*names)[PV_REC_NAME_MAX], pv_err *err)
{
    if (w->encoding < PV_E_FLOAT32 || w->encoding == PV_E_PCM32)
        return pv_fail(err, PV_ERR_USAGE, "encoding=%s is not a MiniSEED encoding (float32 float64 int32 steim1 "
                       "steim2)", pv_recw_encoding_name(w->encoding));
    w->fp = fopen(w->path, "wb");
    if (!w->fp)
        return pv_fail(err, PV_ERR_RUNTIME, "cannot write %s", w->path);
    char type = w->encoding == PV_E_FLOAT64 ? 'd' : w->encoding == PV_E_FLOAT32 ? 'f' : 'i';
    for (size_t c = 0; c < w->nch; c++) {
        MSTrace *m = w->mst[c] = mst_init(NULL);
        if (!m)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        char part[4][16] = {"", "", "", ""};
        const char *p = names[c];
        for (int k = 0; k < 4; k++) {
            size_t len = strcspn(p, "_");
            if (len >= (k == 1 ? 6u : k == 3 ? 4u : 3u) || (k < 3 && p[len] != '_') || (k == 3 && p[len]))
                return pv_fail(err, PV_ERR_USAGE, "'%s' is not NET_STA_LOC_CHA (2, 5, 2, 3 characters at most)",
                               names[c]);
            memcpy(part[k], p, len);
            p += len + (k < 3);
        }
        strcpy(m->network, part[0]);
        strcpy(m->station, part[1]);
        strcpy(m->location, part[2]);
        strcpy(m->channel, part[3]);
        m->dataquality = 'D';
        m->samprate = w->rate;
        m->sampletype = type;
        m->starttime = (hptime_t)llround(w->start * HPTMODULUS);
    }
    return 0;
}

int pv_recw_open(pv_recw **out, const char *path, int format, int encoding, size_t nch, double rate, double start,
                 char (*names)[PV_REC_NAME_MAX], pv_err *err)
{
    *out = NULL;
    if (nch < 1 || nch > PV_REC_MAX_CHANNELS || strlen(path) >= 1024)
        return pv_fail(err, PV_ERR_USAGE, "%zu channels (1..%d) or a name too long", nch, PV_REC_MAX_CHANNELS);
    pv_recw *w = calloc(1, sizeof *w);
    if (!w)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    w->format = format;
    w->encoding = encoding != PV_E_AUTO ? encoding
                  : format == PV_W_WAV  ? PV_E_FLOAT32
                  : format == PV_W_FLAC ? PV_E_PCM24
                                        : PV_E_FLOAT64;
    snprintf(w->path, sizeof w->path, "%s", path);
    w->nch = nch;
    w->rate = rate;
    w->start = start;
    if (!(rate > 0) || !isfinite(rate) || !isfinite(start)) {
        free(w);
        return pv_fail(err, PV_ERR_USAGE, "rate %g or start %g", rate, start);
    }
    int rc = format == PV_W_MSEED ? open_mseed(w, names, err) : open_sndfile(w, err);
    if (rc) {
        w->failed = 1;
        pv_err ignore;
        pv_recw_close(w, &ignore);
        return -1;
    }
    *out = w;
    return 0;
}

static void put_record(char *rec, int len, void *data)
{
    pv_recw *w = data;
    if (!w->failed && fwrite(rec, 1, (size_t)len, w->fp) != (size_t)len)
        w->failed = 1;
}

static int fits(const pv_recw *w, double v, double lim, size_t c, uint64_t i, pv_err *err)
{
    if (fabs(v) < lim)
        return 0;
    return pv_fail(err, PV_ERR_USAGE, "%s: channel %zu, sample %llu is %g, beyond the %s full scale (%g): lower "
                   "gain= or raise scale=", w->path, c + 1, (unsigned long long)i, v,
                   pv_recw_encoding_name(w->encoding), lim);
}

static int write_mseed(pv_recw *w, const double *x, size_t n, pv_err *err)
{
    for (size_t c = 0; c < w->nch; c++) {
        MSTrace *m = w->mst[c];
        size_t es = m->sampletype == 'd' ? 8 : 4;
        void *p = realloc(m->datasamples, (size_t)(m->numsamples + (int64_t)n) * es);
        if (!p)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        m->datasamples = p;
        for (size_t i = 0; i < n; i++) {
            double v = x[i * w->nch + c];
            if (m->sampletype == 'd')
                ((double *)p)[m->numsamples + (int64_t)i] = v;
            else if (m->sampletype == 'f')
                ((float *)p)[m->numsamples + (int64_t)i] = (float)v;
            else if (fits(w, v, w->encoding == PV_E_INT32 ? 2147483647.0 : 134217727.0, c, w->done + i, err))
                return -1;
            else
                ((int32_t *)p)[m->numsamples + (int64_t)i] = (int32_t)lround(v);
        }
        m->numsamples += (int64_t)n;
        m->samplecnt = m->numsamples;
        int64_t packed = 0;
        static const int enc[] = {0, 0, 0, 0, DE_FLOAT32, DE_FLOAT64, DE_INT32, DE_STEIM1, DE_STEIM2};
        if (mst_pack(m, put_record, w, 4096, (flag)enc[w->encoding], 1, &packed, 0, 0, NULL) < 0 || w->failed)
            return pv_fail(err, PV_ERR_RUNTIME, "%s: packing or writing MiniSEED records failed", w->path);
    }
    return 0;
}

/* PCM: the code is x 2^(bits-1), rounded, as the reader divides it back
 * (libsndfile's own normalised writing scales by 2^(bits-1) - 1 instead). */
static int write_sndfile(pv_recw *w, const double *x, size_t n, pv_err *err)
{
    int bits = w->encoding == PV_E_PCM16 ? 16 : w->encoding == PV_E_PCM24 ? 24 : w->encoding == PV_E_PCM32 ? 32 : 0;
    const double *src = x;
    double *codes = NULL;
    if (bits) {
        double full = ldexp(1, bits - 1);
        codes = malloc(n * w->nch * sizeof *codes);
        if (!codes)
            return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
        for (size_t i = 0; i < n * w->nch; i++) {
            codes[i] = nearbyint(x[i] * full);
            if (codes[i] > full - 1 || codes[i] < -full) {
                free(codes);
                return fits(w, x[i], (full - 1) / full, i % w->nch, w->done + i / w->nch, err);
            }
        }
        src = codes;
    }
    int rc = 0;
    if (sf_writef_double(w->sf, src, (sf_count_t)n) != (sf_count_t)n)
        rc = pv_fail(err, PV_ERR_RUNTIME, "%s: %s", w->path, sf_strerror(w->sf));
    free(codes);
    return rc;
}

int pv_recw_write(pv_recw *w, const double *x, size_t n, pv_err *err)
{
    int rc = w->format == PV_W_MSEED ? write_mseed(w, x, n, err) : write_sndfile(w, x, n, err);
    if (rc)
        w->failed = 1;
    w->done += n;
    return rc;
}

int pv_recw_close(pv_recw *w, pv_err *err)
{
    int rc = 0;
    if (w->format == PV_W_MSEED) {
        static const int enc[] = {0, 0, 0, 0, DE_FLOAT32, DE_FLOAT64, DE_INT32, DE_STEIM1, DE_STEIM2};
        for (size_t c = 0; c < w->nch; c++) {
            int64_t packed = 0;
            if (w->mst[c] && !w->failed && w->mst[c]->numsamples > 0 &&
                mst_pack(w->mst[c], put_record, w, 4096, (flag)enc[w->encoding], 1, &packed, 1, 0, NULL) < 0)
                w->failed = 1;
            if (w->mst[c])
                mst_free(&w->mst[c]);
        }
        if (w->fp && fclose(w->fp))
            w->failed = 1;
    } else if (w->sf && sf_close(w->sf)) {
        w->failed = 1;
    }
    if (w->failed) {
        rc = pv_fail(err, PV_ERR_RUNTIME, "%s: writing failed; the file is removed", w->path);
        remove(w->path);
    }
    free(w);
    return rc;
}
