#!/usr/bin/env bash
# Regenerates the hand-made seed corpora in tests/fuzz/corpus/<harness>/
# (run `make` first: the frame and meta seeds come from the tools in bin/).
# ok_* seeds must be accepted by their harness, bad_* refused; the replay
# test checks both in `make check`. Only the seeds written here are
# rewritten; inputs found by the fuzzer and kept as regression seeds
# (ok_fz_*, bad_fz_*) are left alone. What each harness's input looks like is
# described at the top of tests/fuzz/fuzz_<harness>.c.
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
c=$top/tests/fuzz/corpus
PATH=$top/bin:$PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$c"/{frame,args,train,meta,select,set,site,timetable,roughness,building,study}

# ---- frame: streams ----
f=$c/frame
pvgen n1=4 > "$f/ok_f64.pv"
pvgen n1=8 n2=2 labels2=ux,uz label2=component dtype=c128 compress=9 > "$f/ok_c128_deflate.pv"
pvgen n1=3 coords1=0.5,1,4 unit1=m label1=x nframes=3 kind=ground > "$f/ok_three_frames.pv"
pvgen n1=5 func=nan d1=0.25 unit1=s label1=t kind=history > "$f/ok_nan_inf.pv"
pvgen n1=2 | pvcat 'set=n1=3;note=payload and axes disagree' > "$f/ok_axes_mismatch.pv"
: > "$f/ok_empty.pv"
head -c 50 "$f/ok_f64.pv" > "$f/bad_truncated_meta.pv"
head -c 20 "$f/ok_f64.pv" > "$f/bad_truncated_header.pv"
size=$(wc -c < "$f/ok_c128_deflate.pv")
head -c $((size - 1)) "$f/ok_c128_deflate.pv" > "$f/bad_truncated_trailer.pv"
printf 'not a frame stream at all, just text\n' > "$f/bad_magic.pv"
# one flipped byte in the payload of the first frame: a CRC mismatch
cp "$f/ok_three_frames.pv" "$f/bad_flipped_byte.pv"
printf '\377' | dd of="$f/bad_flipped_byte.pv" bs=1 seek=150 conv=notrunc status=none
{ cat "$f/ok_f64.pv"; printf 'PVFRtrailing garbage after a good frame...'; } > "$f/bad_trailing.pv"

# ---- args: command-line words, one per line; NUL; the par= file ----
a=$c/args
: > "$a/ok_empty"
printf 'speed=250km/h\nz=-3.5 m\nfmax=1kHz\nomega=5Hz\nE=5MPa\nrho=2t/m^3\nforce=150kN\nT=500ms\nq=-0.1rad/m\nb=1e6 N s/m^4\nA=5cm^2\nI=2.5e4mm^4' > "$a/ok_units"
printf 'freqs=1,2.5,10Hz\ndepths=1:30:30\nys=-5,0,5km\nhydraulic=impermeable-dpdz\nverbose=yes\nn=16\nseed=-3\nverbose=FALSE' > "$a/ok_lists"
printf 'a.pv\ndir/x=y.pv\nname=two words\nlabel=' > "$a/ok_files"
printf 'n=3\npar=@\nratio=0.25\0# comment line\nspeed=70km/h z=2 label="a b"\nfreqs=5:80:16  # trailing\n\n' > "$a/ok_par"
printf 'par=@\0speed=1\r\nz=2\r\nname="it'"'"'s \\ $x"\r\n' > "$a/ok_par_crlf"
printf 'formt=csv' > "$a/bad_unknown_key"
printf 'speed=2000km/h' > "$a/bad_range"
printf 'speed=5MPa' > "$a/bad_unit_dimension"
printf 'z=nan' > "$a/bad_nan"
printf 'z=0x10' > "$a/bad_hex"
printf 'hydraulic=permeabel' > "$a/bad_choice"
printf 'verbose=maybe' > "$a/bad_bool"
printf 'ys=0:1:0' > "$a/bad_list_count"
printf 'freqs=1,,2' > "$a/bad_list_empty"
printf 'n=1.5' > "$a/bad_int"
printf 'a\nb\nc' > "$a/bad_too_many_files"
printf -- '-v' > "$a/bad_option"
printf 'par=@\0par=@\n' > "$a/bad_par_self"
printf 'par=@\0label="open\n' > "$a/bad_par_quote"
printf 'par=@\0n=1\0n=2\n' > "$a/bad_par_nul"
printf 'par=@\0x.pv\n' > "$a/bad_par_file_word"
printf 'par=@\0speed=1\nspeed=fast\n' > "$a/bad_par_value"
printf 'par=no-such-par-file' > "$a/bad_par_missing"
# numbers are plain decimals (pv_decimal_read): no hex float, inf, nan(...), trailing junk
printf 'z=0x1p4' > "$a/bad_hex_float"
printf 'z=inf' > "$a/bad_inf"
printf 'z=nan(1)' > "$a/bad_nan_payload"
printf 'z=1.5.2' > "$a/bad_trailing_junk"
printf 'ys=1,0x2' > "$a/bad_list_hex"
printf 'n=0x10' > "$a/bad_int_hex"

# ---- train: train files ----
t=$c/train
printf 'name test\nunits kN\n0 150\n2.5 150\n' > "$t/ok_simple"
printf '0 152kN\n2.5 152 kN\n19 150000N\n21.5 0.15MN\n' > "$t/ok_inline_units"
printf '# header\r\nname two  words here\r\n0 1MN # comment\r\n\t3.0\t1MN\r\n' > "$t/ok_comments_crlf"
printf '0 100kN' > "$t/ok_single"
printf 'units MN\n0 0.1\n+2.5e0 .1\n300cm 0.1\n' > "$t/ok_forms"
: > "$t/bad_empty"
printf '# nothing but a comment\nname x\n' > "$t/bad_no_axles"
printf '0 150\n' > "$t/bad_no_unit"
printf '1 150kN\n' > "$t/bad_first_not_zero"
printf '0 1kN\n0 1kN\n' > "$t/bad_duplicate"
printf '0 1kN\n5 1kN\n3 1kN\n' > "$t/bad_order"
printf '0 -1kN\n' > "$t/bad_negative_load"
printf 'units kN\n0 0\n' > "$t/bad_zero_load"
printf 'axles 3\n' > "$t/bad_keyword"
printf 'units lb\n0 1\n' > "$t/bad_units"
printf '0 1kN\n\0002 1kN\n' > "$t/bad_nul"
printf '0 1kN\n2MPa 1kN\n' > "$t/bad_position_unit"
printf 'name\n0 1kN\n' > "$t/bad_name_empty"
printf '0 1 kN extra\n' > "$t/bad_too_many_words"
printf '0 1kN\n2 nan\n' > "$t/bad_nan_load"
printf 'units kN\n0 0x98\n' > "$t/bad_hex_load"
printf 'units kN\n0 0x1p4\n' > "$t/bad_hex_float_load"
printf 'units kN\n0 inf\n' > "$t/bad_inf_load"
printf 'units kN\n0 nan(1)\n' > "$t/bad_nan_payload_load"
printf '0 150kN\n2.5x 150kN\n' > "$t/bad_position_junk"
printf '0 150kN\n0x2 150kN\n' > "$t/bad_position_hex"

# ---- meta: metadata text of one frame ----
m=$c/meta
# frame 0 of each stream of a small pipeline
meta_of() { # FILE: the metadata text of its first frame
    local len
    len=$(od -An -t u4 -j 12 -N 4 "$1" | tr -d ' ')
    tail -c +37 "$1" | head -c "$len"
}
(cd "$tmp" && pvkernel speed=70km/h fmax=5 modes=4 window=4 nq=8 z=2 > g.pv &&
    pvcouple g.pv > c.pv && pvload train=single c.pv > l.pv &&
    pvifft components=vz,pf l.pv > h.pv 2>/dev/null && pvstat h.pv > s.pv)
for k in g:ground c:coupled l:loaded h:history s:stat; do
    meta_of "$tmp/${k%%:*}.pv" > "$m/ok_${k#*:}"
done
pvgen n1=4 label1=f unit1=Hz n2=3 labels2=ux,uy,uz label2=component | pvcat set=soil.elastic=1 \
    'set=soil.lambda=1e7;soil.mu=1e7;soil.rho=1800;soil.delta=0.05' > "$tmp/e.pv"
meta_of "$tmp/e.pv" > "$m/ok_elastic_soil"
printf 'n1=3\nlabels1=a,b,c\nn2=2\ncoords2=-1,1e300\n' > "$m/ok_axes_only"
printf 'receivers.y=1,2,3,\nreceivers.z=\n' > "$m/ok_lists_only"
printf 'no equals sign\n' > "$m/bad_not_meta"
printf 'n1=3' > "$m/bad_no_newline"
printf 'soil.elastic=0\nsoil.lambda=1e7\nsoil.mu=-1\nsoil.rho=1800\nsoil.delta=0\n' > "$m/bad_soil_mu"
printf 'n1=2\nlabel1=component\nlabels1=ux,uz\nn2=1\nlabel2=receiver\nlabels2=r0\nn3=1\nlabel3=hydraulic\nlabels3=\n' > "$m/bad_chain_empty_name"
printf 'n1=2\nn3=4\n' > "$m/bad_axes_gap"
printf 'n1=3\nfuzz.count=2\n' > "$m/bad_count_mismatch"
printf 'n1=1\nlabel1=%s\n' "$(printf 'x%.0s' $(seq 70))" > "$m/bad_label_too_long"
printf 'n1=3\ncoords1=1,2\n' > "$m/bad_coords_count"
printf 'n1=-1\nreceivers.y=1,x\n' > "$m/bad_size_and_list"
printf 'n1=2\ncoords1=0x1,2\nreceivers.y=0x10\n' > "$m/bad_hex_numbers"
printf 'n1=2\ncoords1=1,inf\nreceivers.y=1,nan(2)\n' > "$m/bad_inf_nan_numbers"

# ---- select: select= line, frames= line, then the frame's metadata ----
s=$c/select
printf '\n\n' > "$s/ok_none"
printf 'component:uz\n0,2,5-9\n' > "$s/ok_name"
printf '2:1,f:3\n7-\n' > "$s/ok_index_number"
printf 'component:ux,component:2\n0\n' > "$s/ok_override"
printf 'receiver:r1\n1-3,10\nn1=2\nlabel1=t\nn2=2\nlabel2=receiver\nlabels2=r0,r1\n' > "$s/ok_custom_axes"
printf '4:1\n\n' > "$s/ok_unlabelled"
printf ',,component:uy,,z:0\n18446744073709551615\n' > "$s/ok_empty_terms"
printf 'component\n\n' > "$s/bad_no_colon"
printf 'depth:1\n\n' > "$s/bad_no_axis"
printf 'component:uq\n\n' > "$s/bad_name"
printf 'f:4\n\n' > "$s/bad_index"
printf 'f:-1\n\n' > "$s/bad_negative"
printf '\n1,,2\n' > "$s/bad_frames_syntax"
printf '\n5-3\n' > "$s/bad_frames_range"
printf '\n%s\n' "$(seq -s, 0 64)" > "$s/bad_frames_many"
printf '\n18446744073709551616\n' > "$s/bad_frames_overflow"
printf 'f:1\n\nn1=3\nfuzz.count=2\n' > "$s/bad_axes_mismatch"
printf '1:0\n\nn1=0\n' > "$s/bad_empty_axis"

# ---- set: the set= text; NUL; the metadata of the frame it edits ----
e=$c/set
printf 'note=hello' > "$e/ok_one"
printf 'label1=;unit1=' > "$e/ok_delete"
printf 'n1=3' > "$e/ok_axis_mismatch"
printf 'history=edited' > "$e/ok_history"
printf 'a=1;b=2;a=3;;c=x=y;b=' > "$e/ok_many"
printf 'note=Gr\303\274\303\237\te' > "$e/ok_utf8_tab"
printf 'k=v;k2=\0n1=2\nk=old\nk=older\nk2=gone\n' > "$e/ok_with_meta"
: > "$e/ok_empty"
printf 'x' > "$e/bad_no_equals"
printf 'a b=1' > "$e/bad_key"
printf 'v=a\001b' > "$e/bad_value_control"
printf 'v=\377' > "$e/bad_utf8"
printf 'a=1;b' > "$e/bad_later_item"
printf '=1' > "$e/bad_empty_key"
printf 'v=a\nb' > "$e/bad_newline"

# ---- site: site files (docs/SITES.md) ----
s=$c/site
printf 'halfspace\n' > "$s/ok_halfspace_only"
printf '# crust\nlayer thickness=1.5 soil=paper-elastic rho=1416\nhalfspace soil=paper\n' > "$s/ok_crust"
printf 'layer thickness=2m soil=paper mu=8MPa b=1e7\nlayer thickness=0.5 soil=paper-elastic mu=54MPa nu=0.3\nhalfspace soil=paper-elastic mu=60MPa\n' > "$s/ok_three_media"
printf 'layer thickness=1\n' > "$s/bad_no_halfspace"
printf 'layer soil=paper\nhalfspace\n' > "$s/bad_no_thickness"
printf 'layer thickness=1 colour=red\nhalfspace\n' > "$s/bad_unknown_key"
printf 'layer thickness=nan\nhalfspace\n' > "$s/bad_nan_thickness"
printf 'halfspace nu=0.5\n' > "$s/bad_nu"
printf 'halfspace\nlayer thickness=1\n' > "$s/bad_after_halfspace"
printf 'layer thickness=1 mu=-3MPa\nhalfspace\n' > "$s/bad_negative_mu"
printf 'layer thickness=1e5\nhalfspace\n' > "$s/bad_too_thick"
printf 'halfspace mu=0x10MPa\n' > "$s/bad_hex_mu"
printf 'halfspace rho=inf\n' > "$s/bad_inf_rho"
printf 'layer thickness=1.5.0\nhalfspace\n' > "$s/bad_trailing_junk"
: > "$s/bad_empty"

# ---- timetable: timetable files (docs/ASSESSMENT.md) ----
t=$c/timetable
printf 'passage train=ice3 speed=160km/h day=40 night=4 history=a.pv\n' > "$t/ok_one"
printf '# two\npassage train=a speed=30 day=1 night=0 history=/abs/a.pv\npassage train=a speed=30 day=0 night=2 spread=0.2 history=b.pv name=b\n' > "$t/ok_two"
printf 'passage train=x2000 speed=200km/h day=12 night=0 history=../h.pv name=fast # comment\n\n  # indented comment\npassage train=x2000 speed=100km/h day=0.5 night=3.25 spread=2 history=h.pv\n' > "$t/ok_three_comments"
printf 'passage train=a speed=30 day=1 night=1\n' > "$t/bad_no_history"
printf 'passage train=a speed=301 day=1 night=1 history=a.pv\n' > "$t/bad_speed"
printf 'passage train=a speed=30 day=nan night=1 history=a.pv\n' > "$t/bad_nan_count"
printf 'passage train=a speed=30 day=1 night=1 history=a.pv\npassage train=a speed=30 day=1 night=1 history=a.pv\n' > "$t/bad_duplicate"
printf 'passage train=a speed=30 day=0 night=0 history=a.pv\n' > "$t/bad_no_passages"
printf 'passage train=a speed=30 day=1 night=1 history=a.pv colour=red\n' > "$t/bad_unknown_key"
printf 'train=a\n' > "$t/bad_line_word"
printf 'passage train=a speed=30 day=0x10 night=1 history=a.pv\n' > "$t/bad_hex_count"
printf 'passage train=a speed=inf day=1 night=1 history=a.pv\n' > "$t/bad_inf_speed"
: > "$t/bad_empty"

# ---- roughness: band files (docs/ROUGHNESS.md) ----
g=$c/roughness
printf '# measured\n1m 10\n80cm 8\n63cm 6.5\n' > "$g/ok_three"
printf '31.5mm -5.0\n40mm -3.2\n25mm -5.6\n' > "$g/ok_unsorted_mm"
printf '2 20 # one band, a comment\n' > "$g/ok_one"
printf '1m 10\n80cm\n' > "$g/bad_one_word"
printf '1m 10\n40cm 8\n' > "$g/bad_gap"
printf '1m 10\n1.01m 9\n' > "$g/bad_same_band"
printf '1m 200\n' > "$g/bad_level"
printf '0 3\n' > "$g/bad_wavelength"
printf '1m 0x10\n' > "$g/bad_hex_level"
printf '1m 10\n80cm nan(1)\n' > "$g/bad_nan_level"
: > "$g/bad_empty"

# ---- building: building files (docs/BUILDING.md) ----
g=$c/building
printf 'name house\nfoundation all -10 M\nstorey -2 M\nstorey_high -1 M\namplification 6 M\n' > "$g/ok_fta"
printf '# measured in one house\nname h1\nfoundation 8 0 C\nfoundation 31.5 -5 S\nfoundation 125 -9 C\nfloor 22 0.04 S\n' > "$g/ok_bands_floor"
printf 'name bare\n' > "$g/ok_name_only"
printf 'name x\nfoundation 17 -2 M\n' > "$g/bad_band"
printf 'name x\nfloor 20 0.05 M\namplification 6 M\n' > "$g/bad_two_resonances"
printf 'name x\nstorey -2 Q\n' > "$g/bad_grade"
printf 'foundation all -5 M\n' > "$g/bad_no_name"
printf 'name x\nfoundation all nan M\n' > "$g/bad_nan"
printf 'name x\nfloor 20 M\n' > "$g/bad_arity"
: > "$g/bad_empty"

# ---- study: study files (docs/STUDIES.md) ----
y=$c/study
printf '# a sweep\naxis speed = 70:250:10km/h\nset LW = 240\nrun pvkernel speed=${speed} window=${LW/speed} > g.pv\nresult uz = pvstat g.pv\n' > "$y/ok_sweep"
printf 'random vs = lognormal 150 20%%\nrandom d = normal 0.05 0.01 truncate 0.01 0.1\nrandom h = uniform 1 3\ncorrelate vs h = 0.5\nsamples 50 lhs seed=3\nrun pvkernel mu=${1800*vs^2} delta=${d} h=${h} > g.pv\nresult a b = echo 1 2\n' > "$y/ok_random"
printf 'name zipped\naxis a = 1,2,3m\naxis t = ice3,x2000,paper5\ncombine zip\nthreads 2\nrun pvload train=${t} d=${a} $${HOME}\nresult r = echo 1\ndiscard g.pv\n' > "$y/ok_zip"
printf 'axis v = 1,2\nrun x ${v}\nfoo\nresult r = echo 1\n' > "$y/bad_keyword"
printf 'axis v = 1,2\nrun x ${v}\n' > "$y/bad_no_result"
printf 'axis v = 1:5\nrun x ${v}\nresult r = echo 1\n' > "$y/bad_range"
printf 'random a = normal 1 1\nrun x ${a}\nresult r = echo 1\n' > "$y/bad_no_samples"
printf 'axis v = 1,2\naxis w = 3,4\nrun x ${v}\nresult r = echo 1\n' > "$y/bad_same_cases"
printf 'axis v = 1,2\nrun x ${v} ${nope}\nresult r = echo 1\n' > "$y/bad_unknown_name"
printf 'axis v = 1,2\nrun x ${v/0}\nresult r = echo 1\n' > "$y/bad_division_by_zero"
: > "$y/bad_empty"

for h in frame args train meta select set site timetable roughness building study; do
    printf '%-7s %3d seeds\n' "$h" "$(find "$c/$h" -type f | wc -l)"
done
