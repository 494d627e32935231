/* pvcat's set=: "KEY=VALUE[;KEY=VALUE...]" sets metadata keys of a frame;
 * an empty VALUE deletes every entry of KEY. Items are applied in order, so
 * a later item for the same key wins. A value cannot hold ';'. */
#ifndef PV_METASET_H
#define PV_METASET_H

#include "frame.h"

/* Applies set (NULL: nothing) to m. A bad item (no '=', an invalid key or
 * value) is a usage error naming it; the items before it have then been
 * applied, so check a set= once on an empty pv_meta before using it. */
int pv_metaset_apply(pv_meta *m, const char *set, pv_err *err);

#endif
