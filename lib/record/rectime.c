/* A record's time as text (record.h): below the opener (record.c) and the
 * readers that it opens, which both name times in their messages. */
#include "record.h"

#include <math.h>
#include <stdio.h>
#include <time.h>

void pv_record_time_text(double t, char *buf, size_t cap)
{
    if (!isfinite(t) || fabs(t) > 1e11) {
        snprintf(buf, cap, "unknown");
        return;
    }
    double whole = floor(t);
    long usec = lround((t - whole) * 1e6);
    if (usec >= 1000000) {
        whole += 1;
        usec -= 1000000;
    }
    time_t s = (time_t)whole;
    struct tm tm;
    gmtime_r(&s, &tm);
    snprintf(buf, cap, "%04d-%02d-%02dT%02d:%02d:%02d.%06ldZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
             tm.tm_hour, tm.tm_min, tm.tm_sec, usec);
}
