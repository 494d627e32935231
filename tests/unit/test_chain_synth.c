/* Synthetic 'coupled' streams whose time histories are known in closed form,
 * for the tests of pvload, pvifft and pvstat (pvcouple's stand-in).
 *
 * Run without arguments (as tests/check.sh does) it checks itself; with
 * "gen key=value ..." it writes a coupled stream on stdout:
 *   model=gauss   H(q) = exp(-(q - qc)^2 s^2 / 2): one axle at x = 0 gives
 *                 u(t) = exp(-i qc V t) exp(-V^2 t^2 / (2 s^2)) / (s sqrt(2 pi))
 *                 times exp(-i Omega t)
 *   model=lorentz H(q) = exp(-|q| L):  u(t) = (L / pi) / (L^2 + V^2 t^2)
 * Every (component c, receiver r, hydraulic h) entry is H times
 * (1 + c) (1 + r / 2) (1 + h / 4). Grid: pvkernel's q_n = (n - nq/2 + 1/2) dq,
 * dq = 2 pi / (V T). Faults for the tests: skip=N omits q.index N, dup=N
 * writes it twice, bend=N moves q_N off the grid, cut=N stops after N frames. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frame.h"
#include "harness.h"

typedef struct {
    int lorentz;
    long nq, nr, skip, dup, bend, cut;
    double V, T, omega, qc, s, L;
    char hyd[128];
} synth;

static double complex model(const synth *sy, double q)
{
    if (sy->lorentz)
        return exp(-fabs(q) * sy->L);
    double d = (q - sy->qc) * sy->s;
    return exp(-0.5 * d * d);
}

static int write_frame(pv_writer *w, const synth *sy, long n, pv_err *err)
{
    static const char *const comp[4] = {"ux", "uy", "uz", "pf"};
    double dq = 2 * M_PI / (sy->V * sy->T);
    double q = ((double)n - 0.5 * (double)sy->nq + 0.5) * dq;
    if (n == sy->bend)
        q += 0.3 * dq;
    int nh = 1;
    for (const char *c = sy->hyd; *c; c++)
        nh += *c == ',';
    size_t nr = (size_t)sy->nr, count = 4 * nr * (size_t)nh;
    pv_frame f;
    if (pv_frame_init(&f, PV_KIND_COUPLED, PV_C128, count, err))
        return -1;
    double complex *v = f.data, H = model(sy, q);
    for (int h = 0; h < nh; h++)
        for (size_t r = 0; r < nr; r++)
            for (int c = 0; c < 4; c++)
                v[c + 4 * (r + nr * (size_t)h)] = H * (1 + c) * (1 + 0.5 * (double)r) * (1 + 0.25 * h);
    pv_frame_set_axis_labels(&f, 1, "component", 4, comp);
    char **names = malloc(nr * sizeof *names), *buf = malloc(nr * 32);
    char ys[4096] = "", zs[4096] = "";
    for (size_t r = 0; r < nr; r++) {
        names[r] = buf + 32 * r;
        snprintf(names[r], 32, "y0:z%zu", r);
        size_t ly = strlen(ys), lz = strlen(zs);
        snprintf(ys + ly, sizeof ys - ly, "%s0", r ? "," : "");
        snprintf(zs + lz, sizeof zs - lz, "%s%zu", r ? "," : "", r);
    }
    pv_frame_set_axis_labels(&f, 2, "receiver", nr, (const char *const *)names);
    free(names);
    free(buf);
    char hb[128];
    snprintf(hb, sizeof hb, "%s", sy->hyd);
    const char *hn[8];
    int k = 0;
    for (char *t = strtok(hb, ","); t && k < 8; t = strtok(NULL, ","))
        hn[k++] = t;
    pv_frame_set_axis_labels(&f, 3, "hydraulic", (size_t)k, hn);
    pv_meta_set(&f.meta, "hydraulic", "%s", sy->hyd);
    pv_meta_set(&f.meta, "receivers.y", "%s", ys);
    pv_meta_set(&f.meta, "receivers.z", "%s", zs);
    pv_meta_set(&f.meta, "load.speed", "%.17g", sy->V);
    pv_meta_set(&f.meta, "load.omega", "%.17g", sy->omega);
    pv_meta_set(&f.meta, "q", "%.17g", q);
    pv_meta_set(&f.meta, "omega", "%.17g", sy->omega + q * sy->V);
    pv_meta_set(&f.meta, "q.index", "%ld", n);
    pv_meta_set(&f.meta, "q.count", "%ld", sy->nq);
    pv_meta_set(&f.meta, "q.dq", "%.17g", dq);
    pv_meta_set(&f.meta, "synthetic", "%s", sy->lorentz ? "lorentz" : "gauss");
    pv_meta_add(&f.meta, "history", "test_chain_synth");
    int rc = pv_write(w, &f, err);
    pv_frame_free(&f);
    return rc;
}

static int generate(const synth *sy, FILE *fp, pv_err *err)
{
    pv_writer *w = pv_writer_new(fp, "<out>", 0);
    long written = 0;
    for (long n = 0; n < sy->nq; n++) {
        if (n == sy->skip)
            continue;
        int times = n == sy->dup ? 2 : 1;
        for (int i = 0; i < times; i++) {
            if (sy->cut >= 0 && written >= sy->cut)
                break;
            if (write_frame(w, sy, n, err))
                return -1;
            written++;
        }
    }
    return pv_writer_close(w, err);
}

static void defaults(synth *sy)
{
    memset(sy, 0, sizeof *sy);
    sy->nq = 256;
    sy->nr = 1;
    sy->skip = sy->dup = sy->bend = sy->cut = -1;
    sy->V = 50;
    sy->T = 8;
    sy->s = 1;
    sy->L = 1;
    strcpy(sy->hyd, "permeable,impermeable");
}

static int parse(synth *sy, int argc, char **argv)
{
    for (int i = 2; i < argc; i++) {
        char *eq = strchr(argv[i], '=');
        if (!eq)
            return -1;
        *eq = '\0';
        const char *k = argv[i], *v = eq + 1;
        if (!strcmp(k, "model"))
            sy->lorentz = !strcmp(v, "lorentz");
        else if (!strcmp(k, "nq"))
            sy->nq = atol(v);
        else if (!strcmp(k, "nr"))
            sy->nr = atol(v);
        else if (!strcmp(k, "skip"))
            sy->skip = atol(v);
        else if (!strcmp(k, "dup"))
            sy->dup = atol(v);
        else if (!strcmp(k, "bend"))
            sy->bend = atol(v);
        else if (!strcmp(k, "cut"))
            sy->cut = atol(v);
        else if (!strcmp(k, "V"))
            sy->V = atof(v);
        else if (!strcmp(k, "T"))
            sy->T = atof(v);
        else if (!strcmp(k, "omega"))
            sy->omega = atof(v);
        else if (!strcmp(k, "qc"))
            sy->qc = atof(v);
        else if (!strcmp(k, "s"))
            sy->s = atof(v);
        else if (!strcmp(k, "L"))
            sy->L = atof(v);
        else if (!strcmp(k, "hydraulic"))
            snprintf(sy->hyd, sizeof sy->hyd, "%s", v);
        else
            return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    synth sy;
    defaults(&sy);
    pv_err err = {0};
    if (argc > 1 && strcmp(argv[1], "gen") == 0) {
        if (parse(&sy, argc, argv)) {
            fprintf(stderr, "test_chain_synth: bad arguments\n");
            return 2;
        }
        if (generate(&sy, stdout, &err)) {
            fprintf(stderr, "test_chain_synth: %s\n", err.msg);
            return 1;
        }
        return 0;
    }
    /* self-check: the stream reads back with the grid and values promised */
    PVT_SUITE("chain_synth");
    sy.nq = 16;
    FILE *fp = tmpfile();
    CHECK("generate", fp && generate(&sy, fp, &err) == 0, "%s", err.msg);
    if (!fp)
        PVT_END();
    rewind(fp);
    pv_reader *rd = pv_reader_new(fp, "tmp");
    pv_frame f;
    long n = 0, bad = 0;
    while (pv_read(rd, &f, &err) == 1) {
        double q = NAN;
        double complex *v = f.data;
        if (pv_meta_get_double(&f.meta, "q", &q) || f.count != 8 || pvt_bad(cabs(v[2] - 3 * model(&sy, q)), 1e-15) ||
            pvt_bad(cabs(v[3 + 4] - 4 * 1.25 * model(&sy, q)), 1e-15))
            bad++;
        pv_frame_free(&f);
        n++;
    }
    CHECK("frames", n == 16 && bad == 0, "%ld frames, %ld bad", n, bad);
    pv_reader_free(rd);
    fclose(fp);
    PVT_END();
}
