/* libFuzzer target: site files (docs/SITES.md) through the parser that
 * pvkernel's and pvdisp's soil= uses (pv_text_file_read refuses NUL bytes
 * and more than 1 MiB before parsing; so does this harness). A site the
 * parser accepts must pass pv_site_check and give finite transfer functions
 * at one (k, w); a refused one must say why. pv_fuzz_site returns the
 * number of layers, or -1 when the text is refused. Built by
 * tests/fuzz/run.sh; the replay test runs tests/fuzz/corpus/site through it
 * in `make check`. */
#include <complex.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "sitefile.h"

static int pv_fuzz_site(const uint8_t *data, size_t size)
{
    if (size > ((size_t)1 << 20) || (size && memchr(data, '\0', size))) {
        pv_fuzz_why("site", "not text, or larger than 1 MiB");
        return -1;
    }
    char *text = pv_fuzz_cstr(data, size);
    pv_site s;
    pv_err err = {0, ""};
    int rc = pv_site_parse(text, "<fuzz>", &s, &err);
    free(text);
    if (rc != 0) {
        if (!err.msg[0]) abort(); /* a refusal says why */
        pv_fuzz_why("site", err.msg);
        return -1;
    }
    if (pv_site_check(&s, &err) != 0) abort();
    pv_layers_freq L;
    pv_ground_freq hf;
    if (pv_layers_freq_init(&L, &s, 2 * M_PI * 10, &hf, &err) != 0) abort();
    double complex G[4][4];
    pv_green(&hf, PV_HYD_PERMEABLE, 0.3, 0.2, 0.5, G);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            if (!isfinite(creal(G[i][j])) || !isfinite(cimag(G[i][j]))) abort();
    return s.nl;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_site(data, size);
    return 0;
}
#endif
