/* The FFT workspace's insides (rfft.h), for the measures that work on its
 * spectrum directly (vibmeasure.c: the band levels); internal to lib/measure. */
#ifndef PV_RFFT_PRIV_H
#define PV_RFFT_PRIV_H

#include <complex.h> /* before fftw3.h: fftw_complex is then double complex */
#include <fftw3.h>

#include "rfft.h"

struct pv_rfft {
    size_t n, nc;
    double *x;
    fftw_complex *X, *keep;
    fftw_plan fwd, inv;
};

#endif
