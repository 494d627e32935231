/* Opening a measured record in the format its name or first bytes say, and
 * what every reader shares (record.h). */
#include "record.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && !strcasecmp(s + n - m, tail);
}

int pv_record_guess_format(const char *path, const unsigned char *head, size_t nhead)
{
    static const char *const snd[] = {".wav", ".flac", ".aif", ".aiff", ".au", ".w64", ".caf", ".ogg", NULL};
    if (ends_with(path, ".csv") || ends_with(path, ".tsv") || ends_with(path, ".txt") || ends_with(path, ".dat"))
        return PV_REC_CSV;
    if (ends_with(path, ".mseed") || ends_with(path, ".miniseed") || ends_with(path, ".msd"))
        return PV_REC_MSEED;
    if (ends_with(path, ".npy"))
        return PV_REC_NPY;
    for (int i = 0; snd[i]; i++)
        if (ends_with(path, snd[i]))
            return PV_REC_SNDFILE;
    if (nhead >= 6 && !memcmp(head, "\x93NUMPY", 6))
        return PV_REC_NPY;
    if (nhead >= 4 && (!memcmp(head, "RIFF", 4) || !memcmp(head, "fLaC", 4) || !memcmp(head, "FORM", 4)))
        return PV_REC_SNDFILE;
    /* a SEED data record: 6 digits (or blanks) of sequence number, then D R Q M */
    if (nhead >= 8 && strchr("DRQM", head[6]) && (head[7] == ' ' || head[7] == '\0'))
        return PV_REC_MSEED;
    return PV_REC_AUTO;
}

static int sniff(const char *path, int *format, pv_err *err)
{
    unsigned char head[8] = {0};
    size_t n = 0;
    if (strcmp(path, "-")) {
        FILE *fp = fopen(path, "rb");
        if (!fp)
            return pv_fail(err, PV_ERR_USAGE, "cannot open %s", path);
        n = fread(head, 1, sizeof head, fp);
        fclose(fp);
    }
    *format = pv_record_guess_format(path, head, n);
    if (*format == PV_REC_AUTO && !strcmp(path, "-"))
        *format = PV_REC_CSV;
    if (*format == PV_REC_AUTO)
        return pv_fail(err, PV_ERR_USAGE, "%s: cannot tell the format from its name or first bytes: give format=",
                       path);
    return 0;
}

int pv_record_open(const char *path, int format, const pv_rec_opts *o, pv_record **out, pv_err *err)
{
    *out = NULL;
    if (strlen(path) >= sizeof((pv_record *)0)->path)
        return pv_fail(err, PV_ERR_USAGE, "the file name is longer than %zu bytes", sizeof((pv_record *)0)->path);
    if (format == PV_REC_AUTO && sniff(path, &format, err))
        return -1;
    if (!strcmp(path, "-") && (format == PV_REC_SNDFILE || format == PV_REC_MSEED))
        return pv_fail(err, PV_ERR_USAGE, "WAV/FLAC and MiniSEED are read from a file, not from stdin");
    pv_record *r = calloc(1, sizeof *r);
    if (!r)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    snprintf(r->path, sizeof r->path, "%s", path);
    r->start = NAN;
    int rc;
    switch (format) {
    case PV_REC_CSV: rc = pv_rec_csv_open(r, o, err); break;
    case PV_REC_SNDFILE: rc = pv_rec_sndfile_open(r, o, err); break;
    case PV_REC_MSEED: rc = pv_rec_mseed_open(r, o, err); break;
    case PV_REC_NPY: rc = pv_rec_npy_open(r, o, err); break;
    default: rc = pv_fail(err, PV_ERR_USAGE, "unknown record format %d", format);
    }
    if (rc) {
        free(r);
        return -1;
    }
    r->format = format;
    if (!(r->rate > 0 && isfinite(r->rate)) || r->nch == 0) {
        pv_record_close(r);
        return pv_fail(err, PV_ERR_FORMAT, "%s: no channel or no sample rate", path);
    }
    *out = r;
    return 0;
}

int pv_record_read(pv_record *r, double *buf, size_t n, size_t *got, pv_err *err)
{
    *got = 0;
    if (r->read(r, buf, n, got, err))
        return -1;
    for (size_t i = 0; i < *got * r->nch; i++)
        if (!isfinite(buf[i]))
            return pv_fail(err, PV_ERR_FORMAT, "%s: channel %s, sample %llu is not a finite number", r->path,
                           r->name[i % r->nch], (unsigned long long)(r->done + i / r->nch));
    if (r->fullscale > 0)
        for (size_t i = 0; i < *got * r->nch; i++)
            if (fabs(buf[i]) >= r->fullscale)
                r->clipped[i % r->nch]++;
    r->done += *got;
    return 0;
}

void pv_record_close(pv_record *r)
{
    if (!r)
        return;
    if (r->close)
        r->close(r);
    free(r);
}

int pv_record_find_channel(const pv_record *r, const char *name, pv_err *err)
{
    if (name[0] == '#') {
        char *end;
        long k = strtol(name + 1, &end, 10);
        if (*end || k < 1 || (size_t)k > r->nch)
            return pv_fail(err, PV_ERR_USAGE, "%s: channel '%s': the record has channels #1..#%zu", r->path, name,
                           r->nch);
        return (int)k - 1;
    }
    for (size_t c = 0; c < r->nch; c++)
        if (!strcmp(r->name[c], name))
            return (int)c;
    int found = -1, count = 0;
    for (size_t c = 0; c < r->nch; c++) {
        const char *tail = strrchr(r->name[c], '_');
        if (tail && !strcmp(tail + 1, name)) {
            found = (int)c;
            count++;
        }
    }
    if (count == 1)
        return found;
    char have[600] = "";
    size_t len = 0;
    for (size_t c = 0; c < r->nch && len + 2 < sizeof have; c++)
        len += (size_t)snprintf(have + len, sizeof have - len, "%s%s", c ? "," : "", r->name[c]);
    return pv_fail(err, PV_ERR_USAGE, "%s has %s channel '%s' (it has: %s)", r->path, count ? "more than one" : "no",
                   name, have);
}

