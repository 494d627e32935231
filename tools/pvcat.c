/* pvcat: concatenate frame streams, re-write them with another compression,
 * pick frames or edit metadata; every frame is fully validated on the way. */
#include "frameset.h"
#include "metaset.h"
#include "qstream.h"
#include "tool.h"

static const pv_param params[] = {
    {"compress", PV_P_INT, "0", PV_U_NONE, 0, 9, NULL, "deflate level of the output (0: store)"},
    {"frames", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "frame indices to keep, e.g. 0,2,5-9 (0-based, counted over all inputs)"},
    {"set", PV_P_STRING, "", PV_U_NONE, 1, 0, NULL,
     "KEY=VALUE[;KEY=VALUE...]: set metadata in every frame (empty VALUE deletes KEY)"},
};

static const pv_tool tool = {
    .name = "pvcat",
    .purpose = "concatenate, recompress, pick frames of, or edit porovib streams",
    .synopsis = "pvcat [key=value ...] [file.pv ...] > out.pv",
    .details = "Reads the files in order (or stdin) and writes their frames to stdout. A frame\n"
               "is written only after it has been read and checked completely. With set=, a\n"
               "history line is added; without it the frames are copied unchanged.",
    .example = "pvcat compress=6 frames=0,2 a.pv b.pv > picked.pv",
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .max_files = 4096,
    .reads_frames = 1,
};

static void apply_set(pv_frame *f, const char *set)
{
    pv_err err = {0, ""};
    if (pv_metaset_apply(&f->meta, set, &err) != 0)
        pv_tool_die(&tool, &err);
}

int main(int argc, char **argv)
{
    pv_args *a = pv_tool_start_writing(&tool, argc, argv);
    pv_err err = {0, ""};
    pv_frameset pick;
    if (pv_frameset_parse(&pick, pv_get_string(a, "frames"), &err) != 0)
        pv_tool_die(&tool, &err);
    const char *set = pv_get_string(a, "set");
    if (set) { /* refuse a bad set= before reading anything */
        pv_frame probe = {0};
        apply_set(&probe, set);
        pv_frame_free(&probe);
    }
    pv_writer *w = pv_tool_stdout_writer(&tool, a);
    uint64_t index = 0;
    size_t nf = pv_args_nfiles(a);
    for (size_t i = 0; i < (nf ? nf : 1) && !pv_frameset_done(&pick, index); i++) {
        const char *name;
        FILE *fp = pv_tool_open_path(&tool, nf ? pv_args_file(a, i) : NULL, &name);
        pv_reader *r = pv_reader_new(fp, name);
        if (!r)
            pv_tool_fail(&tool, PV_ERR_RUNTIME, "out of memory");
        pv_frame f;
        int rc = 0;
        while (!pv_frameset_done(&pick, index) && (rc = pv_read(r, &f, &err)) > 0) {
            if (pv_frameset_has(&pick, index)) {
                if (set) { /* an edited case gets a new fingerprint */
                    apply_set(&f, set);
                    pv_tool_history(&tool, &f);
                    if (pv_meta_get(&f.meta, PV_META_CASE_ID))
                        pv_case_stamp(&f.meta);
                }
                if (pv_write(w, &f, &err) != 0)
                    pv_tool_die(&tool, &err);
            }
            pv_frame_free(&f);
            index++;
        }
        if (!pv_frameset_done(&pick, index) && rc < 0)
            pv_tool_die(&tool, &err);
        pv_reader_free(r);
        if (fp != stdin)
            fclose(fp);
    }
    if (pv_writer_close(w, &err) != 0)
        pv_tool_die(&tool, &err);
    pv_args_free(a);
    pv_tool_finish(&tool);
}
