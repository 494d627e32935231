#include "textfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int pv_text_file_read(const char *path, const char *what, char **text, pv_err *err)
{
    *text = NULL;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return pv_fail(err, PV_ERR_USAGE, "%s: cannot open: %s", what, strerror(errno));
    char *buf = malloc(PV_TEXT_FILE_MAX + 1);
    if (!buf) {
        fclose(fp);
        return pv_fail(err, PV_ERR_RUNTIME, "%s: out of memory", what);
    }
    size_t n = fread(buf, 1, PV_TEXT_FILE_MAX + 1, fp);
    int bad = ferror(fp);
    fclose(fp);
    const char *why = bad ? "read error" : n > PV_TEXT_FILE_MAX ? "larger than 1 MiB"
                                         : memchr(buf, '\0', n) ? "not a text file (a NUL byte)" : NULL;
    if (why) {
        free(buf);
        return pv_fail(err, bad ? PV_ERR_RUNTIME : PV_ERR_USAGE, "%s: %s", what, why);
    }
    buf[n] = '\0';
    *text = buf;
    return 0;
}
