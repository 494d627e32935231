/* The BLAS the ground and track solvers call (OpenBLAS). The tools that use
 * them thread over q themselves; OpenBLAS's own threads only contend with
 * theirs (a 192x192 zgetrf spent most of its time syncing), so such a tool
 * calls pv_blas_single_thread() first. Tools without linear algebra never
 * link OpenBLAS at all (its start-up costs every call about 15 ms). */
#ifndef PV_BLAS_H
#define PV_BLAS_H

void pv_blas_single_thread(void);

#endif
