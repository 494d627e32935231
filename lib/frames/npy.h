/* NumPy .npy (format 1.0) headers, so that frames load with numpy.load. */
#ifndef PV_NPY_H
#define PV_NPY_H

#include <stddef.h>
#include <stdint.h>

#define PV_NPY_HEADER_MAX 256

/* Writes the header of a little-endian C-order array of dtype (PV_F64: "<f8",
 * PV_C128: "<c16") with ndim dimensions, padded so the data starts at a
 * multiple of 64 bytes. Returns the header length, or -1 if it does not fit. */
int pv_npy_header(unsigned char *buf, size_t cap, int dtype, const uint64_t *shape, int ndim);

#endif
