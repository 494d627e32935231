/* Replays the fuzzing seed corpora through the fuzz targets: every file of
 * tests/fuzz/corpus/<harness>/ goes through that harness's function; ok_*
 * files must be accepted, bad_* files refused, any other file (an input the
 * fuzzer found) only must not crash. The asan variant of `make check` runs
 * this under the sanitizers. PV_FUZZ_CORPUS overrides the corpus root. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>

#define PV_FUZZ_REPLAY /* the harnesses without their LLVMFuzzerTestOneInput */
#include "../fuzz/fuzz_args.c"
#include "../fuzz/fuzz_building.c"
#include "../fuzz/fuzz_frame.c"
#include "../fuzz/fuzz_meta.c"
#include "../fuzz/fuzz_select.c"
#include "../fuzz/fuzz_set.c"
#include "../fuzz/fuzz_roughness.c"
#include "../fuzz/fuzz_site.c"
#include "../fuzz/fuzz_study.c"
#include "../fuzz/fuzz_timetable.c"
#include "../fuzz/fuzz_train.c"
#include "../fuzz/fuzz_csv.c"
#include "../fuzz/fuzz_wav.c"
#include "../fuzz/fuzz_mseed.c"
#include "../fuzz/fuzz_npy.c"
#include "harness.h"

#define SEED_MAX ((size_t)1 << 20)

static const struct {
    const char *name;
    int (*run)(const uint8_t *, size_t);
} harnesses[] = {
    {"frame", pv_fuzz_read}, {"args", pv_fuzz_args},     {"train", pv_fuzz_train},
    {"meta", pv_fuzz_meta},  {"select", pv_fuzz_select}, {"set", pv_fuzz_set},
    {"site", pv_fuzz_site}, {"timetable", pv_fuzz_timetable}, {"roughness", pv_fuzz_roughness},
    {"building", pv_fuzz_building},
    {"study", pv_fuzz_study},
    {"csv", pv_fuzz_rec_csv}, {"wav", pv_fuzz_rec_wav}, {"mseed", pv_fuzz_rec_mseed}, {"npy", pv_fuzz_rec_npy},
};

/* Runs every seed of one corpus directory; returns how many there were. */
static int replay(const char *root, const char *name, int (*run)(const uint8_t *, size_t),
                  int *ok, int *bad)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/%s", root, name);
    DIR *d = opendir(dir);
    char check[300];
    snprintf(check, sizeof check, "%s/present", name);
    CHECK(check, d != NULL, "cannot open %s (run from the top directory)", dir);
    if (!d)
        return 0;
    unsigned char *buf = malloc(SEED_MAX);
    if (!buf)
        abort();
    int files = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        char path[8192];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        FILE *fp = fopen(path, "rb");
        if (!fp)
            continue;
        size_t n = fread(buf, 1, SEED_MAX, fp);
        fclose(fp);
        /* the seed in a buffer of its own size, so ASan sees any overread */
        unsigned char *seed = malloc(n ? n : 1);
        if (!seed)
            abort();
        memcpy(seed, buf, n);
        int rc = run(seed, n);
        free(seed);
        snprintf(check, sizeof check, "%s/%s", name, e->d_name);
        if (strncmp(e->d_name, "ok_", 3) == 0) {
            CHECK(check, rc >= 0, "valid seed refused");
            ++*ok;
        } else if (strncmp(e->d_name, "bad_", 4) == 0) {
            CHECK(check, rc < 0, "invalid seed accepted");
            ++*bad;
        }
        files++; /* any other seed: it ran without crashing */
    }
    closedir(d);
    free(buf);
    return files;
}

int main(void)
{
    PVT_SUITE("fuzz_replay");
    const char *root = getenv("PV_FUZZ_CORPUS") ? getenv("PV_FUZZ_CORPUS") : "tests/fuzz/corpus";
    for (size_t h = 0; h < sizeof harnesses / sizeof harnesses[0]; h++) {
        int ok = 0, bad = 0;
        int files = replay(root, harnesses[h].name, harnesses[h].run, &ok, &bad);
        char check[64];
        snprintf(check, sizeof check, "%s/seeds", harnesses[h].name);
        CHECK(check, files >= 8 && ok >= 3 && bad >= 3,
              "%d seed files (%d ok_, %d bad_): want at least 8, 3 and 3", files, ok, bad);
    }
    PVT_END();
}
