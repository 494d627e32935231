/* libFuzzer target: delimited text records (a header line, '#' comments, a time column checked for gaps, overlaps and rate changes),
 * through the reader pvimport uses (fuzz_record.h says what is checked).
 * Built by tests/fuzz/run.sh; the replay test runs tests/fuzz/corpus/csv
 * through it in `make check`. */
#include "fuzz_record.h"

static int pv_fuzz_rec_csv(const uint8_t *data, size_t size)
{
    return pv_fuzz_record("csv", PV_REC_CSV, 0, data, size) < 0 ? -1 : 0;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_rec_csv(data, size);
    return 0;
}
#endif
