/* pvdump's select=: "AXIS:NAME_OR_INDEX[,AXIS:NAME_OR_INDEX...]" keeps one
 * index along each named axis of a frame. AXIS is an axis label or its
 * 1-based number; NAME_OR_INDEX a name on a categorical axis or a 0-based
 * index. A later term for the same axis overrides an earlier one. */
#ifndef PV_SELECT_H
#define PV_SELECT_H

#include <stdint.h>

#include "frame.h"

/* Applies select (NULL or "": nothing selected) to the axes ax[0..naxes-1]
 * of frame number frame (named in messages): fixed[i] becomes the index kept
 * along axis i + 1, or -1 where the axis is not selected. A term without ':'
 * or naming a position not on its axis is a usage error (the message lists
 * the names and the index range); an axis the frame lacks is a format error. */
int pv_select_parse(const char *select, const pv_axis *ax, int naxes, uint64_t frame,
                    long *fixed, pv_err *err);

#endif
