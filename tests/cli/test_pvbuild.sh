#!/usr/bin/env bash
# pvbuild: free field -> foundation -> floor. Limits that must hold exactly
# (no building, a massless point foundation, a broadband factor, a storey),
# the foundation's averaging (small: the free field; long: filtered), the
# floor's resonance, histories that pvstat and pvassess read, a layered
# stream, and every misuse as one line naming the parameter, file or frame.
suite=pvbuild
. "$(dirname "$0")/lib.sh"

# three Gauss-Chebyshev nodes across 8 m about y = 16 m: 16 + 4 cos(pi/6), 16, 16 - 4 cos(pi/6)
Y=19.46410161513775,16,12.53589838486225
pvkernel speed=100km/h modes=4 nq=128 window=8 accuracy=1 y=$Y hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff | pvload train=paper5 | pvifft components=vx,vz warn=n > ff.pv
pvkernel speed=100km/h modes=4 nq=128 window=8 accuracy=1 y=16 hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff | pvload train=paper5 | pvifft components=vx,vz warn=n > one.pv

# peak |v| of component C at receiver R of a history
peak() { pvstat measure=peak component=$2 format=text "$1" | awk -v r="$3" '!/^#/ && $2 == r { print $7; exit }'; }
# band level (dB) of nominal band F of vz at receiver R
band() {
    pvstat measure=bands component=vz format=text "$1" |
        awk -v f="$2" -v r="vz@$3@" '/^# f\[Hz\]/ { for (i = 1; i <= NF; i++) if (index($i, r) == 1) c = i - 1 }
            !/^#/ && $2 == f { print $c; exit }'
}

run pvbuild model=empirical building=none at=foundation ff.pv
expect none-runs 0
cp "$T/out" none.pv
a=$(peak ff.pv vz y16:z0); b=$(peak none.pv vz y16:z0)
check empirical-none-is-the-free-field near "$(calc 'b / a' a="$a" b="$b")" 1 1e-12
pvbuild model=empirical building=fta-masonry at=foundation ff.pv > fta.pv
b=$(peak fta.pv vz y16:z0)
check fta-masonry-minus-10dB near "$(calc 'b / a' a="$a" b="$b")" "$(calc '10 ^ (-0.5)')" 1e-9
pvbuild model=empirical building=fta-masonry storeys=3 floor=2 ff.pv > fta2.pv
b=$(peak fta2.pv vz y16:z0)
check fta-floor-2 near "$(calc 'b / a' a="$a" b="$b")" "$(calc '10 ^ ((-10 - 4 + 6) / 20)')" 1e-9
check empirical-keeps-receivers sh -c "pvinfo fta2.pv | grep -q 'names=y19.46410161513775:z0,y16:z0,y12.53589838486225:z0,rail,top'"

# one node (the centre), massless, no passage: the free field itself
pvbuild width=8 length=12 passage=off at=foundation one.pv > point.pv
a=$(peak one.pv vz y16:z0); b=$(peak point.pv vz y16:z0)
check massless-point-is-the-free-field near "$(calc 'b / a' a="$a" b="$b")" 1 1e-12
# a small foundation follows the free field; a long one averages the passage away
w=$(calc '0.2 / cos(atan2(1, 1) * 4 / 6)')
pvkernel speed=100km/h modes=4 nq=128 window=8 accuracy=1 y=16.1,16,15.9 hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff | pvload train=paper5 | pvifft components=vz warn=n > small.pv
pvbuild width=0.23094010767585 length=0.2 at=foundation small.pv > smallf.pv
a=$(peak small.pv vz y16:z0); b=$(peak smallf.pv vz y16:z0)
check small-foundation-is-the-free-field near "$(calc 'b / a' a="$a" b="$b")" 1 2e-3
# 60 m along the track averages the five cars' axle pattern (J0(w a/V)): the peak falls by a third
pvbuild width=0.23094010767585 length=60 at=foundation small.pv > longf.pv
b=$(peak longf.pv vz y16:z0)
check long-foundation-averages lt "$(calc 'b / a' a="$a" b="$b")" 0.75
m=$(pvinfo longf.pv | grep -c 'building.passage=J0(w a/V)')
check passage-on-for-constant-loads test "$m" -eq 1

# the passage average against its definition: for constant loads u(x, t) =
# u(0, t - x/V), so a 20 m foundation's motion is the mean of the receiver's
# own history at 32 Gauss-Chebyshev shifts x_j/V (linear interpolation, the
# record continued anti-periodically: c(t + T) = -c(t)); agrees to 3e-7
pvifft components=vz pad=64 warn=n < <(pvkernel speed=100km/h modes=4 nq=128 window=8 accuracy=1 y=16 \
    hydraulic=permeable tol=5e-2 | pvcouple embankment=paper-stiff | pvload train=paper5) > fine.pv
pvbuild length=20 width=1 y0=16 nodes=1 at=foundation fine.pv > pass.pv
pvdump digits=17 select=receiver:y16:z0 fine.pv | awk '!/^#/ { print $1, $4 }' > u.txt
pvdump digits=17 select=receiver:y16:z0 pass.pv | awk '!/^#/ { print $4 }' > p.txt
e=$(paste u.txt p.txt | awk -v a=10 -v V=27.777777777777779 -v n=32 '{ t[NR - 1] = $1; u[NR - 1] = $2; p[NR - 1] = $3; N = NR }
    END { dt = t[1] - t[0]; pi = atan2(0, -1); m = 0; e = 0
        for (i = 0; i < N; i++) {
            s = 0
            for (j = 1; j <= n; j++) {
                x = (i * dt - a * cos((2 * j - 1) * pi / (2 * n)) / V) / dt; sg = 1
                while (x < 0) { x += N; sg = -sg }
                while (x >= N) { x -= N; sg = -sg }
                k = int(x); f = x - k; k1 = k + 1; s1 = 1
                if (k1 >= N) { k1 -= N; s1 = -1 }
                s += sg * ((1 - f) * u[k] + f * s1 * u[k1])
            }
            d = s / n - p[i]; if (d < 0) d = -d; if (d > e) e = d
            au = u[i] < 0 ? -u[i] : u[i]; if (au > m) m = au
        }
        if (N > 1000 && m > 0) printf "%.6g\n", e / m }')
check passage-is-the-moving-fields-average lt "$e" 1e-5

# a storey without resonance: exactly storey dB below the ground floor
pvbuild width=8 length=12 mass=2e5 f0=0 storeys=2 floor=0 ff.pv > g0.pv
pvbuild width=8 length=12 mass=2e5 f0=0 storeys=2 floor=1 storey=-3 ff.pv > g1.pv
a=$(peak g0.pv vz y16:z0); b=$(peak g1.pv vz y16:z0)
check storey-attenuation near "$(calc 'b / a' a="$a" b="$b")" "$(calc '10 ^ (-3 / 20)')" 1e-9
# the floor's resonance raises its band: a unit load at 12.5 Hz (the quasi-static
# passage has next to nothing there), |H(f0)| = 16.7 (24.4 dB) on a tone
pvkernel speed=100km/h f0=12.5 modes=4 nq=128 window=8 accuracy=1 y=16 hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff | pvload train=single | pvifft components=vz warn=n > harm.pv
pvbuild width=8 length=12 mass=2e5 at=foundation harm.pv > fd.pv
pvbuild width=8 length=12 mass=2e5 f0=12.5 zeta=0.03 harm.pv > fl.pv
d=$(calc 'b - a' a="$(band fd.pv 12.5 y16:z0)" b="$(band fl.pv 12.5 y16:z0)")
check floor-resonance-band between "$d" 15 24.5
check output-receiver sh -c "pvinfo fl.pv | grep -q 'receiver   n=1      names=y16:z0'"
check output-meta sh -c "pvinfo fl.pv | grep -q 'building.grade=S' && pvinfo fl.pv | grep -q 'building.at=floor 0'"

# pvassess takes the floor's histories like any other
printf 'passage train=single speed=100km/h day=40 night=4 history=%s\n' fl.pv > t.tt
run pvassess timetable=t.tt
expect pvassess-reads-floor 0
check pvassess-floor-column has "$T/out" "y16:z0"

# a layered stream: the ground from its soil.name
pvkernel soil=mezher2016 speed=100km/h modes=4 nq=128 window=8 accuracy=1 y=$Y hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff | pvload train=paper5 | pvifft components=vz warn=n > lay.pv
run pvbuild width=8 length=12 mass=2e5 lay.pv
expect layered-stream 0

# show= prints a preset's file, which parses back as a file
pvbuild show=y building=de-strip-concrete > de.txt
pvbuild model=empirical building=de.txt ff.pv > de.pv
check show-roundtrip sh -c "pvinfo de.pv | grep -q 'building.file=de-strip-concrete'"

# print=bands: one table, for the stream's first hydraulic case, which the header names
pvbuild print=bands width=8 length=10 mass=2e5 storeys=2 floor=1 ff.pv > bands.txt
check bands-rows sh -c "test \$(grep -vc '^#' bands.txt) -eq 20"
check bands-names-hydraulic-case sh -c "grep -q '^# physical: .*hydraulic permeable' bands.txt"

# misuse
refuse nodes 2 "give pvkernel y=" pvbuild width=6 ff.pv
refuse floor-storeys 2 "floor=2: a building of storeys=2" pvbuild floor=2 storeys=2 ff.pv
printf 'name x\nfoundation 17 -2 M\n' > bad.bld
refuse building-file-line 2 "bad.bld:2: band '17'" pvbuild model=empirical building=bad.bld ff.pv
refuse building-missing 2 "nosuch.bld" pvbuild model=empirical building=nosuch.bld ff.pv
refuse show-missing 2 "building=nosuch.bld (a file, or a preset: none," pvbuild show=y building=nosuch.bld
# a building file's numbers are plain decimals, as in every other text format (0x10 is not 16)
printf 'name x\nfoundation all 0x10 M\n' > hex.bld
refuse building-file-hex 2 "hex.bld:2: foundation dB '0x10' is not a decimal number" pvbuild model=empirical building=hex.bld ff.pv
printf 'name x\nfloor 20 0x0.1p0 M\n' > hexz.bld
refuse building-file-hex-damping 2 "hexz.bld:2: floor damping ratio '0x0.1p0' is not a decimal number" pvbuild model=empirical building=hexz.bld ff.pv
printf 'name x\nfoundation all 1e-400 M\n' > tiny.bld
refuse building-file-underflow 2 "tiny.bld:2: foundation dB '1e-400' is out of the range" pvbuild model=empirical building=tiny.bld ff.pv
# a record given twice is refused, the name too (the report would carry the last one silently)
printf 'name x\nname y\n' > twice.bld
refuse building-file-name-twice 2 "twice.bld:2: name given twice" pvbuild model=empirical building=twice.bld ff.pv
pvkernel speed=100km/h modes=4 nq=128 window=8 accuracy=1 y=16 hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff | pvload train=paper5 | pvifft components=pf warn=n > pf.pv
refuse pf-component 2 "component 'pf' has no building transfer" pvbuild width=8 pf.pv
refuse passage-needs-constant-loads 2 "passage=on needs a stream of constant loads" pvbuild passage=on width=8 harm.pv
run pvbuild width=8 harm.pv
expect harmonic-stream-passage-auto-off 0
pvkernel speed=100km/h modes=4 nq=128 window=8 accuracy=1 y=16 z=2 hydraulic=permeable tol=5e-2 |
    pvcouple embankment=paper-stiff | pvload train=paper5 | pvifft components=vz warn=n > deep.pv
pvcat 'set=receivers.z=1,2,-0.5,-0.5' deep.pv > deep2.pv
refuse no-surface-receiver 2 "no receiver at the surface" pvbuild width=8 deep2.pv
refuse empty 3 "no frames" sh -c ': | pvbuild'
# a stream that is not histories, or turns into another kind: the error names the file and frame
pvkernel speed=100km/h modes=4 nq=16 window=8 accuracy=1 y=16 hydraulic=permeable tol=5e-2 > kern.pv
refuse ground-stream 3 "kern.pv frame 0 needs a 'history' frame, got a 'ground' frame" pvbuild width=8 kern.pv
cat one.pv kern.pv > then-ground.pv
# (a streaming tool: frame 0, a whole history, may have gone out before; the status says the stream failed)
run pvbuild width=8 then-ground.pv
expect history-then-ground 3 "pvbuild: then-ground.pv frame 1 needs a 'history' frame, got a 'ground' frame"

# every parameter documented in docs/BUILDING.md as `name=`
pvbuild -h > help.txt
missing="" n=0
for p in $(<help.txt awk '/^parameters/ { on = 1; getline; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }'); do
    n=$((n + 1))
    grep -qF -- "\`$p=" "$top/docs/BUILDING.md" || missing="$missing $p"
done
[ "$n" -gt 10 ] && [ -z "$missing" ] && pass params-documented || fail params-documented "missing:$missing (of $n)"
