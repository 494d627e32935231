# The soil's wave speeds from pvkernel's metadata (pvinfo stats=n output,
# read with -F=): V_s = sqrt(mu / rho) and the Rayleigh speed c_R for the
# drained Poisson's ratio and for the undrained one, lambda_u = lambda +
# alpha^2 M (at train frequencies the pore fluid of a Biot soil moves with the
# skeleton; for an elastic soil the two are the same). c_R / V_s is the root
# in (0.5, 1) of the Rayleigh equation (2 - x^2)^2 = 4 sqrt(1 - x^2)
# sqrt(1 - k^2 x^2), k^2 = (1 - 2 nu) / (2 (1 - nu)), found by bisection.
# Prints a table: name, speed [m/s], speed [km/h].
/meta: soil\./ { sub(/.*meta: soil\./, "", $1); s[$1] = $2 }
function rayleigh(nu,   k2, lo, hi, x, f, i) {
    k2 = (1 - 2 * nu) / (2 * (1 - nu)); lo = 0.5; hi = 0.999999
    for (i = 0; i < 100; i++) {
        x = (lo + hi) / 2; f = (2 - x * x) ^ 2 - 4 * sqrt(1 - x * x) * sqrt(1 - k2 * x * x)
        if (f > 0) hi = x; else lo = x
    }
    return x
}
END {
    mu = s["mu"]; rho = s["rho"]; la = s["lambda"]
    lu = la + (s["elastic"] ? 0 : s["alpha"] ^ 2 * s["M"])
    vs = sqrt(mu / rho); nd = la / (2 * (la + mu)); nu = lu / (2 * (lu + mu))
    printf "# soil (preset %s and the keys given): mu = %g Pa, rho = %g kg/m^3, b = %g N s/m^4; name speed[m/s] speed[km/h] (Poisson's ratio, c/V_s)\n", s["name"], mu, rho, s["b"]
    printf "Vs %.6g %.6g\n", vs, vs * 3.6
    printf "cR_drained %.6g %.6g nu %.4g ratio %.5f\n", rayleigh(nd) * vs, rayleigh(nd) * vs * 3.6, nd, rayleigh(nd)
    printf "cR_undrained %.6g %.6g nu %.4g ratio %.5f\n", rayleigh(nu) * vs, rayleigh(nu) * vs * 3.6, nu, rayleigh(nu)
}
