#!/usr/bin/env bash
# Hardening, round three (issue 21), the text side: every number of every
# text format goes through one decimal reader (lib/base/units.c), and site
# files are checked against the same range table as the command line
# (lib/ground/soilparams.c). Each check is of a class, on every tool or
# format it reaches; the tools before this round fail them.
suite=hardening_text
. "$(dirname "$0")/lib.sh"

# ---- 1. Numbers are plain decimals: no hex float, inf, nan(...), trailing junk.
# Train files: a bare load with 'units kN' was strtod's (0x98 read as 152 kN).
for v in 0x98 0x1p4 inf -inf 'nan(1)' 1e5x 1.5.2 +0x1; do
    printf 'units kN\n0 150\n2.5 %s\n' "$v" > t.train
    refuse "train-load-$v" 2 "t.train:3: bad axle load" pvload train=t.train print=y
done
printf '0 150kN\n0x2 150kN\n' > p.train
refuse train-position-hex 2 "p.train:2: bad axle position" pvload train=p.train print=y
printf 'units kN\n0 150\n2.5 1.5e2\n' > ok.train
run pvload train=ok.train print=y
expect train-decimal-exponent 0
check train-decimal-read has "$T/out" "total 300 kN"
# Frame metadata set by hand (pvcat set=) is read by the same reader: numbers, lists, coordinates.
pvkernel speed=70km/h modes=2 nq=8 accuracy=1 z=1 > k.pv
for v in 0x1p4 ' 19' 19x inf; do
    pvcat "set=load.speed=$v" k.pv > v.pv
    STREAMING=1 refuse "meta-speed-'$v'" 3 "load.speed" pvcouple v.pv
done
pvcat set=receivers.y=0x0 k.pv > ry.pv
STREAMING=1 refuse meta-list-hex 3 "receivers.y=0x0" pvcouple ry.pv
pvgen n1=2 | pvcat set=coords1=0x1,2 > cx.pv
refuse meta-coords-hex 3 "coords1 is not a list" pvdump cx.pv
# Site files, timetables, band files, par= and the command line: the same refusals.
for v in 0x10MPa inf 'nan(1)' 5MPax 1.5.2; do
    printf 'halfspace mu=%s\n' "$v" > s.site
    refuse "site-mu-$v" 2 "s.site:1" pvdisp soil=s.site
done
printf 'speed=0x10\n' > a.par
refuse par-hex 2 "speed=0x10" pvkernel par=a.par
refuse cli-hex-float 2 "not a decimal number" pvkernel speed=0x1p4
refuse cli-int-hex 2 "nq=0x10: not an integer" pvkernel nq=0x10

# ---- 2. One range table for the soil: the command line, site files, presets and streams.
# Each key just beyond its range: pvkernel's command line and a site file (through
# pvkernel and pvdisp) refuse it with the same range text, the file's refusal naming
# FILE:LINE and the key; a value inside is taken by all three.
for kv in mu=1e300:1e13 rho=1e300:1e5 b=1e30:1e20 biotM=1e300:1e13 m1=1e300:1e6 rho_f=1e6:1e5 \
          alpha=1.5:1 delta=0.6:0.4999 nu=0.49995:0.4999 mu=1e-4:1e13; do
    v=${kv%%:*} max=${kv#*:}; key=${v%%=*}
    refuse "cli-$v" 2 "$v" pvkernel nq=8 "$v"
    bound=$(sed -n 's/.*is outside the range \(\[[^]]*\]\).*/\1/p' "$T/err")
    printf '# a site\nlayer thickness=1 soil=paper %s\nhalfspace\n' "$v" > r.site
    refuse "site-kernel-$v" 2 "r.site:2: $v" pvkernel soil=r.site nq=8
    check "site-same-range-$v" has "$T/err" "is outside the range $bound"
    refuse "site-disp-$v" 2 "r.site:2: $v" pvdisp soil=r.site nf=2
done
printf 'layer thickness=1 soil=paper mu=1e13 rho=1e5 b=1e20 biotM=1e13 m1=1e6 alpha=1 delta=0.4999\nhalfspace\n' > edge.site
run pvdisp soil=edge.site nf=2 nk=200
expect site-range-edges-taken 0
# A stream's case is a soil too: set by hand beyond the table, the next tool refuses it.
pvcat set=soil.mu=1e300 k.pv > mu.pv
STREAMING=1 refuse stream-soil-mu 2 "mu=1e+300 Pa is outside the range" pvcouple mu.pv

# ---- 3. DIN 4150-2's cycles follow the passage, not the record. The same
# ICE 3 passage (70 km/h, 2.8 s of KB_F above 0.1) in records of 20, 30, 31,
# 64 and 100 s (pvkernel window=): one cycle, and KB_FT2, KB_FTm and a
# timetable's KB_FTr the same to 1e-4 (the records differ in their q grids
# only). Placing cycles where the sum is largest split it at 31 s (KB_FT2
# 1685 -> 3371) and spread KB_FTm over the record's cycles (7.50 -> 5.30).
for w in 20 30 31 64 100; do
    pvkernel speed=70km/h modes=4 window=$w tol=1e-2 y=0 2>/dev/null | pvcouple | pvload train=ice3 |
        pvifft components=vz 2>/dev/null > h$w.pv
    pvstat measure=passage format=text h$w.pv > p$w.txt
    printf 'passage train=ice3 speed=70km/h day=40 night=4 history=h%s.pv\n' "$w" > tt$w.txt
    pvassess timetable=tt$w.txt receiver=y0:z0 > a$w.txt
done
sel='$1 == "vz" && $2 == "y0:z0" && $5 == "permeable"'
ft2=$(field p30.txt "$sel" 8) ftm=$(field p30.txt "$sel" 10)
ftr=$(field a30.txt '$1 == "KB_FTr" && $2 == "day"' 5)
for w in 20 31 64 100; do
    check "takt-one-cycle-${w}s" [ "$(field p$w.txt "$sel" 9)" = 1 ]
    check "takt-kbft2-${w}s" near "$(field p$w.txt "$sel" 8)" "$ft2" "$(calc 'x * 1e-4' x="$ft2")"
    check "takt-kbftm-${w}s" near "$(field p$w.txt "$sel" 10)" "$ftm" "$(calc 'x * 1e-4' x="$ftm")"
    check "takt-kbftr-${w}s" near "$(field a$w.txt '$1 == "KB_FTr" && $2 == "day"' 5)" "$ftr" "$(calc 'x * 1e-3' x="$ftr")"
done
# a passage longer than a cycle: three ICE 3 sets coupled, 600 m at 70 km/h, about
# 31 s above 0.1, two cycles in every record that holds it
{ echo "name three ice3"; echo "units kN"; pvload train=ice3 print=y | awk '!/^#/ && NF == 2 && $1 ~ /^[0-9.]+$/ { p[n] = $1; l[n++] = $2 }
    END { for (k = 0; k < 3; k++) for (i = 0; i < n; i++) printf "%.4f %s\n", p[i] + (p[n - 1] + 7) * k, l[i] }'; } > ten.train
for w in 64 100; do
    pvkernel speed=70km/h modes=4 window=$w tol=1e-2 y=0 2>/dev/null | pvcouple | pvload train=ten.train |
        pvifft components=vz 2>/dev/null | pvstat measure=passage format=text > q$w.txt
done
c64=$(field q64.txt "$sel" 9) c100=$(field q100.txt "$sel" 9)
check takt-long-train-cycles sh -c '[ "$1" -ge 2 ] && [ "$1" = "$2" ]' _ "$c64" "$c100"
check takt-long-train-kbft2 near "$(field q100.txt "$sel" 8)" "$(field q64.txt "$sel" 8)" "$(calc 'x * 1e-3' x="$(field q64.txt "$sel" 8)")"

# ---- 4. pvdisp names the fundamental mode by counting, not by scanning. An
# undamped soft clay under a stiffer crust (the ledsgard profile, delta = 0):
# the fundamental mode, trapped in the buried 41 m/s clay above ~20 Hz, is
# mode 1 at every frequency (no nan), falls towards the clay's S speed, and
# stays below modes 2 and 3; the estimate is its first dip (46.6 m/s near
# 6.7 Hz), not the slowest value of a mislabelled branch (41.58 at 44 Hz).
awk 'BEGIN { split("1.1 3.0 4.5 6.0", h, " "); split("72 41 65 87 100", vs, " "); split("500 500 1500 1500 1500", vp, " ")
  split("1500 1260 1475 1475 1475", r, " ")
  for (i = 1; i <= 5; i++) { nu = (vp[i]^2 - 2 * vs[i]^2) / (2 * (vp[i]^2 - vs[i]^2)); mu = r[i] * vs[i]^2
    printf "%s soil=paper-elastic mu=%.10g nu=%.15g rho=%s delta=0\n", i < 5 ? "layer thickness=" h[i] : "halfspace", mu, nu, r[i] } }' > clay.site
run pvdisp soil=clay.site
expect disp-undamped-runs 0
cp "$T/out" clay.txt
awk "$AWK_NUM"'!/^#/ { n++; c1 = num($2); if ((isnum($4) && !(c1 < $4 + 0)) || (isnum($6) && !($4 + 0 < $6 + 0))) bad++
        if ($1 >= 20 && prev && c1 > prev) up++; if ($1 >= 20) prev = c1; last = c1 }
    END { exit !(n == 60 && nonnum == 0 && !bad && !up && last > 41 && last < 41.5) }' clay.txt &&
    pass disp-fundamental-followed || fail disp-fundamental-followed "$(awk '!/^#/ && $1 % 10 == 4' clay.txt)"
crit=$(sed -n 's/^# critical speed estimate: \([0-9.e+-]*\) m\/s.*at \([0-9.]*\) Hz.*/\1 \2/p' clay.txt)
check disp-first-dip between "${crit% *}" 46.6 46.7
check disp-first-dip-frequency between "${crit#* }" 6 7.5
check disp-says-counted has clay.txt "# modes: counted"
# mode 1 at 44 Hz is the count's root: the compliance of the undamped site peaks there
c44=$(field clay.txt '$1 == 44' 2)
check disp-mode1-44hz between "$c44" 41.5 41.65
# damped, the scan misses modes the count has: nan, and said on stderr and in the header
run pvdisp soil=ledsgard
expect disp-damped-runs 0
check disp-unfollowed-warned has "$T/err" "not followed"
check disp-unfollowed-in-header has "$T/out" "# not followed:"
# a saturated site has no count: said so, its peaks from the slowest as before
run pvdisp soil=paper nf=3
check disp-saturated-not-counted has "$T/out" "not counted: the half-space is saturated"

# ---- 5. Integers typed by hand (select= indices): [+-]digits, nothing around (strtol took ' 1').
pvgen n1=4 n2=3 labels2=ux,uy,uz label2=component dtype=c128 > c3.pv
refuse select-index-blank 2 "no ' 1' on axis 2" pvdump 'select=component: 1' c3.pv
refuse select-axis-blank 3 "no axis ' 2'" pvdump 'select= 2:1' c3.pv
run pvdump select=component:1 c3.pv
expect select-index-plain 0
