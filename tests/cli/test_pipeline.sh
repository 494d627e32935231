#!/usr/bin/env bash
# The whole chain end to end through pipes, pvkernel | pvcouple | pvload |
# pvifft | pvstat, at low resolution (4 modes, small q grids): physical checks
# that fail when a step is wrong (the Doppler band of a moving harmonic load,
# convergence in the q grid, the symmetry of a quasi-static passage, reality)
# and a missing hydraulic case that must stop the pipeline with nothing
# written. The sleeper form and the embankment are always given explicitly.
suite=pipeline
. "$(dirname "$0")/lib.sh"
set -o pipefail
K="modes=4 threads=2"
C="embankment=paper-stiff sleeper=mortar"

# ratio A B: |A - B| / |B| (nothing unless both are numbers and B != 0)
rel() { isnum "$1" "$2" && awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d; if (b < 0) b = -b; if (b > 0) printf "%.6g", d / b }'; }
# peak COMPONENT FILE: the peak |x| at the ground-surface receiver y0:z0 (pvstat text table, one row)
peak() { field "$2" "\$1 == \"$1\" && \$2 == \"y0:z0\"" 7; }

# ---- Doppler band. A harmonic axle load F cos(2 pi f0 t) moving at V is heard
# by a receiver at w = 2 pi f0 + q V. The ground carries waves at speeds c >= c_R,
# the Rayleigh speed (the slowest wave of the soil; with the stiff embankment,
# c_s,e = 173 m/s, the layer has no slower one), so below c_R (subsonic) the
# waves fall between the Doppler limits f0 / (1 + V/c_R) and f0 / (1 - V/c_R);
# outside them only the near field, which decays with |q|. c_R is the
# undrained one (lambda_u = lambda + alpha^2 M): at 15-30 Hz the pore fluid of
# the b = 1e6 soil moves with the skeleton. 70 km/h is 0.35 c_R; at 250 km/h
# the paper's soil is supersonic (V > c_R) and the band has no upper limit.
pvkernel speed=70km/h f0=20 window=3 nq=256 hydraulic=permeable $K |
    pvcouple $C | pvload train=single | pvifft components=vz kind=spectrum > spec.pv
rc=$?
check doppler-pipeline-runs test "$rc" -eq 0
pvinfo stats=n spec.pv | awk -F= '/meta: soil\./ { sub(/.*meta: soil\./, "", $1); s[$1] = $2 }
    function rayleigh(nu,   k2, lo, hi, x, f, i) { k2 = (1 - 2 * nu) / (2 * (1 - nu)); lo = 0.5; hi = 0.999999
        for (i = 0; i < 100; i++) { x = (lo + hi) / 2; f = (2 - x * x) ^ 2 - 4 * sqrt(1 - x * x) * sqrt(1 - k2 * x * x)
            if (f > 0) hi = x; else lo = x }
        return x }
    END { lu = s["lambda"] + s["alpha"] ^ 2 * s["M"]; mu = s["mu"]
        printf "%.10g\n", rayleigh(lu / (2 * (lu + mu))) * sqrt(mu / s["rho"]) }' > cr.txt
cr=$(cat cr.txt)
check doppler-rayleigh-speed between "$cr" 54.8 55.0 # 0.9553 Vs, Vs = 57.48 m/s
pvdump polar=y select=component:vz,receiver:y0:z0,hydraulic:permeable spec.pv > spec.txt
check doppler-spectrum-numeric numeric spec.txt
# (band.txt stays empty, and the checks below fail, unless the spectrum and c_R are numbers)
: > band.txt
numeric spec.txt && isnum "$cr" && awk -v c="$cr" -v V="$(calc '70 / 3.6')" -v f0=20 '!/^#/ && NF {
        e = $4 * $4; tot += e; if ($1 > fmax) fmax = $1
        if ($1 >= 0.95 * f0 / (1 + V / c) && $1 <= 1.05 * f0 / (1 - V / c)) wide += e
        if ($1 >= f0 / (1 + V / c) && $1 <= f0 / (1 - V / c)) band += e
        if (e > m) { m = e; fm = $1 } }
    END { printf "%.6f %.6f %.4f %.4f %.4f %.4f\n", wide / tot, band / tot, fm, f0 / (1 + V / c), f0 / (1 - V / c), fmax }' spec.txt > band.txt
read -r wide band fpk flo fhi fmax < band.txt
# the spectrum reaches well beyond the band (to 62 Hz), so the fractions mean something
check doppler-spectrum-covers lt "$(calc '1.5 * f' f="$fhi")" "$fmax"
check doppler-energy-in-band-5pc lt 0.98 "$wide"     # measured 0.997
check doppler-energy-in-band lt 0.95 "$band"         # measured 0.99
check doppler-peak-in-band between "$fpk" "$flo" "$fhi"

# ---- Convergence in the q grid: one axle at 70 km/h, constant load. The peak
# velocity under the track is converged when the q range (nq at a fixed
# window) or the window (T with nq, dq = 2 pi / (V T)) grows; the
# displacement decays like 1/r along the track, so its peak converges like 1/T
# (each doubling of the window halves the change).
for g in "1.5 64" "3 128" "3 256" "6 256"; do
    set -- $g
    pvkernel speed=70km/h window=$1 nq=$2 hydraulic=permeable $K | pvcouple $C | pvload train=single |
        pvifft components=uz,vz pad=8 warn=n | tee "h-$1-$2.pv" | pvstat measure=peak format=text > "p-$1-$2.txt"
    rc=$?
    check "convergence-T$1-nq$2-runs" test "$rc" -eq 0
done
v1=$(peak vz p-3-128.txt) v2=$(peak vz p-3-256.txt) v3=$(peak vz p-6-256.txt)
check velocity-peak-found between "$v1" 5e-8 5e-7 # m/s per N: ~1e-7
check velocity-peak-converged-in-nq lt "$(rel "$v2" "$v1")" 0.005
check velocity-peak-converged-in-window lt "$(rel "$v3" "$v2")" 0.005
u1=$(peak uz p-1.5-64.txt) u2=$(peak uz p-3-128.txt) u3=$(peak uz p-6-256.txt)
d1=$(rel "$u2" "$u1") d2=$(rel "$u3" "$u2") # measured 2.1% and 1.05%
check displacement-peak-converges-like-1/T lt "$d2" 0.015 "$(calc '0.7 * a' a="$d1")"

# ---- Reality: for constant loads the imaginary part of the inverse transform
# is round-off (pvifft records it relative to the largest |u|).
for f in h-1.5-64.pv h-6-256.pv; do
    pvinfo stats=n "$f" > "$f.info"
    check "real-history-$f" lt "$(meta "$f.info" ifft.imag_residue)" 1e-12
done

# ---- Quasi-static passage. Without losses the ground, the embankment and the
# track respond to a subsonic constant load symmetrically about the axle's
# passage (H(q) is real and even): u(t) = u(-t), v(t) = -v(-t), exactly. The
# Biot soil's viscous coupling (b) makes the response lag, less so the slower
# the train: at walking pace it is quasi-static. (Hysteretic damping, delta,
# would keep an asymmetry of order delta at any speed: its loss angle does not
# vanish as w -> 0, so the checks set delta = delta_e = 0.)
# asym FILE COMPONENT: max |u(t_j) -+ u(-t_j)| / max |u| over the sample pairs
# t_{N-j} = -t_j of pvifft's centred window (and the largest |t_j + t_{N-j}|)
asym() {
    pvdump header=n digits=17 select=component:$2,receiver:y0:z0,hydraulic:permeable "$1" |
        awk -v c="$2" "$AWK_NUM"'NF { t[n] = num($1); u[n++] = num($2) }
        END { for (j = 1; j < n; j++) { a = u[j]; b = (c == "vz") ? -u[n - j] : u[n - j]; d = a - b
                if (d < 0) d = -d; if (d > m) m = d; if (a < 0) a = -a; if (a > M) M = a
                e = t[j] + t[n - j]; if (e < 0) e = -e; if (e > te) te = e }
            if (nonnum == 0 && n > 8 && M > 0) printf "%.6g %.3g\n", m / M, te }'
}
passage() { # SPEED_KMH WINDOW_S SOIL-ARGS...
    local s=$1 w=$2
    shift 2
    pvkernel speed=${s}km/h window=$w nq=128 hydraulic=permeable $K "$@" | pvcouple $C delta_e=0 |
        pvload train=single | pvifft components=uz,vz warn=n
}
passage 70 3 soil=paper-elastic delta=0 > el.pv
read -r a te < <(asym el.pv uz)
check elastic-symmetric-time-axis lt "$te" 1e-12
check elastic-symmetric-uz lt "$a" 1e-10
read -r a te < <(asym el.pv vz)
check elastic-antisymmetric-vz lt "$a" 1e-10
passage 5 43.2 soil=paper delta=0 > slow.pv
passage 70 3 soil=paper delta=0 > fast.pv
read -r as _ < <(asym slow.pv uz)
read -r af _ < <(asym fast.pv uz)
check biot-quasi-static-symmetric lt "$as" 0.01               # measured 0.6%
check biot-asymmetry-grows-with-speed lt "$as" "$(calc 'a / 2' a="$af")" # 2.4% at 70 km/h

# ---- A hydraulic case the recipe asks for but the stream lacks: pvload stops
# with one line naming the stream and the cases it has, nothing reaches the
# file, and the recipe pattern (write to .tmp, rename when complete) leaves
# no target behind.
pvkernel speed=70km/h window=3 nq=32 hydraulic=permeable $K | pvcouple $C |
    pvload train=single hydraulic=impermeable 2> err1.txt | pvifft components=vz 2> err2.txt |
    pvstat measure=peak format=text 2> err3.txt > target.txt.tmp && mv target.txt.tmp target.txt
st=("${PIPESTATUS[@]}")
check missing-case-pipeline-fails test "${st[2]}" -eq 2
check missing-case-message has err1.txt "pvload: <stdin> frame 0 has no hydraulic case 'impermeable' (it has: permeable)"
check missing-case-one-line test "$(wc -l < err1.txt)" -eq 1
check missing-case-downstream-empty has err2.txt "no frames"
check missing-case-nothing-written test ! -s target.txt.tmp
check missing-case-no-target test ! -e target.txt
