#!/usr/bin/env bash
# pvdisp: a homogeneous elastic ground's mode is the Rayleigh wave (the
# root of Rayleigh's equation), at every frequency; a soft layer on a stiff
# half-space disperses from the half-space's Rayleigh speed at low
# frequency to the layer's at high frequency; the critical speed estimate is
# the slowest mode-1 velocity; bad input is refused.
suite=pvdisp
. "$(dirname "$0")/lib.sh"

# the Rayleigh speed of cs, cp by bisection of (2 - x^2)^2 = 4 sqrt(1 - x^2 cs^2/cp^2) sqrt(1 - x^2)
rayleigh() {
    awk -v cs="$1" -v cp="$2" 'function f(x) { return (2 - x*x)^2 - 4 * sqrt(1 - x*x*cs*cs/(cp*cp)) * sqrt(1 - x*x) }
        BEGIN { lo = 0.5; hi = 0.999999; for (i = 0; i < 200; i++) { m = (lo + hi) / 2; if (f(lo) * f(m) <= 0) hi = m; else lo = m }
                printf "%.10g\n", cs * (lo + hi) / 2 }'
}
# the paper's skeleton, dry and nearly undamped: mu 6 MPa, lambda 14 MPa, rho 1816
printf 'halfspace soil=paper-elastic delta=0.001\n' > hom.site
pvdisp soil=hom.site fmin=2 fmax=50 nf=8 > hom.txt
cr=$(rayleigh "$(awk 'BEGIN { print sqrt(6e6/1816) }')" "$(awk 'BEGIN { print sqrt(26e6/1816) }')")
awk -v cr="$cr" '!/^#/ { n++; d = $2 / cr - 1; if (d < 0) d = -d; if (d > w) w = d } END { exit !(n == 8 && w < 1e-3) }' hom.txt &&
    pass homogeneous-is-rayleigh || fail homogeneous-is-rayleigh "c_R = $cr m/s; $(grep -v '^#' hom.txt | awk '{ printf "%s ", $2 }')"

# a soft layer (mu 6 MPa) 3 m thick on a stiff half-space (mu 54 MPa), both dry
cat > two.site <<'SITE'
layer thickness=3 soil=paper-elastic delta=0.001
halfspace soil=paper-elastic mu=54MPa delta=0.001
SITE
pvdisp soil=two.site fmin=0.5 fmax=60 nf=120 modes=1 cmax=200 nk=8000 > two.txt
crl=$cr
crh=$(rayleigh "$(awk 'BEGIN { print sqrt(54e6/1816) }')" "$(awk 'BEGIN { print sqrt(234e6/1816) }')")
awk -v a="$crl" -v b="$crh" '!/^#/ && $2 != "nan" { n++; if (n == 1) lo = $2; hi = $2; if (prev && $2 > prev * 1.001) up++; prev = $2 }
    END { exit !(n > 100 && lo > 0.85 * b && lo < 1.01 * b && hi > 0.99 * a && hi < 1.02 * a && up == 0) }' two.txt &&
    pass layered-disperses-between-the-rayleigh-speeds ||
    fail layered-disperses-between-the-rayleigh-speeds "c_R layer $crl, half-space $crh: $(grep -v '^#' two.txt | awk 'NR % 20 == 1 { printf "%s:%s ", $1, $2 }')"
crit=$(sed -n 's/^# critical speed estimate: \([0-9.e+-]*\) m\/s.*/\1/p' two.txt)
min=$(awk '!/^#/ && $2 != "nan" { if (m == "" || $2 < m) m = $2 } END { print m }' two.txt)
isnum "$crit" "$min" && awk -v c="$crit" -v m="$min" 'BEGIN { d = c / m - 1; exit !(c > 0 && d < 1e-5 && d > -1e-5) }' &&
    pass critical-speed-is-the-slowest-mode-1 || fail critical-speed-is-the-slowest-mode-1 "estimate $crit, slowest $min"
# a published profile against an independent dispersion code: Foti et al.
# (2014), Surface Wave Methods for Near-Surface Site Characterization, Fig.
# 2.30 (vs 100/200/300/400 m/s, vp = 2 vs, rho 1900 kg/m^3, h 5/10/15 m),
# whose fundamental-mode phase velocities TrainCritSpeed's Fast Delta Matrix
# code (Buchen & Ben-Hador 1996) tabulates in its tests/data/soil_dispersion_1.txt
# (github.com/PlatypusBytes/TrainCritSpeed): "omega[rad/s] c1[m/s]" below
cat > foti.site <<'SITE'
layer thickness=5 soil=paper-elastic mu=19MPa nu=0.333333333333333 rho=1900 delta=1e-4
layer thickness=10 soil=paper-elastic mu=76MPa nu=0.333333333333333 rho=1900 delta=1e-4
layer thickness=15 soil=paper-elastic mu=171MPa nu=0.333333333333333 rho=1900 delta=1e-4
halfspace soil=paper-elastic mu=304MPa nu=0.333333333333333 rho=1900 delta=1e-4
SITE
# against_reference NAME SITE CMAX < "omega[rad/s] c1[m/s]" lines: pvdisp's
# mode 1 within 1e-4 of the reference at every one of those frequencies
against_reference() {
    local w c f got worst=0
    while read -r w c; do
        f=$(awk -v w="$w" 'BEGIN { printf "%.15g", w / (2 * 3.141592653589793) }')
        got=$(pvdisp soil="$2" fmin="$f" fmax="$f" nf=1 modes=1 cmax="$3" nk=20000 | awk '!/^#/ { print $2 }')
        worst=$(awk -v a="$got" -v b="$c" -v w="$worst" 'BEGIN { d = a / b - 1; if (d < 0) d = -d; if (!(a > 0)) d = 1; print (d > w ? d : w) }')
    done
    lt "$worst" 1e-4 && pass "$1" || fail "$1" "worst relative difference $worst"
}
against_reference published-profile-against-fast-delta-matrix foti.site 420 <<'REF'
4.163224902615953 357.7022193173076
16.816124513079764 301.63714185489897
29.469024123543573 210.80589336859376
61.101273149703104 111.92549580137607
130.69222100725406 93.79804555451683
307.8328155537474 93.25310843276209
REF
# the railway profile of Mezher et al. (2016), Fig. 15a (E 30/40/75 MPa, nu
# 0.35/0.35/0.40, rho 2000, h 2/4 m): the preset mezher2016 with the damping
# made negligible, against the same code's tests/data/soil_dispersion_2.txt
pvdisp soil=mezher2016 fmin=1 fmax=1 nf=1 > /dev/null || fail mezher-preset "pvdisp soil=mezher2016 failed"
cat > mezher.site <<'SITE'
layer thickness=2 soil=paper-elastic mu=11.111111111111111MPa nu=0.35 rho=2000 delta=1e-4
layer thickness=4 soil=paper-elastic mu=14.814814814814815MPa nu=0.35 rho=2000 delta=1e-4
halfspace soil=paper-elastic mu=26.785714285714286MPa nu=0.4 rho=2000 delta=1e-4
SITE
against_reference mezher-profile-against-fast-delta-matrix mezher.site 120 <<'REF'
1.0 108.5219907779952
29.469024123543573 94.96459110833364
61.101273149703104 78.62415257506807
130.69222100725406 71.78577094176539
314.1592653589793 69.73421571848284
REF
# the embankment as a surface layer: for the paper's ground the estimate
# becomes the speed sweep's critical speed (200 km/h, docs/SITES.md); for the
# normally dispersive mezher2016 it rises from 250 to about 290 km/h
e1=$(pvdisp soil=paper embankment=paper-stiff | sed -n 's/.* = \([0-9.]*\) km\/h.*/\1/p')
e2=$(pvdisp soil=mezher2016 embankment=paper-stiff cmax=200 | sed -n 's/.* = \([0-9.]*\) km\/h.*/\1/p')
check embankment-layer-paper between "$e1" 196 205
check embankment-layer-mezher between "$e2" 280 300
check frame-output sh -c 'pvdisp soil=crust nf=3 format=frame | pvinfo | grep -q "disp.critical_speed="'
refuse pvdisp-f-order 2 "below fmin" pvdisp fmin=10 fmax=5
refuse pvdisp-c-order 2 "must exceed cmin" pvdisp cmin=100 cmax=50
refuse pvdisp-unknown-soil 2 "pvdisp" pvdisp soil=nosuch

# the track's dispersion (trackdisp.h) and its first crossing with mode 1: between the two rows where
# ctrack - c1 changes sign, above the ground's dip on this normally dispersive site
pvdisp soil=mezher2016 track=beam modes=1 fmin=2 fmax=15 nf=27 > tb.txt
cross() { sed -n 's/^# critical speed estimate (track): \([0-9.e+-]*\) m\/s.*/\1/p' "$1"; }
fx() { sed -n 's/^# critical speed estimate (track): .* at \([0-9.e+-]*\) Hz)$/\1/p' "$1"; }
c=$(cross tb.txt); f=$(fx tb.txt)
isnum "$c" "$f" && awk -v c="$c" -v f="$f" '!/^#/ && !done { d = $4 - $2
        if (n++ && (d < 0) != (p < 0)) { lo = p2 < $2 ? p2 : $2; hi = p2 < $2 ? $2 : p2; ok = f >= pf && f <= $1 && c >= lo && c <= hi; done = 1 }
        p = d; pf = $1; p2 = $2 } END { exit !(done && ok) }' tb.txt && pass track-crossing-between-its-rows ||
    fail track-crossing-between-its-rows "$c m/s at $f Hz: $(grep -v '^#' tb.txt | awk '{ printf "%s:%s/%s ", $1, $2, $4 }')"
dip=$(sed -n 's/^# critical speed estimate: \([0-9.e+-]*\) m\/s.*/\1/p' tb.txt)
check track-header-beside-the-dip sh -c "grep -q '^# track=beam: rails EI 1.2831e+07 N m^2' tb.txt && [ -n '$dip' ]"
# a stiffer track crosses later in speed: rails' EI halved, as preset, doubled
c1=$(pvdisp soil=mezher2016 track=beam rail_EI=6.4155e6 modes=1 fmin=2 fmax=15 nf=27 2>/dev/null | cross /dev/stdin)
c4=$(pvdisp soil=mezher2016 track=beam rail_EI=2.5662e7 modes=1 fmin=2 fmax=15 nf=27 2>/dev/null | cross /dev/stdin)
isnum "$c1" "$c" "$c4" && awk -v a="$c1" -v b="$c" -v d="$c4" 'BEGIN { exit !(a < b && b < d) }' &&
    pass track-stiffer-crosses-faster || fail track-stiffer-crosses-faster "EI/2 $c1, EI $c, 2 EI $c4 m/s"
# the crossing converges in the frequency step: each halving of the step moves it less, by 1e-5 at 1/16 Hz
for n in 5 9 17 33 65; do pvdisp soil=mezher2016 track=beam modes=1 fmin=5 fmax=9 nf=$n 2>/dev/null | cross /dev/stdin; done > conv.txt
awk '{ c[NR] = $1 } END { if (NR != 5) exit 1; for (i = 1; i < 4; i++) { d = c[i] - c[5]; e = c[i + 1] - c[5]; if (d < 0) d = -d; if (e < 0) e = -e; if (!(e < d)) exit 1 }
    d = (c[4] - c[5]) / c[5]; if (d < 0) d = -d; exit !(d < 2e-5) }' conv.txt && pass track-crossing-converges-in-the-step ||
    fail track-crossing-converges-in-the-step "$(tr '\n' ' ' < conv.txt)"
check track-frame-output sh -c 'pvdisp soil=crust nf=3 track=ballasted format=frame | pvinfo | grep -q "disp.track_crossing="'
refuse pvdisp-track-key-without-track 2 "pvdisp: rail_EI= needs track=" pvdisp rail_EI=1e7
refuse pvdisp-track-unknown 2 "track" pvdisp track=nosuch
refuse pvdisp-track-ballast-needs-width 2 "ballast_h > 0" pvdisp track=slab ballast_h=0.3 nf=2
