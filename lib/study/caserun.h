/* Running one case of a planned study (docs/STUDIES.md, "Failure and
 * rerun"): in OUT/cases/.tmp-ID/HOST-PID, renamed to OUT/cases/ID once its
 * results are taken; a failed case moves to OUT/failed/ID with its log.
 * Every engine runs cases through this, so they all compute the same bytes. */
#ifndef PV_CASERUN_H
#define PV_CASERUN_H

#include "plan.h"

typedef enum { PV_CASE_PENDING, PV_CASE_RUNNING, PV_CASE_FAILED, PV_CASE_COMPLETE } pv_case_state;

/* Runs case c unless it is complete (*skipped = 1). bindir goes first on the
 * case's PATH (the tools beside pvstudy). A failing case is an error naming
 * the case and its log. */
int pv_case_run(const pv_plan *p, size_t c, const char *out, const char *bindir, int *skipped, pv_err *err);
/* The case's state from the files under out. */
pv_case_state pv_case_state_of(const pv_plan *p, size_t c, const char *out);
/* Removes a folder and everything below it. */
int pv_rm_rf(const char *path);
/* mkdir -p (mode 0777 less the umask). */
int pv_mkdir_p(const char *path, pv_err *err);
/* Writes text to path through path.tmp and a rename. */
int pv_write_file(const char *path, const char *text, pv_err *err);

#endif
