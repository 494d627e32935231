/* The per-passage numbers the national standards start from, computed from
 * one predicted velocity history of one train passage (docs/ASSESSMENT.md):
 *
 *   kbfmax   DIN 4150-2: max of KB_F(t) (KB weighting with DIN 45669-1's
 *            band limitation, tau = 0.125 s, / 1 mm/s);
 *   kbft2    DIN 4150-2's Taktmaximal method: 30 s x sum over the passage's
 *            30 s cycles of KB_FTi^2 (KB_FTi <= 0.1 counted as 0), in s: the
 *            passage's share of T_e KB_FTm^2; the cycles follow the passage
 *            (the first starts where KB_F(t) first exceeds 0.1, whole cycles
 *            follow to where it last does), so a passage shorter than 30 s
 *            is one cycle whatever the record's length (Annex D);
 *   ncycles  the cycles that sum spans (1 when KB_F never exceeds 0.1);
 *   veffmax  SBR Richtlijn B: max of the same KB-weighted running rms, m/s;
 *   vwmax    NS 8176: max of the W_v-weighted running rms, tau = 1 s, m/s;
 *   vdv      BS 6472-1: (int a_w^4 dt)^(1/4), W_b (vertical) or W_d
 *            (horizontal) weighted acceleration, m/s^1.75;
 *   vdb      FTA: 20 lg(v_rms,1s / 1 micro-inch/s) of the velocity inside
 *            DIN 45669-1's band limitation (1-80 Hz; the FTA weights
 *            nothing, but a model's sub-hertz quasi-static bowl is not what
 *            an instrument records);
 *   bands    FTA detailed assessment: one-third-octave levels of the
 *            largest 1 s running rms, VdB, 4 .. 315 Hz. */
#ifndef PV_PASSAGE_H
#define PV_PASSAGE_H

#include <stddef.h>

#include "vibmeasure.h"

#define PV_TAKT 30.0        /* s, DIN 4150-2 cycle */
#define PV_TAKT_FLOOR 0.1   /* KB_FTi at or below it count as 0 */
#define PV_TAU_SLOW 1.0     /* s, 'S' time weighting (NS 8176, SS 460 48 61) */

typedef struct {
    double kbfmax, kbft2;
    size_t ncycles;
    double veffmax, vwmax, vdv, vdb;
    double bands[PV_NBANDS];
} pv_passage;

/* The measures of the velocity history v (m/s, n samples at dt, one period
 * of pvifft's periodic history) in one direction; horizontal selects W_d for
 * the VDV. scratch: 2 n doubles. */
void pv_passage_measure(pv_rfft *fft, const double *v, size_t n, double dt, int horizontal, pv_passage *m,
                        double *scratch);

/* acc = the larger of acc and m, measure by measure (the standards take the
 * worst direction). */
void pv_passage_worst(pv_passage *acc, const pv_passage *m);

/* Taktmaximal sum of a KB_F(t) series (see kbft2 above); *ncycles if not NULL. */
double pv_taktmax_sum(const double *kbf, size_t n, double dt, size_t *ncycles);

/* Vibration dose value (int x^4 dt)^(1/4) of a weighted acceleration. */
double pv_vdv(const double *aw, size_t n, double dt);

#endif
