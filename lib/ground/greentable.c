/* The tabulated kernel (greentable.h). */
#include "greentable.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>


#define DEG 16
#define NP (DEG + 1) /* Chebyshev points of the second kind per interval */
#define NTAIL 3      /* trailing coefficients tested: both parities and one more */

struct pv_green_table {
    pv_ground_freq hf; /* the ground, evaluated exactly (hf.tab NULL) */
    double q, z, P, tol;
    int nhyd, flux, nv; /* nv complex values per point */
    pv_hydraulic hyd[PV_HYD_COUNT];
    size_t n, cap;     /* intervals, contiguous and sorted over [0, P] */
    double *lo, *hi;
    size_t *vi;        /* first value of a tabulated interval in val; SIZE_MAX: exact */
    double *val;       /* per tabulated interval NP points x 2 nv reals */
    size_t nval, capval;
    int *grp;          /* block of each value (the tail test's scale) */
    double x[NP];            /* cos(j pi / DEG): the points on [-1, 1], x_0 = 1 */
    double ct[NTAIL][NP];    /* the trailing coefficients' weights */
    pv_green_table_stats st;
};

/* Value layout per point: A[h][r][c] (9 per case), sh, then Fr[h][c]. */
static int value_count(int nhyd, int flux) { return 9 * nhyd + 1 + (flux ? 3 * nhyd : 0); }

/* The blocks share a scale: displacement or pressure rows by traction or
 * hydraulic columns per case, SH, and the flux per traction or per h. */
static void value_groups(int nhyd, int flux, int *grp)
{
    int v = 0;
    for (int h = 0; h < nhyd; h++)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) grp[v++] = 4 * h + 2 * (r == 2) + (c == 2);
    grp[v++] = 4 * nhyd;
    for (int h = 0; flux && h < nhyd; h++)
        for (int c = 0; c < 3; c++) grp[v++] = 4 * nhyd + 1 + 2 * h + (c == 2);
}

static void exact_values(const pv_green_table *T, double p, double *out)
{
    double complex A[PV_HYD_COUNT][3][3], sh, Fr[PV_HYD_COUNT][3];
    pv_green_rotated_cases(&T->hf, T->nhyd, T->hyd, hypot(T->q, p), T->z, A, &sh, T->flux ? Fr : NULL);
    double complex *o = (double complex *)out;
    int v = 0;
    for (int h = 0; h < T->nhyd; h++)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) o[v++] = A[h][r][c];
    o[v++] = sh;
    for (int h = 0; T->flux && h < T->nhyd; h++)
        for (int c = 0; c < 3; c++) o[v++] = Fr[h][c];
}

static int push_interval(pv_green_table *T, double lo, double hi, size_t vi, pv_err *err)
{
    if (T->n == T->cap) {
        size_t cap = T->cap ? 2 * T->cap : 64;
        double *nl = realloc(T->lo, cap * sizeof *nl);
        if (nl) T->lo = nl;
        double *nh = nl ? realloc(T->hi, cap * sizeof *nh) : NULL;
        if (nh) T->hi = nh;
        size_t *nv = nh ? realloc(T->vi, cap * sizeof *nv) : NULL;
        if (!nv) return pv_fail(err, PV_ERR_RUNTIME, "out of memory tabulating the kernel");
        T->vi = nv;
        T->cap = cap;
    }
    T->lo[T->n] = lo;
    T->hi[T->n] = hi;
    T->vi[T->n] = vi;
    T->n++;
    if (vi != SIZE_MAX) T->st.intervals++;
    return 0;
}

/* Room for one more interval's values at the pool's end; returns its index. */
static int reserve_values(pv_green_table *T, size_t *at, pv_err *err)
{
    size_t need = (size_t)NP * 2 * T->nv;
    if (T->nval + need > T->capval) {
        size_t cap = T->capval ? 2 * T->capval : 32 * need;
        while (cap < T->nval + need) cap *= 2;
        double *nv = realloc(T->val, cap * sizeof *nv);
        if (!nv) return pv_fail(err, PV_ERR_RUNTIME, "out of memory tabulating the kernel");
        T->val = nv;
        T->capval = cap;
    }
    *at = T->nval;
    return 0;
}

/* The tail test on one interval's values: every value's last NTAIL
 * Chebyshev coefficients below tol of its block's largest |value|. Returns
 * the largest ratio seen (accepted when <= tol). */
static double tail_ratio(const pv_green_table *T, const double *vals)
{
    double scale[4 * PV_HYD_COUNT + 1 + 2 * PV_HYD_COUNT] = {0};
    const double complex *f = (const double complex *)vals;
    for (int j = 0; j < NP; j++)
        for (int v = 0; v < T->nv; v++) {
            double m = cabs(f[(size_t)j * T->nv + v]);
            if (m > scale[T->grp[v]]) scale[T->grp[v]] = m;
        }
    /* where the exact value is zero (p_f per traction on a drained surface,
     * the flux per traction on a sealed one) round-off is all there is:
     * pressure per traction (dimensionless) is measured against 1e-2, the
     * flux per traction against w times the displacement per traction */
    double w = fabs(T->hf.top.omega);
    for (int h = 0; h < T->nhyd; h++) {
        scale[4 * h + 2] = fmax(scale[4 * h + 2], 1e-2);
        if (T->flux) scale[4 * T->nhyd + 1 + 2 * h] = fmax(scale[4 * T->nhyd + 1 + 2 * h], w * scale[4 * h]);
    }
    double worst = 0;
    for (int v = 0; v < T->nv; v++) {
        double s = scale[T->grp[v]];
        if (!(s > 0)) {
            if (s != 0) return INFINITY; /* NaN: never tabulated */
            continue;
        }
        double tail = 0;
        for (int t = 0; t < NTAIL; t++) {
            double complex c = 0;
            for (int j = 0; j < NP; j++) c += T->ct[t][j] * f[(size_t)j * T->nv + v];
            tail += cabs(c);
        }
        if (!(tail / s <= worst)) worst = tail / s; /* NaN propagates as failure */
    }
    return worst;
}

/* Nodes of the quads in [lo, hi) (hi included at the table's end). */
static size_t nodes_in(const pv_quad *const *quads, size_t nquad, double lo, double hi, int last)
{
    size_t n = 0;
    for (size_t k = 0; k < nquad; k++) {
        const double *p = quads[k]->p;
        size_t a = 0, b = quads[k]->n;
        while (a < b) { /* first p >= lo */
            size_t m = a + (b - a) / 2;
            if (p[m] < lo) a = m + 1;
            else b = m;
        }
        size_t c = a, d = quads[k]->n;
        while (c < d) { /* first p > hi (last) or >= hi */
            size_t m = c + (d - c) / 2;
            if (last ? p[m] <= hi : p[m] < hi) c = m + 1;
            else d = m;
        }
        n += c - a;
    }
    return n;
}

/* Tabulates [lo, hi] by bisection while the budget of exact evaluations
 * lasts; what will not converge within it (or below the smallest width) is
 * left to exact evaluation. */
static int tabulate(pv_green_table *T, double lo, double hi, long *budget, double minw, pv_err *err)
{
    if (*budget < NP || hi - lo < minw) return push_interval(T, lo, hi, SIZE_MAX, err);
    size_t at = 0;
    if (reserve_values(T, &at, err)) return -1;
    double *vals = T->val + at, mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (int j = 0; j < NP; j++) exact_values(T, mid + half * T->x[j], vals + (size_t)j * 2 * T->nv);
    *budget -= NP;
    T->st.evals += NP;
    double r = tail_ratio(T, vals);
    if (r <= T->tol) {
        T->nval += (size_t)NP * 2 * T->nv;
        return push_interval(T, lo, hi, at, err);
    }
    if (*budget < 2 * NP || half < minw) return push_interval(T, lo, hi, SIZE_MAX, err);
    if (tabulate(T, lo, mid, budget, minw, err)) return -1;
    return tabulate(T, mid, hi, budget, minw, err);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

pv_green_table *pv_green_table_build(const pv_ground_freq *hf, int nhyd, const pv_hydraulic *hyd, double q,
                                     double z, int flux, double P, double tol, const pv_quad *const *quads,
                                     size_t nquad, pv_err *err)
{
    if (hf->top.is_static || nhyd < 1 || nhyd > PV_HYD_COUNT || !(P > 0) || !(tol > 0)) {
        pv_fail(err, PV_ERR_USAGE, "the kernel table needs w != 0, 1 to %d cases, P > 0 and tol > 0", PV_HYD_COUNT);
        return NULL;
    }
    pv_green_table *T = calloc(1, sizeof *T);
    int *grp = malloc((size_t)value_count(nhyd, flux) * sizeof *grp);
    if (!T || !grp) {
        free(T);
        free(grp);
        pv_fail(err, PV_ERR_RUNTIME, "out of memory tabulating the kernel");
        return NULL;
    }
    T->hf = *hf;
    T->hf.tab = NULL;
    T->q = q;
    T->z = z;
    T->P = P;
    T->tol = tol;
    T->nhyd = nhyd;
    T->flux = flux;
    T->nv = value_count(nhyd, flux);
    memcpy(T->hyd, hyd, (size_t)nhyd * sizeof *hyd);
    T->grp = grp;
    value_groups(nhyd, flux, grp);
    /* c_k = (2/DEG) sum'' f_j cos(j k pi / DEG), c_DEG halved */
    for (int j = 0; j < NP; j++) T->x[j] = cos(j * M_PI / DEG);
    for (int t = 0; t < NTAIL; t++) {
        int k = DEG - NTAIL + 1 + t;
        for (int j = 0; j < NP; j++)
            T->ct[t][j] = (2.0 / DEG) * cos(j * k * M_PI / DEG) * ((j == 0 || j == DEG) ? 0.5 : 1.0) *
                          (k == DEG ? 0.5 : 1.0);
    }

    /* first breakpoints: where each medium's P, S and Rayleigh wave numbers
     * meet the p axis (Re sqrt(k^2 - q^2)), then octaves above the largest */
    double bp[3 * PV_GROUND_MEDIA_MAX + 80];
    int nb = 0;
    double kmax = fabs(q);
    bp[nb++] = 0.0;
    for (int i = 0; i < pv_ground_media(hf); i++) {
        const pv_medium *m = pv_ground_medium(hf, i);
        double complex ks = csqrt(m->L2[2]);
        double nu = creal(m->lambda) / (2.0 * creal(m->lambda + m->mu));
        double complex kc[3] = {csqrt(m->L2[0]), ks, pv_rayleigh_from_s(ks, nu)};
        for (int c = 0; c < 3; c++) {
            double pc = fabs(creal(csqrt(kc[c] * kc[c] - q * q)));
            kmax = fmax(kmax, fabs(creal(kc[c])));
            if (pc > 0 && pc < P) bp[nb++] = pc;
        }
    }
    for (double s = 2 * fmax(kmax, 1e-3 * P); s < P && nb < (int)(sizeof bp / sizeof *bp) - 1; s *= 2) bp[nb++] = s;
    bp[nb++] = P;
    qsort(bp, (size_t)nb, sizeof *bp, cmp_double);
    double minw = 1e-9 * fmax(P, kmax);
    for (int i = 0; i + 1 < nb; i++) {
        double lo = bp[i], hi = bp[i + 1];
        if (!(hi > lo)) continue;
        /* pay only where the nodes are dense: at most half their count in
         * exact evaluations */
        long budget = (long)(nodes_in(quads, nquad, lo, hi, i + 2 == nb) / 2);
        if (tabulate(T, lo, hi, &budget, minw, err)) {
            pv_green_table_free(T);
            return NULL;
        }
    }
    return T;
}

void pv_green_table_free(pv_green_table *T)
{
    if (!T) return;
    free(T->lo);
    free(T->hi);
    free(T->vi);
    free(T->val);
    free(T->grp);
    free(T);
}

/* Index in T of each case asked, -1 where T lacks it. */
static int case_index(const pv_green_table *T, pv_hydraulic h)
{
    for (int i = 0; i < T->nhyd; i++)
        if (T->hyd[i] == h) return i;
    return -1;
}

int pv_green_table_serves(const pv_green_table *T, int nhyd, const pv_hydraulic *hyd, double q, double z,
                          int flux)
{
    if (!T || q != T->q || z != T->z || (flux && !T->flux)) return 0;
    for (int h = 0; h < nhyd; h++)
        if (case_index(T, hyd[h]) < 0) return 0;
    return 1;
}

/* Barycentric interpolation at x of one tabulated interval (every value). */
static void interpolate(const pv_green_table *T, size_t i, double x, double *out)
{
    const double *vals = T->val + T->vi[i];
    double mid = 0.5 * (T->lo[i] + T->hi[i]), half = 0.5 * (T->hi[i] - T->lo[i]);
    int nr = 2 * T->nv;
    double wj[NP], den = 0;
    for (int j = 0; j < NP; j++) {
        double d = x - (mid + half * T->x[j]);
        if (d == 0) { /* on a point: its value */
            memcpy(out, vals + (size_t)j * nr, (size_t)nr * sizeof *out);
            return;
        }
        wj[j] = ((j & 1) ? -1.0 : 1.0) * ((j == 0 || j == DEG) ? 0.5 : 1.0) / d;
        den += wj[j];
    }
    for (int v = 0; v < nr; v++) out[v] = 0;
    for (int j = 0; j < NP; j++) {
        const double *f = vals + (size_t)j * nr;
        double w = wj[j] / den;
        for (int v = 0; v < nr; v++) out[v] += w * f[v];
    }
}

void pv_green_table_cases(const pv_green_table *T, int nhyd, const pv_hydraulic *hyd, double p,
                          double complex (*A)[3][3], double complex *sh, double complex (*Fr)[3])
{
    double x = fabs(p);
    double buf[2 * (9 * PV_HYD_COUNT + 1 + 3 * PV_HYD_COUNT)];
    size_t a = 0, b = T->n;
    while (b - a > 1) { /* the last interval whose lo <= x */
        size_t m = a + (b - a) / 2;
        if (T->lo[m] <= x) a = m;
        else b = m;
    }
    if (T->n && x <= T->P && T->vi[a] != SIZE_MAX) interpolate(T, a, x, buf);
    else exact_values(T, x, buf);
    const double complex *o = (const double complex *)buf;
    for (int k = 0; k < nhyd; k++) {
        int h = case_index(T, hyd[k]);
        memcpy(A[k], o + 9 * h, 9 * sizeof *o);
        for (int c = 0; Fr && c < 3; c++) Fr[k][c] = T->flux ? o[9 * T->nhyd + 1 + 3 * h + c] : NAN; /* loud */
    }
    *sh = o[9 * T->nhyd];
}

void pv_green_table_get_stats(const pv_green_table *T, pv_green_table_stats *s) { *s = T->st; }
