/* The track's free-wave dispersion as beams on a foundation (docs/SITES.md,
 * "The track's dispersion and its crossing"): the rails (one Euler-Bernoulli
 * beam, both rails together) on pads, on a sleeper line or a slab (a mass,
 * with its own bending for a slab), on a ballast layer (a rod column of
 * modulus, thickness, density and width: a spring with distributed mass),
 * on a Winkler foundation kf per metre of track. Undamped: for each omega,
 * the real wave number k of the slowest branch, c = omega / k. */
#ifndef PV_TRACKDISP_H
#define PV_TRACKDISP_H

#include "pv_common.h"

typedef struct {
    double EI_r, m_r;   /* rails: bending stiffness N m^2, mass kg/m */
    double k_pad;       /* pads per metre of track, N/m^2; 0: the rails fixed to what is below */
    double EI_s, m_s;   /* sleepers (EI_s = 0) or slab: N m^2, kg/m */
    double E_b, h_b;    /* ballast: Young's modulus Pa, thickness m (h_b = 0: no ballast) */
    double rho_b, w_b;  /* ballast density kg/m^3, width m */
    double kf;          /* the foundation under it all, N/m^2 per metre (0: free) */
} pv_track_beams;

/* The presets: "ballasted" (the paper's rails and sleeper line, lib/track's
 * pv_track_paper, on pads and ballast), "slab" (the paper's rails on pads on
 * a concrete slab) and "beam" (the paper's rails and sleepers as one beam).
 * -1 for an unknown name. */
#define PV_TRACK_BEAMS_PRESETS "ballasted|slab|beam"
int pv_track_beams_preset(const char *name, pv_track_beams *t);
int pv_track_beams_check(const pv_track_beams *t, pv_err *err);

/* The ballast column's dynamic stiffness per metre at its top, on kf. */
double pv_track_ballast_stiffness(const pv_track_beams *t, double omega);
/* The slowest branch's real wave number at omega (> 0), NAN where no wave
 * propagates (below the cut-off of a track on a foundation). */
double pv_track_wavenumber(const pv_track_beams *t, double omega);
/* Its phase velocity omega / k; NAN where none. */
double pv_track_phase_speed(const pv_track_beams *t, double omega);

/* The first crossing of the track's curve ct with the ground's cg over the
 * frequencies f (n, increasing): the first pair of neighbours, both curves
 * finite at both, where ct - cg changes sign (or is zero), linear between
 * them: the crossing's frequency *fc and speed *cc. 0, or -1 for none. */
int pv_track_crossing(const double *f, const double *cg, const double *ct, int n, double *fc, double *cc);

#endif
