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
