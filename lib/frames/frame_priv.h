/* Internals shared by the frame modules; not part of the tool interface. */
#ifndef PV_FRAME_PRIV_H
#define PV_FRAME_PRIV_H

#include "frame.h"

/* 1 if the n bytes at val are a valid metadata value (UTF-8, no control chars but tab). */
int pv_meta_value_ok_n(const char *val, size_t n);
/* Length of the valid UTF-8 sequence at s (at most n bytes), 0 if invalid. */
size_t pv_utf8_seq(const unsigned char *s, size_t n);
/* "key=value\n" lines; fails on an entry that is not valid. *text is malloc'd. */
int pv_meta_encode(const pv_meta *m, char **text, size_t *len);
/* Parses len bytes of metadata text, appending to m; why receives the reason. */
int pv_meta_decode(pv_meta *m, const char *text, size_t len, char *why, size_t whylen);

#endif
