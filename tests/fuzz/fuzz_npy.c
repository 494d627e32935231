/* libFuzzer target: NumPy .npy records (header dictionary, dtype, shape), read at rate=100 Hz,
 * through the reader pvimport uses (fuzz_record.h says what is checked).
 * Built by tests/fuzz/run.sh; the replay test runs tests/fuzz/corpus/npy
 * through it in `make check`. */
#include "fuzz_record.h"

static int pv_fuzz_rec_npy(const uint8_t *data, size_t size)
{
    return pv_fuzz_record("npy", PV_REC_NPY, 100, data, size) < 0 ? -1 : 0;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_rec_npy(data, size);
    return 0;
}
#endif
