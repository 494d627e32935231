/* libFuzzer target: MiniSEED through libmseed, with the header scan for gaps, overlaps, rate changes and unaligned channels,
 * through the reader pvimport uses (fuzz_record.h says what is checked).
 * Built by tests/fuzz/run.sh; the replay test runs tests/fuzz/corpus/mseed
 * through it in `make check`. */
#include "fuzz_record.h"

static int pv_fuzz_rec_mseed(const uint8_t *data, size_t size)
{
    return pv_fuzz_record("mseed", PV_REC_MSEED, 0, data, size) < 0 ? -1 : 0;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_rec_mseed(data, size);
    return 0;
}
#endif
