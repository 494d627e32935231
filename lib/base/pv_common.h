/* porovib: definitions shared by every library module and tool.
 * Library functions never print or exit: they return 0 on success and -1 on
 * failure, with a one-line message in a pv_err that the tool prints. */
#ifndef PV_COMMON_H
#define PV_COMMON_H

#include <stddef.h>
#include <stdint.h>

#define PV_RELEASE "0.1.0"
/* What --version and history lines say: the release, "+" the build's own
 * version when make passes it (git describe; Makefile, pv_version.h). */
#ifdef PV_VERSION_BUILD
#define PV_VERSION PV_RELEASE "+" PV_VERSION_BUILD
#else
#define PV_VERSION PV_RELEASE
#endif

/* Exit codes of every tool (docs/TOOLS.md). */
enum {
    PV_EXIT_OK = 0,
    PV_EXIT_RUNTIME = 1, /* I/O failure, numerical failure, resource limit */
    PV_EXIT_USAGE = 2,   /* bad parameter, unknown key, out-of-range value */
    PV_EXIT_FORMAT = 3   /* input stream malformed, wrong kind, CRC mismatch */
};

/* Error class, so that a tool can map a failure to its exit code. */
typedef enum {
    PV_ERR_NONE = 0,
    PV_ERR_RUNTIME,
    PV_ERR_USAGE,
    PV_ERR_FORMAT,
    PV_ERR_EPIPE /* the reader downstream went away: end quietly, status 0 */
} pv_errclass;

typedef struct {
    pv_errclass cls;
    char msg[512];
} pv_err;

/* Set err (may be NULL) and return -1, printf-style. */
int pv_fail(pv_err *err, pv_errclass cls, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Exit code that matches an error class. */
int pv_exit_code(const pv_err *err);

/* The shortest %g form of v that reads back to the same double (into buf of
 * at least 32 bytes). Names and lists made from numbers use it, so that two
 * different numbers never print alike. */
void pv_fmt_exact(char *buf, size_t len, double v);

#endif
