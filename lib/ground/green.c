/* The ground in (x, y, z) components (green.h). */
#include "green.h"

#include <math.h>

#include "greentable.h"

void pv_green(const pv_ground_freq *g, pv_hydraulic hyd, double q, double p, double z, double complex G[4][4])
{
    double complex A[3][3], sh;
    pv_green_rotated(g, hyd, hypot(q, p), z, A, &sh);
    pv_green_rotate(q, p, (const double complex(*)[3])A, sh, G);
}

/* G of nhyd cases at depth z sharing the waves (from the table at one q
 * where it serves), and if Fr is not NULL (z = 0) each case's rotated-frame
 * surface flux per (t_r, t_z, h). */
static void green_cases(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double q, double p, double z,
                        double complex (*G)[4][4], double complex (*Fr)[3])
{
    double complex A[PV_HYD_COUNT][3][3], sh;
    if (pv_green_table_serves(g->tab, nhyd, hyd, q, z, Fr != NULL))
        pv_green_table_cases(g->tab, nhyd, hyd, p, A, &sh, Fr);
    else pv_green_rotated_cases(g, nhyd, hyd, hypot(q, p), z, A, &sh, Fr);
    for (int h = 0; h < nhyd; h++) pv_green_rotate(q, p, (const double complex(*)[3])A[h], sh, G[h]);
}

void pv_green_cases(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double q, double p, double z,
                    double complex (*G)[4][4])
{
    green_cases(g, nhyd, hyd, q, p, z, G, NULL);
}

void pv_green_cases_flux(const pv_ground_freq *g, int nhyd, const pv_hydraulic *hyd, double q, double p,
                         double complex (*G)[4][4], double complex *Fh)
{
    double complex Fr[PV_HYD_COUNT][3];
    green_cases(g, nhyd, hyd, q, p, 0.0, G, Fr);
    for (int h = 0; h < nhyd; h++) Fh[h] = Fr[h][2];
}

void pv_green_surface_flux(const pv_ground_freq *g, pv_hydraulic hyd, double q, double p, double complex G[4][4],
                           double complex F[4])
{
    double k = hypot(q, p), c = k > 0 ? q / k : 1.0, s = k > 0 ? p / k : 0.0;
    double complex Fr[1][3];
    green_cases(g, 1, &hyd, q, p, 0.0, (double complex(*)[4][4])G, Fr);
    F[PV_TX] = c * Fr[0][0];
    F[PV_TY] = s * Fr[0][0];
    F[PV_TZ] = Fr[0][1];
    F[PV_TH] = Fr[0][2];
}
