/* The physical limits that every tool applies to the same quantity, in SI.
 * Parameter tables and stream checks use these, so a value one tool accepts
 * is never refused by the next one after hours of work (docs/TOOLS.md). */
#ifndef PV_LIMITS_H
#define PV_LIMITS_H

#define PV_SPEED_MIN 0.01        /* m/s: slower is a static problem */
#define PV_SPEED_MAX 300.0       /* m/s (1080 km/h): no train runs faster */
#define PV_LOAD_FREQ_MAX 1e4     /* Hz: |f0| of a load harmonic */
#define PV_AXLE_LOAD_MAX 1e7     /* N per axle (about 1000 t) */
#define PV_AXLE_LOAD_PHYSICAL 1e4 /* N: below, an axle load is a unit load, not a vehicle's (pvrough's Hertz spring) */
#define PV_ROUGH_AXLES_MAX 2048   /* axles pvrough couples through the track: a dense n x n solve per case, 9 s CPU at 2048 */
#define PV_TRAIN_LENGTH_MAX 1e4  /* m from the first to the last axle */
#define PV_TRAIN_AXLES_MAX 4096  /* axles in one train */
#define PV_NQ_MAX (1L << 24)     /* q samples of one grid */
#define PV_RECEIVERS_MAX 4096    /* receivers of one case */

/* "the range (0.01 .. 300 m/s)" style text lives with each check. */

#endif
