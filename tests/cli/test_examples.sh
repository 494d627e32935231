#!/usr/bin/env bash
# The worked studies of examples/ run at low resolution (QUICK=1), each into
# its own temporary OUT directory with the tools under test (PV_BIN), so that
# the examples cannot rot: every study must finish, make its picture, and give
# its key number within a band around the value measured at that resolution
# (examples/<study>/README.md quotes them). The bands are wide enough for
# round-off and narrow enough to catch a wrong sign, a lost factor or a
# broken recipe.
suite=examples
. "$(dirname "$0")/lib.sh"
set -o pipefail
bin=${PV_BIN:-$(dirname "$(command -v pvkernel)")}

STUDIES="fig5 speed-sweep harmonic-doppler pore-pressure-depth custom-train custom-soil layered-site ledsgard assessment roughness building uncertainty measured"

# run_study NAME: runs examples/NAME with QUICK=1 into $T/NAME, its output in
# $T/NAME.log, make's status in $T/NAME.rc
run_study() {
    env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -s -C "$top/examples/$1" QUICK=1 OUT="$T/$1" BIN="$bin" > "$T/$1.log" 2>&1
    echo $? > "$T/$1.rc"
}
# two studies at a time: pvcouple, most of the time, runs on one core
t0=$SECONDS
for s in $STUDIES; do
    [ "$(jobs -rp | wc -l)" -lt 2 ] || wait -n
    run_study "$s" &
done
wait
echo "# test_examples: the quick studies took $((SECONDS - t0)) s" >&2

# study NAME: the study finished (make's status 0)
study() {
    local st
    st=$(cat "$T/$1.rc" 2>/dev/null)
    if [ "$st" = 0 ]; then
        pass "$1/runs"
    else
        fail "$1/runs" "make QUICK=1 exited ${st:-?}: $(tail -n 5 "$T/$1.log" | tr '\n' ' ' | head -c 400)"
    fi
}
# png FILE: a PNG image that is not empty
png() { [ -s "$1" ] && [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }

# ---- fig5: the paper's Figure 5 case, 250 km/h (quick: 132.6 / 132.0 mm/s;
# full: 135.0 / 134.3 mm/s, the paper's 135 mm/s)
study fig5
d=$T/fig5
check fig5/picture png "$d/fig5.png"
vp=$(field "$d/peaks.txt" '$1 == "vz" && $2 == "y0:z0" && $5 == "permeable"' 7)
vi=$(field "$d/peaks.txt" '$1 == "vz" && $2 == "y0:z0" && $5 == "impermeable"' 7)
check fig5/peak-velocity-permeable between "$vp" 0.125 0.140
# the cases within 3 % (the paper: the permeable twice the impermeable)
check fig5/impermeable-over-permeable between "$(calc 'i / p' i="$vi" p="$vp")" 0.97 1.03
check fig5/spectral-peaks-numeric numeric "$d/spectral-peaks.txt" 5
# the largest spectral peak (8.25 Hz), near 3 V / 24.775 m, the car length's third harmonic
fpk=$(awk '!/^#/ && NF { if ($2 > m) { m = $2; f = $1 } } END { print f }' "$d/spectral-peaks.txt")
check fig5/largest-spectral-peak between "$fpk" 7.9 8.6

# ---- speed-sweep: the critical speed (quick: 170, 200, 240 km/h; the
# largest displacement at 208 km/h after the parabola; full: 200.1 km/h)
study speed-sweep
d=$T/speed-sweep
check speed-sweep/picture png "$d/sweep.png"
check speed-sweep/shear-speed near "$(field "$d/waves.txt" '$1 == "Vs"' 2)" 57.4801 1e-3
check speed-sweep/rayleigh-speed near "$(field "$d/waves.txt" '$1 == "cR_undrained"' 2)" 54.907 1e-3
check speed-sweep/three-speeds numeric "$d/sweep-uz.txt" 3
vc=$(field "$d/crit.txt" '$1 == "uz" && $2 == "permeable" && $3 == "largest"' 5)
check speed-sweep/critical-speed between "$vc" 190 215
check speed-sweep/critical-speed-inside test "$(row "$d/crit.txt" '$1 == "uz" && $2 == "permeable" && $3 == "largest"' | awk '{ print $NF }')" = inside
u200=$(field "$d/sweep-uz.txt" '$1 > 55.5 && $1 < 55.6' 2)
check speed-sweep/largest-at-200 gt "$u200" "$(field "$d/sweep-uz.txt" '$1 > 47.2 && $1 < 47.3' 2)" \
    "$(field "$d/sweep-uz.txt" '$1 > 66.6 && $1 < 66.7' 2)"
check speed-sweep/displacement-at-200 between "$u200" 8.2e-3 8.9e-3 # 8.54 mm (full: 8.53 mm)

# ---- harmonic-doppler: f0 = 20 Hz at 70 km/h, one 152 kN axle (quick:
# 99.3 % of the energy in the band 14.77-30.97 Hz, the spectral peak at
# 16.5 Hz, 25.1 Hz heard ahead and 16.4 Hz behind)
study harmonic-doppler
d=$T/harmonic-doppler
check harmonic-doppler/picture png "$d/doppler.png"
b() { field "$d/band.txt" '$1 == "permeable"' "$1"; }
check harmonic-doppler/band-low near "$(b 5)" 14.769 0.01
check harmonic-doppler/band-high near "$(b 6)" 30.966 0.01
check harmonic-doppler/energy-in-band between "$(b 7)" 0.95 1
check harmonic-doppler/peak-in-band between "$(b 8)" "$(b 5)" "$(b 6)"
check harmonic-doppler/higher-ahead between "$(b 9)" 21 31
check harmonic-doppler/lower-behind between "$(b 10)" 14.7 19

# ---- pore-pressure-depth: 70 km/h (quick: permeable 1.41 kPa at 2 m,
# impermeable 3.90 kPa at the surface; full: 1.47 kPa at 1.5 m, 4.28 kPa)
study pore-pressure-depth
d=$T/pore-pressure-depth
check pore-pressure-depth/picture png "$d/depth.png"
check pore-pressure-depth/depth-table numeric <(grep -v '^#' "$d/depth.txt") 9
pm=$(field "$d/maxima.txt" '$1 == "permeable"' 2)
im=$(field "$d/maxima.txt" '$1 == "impermeable"' 2)
check pore-pressure-depth/permeable-maximum between "$pm" 1300 1550
check pore-pressure-depth/permeable-maximum-below-surface between "$(field "$d/maxima.txt" '$1 == "permeable"' 3)" 0.9 3.1
check pore-pressure-depth/drained-surface lt "$(field "$d/maxima.txt" '$1 == "permeable"' 4)" "$(calc '1e-9 * m' m="$pm")"
check pore-pressure-depth/impermeable-maximum-at-surface near "$(field "$d/maxima.txt" '$1 == "impermeable"' 3)" 0 0
check pore-pressure-depth/impermeable-over-permeable between "$(calc 'i / p' i="$im" p="$pm")" 2.5 3.1

# ---- custom-train: the freight train of freight.train against paper5 at
# 100 km/h (quick: 57.37 against 35.20 mm/s under the track, ratio 1.63)
study custom-train
d=$T/custom-train
check custom-train/picture png "$d/trains.png"
check custom-train/train-file-read has "$d/train.txt" "# 20 axles, 76.7 m first to last, total 4400 kN"
ct() { field "$d/compare.txt" "\$1 == \"$1\"" "$2"; }
check custom-train/peak-velocity between "$(ct train 6)" 54 61
check custom-train/ratio-under-track between "$(calc 'a / b' a="$(ct train 6)" b="$(ct ref 6)")" 1.5 1.75
check custom-train/ratio-beside between "$(calc 'a / b' a="$(ct train 7)" b="$(ct ref 7)")" 1.7 2.1

# ---- custom-soil: soil.par (mu = 20 MPa, rho = 1950 kg/m^3, b = 1e9) against
# the paper's soil at 250 km/h (quick: 44.7 against 132.6 mm/s)
study custom-soil
d=$T/custom-soil
check custom-soil/picture png "$d/soils.png"
check custom-soil/shear-speed near "$(field "$d/waves-custom.txt" '$1 == "Vs"' 2)" 101.274 1e-3
cs() { field "$d/compare.txt" "\$1 == \"$1\"" "$2"; }
check custom-soil/subsonic lt "$(cs custom 4)" 0.8
check custom-soil/supersonic-reference gt "$(cs ref 4)" 1.2
check custom-soil/velocity-ratio between "$(calc 'a / b' a="$(cs custom 5)" b="$(cs ref 5)")" 0.28 0.4
# the less permeable soil: its surface acts as sealed (the cases within 10 %);
# the paper's soil: the sealed surface doubles the pore pressure at 1 m
check custom-soil/low-permeability-cases-alike between "$(calc 'a / b' a="$(cs custom 7)" b="$(cs custom 8)")" 0.9 1.1
check custom-soil/reference-sealed-doubles between "$(calc 'b / a' a="$(cs ref 7)" b="$(cs ref 8)")" 1.7 2.3

# ---- the studies' README.md files, the docs/ pages they name, and their links
for s in $STUDIES; do
    check "$s/readme" test -s "$top/examples/$s/README.md"
done
n=$(ls -d "$top"/examples/*/Makefile | wc -l)
check every-study-tested test "$n" -eq "$(echo $STUDIES | wc -w)"
(cd "$top" && grep -IonE 'docs/[A-Za-z0-9_./-]+' -r examples --include='*.md' --include='*.par' \
    --include='*.train' --include='Makefile' --include='*.mk' --include='*.gp' --include='*.awk') |
    awk '{ i = index($0, "docs/"); p = substr($0, i); sub(/[.]+$/, "", p); print substr($0, 1, i - 2) "\t" p }' > docrefs.txt
m=$(while IFS=$'\t' read -r w p; do [ -e "$top/$p" ] || printf ' %s (named in %s)' "$p" "$w"; done < docrefs.txt)
[ "$(wc -l < docrefs.txt)" -gt 10 ] && [ -z "$m" ] && pass docs-paths-exist || fail docs-paths-exist "missing:$m"
# relative links between the README files: [text](dir/README.md)
(cd "$top/examples" && grep -onE '\]\([^):#]+\.md' README.md */README.md) | sed -E 's/:[0-9]+:\]\(/\t/' > links.txt
m=$(while IFS=$'\t' read -r w p; do [ -e "$top/examples/$(dirname "$w")/$p" ] || printf ' %s (in %s)' "$p" "$w"; done < links.txt)
[ -s links.txt ] && [ -z "$m" ] && pass readme-links-exist || fail readme-links-exist "missing:$m"

# ---- layered-site: the mezher2016 site (quick: 250, 350, 450 km/h at
# tol=2e-2; the estimate 250.3 km/h, the largest |u_z| 3.98 mm at 350 km/h;
# full: 4.05 mm at 325 km/h)
study layered-site
d=$T/layered-site
check layered-site/picture png "$d/layered.png"
check layered-site/estimate between "$(field "$d/crit.txt" '$1 == "pvdisp-estimate"' 2)" 245 255
check layered-site/estimate-with-embankment between "$(field "$d/crit.txt" '$1 == "pvdisp-estimate-embankment"' 2)" 280 300
check layered-site/largest-uz-speed between "$(field "$d/crit.txt" '$1 == "largest-uz"' 2)" 340 360
check layered-site/largest-uz between "$(field "$d/crit.txt" '$1 == "largest-uz"' 3)" 0.0037 0.0043
check layered-site/three-speeds numeric "$d/sweep-uz.txt" 3

# ---- ledsgard: the X2000 on the reconstructed soft-clay site (quick: 70,
# 170, 250 km/h at tol=2e-2: estimate 168 km/h, 194 with the embankment
# layer; the rail's |u_z| 4.9, 6.2, 8.0 mm)
study ledsgard
d=$T/ledsgard
check ledsgard/picture png "$d/layered.png"
check ledsgard/estimate between "$(field "$d/crit.txt" '$1 == "pvdisp-estimate"' 2)" 160 175
check ledsgard/estimate-with-embankment between "$(field "$d/crit.txt" '$1 == "pvdisp-estimate-embankment"' 2)" 185 200
r170=$(field "$d/ledsgard.txt" '$1 == 170' 3) r250=$(field "$d/ledsgard.txt" '$1 == 250' 3)
check ledsgard/displacement-grows-with-speed sh -c "[ -n '$r250' ] && awk -v a='$r170' -v b='$r250' 'BEGIN { exit !(a > 1.1 && b > a) }'"

# ---- assessment: three train types on the paper's soil and mezher2016
# (quick: KB_Fmax at 8 m 1.224 and 0.137, KB_FTr night 0.082 on the paper's
# soil, VDV day 0.0921; the DIN verdict at 8 m not met / met)
study assessment
d=$T/assessment
check assessment/picture png "$d/bands.png"
cellv() { awk -v l="$2" -v c="$3" 'index($0, l) == 1 { n = split($0, w, /   */); print w[n - 3 + c]; exit }' "$1"; }
check assessment/kb-paper-8m between "$(cellv "$d/report-paper.txt" "KB_Fmax day" 1)" 1.15 1.30
check assessment/kb-layered-8m between "$(cellv "$d/report-mezher2016.txt" "KB_Fmax day" 1)" 0.125 0.15
check assessment/kbftr-paper-8m between "$(cellv "$d/report-paper.txt" "KB_FTr night" 1)" 0.075 0.09
check assessment/vdv-paper-8m between "$(cellv "$d/report-paper.txt" "VDV day" 1)" 0.085 0.10
check assessment/din-verdicts sh -c "grep -q '^verdict day .*NOT MET  *met  *met\$' '$d/report-paper.txt' && ! grep -A30 'DIN 4150-2' '$d/report-mezher2016.txt' | grep -m2 '^verdict' | grep -q 'NOT'"
check assessment/frames sh -c "pvinfo '$d/assessment-paper.pv' | grep -q 'names=DIN_KB_Fmax_day'"

# ---- measured: a MiniSEED record (the crust site's passage as a logger
# writes it) imported beside the paper soil's prediction (quick: KB_Fmax
# 0.2200 measured, 0.2302 predicted; 4 Hz band -1.80 dB, 8 Hz -5.62 dB)
study measured
d=$T/measured
check measured/picture png "$d/measured.png"
km=$(field "$d/passage-measured.txt" '$2 == "y16:z0"' 7)
kp=$(field "$d/passage-predicted.txt" '$2 == "y16:z0"' 7)
check measured/kbfmax-measured between "$km" 0.20 0.24
check measured/measured-over-predicted between "$(calc 'a / b' a="$km" b="$kp")" 0.93 0.98
check measured/difference-4Hz between "$(field "$d/difference.txt" '$1 == 4' 4)" -2.5 -1.2
check measured/difference-8Hz between "$(field "$d/difference.txt" '$1 == 8' 4)" -7 -4.5
check measured/imported-from-mseed sh -c "pvinfo '$d/measured.pv' | grep -q 'record.format=mseed STEIM 2'"
check measured/report-both-rows sh -c "grep -q '^#   measured  *ice3' '$d/report.txt' && grep -q '^#   predicted  *ice3' '$d/report.txt'"

# ---- roughness: the ICE 3 on mezher2016 at 200 km/h, two load
# frequencies (quick, over 400 m of track: the 16 Hz band's dynamic level
# 97.8 dB re 1e-9 m/s at 8 m; 31.5 Hz falling 104.6 / 97.7 / 85.7 / 75.4 dB
# from 8 to 64 m)
study roughness
d=$T/roughness
check roughness/picture png "$d/roughness.png"
lv() { awk -v f="$2" -v c="$3" '!/^#/ && $2 == f { print $c }' "$d/levels-mezher2016-200.txt"; }
check roughness/dynamic-16Hz-8m between "$(lv "$d" 16 3)" 95 100.5
check roughness/dynamic-over-static-16Hz-16m sh -c "awk -v a=$(lv "$d" 16 6) -v b=$(lv "$d" 16 7) 'BEGIN { exit !(a > b + 40) }'"
check roughness/decays-with-distance sh -c "awk -v a=$(lv "$d" 31.5 3) -v b=$(lv "$d" 31.5 6) -v c=$(lv "$d" 31.5 9) -v e=$(lv "$d" 31.5 12) 'BEGIN { exit !(a > b && b > c && c > e) }'"
# the sample histories' passage measures (4 realisations): KB_Fmax falls with distance
kb() { awk -v r="$2" '$1 == "vz" && $2 == r { s += $7; n++ } END { if (n == 4) printf "%.6g\n", s / n }' "$d/passage-mezher2016-200.txt"; }
check roughness/passage-kbf-8m between "$(kb "$d" y8:z0)" 0.3 1.5
k8=$(kb "$d" y8:z0) k16=$(kb "$d" y16:z0) k64=$(kb "$d" y64:z0)
check roughness/passage-kbf-decays sh -c "[ -n '$k64' ] && awk -v a='$k8' -v b='$k16' -v c='$k64' 'BEGIN { exit !(a > b && b > c && c > 0) }'"

# ---- building: a house and a five-storey building at 16 m (quick: KB_Fmax
# night 0.230 in the free field on the paper's soil, DIN not met; 0.172 on
# the house's foundation, 0.138 on its first floor, met; FTA's fta-masonry
# floor exactly half the free field's; the house's floor +11.6 dB in its
# 20 Hz band without the passage average, its foundation -0.2 dB at 4 Hz)
study building
d=$T/building
check building/picture png "$d/building.png"
sv() { awk -v w="$2" -v c="$3" '$1 == w { print $c; exit }' "$d/summary-$1.txt"; }
check building/free-kb-paper between "$(sv paper free 2)" 0.21 0.25
check building/house-below-free sh -c "awk -v f=$(sv paper free 2) -v a=$(sv paper house-foundation 2) -v b=$(sv paper house-floor 2) 'BEGIN { exit !(b < a && a < f && b > 0) }'"
check building/fta-floor-half near "$(calc 'b / a' a="$(sv paper free 2)" b="$(sv paper house-fta-floor 2)")" 0.5 0.01
check building/din-verdicts sh -c "[ '$(sv paper free 3)' = NOT-MET ] && [ '$(sv paper house-foundation 3)' = met ]"
bv() { awk -v f="$2" -v c="$3" '!/^#/ && $2 == f { print $c }' "$d/bands-$1.txt"; }
check building/floor-resonance-band between "$(bv paper-house 20 6)" 8 15
check building/foundation-low-frequency near "$(bv paper-house 4 5)" 0 1
check building/layered-site-runs between "$(sv mezher2016 free 2)" 0.005 0.05
# ---- uncertainty: the Monte Carlo of a layered site (quick: 16 samples;
# VdB at 16 m p95 73.4 [65.0, 76.5], KB_Fmax p95 0.042)
study uncertainty
d=$T/uncertainty/study
check uncertainty/picture png "$T/uncertainty/uncertainty.png"
check uncertainty/convergence-picture png "$d/plot-VdB.png"
st() { awk -F, -v m="$1" -v col="$2" 'NR == 1 { for (j = 1; j <= NF; j++) c[$j] = j; next } $1 == m { print $c[col] }' "$d/stats.csv"; }
check uncertainty/samples test "$(st VdB n)" = 16 -a "$(wc -l < "$d/table.csv")" = 17
check uncertainty/vdb-p95 between "$(st VdB p95)" 65 80
check uncertainty/kbf-p95 between "$(st KB_Fmax p95)" 0.02 0.07
check uncertainty/p95-inside-its-interval sh -c "awk -v l=$(st VdB p95_lo) -v p=$(st VdB p95) -v h=$(st VdB p95_hi) 'BEGIN { exit !(l <= p && p <= h && l < h) }'"
check uncertainty/convergence-rows test "$(grep -c '^VdB,' "$d/convergence.csv")" = 2
