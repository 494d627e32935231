/* The physical case carried in frame metadata, so that every downstream tool
 * (and a person running pvinfo) knows what produced a frame. Keys:
 *   soil.lambda soil.mu soil.rho soil.rho_f soil.m soil.alpha soil.M soil.b
 *   soil.delta soil.elastic soil.name        (SI)
 *   load.speed (m/s) load.omega (rad/s)       w = load.omega + q load.speed
 *   q (1/m) omega (rad/s) q.index q.count q.dq
 *   footprint.a (m) footprint.modes
 *   hydraulic (comma list of case names)
 *   receivers.y receivers.z (comma lists, m) */
#ifndef PV_CASEMETA_H
#define PV_CASEMETA_H

#include "frame.h"
#include "ground.h"

int pv_meta_put_soil(pv_meta *m, const pv_soil *s, const char *name);
int pv_meta_get_soil(const pv_meta *m, pv_soil *s, pv_err *err);
int pv_meta_put_case(pv_meta *m, const pv_ground_case *gc);
/* Reads speed, Omega, footprint, hydraulic list and soil; receivers are
 * returned in a malloc'ed array (*rc, caller frees). */
int pv_meta_get_case(const pv_meta *m, pv_ground_case *gc, pv_receiver **rc, pv_err *err);
/* "permeable,impermeable" -> hyd[], n; error names the bad word. */
int pv_parse_hydraulic_list(const char *text, pv_hydraulic hyd[PV_HYD_COUNT], int *n, pv_err *err);
/* The name of a receiver, "y<y>:z<z>" with the shortest exact numbers, so that
 * distinct receivers never share a name and the name reads back to (y, z). */
#define PV_RECEIVER_NAME_MAX 72
void pv_receiver_name(char buf[PV_RECEIVER_NAME_MAX], double y, double z);
int pv_meta_put_list(pv_meta *m, const char *key, const double *v, size_t n);
/* Parses a comma list into a malloc'ed array. */
int pv_meta_get_list(const pv_meta *m, const char *key, double **v, size_t *n, pv_err *err);

#endif
