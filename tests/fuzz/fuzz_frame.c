/* libFuzzer target: arbitrary bytes through the frame reader. Whatever it
 * accepts must also survive the axis and statistics code, and must write
 * and read back to the same frame. Built by tests/fuzz/run.sh; the same
 * function replays the seed corpus in `make check` (test_fuzz_replay). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frame.h"
#include "frame_stats.h"

/* Re-writes f and reads it back; aborts if the copy differs (a real bug). */
static void check_rewrite(const pv_frame *f)
{
    char *mem = NULL;
    size_t len = 0;
    FILE *w = open_memstream(&mem, &len);
    if (!w)
        return;
    pv_writer *pw = pv_writer_new(w, "<fuzz-out>", 1);
    pv_err err;
    int wrote = pw && pv_write(pw, f, &err) == 0;
    pv_writer_close(pw, NULL);
    fclose(w);
    if (wrote && len) {
        FILE *r = fmemopen(mem, len, "rb");
        pv_reader *pr = pv_reader_new(r, "<fuzz-back>");
        pv_frame g;
        if (pv_read(pr, &g, &err) != 1)
            abort();
        size_t bytes = (size_t)f->count * pv_dtype_size(f->dtype);
        if (g.kind != f->kind || g.dtype != f->dtype || g.count != f->count ||
            g.meta.n != f->meta.n || (bytes && memcmp(g.data, f->data, bytes) != 0))
            abort();
        pv_frame_free(&g);
        pv_reader_free(pr);
        fclose(r);
    }
    free(mem);
}

/* Returns the number of frames read before a clean end, or -1 on an error. */
static int pv_fuzz_read(const uint8_t *data, size_t size)
{
    static unsigned char empty;
    FILE *fp = fmemopen(size ? (void *)data : &empty, size ? size : 1, "rb");
    if (!fp)
        return -1;
    if (!size)
        fgetc(fp);
    pv_reader *r = pv_reader_new(fp, "<fuzz>");
    pv_frame f;
    pv_err err;
    int rc;
    while ((rc = pv_read(r, &f, &err)) > 0) {
        pv_err aerr;
        pv_frame_check_axes(&f, &aerr);
        for (int i = 1; i <= pv_frame_naxes(&f); i++) {
            pv_axis ax;
            if (pv_frame_axis(&f, i, &ax, &aerr) == 0) {
                if (ax.n)
                    (void)pv_axis_coord(&ax, ax.n - 1);
                pv_axis_free(&ax);
            }
        }
        pv_stats s;
        pv_frame_stats(&f, &s);
        check_rewrite(&f);
        pv_frame_free(&f);
    }
    int frames = (int)pv_reader_frames(r);
    pv_reader_free(r);
    fclose(fp);
    return rc < 0 ? -1 : frames;
}

#ifndef PV_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pv_fuzz_read(data, size);
    return 0;
}
#endif
