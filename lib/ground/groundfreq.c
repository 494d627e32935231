/* The ground at one frequency (groundfreq.h): the one dispatch point to
 * the kind that implements it. */
#include "groundfreq.h"

#include <math.h>

int pv_ground_media(const pv_ground_freq *g)
{
    return g->kind->media(g);
}

const pv_medium *pv_ground_medium(const pv_ground_freq *g, int i)
{
    return g->kind->medium(g, i);
}

void pv_green_rotated_cases(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double k, double z,
                            double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3])
{
    g->kind->cases(g, nhyd, hyd, k, z, A, sh, Fr);
}

void pv_green_rotated_depths(const pv_ground_freq *g, pv_hydraulic hyd, double k, size_t nz, const double *z,
                             double complex (*A)[3][3], double complex *sh)
{
    g->kind->depths(g, hyd, k, nz, z, A, sh);
}

void pv_green_rotated(const pv_ground_freq *g, pv_hydraulic hyd, double k, double z, double complex A[3][3],
                      double complex *sh)
{
    g->kind->depths(g, hyd, k, 1, &z, (double complex(*)[3][3])A, sh);
}

void pv_green_rotated_deriv(const pv_ground_freq *g, pv_hydraulic hyd, double k, double z, int order,
                            double complex A[3][3], double complex *sh)
{
    g->kind->deriv(g, hyd, k, z, order, A, sh);
}

void pv_green_rotate(double q, double p, const double complex A[3][3], double complex sh, double complex G[4][4])
{
    double k = hypot(q, p);
    double c = 1.0, s = 0.0;
    if (k > 0) {
        c = q / k;
        s = p / k;
    }
    /* rows ur, uz, pf; columns tr, tz, h. t_r = c t_x + s t_y, t_th = -s t_x + c t_y,
     * u_x = c u_r - s u_th, u_y = s u_r + c u_th. */
    G[PV_UX][PV_TX] = c * c * A[0][0] + s * s * sh;
    G[PV_UX][PV_TY] = c * s * (A[0][0] - sh);
    G[PV_UY][PV_TX] = G[PV_UX][PV_TY];
    G[PV_UY][PV_TY] = s * s * A[0][0] + c * c * sh;
    G[PV_UX][PV_TZ] = c * A[0][1];
    G[PV_UY][PV_TZ] = s * A[0][1];
    G[PV_UX][PV_TH] = c * A[0][2];
    G[PV_UY][PV_TH] = s * A[0][2];
    G[PV_UZ][PV_TX] = c * A[1][0];
    G[PV_UZ][PV_TY] = s * A[1][0];
    G[PV_UZ][PV_TZ] = A[1][1];
    G[PV_UZ][PV_TH] = A[1][2];
    G[PV_PF][PV_TX] = c * A[2][0];
    G[PV_PF][PV_TY] = s * A[2][0];
    G[PV_PF][PV_TZ] = A[2][1];
    G[PV_PF][PV_TH] = A[2][2];
}
