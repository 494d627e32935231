/* Tool-level helpers: the only library code that prints to stderr and exits.
 * Physics and format code return errors; main() uses these to report them. */
#ifndef PV_TOOL_H
#define PV_TOOL_H

#include <stdio.h>

#include "cli.h"
#include "frame.h"

/* Handles -h/--help/--version/--man/--completion, no arguments on a terminal (prints usage),
 * a terminal on stdin for a frame-reading tool, and parse errors (exit 2).
 * Sets SIGPIPE to its default action so that a closed pipe ends the tool quietly. */
pv_args *pv_tool_start(const pv_tool *t, int argc, char **argv);

/* Prints "<tool>: <message>" and exits with the code of the error class;
 * an EPIPE exits 0 silently. */
_Noreturn void pv_tool_die(const pv_tool *t, const pv_err *err);

/* printf-style failure with an explicit class. */
_Noreturn void pv_tool_fail(const pv_tool *t, pv_errclass cls, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Appends the history lines of this run to f: the command line as typed and
 * every parameter as resolved (defaults included, SI units). A failure marks
 * the metadata, so that pv_write refuses the frame. */
void pv_tool_history(const pv_tool *t, pv_frame *f);

/* Allocations that cannot fail quietly: zeroed n x size bytes (overflow
 * checked), or a one-line "out of memory" and exit 1. */
void *pv_tool_alloc(const pv_tool *t, size_t n, size_t size);
void *pv_tool_realloc(const pv_tool *t, void *p, size_t n, size_t size);
char *pv_tool_strdup(const pv_tool *t, const char *s);

/* Opens the input stream: the positional file if given, else stdin. */
FILE *pv_tool_open_input(const pv_tool *t, const pv_args *a, const char **name);
/* Opens one input path ("-" or NULL: stdin); dies with a message on failure. */
FILE *pv_tool_open_path(const pv_tool *t, const char *path, const char **name);

/* A frame reader on one input path (pv_tool_open_path's rules); dies on out
 * of memory. pv_tool_close_reader frees it and closes the file (not stdin). */
pv_reader *pv_tool_open_reader(const pv_tool *t, const char *path, const char **name, FILE **fp);
void pv_tool_close_reader(pv_reader *rd, FILE *fp);
/* The reader on the tool's one input: the positional file if given, else stdin. */
pv_reader *pv_tool_open_input_reader(const pv_tool *t, const pv_args *a, const char **name, FILE **fp);

/* Reads the one frame of the file at path into f; what names it in messages.
 * An empty stream, a second frame or a bad one ends the tool with a message. */
void pv_tool_read_one_frame(const pv_tool *t, const char *path, const char *what, pv_frame *f);

/* Writes f alone to stdout (deflate level compress) and closes the stream:
 * refuses a terminal, dies on a failed write (EPIPE quietly). */
void pv_tool_write_one_frame(const pv_tool *t, const pv_frame *f, int compress);

/* For tools that write frames: refuses (exit 2) when stdout is a terminal. */
void pv_tool_refuse_terminal_output(const pv_tool *t);

/* The start of a tool that writes frames: pv_tool_start, then
 * pv_tool_refuse_terminal_output. */
pv_args *pv_tool_start_writing(const pv_tool *t, int argc, char **argv);

/* The frame writer on stdout at the deflate level of the tool's compress=
 * parameter; dies on out of memory. */
pv_writer *pv_tool_stdout_writer(const pv_tool *t, const pv_args *a);

/* Reports a failed write on stream (EPIPE: exit 0 silently; else exit 1). */
_Noreturn void pv_tool_write_error(const pv_tool *t, int errnum, const char *stream);

/* The decisions of pv_tool_start, separate so that they can be tested:
 * show the usage for a bare call on a terminal (frame reader or required
 * parameters), and refuse a terminal as the frame stream on stdin. */
int pv_tool_wants_usage(const pv_tool *t, int argc, int stdin_is_tty);
int pv_tool_stdin_refused(const pv_tool *t, const pv_args *a, int stdin_is_tty);

/* Flushes stdout and exits 0, or reports the write error (EPIPE quietly). */
_Noreturn void pv_tool_finish(const pv_tool *t);

/* Progress on stderr. enabled > 0: always (verbose asked); 0: only when stderr
 * is a terminal; < 0: never. Prints only when the percentage changes. */
void pv_tool_progress(const pv_tool *t, int enabled, size_t done, size_t total);

#endif
