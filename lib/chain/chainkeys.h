/* The metadata keys that pass from one tool of the chain to the next, in one
 * place (docs/STREAMS.md describes each). A tool reads them through the
 * typed readers (pv_meta_get_qframe, pv_meta_get_load, pv_meta_get_case)
 * rather than by string, so a misspelt key is a compile error, not a NaN. */
#ifndef PV_CHAINKEYS_H
#define PV_CHAINKEYS_H

/* per q frame */
#define PV_KEY_Q "q"             /* wave number, 1/m */
#define PV_KEY_OMEGA "omega"     /* w = Omega + q V, rad/s */
#define PV_KEY_Q_INDEX "q.index" /* 0 .. q.count - 1 */
#define PV_KEY_Q_SHARD "q.shard" /* "k/n" of pvkernel shards=n shard=k; absent: unsharded */
#define PV_KEY_PART "part"       /* ground frames: compliance or receivers */
#define PV_KEY_UNITS "units"
/* per case */
#define PV_KEY_Q_COUNT "q.count"
#define PV_KEY_Q_HALF "q.half"       /* "conj": the stream holds q > 0 only, H(-q) = conj H(q) */
#define PV_KEY_Q_DQ "q.dq"             /* absent for an explicit q list */
#define PV_KEY_LOAD_SPEED "load.speed" /* V, m/s */
#define PV_KEY_LOAD_OMEGA "load.omega" /* Omega, rad/s */
#define PV_KEY_HYDRAULIC "hydraulic"
#define PV_KEY_RECEIVERS_Y "receivers.y"
#define PV_KEY_RECEIVERS_Z "receivers.z"
#define PV_KEY_HARMONIC_OMEGA "harmonic.omega"
#define PV_KEY_TRAIN_LENGTH "train.length"
#define PV_KEY_CASE_ID "case.id"
/* a-posteriori error estimates (docs/ACCURACY.md) */
#define PV_KEY_HALF_MODES "couple.half_modes" /* the modes of the .half components (pvcouple check=y) */
#define PV_KEY_ERROR_QUADRATURE "error.quadrature" /* pvkernel: p quadrature, sampled q */
#define PV_KEY_TOL "tol"                     /* the relative accuracy asked of pvkernel */

#endif
