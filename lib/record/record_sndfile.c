/* Sound files through libsndfile (record.h): WAV, FLAC and what else it
 * reads. Integer (PCM) samples come scaled to [-1, 1) (a code over
 * 2^(bits-1)), float samples as stored; the user's sensitivity turns
 * either into physical units. PCM samples at the largest code of either
 * sign are counted as clipped. A file that ends before the frames its
 * header promises is an error, not a shorter record. */
#include "record.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sndfile.h>

typedef struct {
    SNDFILE *sf;
    sf_count_t frames;
} snd_state;

static int snd_read(pv_record *r, double *buf, size_t n, size_t *got, pv_err *err)
{
    snd_state *s = r->priv;
    sf_count_t left = s->frames - (sf_count_t)r->done;
    sf_count_t want = (sf_count_t)n < left ? (sf_count_t)n : left;
    if (want <= 0) {
        *got = 0;
        return 0;
    }
    sf_count_t k = sf_readf_double(s->sf, buf, want);
    if (k < 0 || sf_error(s->sf))
        return pv_fail(err, PV_ERR_FORMAT, "%s: after %llu samples: %s", r->path, (unsigned long long)r->done,
                       sf_strerror(s->sf));
    if (k == 0)
        return pv_fail(err, PV_ERR_FORMAT, "%s: truncated: %llu samples of the %lld its header gives", r->path,
                       (unsigned long long)r->done, (long long)s->frames);
    *got = (size_t)k;
    return 0;
}

static void snd_close(pv_record *r)
{
    snd_state *s = r->priv;
    if (!s)
        return;
    if (s->sf)
        sf_close(s->sf);
    free(s);
    r->priv = NULL;
}

/* The encoding's name and the largest code's value as sndfile scales it. */
static void describe(pv_record *r, int format)
{
    int bits = 0;
    const char *name = "other";
    switch (format & SF_FORMAT_SUBMASK) {
    case SF_FORMAT_PCM_S8: bits = 8; name = "pcm8"; break;
    case SF_FORMAT_PCM_U8: bits = 8; name = "pcmu8"; break;
    case SF_FORMAT_PCM_16: bits = 16; name = "pcm16"; break;
    case SF_FORMAT_PCM_24: bits = 24; name = "pcm24"; break;
    case SF_FORMAT_PCM_32: bits = 32; name = "pcm32"; break;
    case SF_FORMAT_FLOAT: name = "float32"; break;
    case SF_FORMAT_DOUBLE: name = "float64"; break;
    default: break;
    }
    snprintf(r->encoding, sizeof r->encoding, "%s", name);
    r->fullscale = bits ? ldexp(ldexp(1, bits - 1) - 1, 1 - bits) : 0;
    int major = format & SF_FORMAT_TYPEMASK;
    snprintf(r->format_name, sizeof r->format_name, "%s",
             major == SF_FORMAT_WAV || major == SF_FORMAT_WAVEX || major == SF_FORMAT_RF64 ? "wav"
             : major == SF_FORMAT_FLAC                                                    ? "flac"
                                                                                          : "sndfile");
}

/* A WAV whose data chunk is shorter than its header says: libsndfile
 * reads what is there as if it were all, so the sizes are compared here. */
static int wav_truncated(const pv_record *r, pv_err *err)
{
    FILE *fp = fopen(r->path, "rb");
    if (!fp)
        return pv_fail(err, PV_ERR_USAGE, "cannot open %s", r->path);
    unsigned char h[12];
    int rc = 0;
    if (fread(h, 1, 12, fp) == 12 && !memcmp(h, "RIFF", 4) && !memcmp(h + 8, "WAVE", 4) && !fseek(fp, 0, SEEK_END)) {
        long size = ftell(fp), off = 12;
        for (int k = 0; k < 64 && off + 8 <= size; k++) {
            unsigned char c[8];
            if (fseek(fp, off, SEEK_SET) || fread(c, 1, 8, fp) != 8)
                break;
            unsigned long len = c[4] | (unsigned long)c[5] << 8 | (unsigned long)c[6] << 16 | (unsigned long)c[7] << 24;
            if (!memcmp(c, "data", 4)) {
                if (len != 0xFFFFFFFFul && len != 0 && (unsigned long)(size - off - 8) < len)
                    rc = pv_fail(err, PV_ERR_FORMAT, "%s: truncated: the data chunk holds %ld of the %lu bytes its "
                                 "header gives", r->path, size - off - 8, len);
                break;
            }
            off += 8 + (long)len + (long)(len & 1);
        }
    }
    fclose(fp);
    return rc;
}

int pv_rec_sndfile_open(pv_record *r, const pv_rec_opts *o, pv_err *err)
{
    (void)o;
    snd_state *s = calloc(1, sizeof *s);
    if (!s)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    r->priv = s;
    r->close = snd_close;
    r->read = snd_read;
    SF_INFO info;
    memset(&info, 0, sizeof info);
    s->sf = sf_open(r->path, SFM_READ, &info);
    if (!s->sf) {
        snd_close(r);
        return pv_fail(err, PV_ERR_FORMAT, "%s: %s", r->path, sf_strerror(NULL));
    }
    if (info.channels < 1 || info.channels > PV_REC_MAX_CHANNELS || info.samplerate < 1 || info.frames < 2) {
        snd_close(r);
        return pv_fail(err, PV_ERR_FORMAT, "%s: %d channels, %d Hz, %lld samples: 1..%d channels and 2 samples at "
                       "least, please", r->path, info.channels, info.samplerate, (long long)info.frames,
                       PV_REC_MAX_CHANNELS);
    }
    /* a float file's values as stored, not rescaled */
    sf_command(s->sf, SFC_SET_NORM_DOUBLE, NULL, SF_TRUE);
    s->frames = info.frames;
    r->nch = (size_t)info.channels;
    r->rate = info.samplerate;
    r->nsamples = (uint64_t)info.frames;
    for (size_t c = 0; c < r->nch; c++)
        snprintf(r->name[c], PV_REC_NAME_MAX, "%zu", c + 1);
    describe(r, info.format);
    if (wav_truncated(r, err)) {
        snd_close(r);
        return -1;
    }
    return 0;
}
