#!/usr/bin/env bash
# Dynamic axle forces from roughness (pvrough, pvload forces=, pvrlevels):
# the track's moving receptance under the wheel is passive, real
# (A(-Omega) = conj A(Omega)) and tends to the stationary one as V -> 0; the
# single axle's force is the closed form 1 / (A + a_w + 1/k_H); without
# cross-receptances every axle of a train carries the single axle's force with
# its roughness phase; levels scale with the roughness; misuse is refused.
suite=pvrough
. "$(dirname "$0")/lib.sh"

small="modes=4 accuracy=1 y=8 hydraulic=permeable threads=2"
coupled() { pvkernel "$@" $small | pvcouple embankment=paper-stiff; }
rec() { pvinfo "$1" | sed -n "s/^  meta: rough.receptance_$2=//p"; }

# the receptance at the rail under a slow load: V = 0.05, 0.1, 0.2 m/s over 200 m of track
for V in 0.05 0.1 0.2; do
    coupled speed=$V f0=20 window=$(calc '200 / v' v=$V) nq=512 > c$V.pv
    pvrough train=single load=152kN c$V.pv > f$V.pv
done
coupled speed=0.1 f0=-20 window=2000 nq=512 > cneg.pv
pvrough train=single load=152kN cneg.pv > fneg.pv
re1=$(rec f0.05.pv re); im1=$(rec f0.05.pv im); re2=$(rec f0.1.pv re); im2=$(rec f0.1.pv im)
re4=$(rec f0.2.pv re); im4=$(rec f0.2.pv im); ren=$(rec fneg.pv re); imn=$(rec fneg.pv im)
check receptance-passive gt "$im2" 0
check receptance-real sh -c "awk -v a=$re2 -v b=$im2 -v c=$ren -v d=$imn 'BEGIN { m = sqrt(a * a + b * b); exit !((a - c) ^ 2 + (b + d) ^ 2 < 1e-20 * m * m) }'"
# V -> 0: the change falls as V^2 (second order: the observed order log2(d2/d1)
# is 2.000, where first order would be 1), so the V = 0.05 m/s value is the stationary one to 2 %
check receptance-converges-second-order sh -c "awk -v a=$re1 -v b=$im1 -v c=$re2 -v d=$im2 -v e=$re4 -v f=$im4 'BEGIN {
    d1 = sqrt((a - c) ^ 2 + (b - d) ^ 2); d2 = sqrt((c - e) ^ 2 + (d - f) ^ 2); m = sqrt(a * a + b * b)
    p = log(d2 / d1) / log(2); exit !(d1 > 0 && p > 1.8 && p < 2.2 && d1 < 0.02 * m) }'"

# the single axle against the closed form, with the Hertz spring pvrough reports
F=$(pvdump select=quantity:F_abs,axle:a0 f0.1.pv | awk '!/^#/ && NF { print $NF }')
kH=$(pvinfo f0.1.pv | sed -n 's/^  meta: rough.vehicle=.*contact=//p')
check single-axle-closed-form sh -c "awk -v re=$re2 -v im=$im2 -v kH=$kH -v F=$F 'BEGIN {
    W = 2 * 3.14159265358979 * 20; ar = re - 1 / (1800 * W * W) + 1 / kH
    want = 1 / sqrt(ar * ar + im * im); exit !((F - want) ^ 2 < 1e-16 * want * want) }'"

# a train at 100 km/h: without cross-receptances each axle is the single axle
# (one contact stiffness for both: the Hertz default follows the axle load)
coupled speed=100km/h f0=16 window=14.4 nq=256 > c16.pv
pvrough train=single vehicle=custom unsprung=1800 contact=1.4e9 c16.pv > f16s.pv
pvrough train=ice3 vehicle=custom unsprung=1800 contact=1.4e9 cross=n c16.pv > f16n.pv
pvrough train=ice3 vehicle=custom unsprung=1800 contact=1.4e9 c16.pv > f16c.pv
s=$(pvdump select=quantity:F_abs f16s.pv | awk '!/^#/ && NF { print $NF }')
pvdump select=quantity:F_abs f16n.pv | awk -v s="$s" '!/^#/ && NF { n++; if (($NF - s) ^ 2 > 1e-20 * s * s) bad++ }
    END { exit !(n == 32 && !bad) }' && pass uncoupled-axles-are-single || fail uncoupled-axles-are-single "single $s"
pvdump select=quantity:F_abs f16n.pv > fn.txt; pvdump select=quantity:F_abs f16c.pv > fc.txt
check coupled-differs sh -c '! cmp -s fn.txt fc.txt'

# the chain to levels: twice the roughness (+6.02 dB) is +6.02 dB everywhere
coupled speed=100km/h f0=20 window=14.4 nq=256 > c20.pv
pvrough train=ice3 vehicle=custom unsprung=1800 contact=1.4e9 c20.pv > f20c.pv # one wheel over the grid
pvload train=ice3 forces=f16c.pv c16.pv > l16.pv
pvload train=ice3 forces=f20c.pv c20.pv > l20.pv
printf '10m 30\n8m 29\n6.3m 28\n5m 27\n4m 26\n3.15m 25\n2.5m 24\n2m 23\n1.6m 22\n1.25m 21\n1m 20\n' > r1.txt
awk '{ print $1, $2 + 20 * log(2) / log(10) }' r1.txt > r2.txt
pvrlevels roughness=r1.txt format=frames l16.pv l20.pv > L1.pv
pvrlevels roughness=r2.txt format=frames l16.pv l20.pv > L2.pv
paste <(pvdump L1.pv | awk '!/^#/ && NF { print $NF }') <(pvdump L2.pv | awk '!/^#/ && NF { print $NF }') |
    awk '$1 != "-inf" { n++; d = $2 - $1 - 6.0206; if (d * d > 1e-12) bad++ } END { exit !(n > 10 && !bad) }' &&
    pass levels-linear-in-roughness || fail levels-linear-in-roughness "$(paste <(pvdump L1.pv) <(pvdump L2.pv) | head -5)"
# the expected energy: sum_j S_j dOmega_j / V times line_j^2 / V (pvifft kind=transfer), all inside 1-80 Hz
pvrlevels roughness=r1.txt tpass=1 format=frames l16.pv l20.pv | pvdump select=part:dynamic,receiver:y8:z0 |
    awk '!/^#/ && NF && $NF != "-inf" { e += 10 ^ ($NF / 10) * 1e-18 } END { printf "%.10g\n", e }' > eb.txt
for f in 16 20; do pvifft components=vz kind=transfer l$f.pv | pvdump select=quantity:line,receiver:y8:z0 |
    awk '!/^#/ && NF { print $NF }'; done > lines.txt
check levels-energy sh -c "awk -v e=$(cat eb.txt) 'NR == 1 { a = \$1 } NR == 2 { b = \$1 } END {
    V = 100 / 3.6; dW = 2 * 3.14159265358979 * 2; pi = 3.14159265358979
    S1 = 1e-12 * 10 ^ (2.2) / (2 * pi * (1 / sqrt(1.6 * 1.25) - 1 / sqrt(2 * 1.6)))
    S2 = 1e-12 * 10 ^ (2.1) / (2 * pi * (1 / sqrt(1.25 * 1) - 1 / sqrt(1.6 * 1.25)))
    want = S1 * dW / V * a * a / V + S2 * dW / V * b * b / V; exit !(e > 0.999 * want && e < 1.001 * want) }' lines.txt"

# misuse
# a window of 200 m of track (7.2 s) holds no 193 m train: pairs 193 m apart would couple as 7 m apart
coupled speed=100km/h f0=25 window=7.2 nq=128 > cshort.pv
refuse window-shorter-than-twice-the-train 2 "the q grid repeats the track every 200 m" pvrough train=ice3 cshort.pv
run pvrough train=ice3 cross=n cshort.pv
expect window-short-uncoupled-ok 0
refuse static-stream 2 "a harmonic load f0 != 0" sh -c 'pvkernel speed=100km/h nq=16 modes=1 accuracy=1 y=8 hydraulic=permeable | pvcouple embankment=paper-stiff | pvrough'
refuse no-rail 2 "has no receiver 'wheel'" pvrough receiver=wheel c16.pv
refuse wrong-train 2 "holds 32 axles; the train" pvload train=paper5 forces=f16c.pv c16.pv
refuse wrong-frequency 2 "forces= were computed" pvload train=ice3 forces=f16c.pv c20.pv
refuse forces-with-amp 2 "forces= takes one input" pvload train=ice3 forces=f16c.pv amp=2 c16.pv
refuse suspension-needs-k1 2 "need a primary suspension" pvrough vehicle=custom bogie=3000 c16.pv
refuse custom-keys-need-custom 2 "give vehicle=custom" pvrough train=ice3 unsprung=1500 c16.pv
refuse levels-one-frequency 2 "one frequency is no grid" pvrlevels roughness=r1.txt l16.pv
refuse levels-not-dynamic 2 "pvrough's forces" sh -c 'pvload train=ice3 c16.pv > plain.pv; pvrlevels roughness=r1.txt plain.pv l20.pv'
refuse levels-uncovered 2 "covers wavelengths" pvrlevels roughness=iso3095 l16.pv l20.pv
printf '1m 10\n8m\n' > bad.txt
refuse roughness-file-line 2 "bad.txt:2:" pvrlevels roughness=bad.txt l16.pv l20.pv
pvkernel speed=100km/h window=14.4 nq=64 $small | pvcouple embankment=paper-stiff | pvload train=ice3 | pvifft components=vz warn=n > st.pv
cat st.pv st.pv > st2.pv
refuse levels-static-two-frames 2 "holds more than one frame" pvrlevels roughness=r1.txt static=st2.pv l16.pv l20.pv

# sample histories (pvrsample): seeded, each realisation its own, linear in the
# roughness amplitude, the expected energy over realisations, read by pvstat
pvrsample roughness=r1.txt realisations=5 seed=3 l16.pv l20.pv > S5.pv
pvrsample roughness=r1.txt realisations=5 seed=3 l16.pv l20.pv > S5b.pv
pvrsample roughness=r1.txt realisations=5 seed=4 l16.pv l20.pv > S5c.pv
pvrsample roughness=r1.txt realisations=3 seed=3 l16.pv l20.pv > S3.pv
check samples-seeded cmp -s S5.pv S5b.pv
pvdump S5.pv > S5.txt; pvdump S5c.pv > S5c.txt; pvdump frames=2 S5.pv > S5f2.txt; pvdump frames=2 S3.pv > S3f2.txt
check samples-seed-matters sh -c '! cmp -s S5.txt S5c.txt'
check samples-realisation-independent-of-count cmp -s S5f2.txt S3f2.txt
pvrsample roughness=r2.txt realisations=5 seed=3 l16.pv l20.pv > S5x2.pv
paste -d'|' <(pvdump digits=17 header=n S5.pv) <(pvdump digits=17 header=n S5x2.pv) |
    awk -F'|' 'NF == 2 { n1 = split($1, a, " "); split($2, b, " "); x = a[n1]; y = b[n1]; n++
        d = y - 2 * x; d = d < 0 ? -d : d; if (d > dm) dm = d; m = x < 0 ? -x : x; if (m > am) am = m }
        END { exit !(n > 1000 && am > 0 && dm < 1e-6 * am) }' && # r2.txt's levels carry 6 digits
    pass samples-linear-in-roughness || fail samples-linear-in-roughness "twice the amplitude is not twice the history"
# the mean of int vz^2 dt over 64 realisations against pvrlevels' energy (eb.txt, 1-80 Hz: all of it here)
pvrsample roughness=r1.txt realisations=64 l16.pv l20.pv | pvdump digits=17 select=component:vz,receiver:y8:z0 |
    awk '/^# frame/ { f++ } !/^#/ && NF == 3 { if (n == 1) t1 = $1; if (!n) t0 = $1; n++; s += $NF * $NF }
         END { printf "%.10g\n", f ? s * (t1 - t0) / f : 0 }' > es.txt
check samples-expected-energy sh -c "awk -v e=$(cat eb.txt) -v s=$(cat es.txt) 'BEGIN { exit !(s > 0.85 * e && s < 1.15 * e) }'"
pvstat measure=passage format=text S5.pv > sp.txt
check samples-passage-measures sh -c "awk '\$1 == \"vz\" && \$2 == \"y8:z0\" { n++; if (!(\$7 > 0 && \$7 < 1e6)) bad++ } END { exit !(n == 5 && !bad) }' sp.txt"
refuse samples-one-frequency 2 "at least two" pvrsample roughness=r1.txt l16.pv
coupled speed=100km/h f0=25 window=28.8 nq=512 > c25.pv
pvrough train=ice3 vehicle=custom unsprung=1800 contact=1.4e9 c25.pv > f25c.pv
pvload train=ice3 forces=f25c.pv c25.pv > l25.pv
refuse samples-other-window 2 "the same window=" pvrsample roughness=r1.txt l16.pv l25.pv
refuse samples-not-dynamic 2 "pvrough's forces" pvrsample roughness=r1.txt plain.pv l20.pv
refuse samples-bad-component 2 "is not one of" pvrsample roughness=r1.txt components=vw l16.pv l20.pv

# issue 21, item 11: a unit-load train (single: 1 N) sets no Hertz spring; a
# physical load does (load=), and the spring is Hertz's at that load
refuse unit-load-hertz 2 "carries 1 N per axle, a unit load" pvrough train=single c16.pv
refuse unit-load-file 2 "a unit load" sh -c 'printf "name tiny\n0 1N\n2.5 1N\n" > tiny.train; pvrough train=tiny.train vehicle=custom c16.pv'
refuse load-and-contact 2 "give one" pvrough train=single load=152kN contact=1e9 c16.pv
run pvrough train=single rigid=y c16.pv
expect unit-load-rigid-ok 0
run pvrough train=single contact=1.4e9 c16.pv
expect unit-load-contact-ok 0
kHs=$(pvrough train=single load=152kN c16.pv | pvinfo - | sed -n 's/^  meta: rough.vehicle=.*contact=//p')
kHi=$(pvrough train=ice3 c16.pv | pvinfo - | sed -n 's/^  meta: rough.vehicle=.*contact=//p')
check hertz-at-the-load-given sh -c "awk -v k=$kHs -v i=$kHi 'BEGIN {
    want = 2 * 1.5 * exp(log(76000) / 3) / (4.57e-8 * exp(-0.149 * log(0.46)))
    exit !((k - want) ^ 2 < 1e-24 * want * want && k == i && k > 2e9) }'"

# issue 21, item 9: pvrough couples at most 2048 axles (its dense solve grows
# as the cube: 9 s of CPU at 2048); each axle alone runs at any length; progress on stderr when asked
awk 'BEGIN { print "name long"; for (i = 0; i < 2049; i++) printf "%.3f 150kN\n", 4.8 * i }' > long.train
refuse axles-above-the-limit 2 "has 2049 axles: pvrough couples at most 2048" pvrough train=long.train vehicle=custom c16.pv
run pvrough train=ice3 verbose=y c16.pv
check progress-when-asked sh -c "tr '\r' '\n' < '$T/err' | grep -q '^pvrough: 68/68 (100%)\$'" # the ICE 3's 68 distinct axle distances
run pvrough train=ice3 c16.pv
check no-progress-on-a-file sh -c "[ ! -s '$T/err' ]"
