/* Sets of frame indices as users type them: "0,2,5-9" (0-based, inclusive
 * ranges, "7-" means 7 to the end). An empty text selects every frame. */
#ifndef PV_FRAMESET_H
#define PV_FRAMESET_H

#include <stdint.h>

#include "pv_common.h"

#define PV_FRAMESET_MAX 64

typedef struct {
    size_t n; /* ranges; 0: every frame */
    uint64_t lo[PV_FRAMESET_MAX], hi[PV_FRAMESET_MAX];
} pv_frameset;

int pv_frameset_parse(pv_frameset *s, const char *text, pv_err *err);
int pv_frameset_has(const pv_frameset *s, uint64_t index);
/* 1 when no index >= index is selected: the reader may stop. */
int pv_frameset_done(const pv_frameset *s, uint64_t index);

#endif
