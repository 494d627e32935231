#!/usr/bin/env bash
# Layered sites through pvkernel and the chain: soil= takes a site preset or
# a site file; the paper's soil as a site, or split into identical layers,
# is the homogeneous soil; a dry crust has no pore pressure; every misuse of
# a site file is a one-line FILE:LINE error.
suite=sites
. "$(dirname "$0")/lib.sh"

small="speed=100km/h modes=4 nq=16 accuracy=1 y=0,6 z=0.5,2.5 tol=1e-2"
pvkernel $small hydraulic=permeable,impermeable > hom.pv
pvkernel $small hydraulic=permeable,impermeable soil=site-paper > site0.pv
cat > split.site <<'SITE'
# the paper's soil cut into three layers of itself
layer thickness=0.8 soil=paper
layer thickness=1.2m soil=paper   # a comment after a line
layer thickness=2 soil=paper
halfspace soil=paper
SITE
pvkernel $small hydraulic=permeable,impermeable soil=split.site > split.pv
for f in site0 split; do
    for h in permeable impermeable; do
        d=$(sel_maxrel hom.pv "hydraulic:$h" $f.pv "hydraulic:$h")
        lt "$d" 1e-10 && pass "$f-is-the-half-space/$h" || fail "$f-is-the-half-space/$h" "$d"
    done
done
check site-in-metadata sh -c 'pvinfo split.pv | grep -q "site.layers=3" && pvinfo split.pv | grep -q "site.thickness=0.8[0-9]*,1.2[0-9]*,2$"'

# a dry crust over the paper soil: no pore pressure in the crust, some below the water table
pvkernel $small soil=crust hydraulic=permeable | pvcouple embankment=paper-stiff | pvload train=paper5 |
    pvifft components=vz,pf warn=n | pvstat measure=summary format=text > crust.txt
awk '$1 == "pf" && $2 == "y0:z0.5" { a = $7 } $1 == "pf" && $2 == "y0:z2.5" { b = $7 } $1 == "vz" && $2 == "y0:z0" { v = $7 }
    END { exit !(a == 0 && b > 100 && v > 0) }' crust.txt && pass crust-chain || fail crust-chain "$(cat crust.txt)"

# Young's modulus: E=15MPa nu=0.25 is mu=6MPa exactly (15e6 / 2.5), so the stream is the same, bit for bit
pvkernel $small E=15MPa nu=0.25 > byE.pv
pvkernel $small mu=6MPa nu=0.25 > bymu.pv
check E-is-its-mu sh -c "'$top/tests/samestream.sh' byE.pv bymu.pv > /dev/null"
printf 'layer thickness=2 E=15MPa nu=0.25\nhalfspace nu=0.25 E=30MPa\n' > E.site # the same name: the case names it
pvkernel $small soil=E.site > siteE.pv
printf 'layer thickness=2 mu=6MPa nu=0.25\nhalfspace mu=12MPa nu=0.25\n' > E.site
pvkernel $small soil=E.site > sitemu.pv
check E-in-a-site-is-its-mu sh -c "'$top/tests/samestream.sh' siteE.pv sitemu.pv > /dev/null"
refuse E-with-mu 2 "pvkernel: E= and mu= together" pvkernel E=15MPa mu=6MPa nq=4
refuse E-range 2 "E=1e14" pvkernel E=1e14 nq=4
refuse E-nu-mu-range 2 "gives mu=" pvkernel E=2e13 nu=-0.99 nq=4
refuse E-on-a-site 2 "E= changes a homogeneous soil" pvkernel soil=crust E=15MPa nq=4
printf 'halfspace E=15MPa mu=6MPa\n' > em.site
refuse site-E-with-mu 2 "em.site:1: E= and mu= together" pvkernel soil=em.site nq=4
refuse site-missing-file 2 "unknown soil preset" pvkernel soil=nosuch nq=4
refuse site-with-soil-keys 2 "layered site" pvkernel soil=crust mu=3MPa nq=4
refuse site-dry-top-leaky 2 "top layer is dry" pvkernel soil=crust hydraulic=leaky chi=1e-7 nq=4
refuse site-dry-top-mixed 2 "top layer is dry" pvkernel soil=crust hydraulic=mixed nq=4
bad() { printf '%b' "$2" > "$1.site"; }
bad nothick 'layer soil=paper\nhalfspace\n'
refuse site-needs-thickness 2 "nothick.site:1: a layer needs thickness=" pvkernel soil=nothick.site nq=4
bad nohalf 'layer thickness=1\n'
refuse site-needs-halfspace 2 "no 'halfspace' line" pvkernel soil=nohalf.site nq=4
bad badkey '\n# ok\nlayer thickness=1 colour=red\nhalfspace\n'
refuse site-unknown-key 2 "badkey.site:3: unknown key 'colour'" pvkernel soil=badkey.site nq=4
bad badnum 'layer thickness=1 mu=lots\nhalfspace\n'
refuse site-bad-number 2 "badnum.site:1:" pvkernel soil=badnum.site nq=4
bad zero 'layer thickness=0\nhalfspace\n'
refuse site-zero-thickness 2 "zero.site:1: a layer needs thickness=" pvkernel soil=zero.site nq=4
bad after 'halfspace\nlayer thickness=1\n'
refuse site-after-halfspace 2 "after.site:2: nothing may follow the half-space" pvkernel soil=after.site nq=4
bad order 'layer thickness=1 mu=3MPa soil=paper\nhalfspace\n'
refuse site-soil-first 2 "order.site:1: soil= comes before" pvkernel soil=order.site nq=4
bad badsoil 'halfspace nu=0.7\n'
refuse site-bad-soil 2 "badsoil.site:1: nu=0.7" pvkernel soil=badsoil.site nq=4
bad badline 'ground thickness=1\n'
refuse site-bad-line 2 "badline.site:1: 'ground'" pvkernel soil=badline.site nq=4
{ for i in $(seq 13); do echo "layer thickness=1"; done; echo halfspace; } > many.site
refuse site-too-many-layers 2 "many.site:13: more than 12 layers" pvkernel soil=many.site nq=4

# the tabulated layered kernel (interp=, docs/THEORY.md): each receiver, near
# and far, as the exact kernel's to 1e-9 of its own largest value; recorded
tab="speed=100km/h modes=4 nq=16 accuracy=1 y=0,16,48 tol=1e-2 hydraulic=permeable soil=crust"
pvkernel $tab > tab1all.pv
pvkernel $tab interp=0 > tab0all.pv
for i in 0 1; do pvcat frames="$(seq -s, 1 2 31)" tab${i}all.pv > tab$i.pv; done # the receivers' frames
for r in y0:z0 y16:z0 y48:z0; do
    d=$(sel_maxrel tab0.pv "receiver:$r" tab1.pv "receiver:$r")
    lt "$d" 1e-10 && pass "table-is-exact/$r" || fail "table-is-exact/$r" "$d"
done
check table-recorded sh -c 'pvinfo tab1.pv | grep -q "kernel.interp=1e-12" && pvinfo tab0.pv | grep -q "kernel.interp=0$"'
check table-per-q-record sh -c 'pvinfo tab1all.pv | grep -q "kernel.table=[1-9][0-9]* intervals, [1-9][0-9]* exact evaluations" && ! pvinfo tab0all.pv | grep -q "kernel.table="'
refuse table-tolerance-range 2 "interp" pvkernel soil=crust interp=1e-3 nq=4

# the Ledsgard reconstruction (docs/SITES.md): four layers, the organic clay's
# mu = 1260 x 41^2, the estimate near the reported 45 m/s Rayleigh speed
pvkernel soil=ledsgard nq=4 modes=1 accuracy=1 hydraulic=permeable > led.pv
check ledsgard-preset sh -c 'pvinfo led.pv | grep -q "site.layers=4" && pvinfo led.pv | grep -q "site.2=elastic lambda=[0-9.e+]* mu=2118060 rho=1260"'
est=$(pvdisp soil=ledsgard fmin=1 fmax=20 nf=20 | sed -n 's/^# critical speed estimate: \([0-9.]*\) m\/s.*/\1/p')
check ledsgard-estimate between "$est" 44 50

# an undamped site at its own wave numbers (issue 21 item 6): a layer as fast
# as the half-space, where the kernel table's breakpoints fall on the layer's
# wave numbers exactly; the tools before the limit (medium.h) wrote NaN here
cat > undamped.site <<'SITE'
layer thickness=2 soil=paper-elastic mu=125MPa nu=0.3 rho=2000 delta=0
layer thickness=3 soil=paper-elastic mu=45MPa nu=0.3 rho=2000 delta=0
halfspace soil=paper-elastic mu=125MPa nu=0.3 rho=2000 delta=0
SITE
run pvkernel threads=1 soil=undamped.site speed=200km/h f0=5 tol=2e-2 y=0,10 q=-0.015454759709090469
expect undamped-own-wave-number 0
check undamped-own-wave-number-finite sh -c 'pvinfo "$1" | grep -q "1 of q.count 1, complete"' sh "$T/out"
