/* The harness's NaN rules (harness.h): a NaN in an accumulated error, a
 * running worst, a count of bad points or a closeness check must make the
 * check fail. These are the checks that would pass on NaN without them. */
#include "harness.h"

int main(void)
{
    PVT_SUITE("harness");
    const double nan = NAN, inf = INFINITY;
    CHECK("max-keeps-nan", isnan(pvt_max(nan, 1)) && isnan(pvt_max(1, nan)) && pvt_max(1, 2) == 2 &&
                               pvt_max(-1, -2) == -1 && pvt_max(0, inf) == inf,
          "pvt_max(NaN, 1) = %g, pvt_max(1, NaN) = %g", pvt_max(nan, 1), pvt_max(1, nan));
    CHECK("min-keeps-nan", isnan(pvt_min(nan, 1)) && isnan(pvt_min(1, nan)) && pvt_min(1, 2) == 1,
          "pvt_min(NaN, 1) = %g", pvt_min(nan, 1));
    /* a running maximum over {1e-3, NaN, 1e-20} stays NaN: fmax would give 1e-3 */
    double errs[3] = {1e-3, nan, 1e-20}, w = 0, wf = 0, ww = 0;
    for (int i = 0; i < 3; i++) {
        w = pvt_max(w, errs[i]);
        wf = fmax(wf, errs[i]);
        if (pvt_worse(errs[i], ww)) ww = errs[i];
    }
    CHECK("accumulated-nan-fails", !(w < 1) && isnan(w) && wf == 1e-3, "pvt_max gives %g (fmax %g)", w, wf);
    CHECK("running-worst-keeps-nan", isnan(ww) && pvt_worse(2, 1) && !pvt_worse(1, 2) && !pvt_worse(1, 1),
          "worst %g", ww);
    CHECK("bad-counts-nan", pvt_bad(nan, 1) && pvt_bad(2, 1) && !pvt_bad(1, 1) && pvt_bad(inf, 1), "pvt_bad");
    CHECK("relerr", pvt_relerr(1.1, 1, 0) > 0.0999 && pvt_relerr(1.1, 1, 0) < 0.1001 && pvt_relerr(0, 0, 0) == 0 &&
                        pvt_relerr(1e-3, 0, 1) == 1e-3 && isnan(pvt_relerr(nan, 1, 0)) &&
                        isnan(pvt_relerr(1, nan, 0)) && isnan(pvt_relerr(inf, 1, 0)) && isnan(pvt_relerr(1, inf, 0)) &&
                        isnan(pvt_relerr(1 + I * nan, 1, 0)),
          "pvt_relerr(1.1, 1) = %g", pvt_relerr(1.1, 1, 0));
    CHECK("close-refuses-non-finite", pvt_close(1, 1 + 1e-13, 1e-12, 0) && !pvt_close(nan, 1, 1, 1) &&
                                          !pvt_close(1, nan, 1, 1) && !pvt_close(1, inf, 1e-12, 0) &&
                                          !pvt_close(inf, inf, 1, 0) && !pvt_close(1 + I * inf, 1, 1, 1),
          "pvt_close");
    PVT_END();
}
