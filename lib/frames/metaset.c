/* pvcat's set= items applied to frame metadata (metaset.h). */
#include "metaset.h"

#include <stdlib.h>
#include <string.h>

int pv_metaset_apply(pv_meta *m, const char *set, pv_err *err)
{
    if (!set)
        return 0;
    char *copy = strdup(set);
    if (!copy)
        return pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    int rc = 0;
    char *save = NULL;
    for (char *item = strtok_r(copy, ";", &save); item && rc == 0;
         item = strtok_r(NULL, ";", &save)) {
        char *eq = strchr(item, '=');
        if (!eq) {
            rc = pv_fail(err, PV_ERR_USAGE, "set=%s: '%s' is not KEY=VALUE", set, item);
            break;
        }
        *eq = '\0';
        if (!pv_meta_valid_key(item))
            rc = pv_fail(err, PV_ERR_USAGE,
                         "set=%s: invalid key '%s' (allowed: A-Z a-z 0-9 _ . : -)", set, item);
        else if (!eq[1])
            pv_meta_del(m, item);
        else if (!pv_meta_valid_value(eq + 1))
            rc = pv_fail(err, PV_ERR_USAGE, "set=%s: invalid value for '%s'", set, item);
        else if (pv_meta_set(m, item, "%s", eq + 1) != 0)
            rc = pv_fail(err, PV_ERR_RUNTIME, "out of memory");
    }
    free(copy);
    return rc;
}
