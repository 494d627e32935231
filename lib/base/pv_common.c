#include "pv_common.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

int pv_fail(pv_err *err, pv_errclass cls, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        err->cls = cls;
    }
    return -1;
}

int pv_exit_code(const pv_err *err)
{
    switch (err ? err->cls : PV_ERR_RUNTIME) {
    case PV_ERR_USAGE: return PV_EXIT_USAGE;
    case PV_ERR_FORMAT: return PV_EXIT_FORMAT;
    case PV_ERR_NONE:
    case PV_ERR_EPIPE: return PV_EXIT_OK;
    default: return PV_EXIT_RUNTIME;
    }
}

void pv_fmt_exact(char *buf, size_t len, double v)
{
    for (int prec = 6; prec <= 17; prec++) {
        snprintf(buf, len, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            return;
    }
}
