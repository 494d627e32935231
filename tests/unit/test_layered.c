/* The layered ground (lib/ground/layered.h) against the half-space and
 * itself: a site of no layers, a layer of the half-space's own soil and a
 * stack of identical layers are the half-space; a vanishing layer
 * disappears; reality, reciprocity and passivity as for the half-space; the
 * water table drains; and the independent layered ODE oracle
 * (tests/oracle/layered_ode.h) where it is available. */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ground.h"
#include "harness.h"
#include "layered.h"
#include "../oracle/layered_ode.h"

static pv_soil soil_of(const char *name)
{
    pv_soil s;
    pv_soil_preset(name, &s);
    return s;
}

/* A stiffer saturated soil and a dry crust, for contrasts. */
static pv_soil stiff_biot(void)
{
    pv_soil s = soil_of("paper");
    s.mu = 20e6;
    s.lambda = 30e6;
    s.rho = 1950;
    s.b = 1e7;
    return s;
}

static pv_soil dry_crust(void)
{
    pv_soil s = soil_of("paper-elastic");
    s.mu = 15e6;
    s.lambda = 20e6;
    s.rho = 1700;
    return s;
}

/* G of a site (or the half-space when site is NULL) at one point. */
static int green(const pv_site *site, const pv_soil *half, pv_hydraulic hyd, double q, double p, double w,
                 double z, double complex G[4][4])
{
    pv_err err;
    pv_ground_freq hf;
    pv_layers_freq L;
    if (site) {
        if (pv_layers_freq_init(&L, site, w, &hf, &err)) return -1;
    } else if (pv_halfspace_init(&hf, half, w, &err))
        return -1;
    pv_green(&hf, hyd, q, p, z, G);
    return 0;
}

/* max |A - B| over the scale of B: per input column for the displacements
 * (m per unit input), over the whole matrix for the pore pressure (whose
 * traction columns vanish on a drained surface: round-off against Pa/Pa) */
static double coldiff(const double complex A[4][4], const double complex B[4][4])
{
    double worst = 0, psc = 0, pd = 0;
    for (int j = 0; j < 4; j++) {
        double sc = 0, d = 0;
        for (int i = 0; i < 3; i++) {
            sc = pvt_max(sc, cabs(B[i][j]));
            d = pvt_max(d, cabs(A[i][j] - B[i][j]));
        }
        worst = pvt_max(worst, sc > 0 ? d / sc : d);
        psc = pvt_max(psc, cabs(B[PV_PF][j]));
        pd = pvt_max(pd, cabs(A[PV_PF][j] - B[PV_PF][j]));
    }
    return pvt_max(worst, psc > 0 ? pd / psc : pd);
}

static const double pts[][2] = {{0.3, 0.2}, {1.1, -0.6}, {0.05, 2.5}, {4.0, 1.0}};
static const double freqs[] = {3, 12, 40};
static const double depths[] = {0, 0.7, 2, 3.1, 6};

static void test_half_space_limits(void)
{
    const pv_soil soils[2] = {soil_of("paper"), soil_of("paper-elastic")};
    const pv_hydraulic hyds[] = {PV_HYD_PERMEABLE, PV_HYD_IMPERMEABLE, PV_HYD_DPDZ};
    double w0 = 0, w1 = 0, w3 = 0;
    for (int is = 0; is < 2; is++)
        for (int ih = 0; ih < (is ? 1 : 3); ih++)
            for (int iw = 0; iw < 3; iw++)
                for (int ip = 0; ip < 4; ip++)
                    for (int iz = 0; iz < 5; iz++) {
                        double w = 2 * M_PI * freqs[iw], q = pts[ip][0], p = pts[ip][1], z = depths[iz];
                        double complex G[4][4], Gs[4][4];
                        green(NULL, &soils[is], hyds[ih], q, p, w, z, G);
                        pv_site s0 = {.nl = 0, .half = soils[is]};
                        green(&s0, NULL, hyds[ih], q, p, w, z, Gs);
                        w0 = pvt_max(w0, coldiff(Gs, G));
                        pv_site s1 = {.nl = 1, .h = {2.0}, .layer = {soils[is]}, .half = soils[is]};
                        green(&s1, NULL, hyds[ih], q, p, w, z, Gs);
                        w1 = pvt_max(w1, coldiff(Gs, G));
                        pv_site s3 = {.nl = 3, .h = {0.7, 1.3, 1.1}, .layer = {soils[is], soils[is], soils[is]},
                                      .half = soils[is]};
                        green(&s3, NULL, hyds[ih], q, p, w, z, Gs);
                        w3 = pvt_max(w3, coldiff(Gs, G));
                    }
    CHECK("no-layers-is-the-half-space", w0 < 1e-12, "worst %.3g of each input column", w0);
    CHECK("one-layer-of-its-own-soil-is-the-half-space", w1 < 1e-12, "worst %.3g", w1);
    /* worst 1.7e-12 at 6 m, 40 Hz, k = 4.1 1/m, where the field has decayed by 1e-11 */
    CHECK("identical-layers-are-the-half-space", w3 < 5e-12, "worst %.3g", w3);
}

/* A layer of vanishing thickness disappears, whatever it is made of: the
 * change is first order in its thickness (a stiffer, less permeable layer
 * is a hydraulic barrier in proportion to b h), and stays clean down to
 * 1 nm (the global system does not lose it to round-off). */
static double thin_layer_change(double h)
{
    pv_soil base = soil_of("paper"), thin = stiff_biot();
    pv_site s2 = {.nl = 2, .h = {1.5, h}, .layer = {base, thin}, .half = base};
    pv_site s1 = {.nl = 1, .h = {1.5}, .layer = {base}, .half = base};
    double worst = 0;
    for (int iw = 0; iw < 3; iw++)
        for (int ip = 0; ip < 4; ip++)
            for (int iz = 0; iz < 5; iz++) {
                double complex G[4][4], Gt[4][4];
                double w = 2 * M_PI * freqs[iw];
                green(&s1, NULL, PV_HYD_PERMEABLE, pts[ip][0], pts[ip][1], w, depths[iz], G);
                green(&s2, NULL, PV_HYD_PERMEABLE, pts[ip][0], pts[ip][1], w, depths[iz], Gt);
                worst = pvt_max(worst, coldiff(Gt, G));
            }
    return worst;
}

static void test_vanishing_layer(void)
{
    double d5 = thin_layer_change(1e-5), d7 = thin_layer_change(1e-7), d9 = thin_layer_change(1e-9);
    CHECK("vanishing-layer-disappears", d9 < 1e-5, "a 1 nm stiff layer changes G by %.3g", d9);
    CHECK("vanishing-layer-first-order", fabs(d5 / d7 / 100 - 1) < 0.05 && fabs(d7 / d9 / 100 - 1) < 0.05,
          "changes %.3g %.3g %.3g for h = 1e-5, 1e-7, 1e-9 m: not proportional to h", d5, d7, d9);
}

/* The three sites of the symmetry checks: saturated over saturated, a dry
 * crust over saturated soil (a water table at 1.5 m), and saturated over a
 * stiffer dry half-space. */
static pv_site sites(int i)
{
    pv_site s = {0};
    if (i == 0) s = (pv_site){.nl = 2, .h = {1.0, 2.5}, .layer = {soil_of("paper"), stiff_biot()}, .half = soil_of("paper")};
    if (i == 1) s = (pv_site){.nl = 1, .h = {1.5}, .layer = {dry_crust()}, .half = soil_of("paper")};
    if (i == 2) {
        pv_soil e = dry_crust();
        e.mu = 60e6;
        e.lambda = 90e6;
        s = (pv_site){.nl = 1, .h = {3.0}, .layer = {soil_of("paper")}, .half = e};
    }
    return s;
}

static void test_symmetries(void)
{
    double wr = 0, wrec = 0, wpass = 1;
    for (int is = 0; is < 3; is++) {
        pv_site s = sites(is);
        for (int ih = 0; ih < 2; ih++)
            for (int iw = 0; iw < 3; iw++)
                for (int ip = 0; ip < 4; ip++) {
                    double w = 2 * M_PI * freqs[iw], q = pts[ip][0], p = pts[ip][1];
                    pv_hydraulic hyd = ih ? PV_HYD_IMPERMEABLE : PV_HYD_PERMEABLE;
                    double complex G[4][4], Gm[4][4], Gr[4][4];
                    green(&s, NULL, hyd, q, p, w, 2.2, G);
                    green(&s, NULL, hyd, -q, -p, -w, 2.2, Gm);
                    double d = 0, sc = 0;
                    for (int i = 0; i < 4; i++)
                        for (int j = 0; j < 4; j++) {
                            d = pvt_max(d, cabs(Gm[i][j] - conj(G[i][j])));
                            sc = pvt_max(sc, cabs(G[i][j]));
                        }
                    wr = pvt_max(wr, d / sc);
                    /* the surface traction block: reciprocal, and it absorbs power */
                    green(&s, NULL, hyd, q, p, w, 0.0, G);
                    green(&s, NULL, hyd, -q, -p, w, 0.0, Gr);
                    d = sc = 0;
                    for (int i = 0; i < 3; i++)
                        for (int j = 0; j < 3; j++) {
                            d = pvt_max(d, cabs(G[i][j] - Gr[j][i]));
                            sc = pvt_max(sc, cabs(G[i][j]));
                        }
                    wrec = pvt_max(wrec, d / sc);
                    double complex D[9];
                    double ev[3];
                    for (int i = 0; i < 3; i++)
                        for (int j = 0; j < 3; j++) D[i * 3 + j] = (G[i][j] - conj(G[j][i])) / (2 * I);
                    LAPACKE_zheev(LAPACK_ROW_MAJOR, 'N', 'U', 3, D, 3, ev);
                    wpass = pvt_min(wpass, ev[0] / sc);
                }
    }
    CHECK("reality", wr < 1e-12, "max |G(-q,-p,-w) - conj G| = %.3g of max |G|", wr);
    CHECK("reciprocity", wrec < 1e-10, "max |G_ij(q,p) - G_ji(-q,-p)| = %.3g of max |G|", wrec);
    CHECK("passivity", wpass > -1e-12, "smallest eigenvalue of (G - G^H)/2i: %.3g of max |G|", wpass);
}

/* A dry crust over saturated soil: no pore pressure in the crust, the water
 * table drained, a surface hydraulic input that does nothing. */
static void test_water_table(void)
{
    pv_site s = sites(1);
    double complex G[4][4], Gb[4][4], Ga[4][4];
    double w = 2 * M_PI * 12;
    green(&s, NULL, PV_HYD_PERMEABLE, 0.4, 0.3, w, 0.8, G);
    green(&s, NULL, PV_HYD_PERMEABLE, 0.4, 0.3, w, 1.5 + 1e-9, Gb);
    green(&s, NULL, PV_HYD_PERMEABLE, 0.4, 0.3, w, 2.5, Ga);
    double pcrust = 0, ptable = 0, pbelow = 0, hcol = 0;
    for (int j = 0; j < 3; j++) {
        pcrust = pvt_max(pcrust, cabs(G[PV_PF][j]));
        ptable = pvt_max(ptable, cabs(Gb[PV_PF][j]));
        pbelow = pvt_max(pbelow, cabs(Ga[PV_PF][j]));
    }
    for (int i = 0; i < 4; i++) hcol = pvt_max(hcol, cabs(G[i][PV_TH]));
    CHECK("dry-crust-has-no-pore-pressure", pcrust == 0, "%.3g", pcrust);
    CHECK("water-table-is-drained", ptable < 1e-6 * pbelow && pbelow > 0, "p_f just below %.3g, 1 m below %.3g", ptable, pbelow);
    CHECK("dry-top-has-no-hydraulic-input", hcol == 0, "%.3g", hcol);
}

static oracle_soil to_oracle(const pv_soil *s)
{
    return (oracle_soil){s->lambda, s->mu, s->rho, s->rho_f, s->m, s->alpha, s->M, s->b, s->delta, s->elastic, s->chi};
}

/* Against the independent layered ODE oracle (its own modes, bounded
 * exponentials and global system, checked by its own suite): the three
 * symmetry sites plus a dry crust over a soft saturated layer over the
 * paper soil, at depths in every medium, three hydraulic cases. */
static void test_oracle(void)
{
    pv_site st[4] = {sites(0), sites(1), sites(2)};
    pv_soil soft = soil_of("paper");
    soft.mu = 3e6;
    soft.lambda = 7e6;
    st[3] = (pv_site){.nl = 2, .h = {1.2, 2.5}, .layer = {dry_crust(), soft}, .half = soil_of("paper")};
    st[0].layer[0].chi = 2e-7;
    st[2].layer[0].chi = 2e-7;
    const double zs[] = {0, 0.6, 1.3, 2.9, 4.5, 8};
    const pv_hydraulic hyds[] = {PV_HYD_PERMEABLE, PV_HYD_IMPERMEABLE, PV_HYD_LEAKY};
    double worst = 0;
    int ran = 0, bad = 0;
    for (int is = 0; is < 4; is++) {
        oracle_layer ol[PV_SITE_LAYERS_MAX];
        for (int i = 0; i < st[is].nl; i++) ol[i] = (oracle_layer){st[is].h[i], to_oracle(&st[is].layer[i])};
        oracle_soil oh = to_oracle(&st[is].half);
        for (int ih = 0; ih < 3; ih++) {
            if ((is == 1 || is == 3) && ih) continue; /* a dry top: one case is all cases */
            for (int iw = 0; iw < 3; iw++)
                for (int ip = 0; ip < 3; ip++)
                    for (int iz = 0; iz < 6; iz++) {
                        double w = 2 * M_PI * freqs[iw], q = pts[ip][0], p = pts[ip][1];
                        double complex G[4][4], Go[4][4];
                        green(&st[is], NULL, hyds[ih], q, p, w, zs[iz], G);
                        int hyd_o = hyds[ih] == PV_HYD_LEAKY ? 3 : (int)hyds[ih];
                        if (oracle_layered_green(st[is].nl, ol, &oh, hyd_o, q, p, w, zs[iz], Go)) {
                            bad++;
                            continue;
                        }
                        ran++;
                        double d = coldiff(G, Go);
                        if (pvt_worse(d, worst) && getenv("LAYERED_VERBOSE"))
                            printf("# site %d hyd %d f %g k (%g, %g) z %g: %.3g\n", is, ih, freqs[iw], q, p, zs[iz], d);
                        worst = pvt_max(worst, d);
                    }
        }
    }
    CHECK("oracle/solved", bad == 0 && ran > 300, "%d oracle failures, %d points", bad, ran);
    CHECK("oracle/agrees", worst < 1e-9, "worst %.3g over %d points", worst, ran);
}

/* The mixed surface and the flux on a layered site: the surface flux obeys
 * the same poroelastic reciprocity as on the half-space (F_x = -iw G_xh,
 * F_y = -iw G_yh, F_z = iw G_zh), and a drained footprint (chi -> infinity)
 * is the permeable case. */
static void test_flux_and_mixed(void)
{
    pv_site s = sites(0);
    double wr = 0;
    for (int iw = 0; iw < 3; iw++)
        for (int ip = 0; ip < 4; ip++) {
            double w = 2 * M_PI * freqs[iw];
            pv_ground_freq hf;
            pv_layers_freq L;
            pv_err err;
            pv_layers_freq_init(&L, &s, w, &hf, &err);
            double complex G[4][4], F[4];
            pv_green_surface_flux(&hf, PV_HYD_PERMEABLE, pts[ip][0], pts[ip][1], G, F);
            const double sgn[3] = {-1, -1, 1};
            double sc = 0;
            for (int j = 0; j < 3; j++) sc = pvt_max(sc, cabs(w * G[j][PV_TH]));
            for (int j = 0; j < 3; j++) wr = pvt_max(wr, cabs(F[j] - I * w * sgn[j] * G[j][PV_TH]) / sc);
        }
    CHECK("flux-reciprocity", wr < 1e-8, "worst %.3g", wr);
    pv_receiver rc[] = {{0, 0}, {0, 1.5}, {5, 0}};
    s.layer[0].chi = 1e14;
    pv_ground_case gc = {.soil = s.layer[0], .site = &s, .V = 100 / 3.6, .nhyd = 2,
                         .hyd = {PV_HYD_PERMEABLE, PV_HYD_MIXED}, .nr = 3, .rc = rc};
    gc.proj = (pv_proj_opts){.a = 4, .M = 8, .accuracy = 1, .pfun = 8};
    size_t lc = pv_ground_compliance_len(&gc), lr = pv_ground_receivers_len(&gc);
    double complex *C = malloc(lc * sizeof *C), *R = malloc(lr * sizeof *R);
    pv_err err;
    int ok = pv_ground_at(&gc, 0.6, C, R, NULL, &err) == 0;
    CHECK("mixed/computed", ok, "%s", err.msg);
    double dc = 0, mc = 0, du = 0, mu = 0;
    size_t N = pv_proj_size(8);
    for (size_t i = 0; i < lc / 2; i++) {
        dc = pvt_max(dc, cabs(C[lc / 2 + i] - C[i]));
        mc = pvt_max(mc, cabs(C[i]));
    }
    for (size_t r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            for (size_t j = 0; j < N; j++) {
                size_t at = (r * 4 + c) * N + j;
                du = pvt_max(du, cabs(R[lr / 2 + at] - R[at]));
                mu = pvt_max(mu, cabs(R[at]));
            }
    CHECK("mixed/drained-footprint-is-permeable", ok && dc < 1e-8 * mc && du < 1e-8 * mu,
          "compliance %.3g, displacements %.3g (relative)", dc / mc, du / mu);
    free(C);
    free(R);
}

int main(void)
{
    PVT_SUITE("layered");
    test_half_space_limits();
    test_vanishing_layer();
    test_symmetries();
    test_water_table();
    test_oracle();
    test_flux_and_mixed();
    PVT_END();
}
