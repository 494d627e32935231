/* libFuzzer target: building files (docs/BUILDING.md, lib/building/
 * bldtransfer.h) through the parser pvbuild building= uses
 * (pv_text_file_read refuses NUL bytes and more than 1 MiB before parsing;
 * so does this harness). An accepted file must have a name, grades C/S/M,
 * finite factors in range in every band and at most one model of the
 * floor's resonance; a refused one must say why. pv_fuzz_building returns
 * 0 for an accepted text, -1 for a refused one. Built by tests/fuzz/run.sh; the replay test runs
 * tests/fuzz/corpus/building through it in `make check`. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "bldtransfer.h"
#include "fuzz_util.h"

static int pv_fuzz_building(const uint8_t *data, size_t size)
{
    if (size > ((size_t)1 << 20) || (size && memchr(data, '\0', size))) {
        pv_fuzz_why("building", "not text, or larger than 1 MiB");
        return -1;
    }
    char *text = pv_fuzz_cstr(data, size);
    pv_bld_emp e;
    pv_err err = {0, ""};
    int rc = pv_bld_emp_parse(text, "<fuzz>", &e, &err);
    free(text);
    if (rc != 0) {
        if (!err.msg[0]) abort(); /* a refusal says why */
        pv_fuzz_why("building", err.msg);
        return -1;
    }
    if (!e.name[0] || (e.has_amp && e.has_floor)) abort();
    for (int b = 0; b < PV_NBANDS; b++) {
        if (!(e.found[b] >= -60 && e.found[b] <= 40) || !strchr("CSM", e.found_grade[b])) abort();
        for (int k = -1; k < 12; k++) {
            double db = pv_bld_emp_db(&e, b, k);
            if (!isfinite(db)) abort();
        }
    }
    if (!strchr("CSM", pv_bld_emp_grade(&e, 7))) abort();
    return 0;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_building(data, size);
    return 0;
}
#endif
