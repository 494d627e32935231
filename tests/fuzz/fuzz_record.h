/* The measured-record harnesses' shared step (fuzz_csv.c, fuzz_wav.c,
 * fuzz_mseed.c, fuzz_npy.c): the input goes to a temporary file (libsndfile
 * and libmseed read files) and through pv_record_open and reads of 100
 * samples until the end, as pvimport reads it. An accepted record must
 * hold 1..PV_REC_MAX_CHANNELS channels at a finite positive rate, deliver
 * finite samples only (pv_record_read refuses others) and, when its header
 * gave a count, exactly that many; a refusal must say why. Returns the
 * samples per channel, or -1 when the input is refused. */
#ifndef PV_FUZZ_RECORD_H
#define PV_FUZZ_RECORD_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz_util.h"
#include "record.h"

static inline long pv_fuzz_record(const char *harness, int format, double rate, const uint8_t *data, size_t size)
{
    char path[] = "/tmp/pvfuzz-recordXXXXXX";
    int fd = mkstemp(path);
    if (fd < 0)
        abort();
    if (size && write(fd, data, size) != (ssize_t)size)
        abort();
    close(fd);
    pv_rec_opts o = {rate, NULL, 1};
    pv_err err = {0, ""};
    pv_record *r = NULL;
    long total = -1;
    if (pv_record_open(path, format, &o, &r, &err) == 0) {
        if (r->nch < 1 || r->nch > PV_REC_MAX_CHANNELS || !(r->rate > 0) || !isfinite(r->rate))
            abort();
        double *buf = malloc(100 * r->nch * sizeof *buf);
        if (!buf)
            abort();
        size_t got;
        total = 0;
        while (pv_record_read(r, buf, 100, &got, &err) == 0 && got > 0) {
            for (size_t i = 0; i < got * r->nch; i++)
                if (!isfinite(buf[i]))
                    abort();
            total += (long)got;
        }
        if (err.msg[0])
            total = -1;
        else if (r->nsamples && (uint64_t)total != r->nsamples)
            abort();
        free(buf);
        pv_record_close(r);
    }
    unlink(path);
    if (total < 0) {
        if (!err.msg[0])
            abort(); /* a refusal says why */
        pv_fuzz_why(harness, err.msg);
    }
    return total;
}

#endif
