#include "blas.h"

#include <cblas.h>

void pv_blas_single_thread(void)
{
    openblas_set_num_threads(1);
}
