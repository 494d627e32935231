/* A measured record: the samples of one or more channels at one sample
 * rate, read from a file in blocks so that memory stays bounded by the
 * caller's block, never by the record's length (docs/MEASURED.md).
 *
 * Formats: delimited text (CSV/TSV/;/blanks with a header line, '#'
 * comments, a time column or a given rate), anything libsndfile reads
 * (WAV, FLAC, ...), MiniSEED (libmseed) and NumPy .npy. A reader refuses,
 * with a message naming the file and the line, byte offset or record, what
 * it cannot read as one uniformly sampled record: gaps, overlaps, a change
 * of sample rate, channels that do not start together. It mends nothing. */
#ifndef PV_RECORD_H
#define PV_RECORD_H

#include <stddef.h>
#include <stdint.h>

#include "pv_common.h"

typedef enum { PV_REC_AUTO = -1, PV_REC_CSV = 0, PV_REC_SNDFILE, PV_REC_MSEED, PV_REC_NPY } pv_rec_format;

#define PV_REC_MAX_CHANNELS 64
#define PV_REC_NAME_MAX 64

/* What the caller tells a reader that the file may not say. */
typedef struct {
    double rate;          /* Hz; 0: from the file (CSV's time column; required for .npy) */
    const char *time_col; /* CSV: the time column's name; NULL: "t" or "time" if present, else none */
    double time_scale;    /* CSV: seconds per unit of the time column (1; 1e-3 for ms) */
} pv_rec_opts;

typedef struct pv_record pv_record;

struct pv_record {
    int format;
    char path[1024];
    char format_name[32];             /* "csv", "wav", "flac", "mseed", "npy" */
    char encoding[48];                /* "text", "pcm16", "float64", "steim2", "<f8", ... */
    size_t nch;
    char name[PV_REC_MAX_CHANNELS][PV_REC_NAME_MAX];
    char unit[PV_REC_MAX_CHANNELS][24]; /* from a CSV header "vz [mm/s]"; "" when the file does not say */
    double rate;                      /* Hz */
    double start;                     /* UTC seconds since 1970 of the first sample; NAN: not in the file */
    double t0;                        /* the first sample's time on the file's own clock (CSV's time column), s; 0 */
    uint64_t nsamples;                /* per channel; 0 when known only at the end (CSV) */
    double fullscale;                 /* PCM: |x| of the largest code, as the reader scales it; 0: none */
    uint64_t clipped[PV_REC_MAX_CHANNELS]; /* samples at full scale so far, per channel (PCM only) */
    uint64_t done;                    /* samples per channel delivered so far */
    int (*read)(pv_record *r, double *buf, size_t n, size_t *got, pv_err *err);
    void (*close)(pv_record *r);
    void *priv;
};

/* Opens path ("-": stdin, CSV and .npy only) in format (PV_REC_AUTO: from
 * the name's ending, then the first bytes). */
int pv_record_open(const char *path, int format, const pv_rec_opts *o, pv_record **out, pv_err *err);
/* Reads up to n samples per channel, interleaved (buf holds n * nch), into
 * buf; *got = 0 at the end. Errors name the file and where. */
int pv_record_read(pv_record *r, double *buf, size_t n, size_t *got, pv_err *err);
void pv_record_close(pv_record *r);

/* The channel whose name is name, or, for MiniSEED's NET_STA_LOC_CHA names,
 * whose last part (CHA) is name when only one has it; or "#k" (1-based).
 * -1 with a message listing the channels otherwise. */
int pv_record_find_channel(const pv_record *r, const char *name, pv_err *err);

/* "2026-12-25T12:00:00.000000Z" of UTC seconds since 1970, or "unknown". */
void pv_record_time_text(double t, char *buf, size_t cap);

/* The format a name ending or a file's first bytes say (PV_REC_AUTO when neither). */
int pv_record_guess_format(const char *path, const unsigned char *head, size_t nhead);

/* Each reader's open (record_*.c); r is zeroed with path set. */
int pv_rec_csv_open(pv_record *r, const pv_rec_opts *o, pv_err *err);
int pv_rec_sndfile_open(pv_record *r, const pv_rec_opts *o, pv_err *err);
int pv_rec_mseed_open(pv_record *r, const pv_rec_opts *o, pv_err *err);
int pv_rec_npy_open(pv_record *r, const pv_rec_opts *o, pv_err *err);

#endif
