/* libFuzzer target: train files (docs/TRAINS.md) through the parser that
 * pvload's train= uses (pv_train_read_file refuses NUL bytes and more than
 * 1 MiB before parsing; so does this harness). A train the parser accepts
 * must pass pv_train_check, have a finite length, and format into a train
 * file whose length pv_train_format predicts, also when truncated.
 * pv_fuzz_train returns the number of axles, or -1 when the text is refused.
 * Built by tests/fuzz/run.sh; the replay test runs tests/fuzz/corpus/train
 * through it in `make check`. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "train.h"

#define TRAIN_FUZZ_FILE_MAX ((size_t)1 << 20)

static void train_check_format(const pv_train *t)
{
    size_t need = pv_train_format(t, NULL, 0);
    char *buf = malloc(need + 1);
    if (!buf)
        abort();
    if (pv_train_format(t, buf, need + 1) != need || strlen(buf) != need)
        abort();
    /* a buffer too small holds a NUL-terminated prefix */
    size_t cap = need / 2 + 1;
    char *part = malloc(cap);
    if (!part)
        abort();
    if (pv_train_format(t, part, cap) != need || strlen(part) != cap - 1 ||
        memcmp(part, buf, cap - 1) != 0)
        abort();
    free(part);
    free(buf);
}

static int pv_fuzz_train(const uint8_t *data, size_t size)
{
    if (size > TRAIN_FUZZ_FILE_MAX || (size && memchr(data, '\0', size))) {
        pv_fuzz_why("train", "not text, or larger than 1 MiB");
        return -1;
    }
    char *text = pv_fuzz_cstr(data, size);
    pv_train t;
    pv_err err = {0, ""};
    int rc = pv_train_parse(text, "<fuzz>", &t, &err);
    free(text);
    if (rc != 0) {
        if (t.ax || t.n || !err.msg[0])
            abort(); /* a refused train leaves nothing to free, and says why */
        pv_fuzz_why("train", err.msg);
        return -1;
    }
    if (pv_train_check(&t, &err) != 0 || !isfinite(pv_train_length(&t)) || !t.name[0])
        abort();
    (void)pv_train_sum(&t, 1.0);
    train_check_format(&t);
    int n = (int)t.n;
    pv_train_free(&t);
    return n;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_train(data, size);
    return 0;
}
#endif
