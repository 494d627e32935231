/* Built-in trains. Every number and its source is listed in docs/TRAINS.md;
 * numbers marked "approx." there are approximate and must not be read as
 * more precise than they are. Layouts are built car by car from the nose of
 * the train, then shifted so that the first axle is at 0. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "train.h"

typedef struct {
    pv_train *t;
    double s; /* the front of the next car, m behind the nose */
    pv_err *err;
    int rc;
} builder;

/* A bogie of two axles a apart, centred at c (m behind the nose). */
static void bogie(builder *b, double c, double a, double load)
{
    if (b->rc)
        return;
    b->rc |= pv_train_push(b->t, c - a / 2, load, b->err);
    b->rc |= pv_train_push(b->t, c + a / 2, load, b->err);
}

/* A car of length len on two bogies lb apart, the first bogie front metres
 * behind the car's front. */
static void car(builder *b, double len, double front, double lb, double a, double load)
{
    bogie(b, b->s + front, a, load);
    bogie(b, b->s + front + lb, a, load);
    b->s += len;
}

static void finish(builder *b)
{
    if (b->rc || b->t->n == 0)
        return;
    double p0 = b->t->ax[0].pos;
    for (size_t k = 0; k < b->t->n; k++)
        b->t->ax[k].pos -= p0;
    b->t->ax[0].pos = 0.0;
}

/* ICE3 / Velaro cars (docs/TRAINS.md): intermediate car 24.775 m, end car
 * 25.835 m (the longer nose), bogie centres 17.375 m, axles 2.5 m. */
#define ICE_MID 24.775
#define ICE_END 25.835
#define ICE_LB 17.375
#define ICE_A 2.5
#define ICE_INNER ((ICE_MID - ICE_LB) / 2) /* 3.7 m: car end to bogie centre */
#define ICE_LOAD 152e3

static void paper5(builder *b)
{
    for (int c = 0; c < 5; c++)
        car(b, ICE_MID, ICE_INNER, ICE_LB, ICE_A, ICE_LOAD);
}

static void ice3(builder *b)
{
    double nose = ICE_END - ICE_LB - ICE_INNER; /* 4.76 m */
    car(b, ICE_END, nose, ICE_LB, ICE_A, ICE_LOAD);
    for (int c = 0; c < 6; c++)
        car(b, ICE_MID, ICE_INNER, ICE_LB, ICE_A, ICE_LOAD);
    car(b, ICE_END, ICE_INNER, ICE_LB, ICE_A, ICE_LOAD);
}

/* TGV family (Thalys PBKA / TGV Reseau / Atlantique): power car 22.15 m on
 * bogies 14 m apart (axles 3 m), articulated trailers 18.7 m between shared
 * (Jakobs) bogies, end trailers 21.84 m (docs/TRAINS.md). */
#define TGV_PC 22.15
#define TGV_PC_LB 14.0
#define TGV_A 3.0
#define TGV_TR 18.7
#define TGV_END_TR 21.84

static void tgv_family(builder *b, int trailers, double pc_load, double tr_load)
{
    double pc_front = (TGV_PC - TGV_PC_LB) / 2; /* 4.075 m, symmetric power car (approx.) */
    car(b, TGV_PC, pc_front, TGV_PC_LB, TGV_A, pc_load);
    /* trailer set: the first bogie 3.14 m into the first end trailer, then one
     * shared bogie every 18.7 m, trailers + 1 bogies in all */
    double first = b->s + (TGV_END_TR - TGV_TR);
    for (int k = 0; k <= trailers; k++)
        bogie(b, first + TGV_TR * k, TGV_A, tr_load);
    b->s += 2 * TGV_END_TR + (trailers - 2) * TGV_TR;
    car(b, TGV_PC, pc_front, TGV_PC_LB, TGV_A, pc_load);
}

static void thalys(builder *b)
{
    /* 170 kN power-car axles; trailer axles from the 385 t service mass:
     * (385 t g - 8 x 170 kN) / 18 = 134 kN (approx.) */
    tgv_family(b, 8, 170e3, 134e3);
}

static void tgv(builder *b)
{
    /* TGV Atlantique-type: 10 trailers; round loads (approx.): 17 t power-car
     * axles (the French high-speed lines' limit), 15 t trailer axles */
    tgv_family(b, 10, 17e3 * 9.81, 15e3 * 9.81);
}

/* X2000 (SJ X2): power car and 5 coaches. Lengths, bogie centres and axle
 * spacing from its specification (docs/TRAINS.md, S); overhangs taken
 * symmetric and the loads (73 t / 4 axles; coaches above their 47 t tare)
 * estimated. */
static void x2000(builder *b)
{
    car(b, 17.75, 0.5 * (17.75 - 8.975), 8.975, 2.9, 180e3);
    for (int c = 0; c < 5; c++)
        car(b, 24.95, 0.5 * (24.95 - 17.7), 17.7, 2.9, 120e3);
}

static void single(builder *b)
{
    b->rc |= pv_train_push(b->t, 0.0, 1.0, b->err);
}

typedef struct {
    const char *name;
    const char *title;
    void (*build)(builder *);
} preset;

static const preset presets[] = {
    {"paper5", "5-car high-speed train (ICE3/Velaro intermediate cars; reconstructed)", paper5},
    {"ice3", "ICE3 / Velaro, 8 cars", ice3},
    {"thalys", "Thalys PBKA: 2 power cars + 8 articulated trailers", thalys},
    {"tgv", "TGV Atlantique-type: 2 power cars + 10 articulated trailers", tgv},
    {"x2000", "X2000 (Ledsgard): power car + 5 coaches (approximate)", x2000},
    {"single", "one axle of 1 N (the transfer function itself)", single},
};

const char *pv_train_preset_names(void)
{
    return PV_TRAIN_PRESETS;
}

int pv_train_preset(const char *name, pv_train *t, pv_err *err)
{
    memset(t, 0, sizeof *t);
    for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++) {
        if (strcmp(presets[i].name, name) != 0)
            continue;
        snprintf(t->name, sizeof t->name, "%s", presets[i].name);
        snprintf(t->source, sizeof t->source, "preset %s: %s", presets[i].name, presets[i].title);
        builder b = {t, 0.0, err, 0};
        presets[i].build(&b);
        finish(&b);
        if (b.rc || pv_train_check(t, err)) {
            pv_train_free(t);
            return -1;
        }
        return 0;
    }
    return pv_fail(err, PV_ERR_USAGE, "unknown train preset '%s' (%s)", name,
                   pv_train_preset_names());
}

/* A name is a preset, else a file (train.c reads it): the one place that
 * knows both, so that train.c needs nothing of the presets. */
int pv_train_get(const char *name_or_path, pv_train *t, pv_err *err)
{
    if (pv_train_preset(name_or_path, t, NULL) == 0)
        return 0;
    if (!strchr(name_or_path, '/') && !strchr(name_or_path, '.')) {
        FILE *fp = fopen(name_or_path, "rb");
        if (!fp)
            return pv_fail(err, PV_ERR_USAGE, "unknown train '%s': not a preset (%s) nor a file",
                           name_or_path, pv_train_preset_names());
        fclose(fp);
    }
    return pv_train_read_file(name_or_path, t, err);
}
