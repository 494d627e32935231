/* The manuals' and the prediction practice's transfer from the free field
 * into a building, per one-third-octave band (4 .. 315 Hz), each number with
 * its grade: C confirmed, S secondary, M from memory (docs/BUILDING.md, as
 * docs/ASSESSMENT.md grades the measures). A building file holds one record
 * a line, '#' comments:
 *   name        WORD                 what the report calls the building
 *   foundation  all|BAND  DB  GRADE  free field -> foundation, dB (all: every
 *                                    band not given by itself; between given
 *                                    bands linear in lg f, flat outside)
 *   storey      DB  GRADE            per storey, floors 1 .. 5 above the ground floor
 *   storey_high DB  GRADE            per storey above the fifth (default: storey's)
 *   amplification DB GRADE           the floors' and walls' resonance, broadband (FTA)
 *   floor       F0  ZETA  GRADE      the floor's resonance: natural frequency (Hz),
 *                                    damping ratio; its band gain (bldfloor.h)
 * BAND is a nominal centre (4, 5, 6.3 .. 315). amplification and floor are
 * two models of one resonance: a file gives one of them at most. */
#ifndef PV_BLDTRANSFER_H
#define PV_BLDTRANSFER_H

#include "pv_common.h"
#include "vibmeasure.h"

typedef struct {
    char name[64];
    double found[PV_NBANDS]; /* dB, resolved over every band */
    char found_grade[PV_NBANDS];
    double storey, storey_high;
    char storey_grade, storey_high_grade;
    int has_amp, has_floor;
    double amp;
    char amp_grade;
    double f0, zeta;
    char floor_grade;
} pv_bld_emp;

/* Parses a building file's text (name for messages: "NAME:LINE: ..."). */
int pv_bld_emp_parse(const char *text, const char *name, pv_bld_emp *e, pv_err *err);

/* A preset by name, or else a file at that path. */
int pv_bld_emp_get(const char *name_or_path, pv_bld_emp *e, pv_err *err);
/* A preset's file text (NULL if unknown), and the names as a comma list. */
const char *pv_bld_emp_preset_text(const char *name);
const char *pv_bld_emp_preset_names(void);

/* The transfer in dB in band b (0 .. PV_NBANDS-1) to the foundation
 * (floor < 0) or to floor k >= 0 (0: the ground floor): the foundation's
 * figure, the storeys' attenuation and the floor's resonance. */
double pv_bld_emp_db(const pv_bld_emp *e, int b, int floor);

/* The band of frequency f (Hz) for the gain of a history: the band holding
 * it, the first below 4 Hz, the last above 315 Hz. */
int pv_bld_band_of(double f);

/* The worst grade among the numbers a result at this floor used ('C' < 'S' < 'M'). */
char pv_bld_emp_grade(const pv_bld_emp *e, int floor);

#endif
