/* A-posteriori estimates of the discretisation error of a time history,
 * from the history and its q spectrum alone (docs/ACCURACY.md). Each is a
 * relative error of the series' peak value:
 *   window:   what wraps around onto the train comes from about a window
 *             away: the largest |x| in the outer 2.5 % of the window, e, times
 *             the decay from a tenth of the window in to the edge, e / e_10
 *             (at most 1), over the peak
 *   qmax:     the band beyond |q| = qmax, (1/2 pi) sum |X(q)| dq, continued
 *             geometrically from the two outermost sixteenths of the band
 *             (their ratio r; r >= 1/2: the outermost sixteenth itself), over
 *             the peak
 *   sampling: half the drop from the largest sample to its lower neighbour
 *             on the steeper side, over the peak: at a kink (the velocity under
 *             an axle) the true peak lies within dt/2 of a sample, so this
 *             bounds what sampling misses; a smooth peak is missed by less.
 * The mode truncation is estimated by pvifft itself, from pvcouple's .half
 * components (docs/ACCURACY.md). */
#ifndef PV_ERREST_H
#define PV_ERREST_H

#include <complex.h>
#include <stddef.h>

double pv_err_window(const double *x, size_t n);
/* X: the series' spectrum on nq uniform q samples, spacing dq; peak: its max |x(t)| */
double pv_err_qmax(const double complex *X, size_t nq, double dq, double peak);
double pv_err_sampling(const double *x, size_t n);

#endif
