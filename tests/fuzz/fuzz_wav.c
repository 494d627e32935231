/* libFuzzer target: sound files through libsndfile (WAV, FLAC, ...) with the data-chunk size check,
 * through the reader pvimport uses (fuzz_record.h says what is checked).
 * Built by tests/fuzz/run.sh; the replay test runs tests/fuzz/corpus/wav
 * through it in `make check`. */
#include "fuzz_record.h"

static int pv_fuzz_rec_wav(const uint8_t *data, size_t size)
{
    return pv_fuzz_record("wav", PV_REC_SNDFILE, 0, data, size) < 0 ? -1 : 0;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_rec_wav(data, size);
    return 0;
}
#endif
