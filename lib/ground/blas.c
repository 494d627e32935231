#include "blas.h"

#include <cblas.h>

/* OpenBLAS's own (not in cblas.h): stops its thread pool. Weak, so that
 * another BLAS, which lacks it, links too. */
extern int blas_thread_shutdown_(void) __attribute__((weak));

void pv_blas_single_thread(void)
{
    openblas_set_num_threads(1);
    /* the pool's idle threads otherwise keep polling (sched_yield) beside
     * the tools' own workers: 30 % of pvkernel's wall time on two cores */
    if (blas_thread_shutdown_) blas_thread_shutdown_();
}
