#!/usr/bin/env bash
# The leaky surface through the whole chain: hydraulic=leaky chi= gives the
# permeable histories for a very large chi and the impermeable ones for
# chi = 0, something between them for a finite chi, soil.chi in every
# stream; chi without leaky and leaky without chi are refused.
suite=leaky
. "$(dirname "$0")/lib.sh"

small="speed=70km/h modes=4 nq=64 accuracy=1 y=0 z=2 tol=1e-2"
chain() { pvkernel $small "$@" | pvcouple embankment=paper-stiff | pvload train=paper5 |
    pvifft components=vz,pf pad=2 warn=n; }
chain hydraulic=permeable,impermeable > both.pv
chain hydraulic=leaky chi=1e6 > big.pv
chain hydraulic=leaky chi=0 > zero.pv
chain hydraulic=leaky chi=1e-7 > mid.pv
check leaky-case-named sh -c 'pvinfo big.pv | grep -q "names=leaky"'
check soil-chi-in-metadata sh -c 'pvinfo big.pv | grep -q "soil.chi=1000000"'

for c in vz pf; do
    d=$(sel_maxrel both.pv "component:$c,hydraulic:permeable" big.pv "component:$c,hydraulic:leaky")
    lt "$d" 1e-6 && pass "chi-large-is-permeable/$c" || fail "chi-large-is-permeable/$c" "$d"
    d=$(sel_maxrel both.pv "component:$c,hydraulic:impermeable" zero.pv "component:$c,hydraulic:leaky")
    lt "$d" 1e-9 && pass "chi-zero-is-impermeable/$c" || fail "chi-zero-is-impermeable/$c" "$d"
done
# a finite chi: the pore pressure at 2 m lies between the drained and the sealed surface's
peak() { pvstat measure=summary format=text "$1" | awk -v c="$2" -v h="$3" '$1 == c && $2 == "y0:z2" && $5 == h { print $7 }'; }
pp=$(peak both.pv pf permeable) pi=$(peak both.pv pf impermeable) pm=$(peak mid.pv pf leaky)
isnum "$pp" "$pi" "$pm" && awk -v a="$pp" -v b="$pi" -v m="$pm" 'BEGIN { lo = a < b ? a : b; hi = a < b ? b : a; exit !(m > lo && m < hi && hi > 1.05 * lo) }' &&
    pass finite-chi-between-the-limits || fail finite-chi-between-the-limits "pf at 2 m: permeable $pp, impermeable $pi, chi=1e-7 $pm"

refuse leaky-needs-chi 2 "needs chi=" pvkernel $small hydraulic=leaky
refuse chi-needs-leaky 2 "leaky or mixed" pvkernel $small chi=1e-7
refuse chi-negative 2 "chi" pvkernel $small hydraulic=leaky chi=-1
refuse leaky-elastic 2 "saturated soil" pvkernel $small hydraulic=leaky chi=1e-7 soil=paper-elastic

# the study's recipe (pipelines/leaky.mk), one speed and one chi
# (gnuplot draws its picture: a test dependency, .ci/deps; missing, the study fails)
if ! command -v gnuplot > /dev/null; then
    fail study-runs "gnuplot is not installed (gnuplot-nox, .ci/deps): the study draws a picture"
else
    (cd "$top" && make -s -f pipelines/leaky.mk BIN="$(dirname "$(command -v pvkernel)")" OUT="$T/lk" SPEEDS=70 \
        CHIS=1e-7 TOL=1e-2 > "$T/lk.log" 2>&1)
    expect_rc=$?
    [ "$expect_rc" -eq 0 ] && pass study-runs || fail study-runs "make -f pipelines/leaky.mk: $(tail -3 "$T/lk.log")"
    awk "$AWK_NUM"'!/^#/ { if ($1 == "inf" || $1 == "1e-7" || $1 == "0") { rows++; for (i = 2; i <= 4; i++) num($i) } }
        END { exit !(rows == 3 && nonnum == 0) }' "$T/lk/leaky-70.txt" && pass study-table || fail study-table "$(cat "$T/lk/leaky-70.txt")"
    check study-picture test -s "$T/lk/leaky.png"
fi
