/* Writing records for the next tool: WAV/FLAC through libsndfile (for
 * listening and analysis software), MiniSEED through libmseed (for
 * seismology tools). Samples come interleaved in blocks; memory holds a
 * block (MiniSEED: up to a record per channel). A value that does not fit
 * the encoding (|x| >= 1 for PCM, beyond int32 for MiniSEED integers) is an
 * error naming the channel and sample, never clipped. */
#ifndef PV_RECWRITE_H
#define PV_RECWRITE_H

#include <stddef.h>
#include <stdint.h>

#include "pv_common.h"
#include "record.h"

typedef enum { PV_W_WAV, PV_W_FLAC, PV_W_MSEED } pv_wformat;
typedef enum { PV_E_AUTO, PV_E_PCM16, PV_E_PCM24, PV_E_PCM32, PV_E_FLOAT32, PV_E_FLOAT64, PV_E_INT32,
               PV_E_STEIM1, PV_E_STEIM2 } pv_wencoding;

typedef struct pv_recw pv_recw;

/* names: MiniSEED's NET_STA_LOC_CHA per channel (ignored for WAV/FLAC);
 * start: UTC seconds of the first sample (MiniSEED). */
int pv_recw_open(pv_recw **w, const char *path, int format, int encoding, size_t nch, double rate, double start,
                 char (*names)[PV_REC_NAME_MAX], pv_err *err);
int pv_recw_write(pv_recw *w, const double *x, size_t n, pv_err *err);
/* Flushes and closes; returns -1 on a failed write (the file is then removed). */
int pv_recw_close(pv_recw *w, pv_err *err);
const char *pv_recw_encoding_name(int encoding);

#endif
