/* .npy header: magic, version 1.0, little-endian header length, then a
 * Python dict literal padded with blanks and ended by a newline. */
#include "npy.h"

#include <stdio.h>
#include <string.h>

#include "frame.h"

int pv_npy_header(unsigned char *buf, size_t cap, int dtype, const uint64_t *shape, int ndim)
{
    const char *descr = dtype == PV_F64 ? "<f8" : dtype == PV_C128 ? "<c16" : NULL;
    if (!descr || ndim < 1 || ndim > 32 || cap < 16)
        return -1;
    char dict[PV_NPY_HEADER_MAX];
    size_t n = (size_t)snprintf(dict, sizeof dict,
                                "{'descr': '%s', 'fortran_order': False, 'shape': (", descr);
    for (int i = 0; i < ndim && n < sizeof dict; i++)
        n += (size_t)snprintf(dict + n, sizeof dict - n, "%llu,%s",
                              (unsigned long long)shape[i], i + 1 < ndim ? " " : "");
    if (n < sizeof dict)
        n += (size_t)snprintf(dict + n, sizeof dict - n, "), }");
    size_t total = 10 + n + 1; /* magic(6) version(2) hlen(2) dict '\n' */
    size_t padded = (total + 63) / 64 * 64;
    if (n >= sizeof dict || padded > cap || padded - 10 > 65535)
        return -1;
    memcpy(buf, "\x93NUMPY\x01\x00", 8);
    size_t hlen = padded - 10;
    buf[8] = (unsigned char)(hlen & 0xFF);
    buf[9] = (unsigned char)(hlen >> 8);
    memcpy(buf + 10, dict, n);
    memset(buf + 10 + n, ' ', padded - total);
    buf[padded - 1] = '\n';
    return (int)padded;
}
