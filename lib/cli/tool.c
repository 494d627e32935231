/* The common behaviour of every tool's main(): help, refusing a terminal
 * where a frame stream belongs, error reporting with the right exit code,
 * and checking that standard output really was written. */
#include "tool.h"

#include <errno.h>
#include <stdint.h>
#include <malloc.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>


static int has_required(const pv_tool *t)
{
    for (size_t i = 0; i < t->nparams; i++)
        if (!t->params[i].def)
            return 1;
    return 0;
}

int pv_tool_wants_usage(const pv_tool *t, int argc, int stdin_is_tty)
{
    return argc <= 1 && stdin_is_tty && (t->reads_frames || has_required(t));
}

int pv_tool_stdin_refused(const pv_tool *t, const pv_args *a, int stdin_is_tty)
{
    return t->reads_frames && stdin_is_tty && pv_args_nfiles(a) == 0;
}

_Noreturn void pv_tool_die(const pv_tool *t, const pv_err *err)
{
    if (err && err->cls == PV_ERR_EPIPE)
        _Exit(PV_EXIT_OK); /* nobody is left to read what we would flush */
    fprintf(stderr, "%s: %s\n", t->name, err && err->msg[0] ? err->msg : "failed");
    /* A failure whose class was never set must still not look like success. */
    exit(err && err->cls != PV_ERR_NONE ? pv_exit_code(err) : PV_EXIT_RUNTIME);
}

_Noreturn void pv_tool_fail(const pv_tool *t, pv_errclass cls, const char *fmt, ...)
{
    pv_err err = {cls, ""};
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err.msg, sizeof err.msg, fmt, ap);
    va_end(ap);
    pv_tool_die(t, &err);
}

_Noreturn void pv_tool_write_error(const pv_tool *t, int errnum, const char *stream)
{
    if (errnum == EPIPE)
        _Exit(PV_EXIT_OK);
    pv_tool_fail(t, PV_ERR_RUNTIME, "write error on %s: %s", stream,
                 strerror(errnum ? errnum : EIO));
}

/* The process's command line, kept for the history lines of its frames. */
static struct {
    int argc;
    char **argv;
    const pv_args *args;
} cmdline;

void pv_tool_history(const pv_tool *t, pv_frame *f)
{
    const char *resolved = cmdline.args ? pv_args_summary(cmdline.args) : NULL;
    if (cmdline.args && !resolved)
        pv_meta_mark_failed(&f->meta, "history.resolved");
    pv_frame_add_history_resolved(f, t->name, cmdline.argc, cmdline.argv, resolved);
}

void *pv_tool_alloc(const pv_tool *t, size_t n, size_t size)
{
    if (size && n > SIZE_MAX / size)
        pv_tool_fail(t, PV_ERR_RUNTIME, "out of memory: %zu x %zu bytes do not fit in memory", n, size);
    void *p = calloc(n ? n : 1, size ? size : 1);
    if (!p)
        pv_tool_fail(t, PV_ERR_RUNTIME, "out of memory for %zu bytes", n * size);
    return p;
}

void *pv_tool_realloc(const pv_tool *t, void *p, size_t n, size_t size)
{
    if (size && n > SIZE_MAX / size)
        pv_tool_fail(t, PV_ERR_RUNTIME, "out of memory: %zu x %zu bytes do not fit in memory", n, size);
    void *q = realloc(p, n * size > 0 ? n * size : 1);
    if (!q)
        pv_tool_fail(t, PV_ERR_RUNTIME, "out of memory for %zu bytes", n * size);
    return q;
}

char *pv_tool_strdup(const pv_tool *t, const char *s)
{
    char *d = strdup(s);
    if (!d)
        pv_tool_fail(t, PV_ERR_RUNTIME, "out of memory");
    return d;
}

pv_args *pv_tool_start(const pv_tool *t, int argc, char **argv)
{
    cmdline.argc = argc;
    cmdline.argv = argv;
    signal(SIGPIPE, SIG_DFL);
#ifdef M_MMAP_THRESHOLD
    /* frames of 0.1-10 MB come and go once per q: keep them on the heap
     * instead of an mmap and page faults per frame */
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 128 << 20);
#endif
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            pv_usage(t, stdout);
            pv_tool_finish(t);
        }
        if (strcmp(argv[i], "--man") == 0) {
            pv_man_page(t, stdout);
            pv_tool_finish(t);
        }
        if (strcmp(argv[i], "--completion") == 0) {
            pv_completion_script(t, stdout);
            pv_tool_finish(t);
        }
        if (strcmp(argv[i], "--version") == 0) {
            printf("%s (porovib) %s\n", t->name, PV_VERSION);
            pv_tool_finish(t);
        }
    }
    int tty = isatty(STDIN_FILENO);
    if (pv_tool_wants_usage(t, argc, tty)) {
        pv_usage(t, stderr);
        exit(PV_EXIT_USAGE);
    }
    pv_err err = {PV_ERR_NONE, ""};
    pv_args *a = pv_args_parse(t, argc, argv, &err);
    if (!a)
        pv_tool_die(t, &err);
    if (pv_tool_stdin_refused(t, a, tty)) {
        fprintf(stderr,
                "%s: standard input is a terminal; give an input file or pipe a frame stream "
                "(%s -h for help)\n",
                t->name, t->name);
        pv_args_free(a);
        exit(PV_EXIT_USAGE);
    }
    cmdline.args = a;
    return a;
}

void pv_tool_refuse_terminal_output(const pv_tool *t)
{
    if (isatty(STDOUT_FILENO))
        pv_tool_fail(t, PV_ERR_USAGE,
                     "standard output is a terminal; redirect the frame stream to a file or a "
                     "pipe (e.g. %s ... | pvinfo)",
                     t->name);
}

pv_args *pv_tool_start_writing(const pv_tool *t, int argc, char **argv)
{
    pv_args *a = pv_tool_start(t, argc, argv);
    pv_tool_refuse_terminal_output(t);
    return a;
}

pv_writer *pv_tool_stdout_writer(const pv_tool *t, const pv_args *a)
{
    pv_writer *w = pv_writer_new(stdout, "<stdout>", (int)pv_get_int(a, "compress"));
    if (!w)
        pv_tool_fail(t, PV_ERR_RUNTIME, "out of memory");
    return w;
}

FILE *pv_tool_open_path(const pv_tool *t, const char *path, const char **name)
{
    if (!path || strcmp(path, "-") == 0) {
        *name = "<stdin>";
        return stdin;
    }
    FILE *fp = fopen(path, "rb");
    if (!fp)
        pv_tool_fail(t, PV_ERR_RUNTIME, "cannot open '%s': %s", path, strerror(errno));
    *name = path;
    return fp;
}

pv_reader *pv_tool_open_reader(const pv_tool *t, const char *path, const char **name, FILE **fp)
{
    *fp = pv_tool_open_path(t, path, name);
    pv_reader *rd = pv_reader_new(*fp, *name);
    if (!rd)
        pv_tool_fail(t, PV_ERR_RUNTIME, "out of memory");
    return rd;
}

void pv_tool_close_reader(pv_reader *rd, FILE *fp)
{
    pv_reader_free(rd);
    if (fp != stdin)
        fclose(fp);
}

pv_reader *pv_tool_open_input_reader(const pv_tool *t, const pv_args *a, const char **name, FILE **fp)
{
    return pv_tool_open_reader(t, pv_args_nfiles(a) ? pv_args_file(a, 0) : NULL, name, fp);
}

void pv_tool_write_one_frame(const pv_tool *t, const pv_frame *f, int compress)
{
    pv_err err = {0};
    pv_tool_refuse_terminal_output(t);
    pv_writer *wr = pv_writer_new(stdout, "<stdout>", compress);
    if (!wr)
        pv_tool_fail(t, PV_ERR_RUNTIME, "out of memory");
    if (pv_write(wr, f, &err) || pv_writer_close(wr, &err))
        pv_tool_die(t, &err);
}

void pv_tool_read_one_frame(const pv_tool *t, const char *path, const char *what, pv_frame *f)
{
    pv_err err = {0};
    const char *name;
    FILE *fp;
    pv_reader *rd = pv_tool_open_reader(t, path, &name, &fp);
    int rc = pv_read(rd, f, &err);
    if (rc < 0)
        pv_tool_die(t, &err);
    if (rc == 0)
        pv_tool_fail(t, PV_ERR_FORMAT, "%s: no frames (an empty stream)", what);
    pv_frame extra;
    memset(&extra, 0, sizeof extra);
    if ((rc = pv_read(rd, &extra, &err)) != 0) {
        if (rc < 0)
            pv_tool_die(t, &err);
        pv_tool_fail(t, PV_ERR_USAGE, "%s holds more than one frame: one, please", what);
    }
    pv_tool_close_reader(rd, fp);
}

FILE *pv_tool_open_input(const pv_tool *t, const pv_args *a, const char **name)
{
    return pv_tool_open_path(t, pv_args_nfiles(a) ? pv_args_file(a, 0) : NULL, name);
}

_Noreturn void pv_tool_finish(const pv_tool *t)
{
    errno = 0;
    int bad = ferror(stdout);
    if (fflush(stdout) != 0)
        bad = 1;
    int e = errno;
    if (!bad && fclose(stdout) != 0) {
        bad = 1;
        e = errno;
    }
    if (bad)
        pv_tool_write_error(t, e, "<stdout>");
    exit(PV_EXIT_OK);
}

void pv_tool_progress(const pv_tool *t, int enabled, size_t done, size_t total)
{
    static int last = -1; /* the percentage shown last, to print only on change */
    if (enabled < 0 || (enabled == 0 && !isatty(STDERR_FILENO)) || total == 0)
        return;
    int pct = (int)(100.0 * (double)done / (double)total);
    if (pct == last && done < total)
        return;
    last = pct;
    fprintf(stderr, "\r%s: %zu/%zu (%d%%)%s", t->name, done, total, pct,
            done >= total ? "\n" : "");
    if (done >= total)
        last = -1;
}
